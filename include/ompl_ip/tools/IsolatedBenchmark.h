#ifndef OMPL_IP_TOOLS_ISOLATED_BENCHMARK_
#define OMPL_IP_TOOLS_ISOLATED_BENCHMARK_

#include <ompl/tools/benchmark/Benchmark.h>

#include <cstddef>

namespace ompl_ip
{
    /** \brief OMPL's Benchmark with every run in a child process of its own, so that a planner that crashes (OMPL
        1.5.2's kBITstar segfaults under Benchmark on some problems) loses only that run: it is recorded with
        status CRASH (`status ENUM` "Crash" in the log and in Planner Arena's database), `solved` 0, its wall
        time and `crashed BOOLEAN` 1, and the campaign goes on. Every other run is OMPL's own Benchmark of that
        planner for one run, in the child (the pre-run and post-run events run there too; what the post-run event
        adds to the run's properties comes back), so the log is the one Benchmark would have written.

        The child is a fork of this process: the problem, the planners and their parameters are shared as they
        are at the run; the random seed generator is advanced before every fork, so runs are independent samples
        and the whole benchmark is reproducible from one seed. POSIX only. */
    class IsolatedBenchmark : public ompl::tools::Benchmark
    {
    public:
        using ompl::tools::Benchmark::Benchmark;

        /** \brief Run \e request's runs of every planner, each in a child process. */
        void benchmark(const Request &request) override;

        /** \brief The runs done so far (in the pre-run event of run k: k, counting every planner's). */
        std::size_t completedRuns() const { return completed_; }

        /** \brief The runs that crashed in the last benchmark(). */
        std::size_t crashedRuns() const { return crashed_; }

    private:
        /** \brief Runs done so far, crashed ones among them. */
        std::size_t completed_{0}, crashed_{0};
    };
}  // namespace ompl_ip

#endif
