#ifndef OMPL_IP_BENCHMARKS_COMMON_GOOGLE_BENCHMARK_MAIN_
#define OMPL_IP_BENCHMARKS_COMMON_GOOGLE_BENCHMARK_MAIN_

// The main() body of the Google Benchmark programs: the allocator settings the figures are measured with (an opt-in,
// ompl_ip/util/AllocatorSettings.h), then Google Benchmark's own run.

#include "ompl_ip/util/AllocatorSettings.h"

#include <benchmark/benchmark.h>

namespace benchmark_common
{
    /** \brief Runs the registered benchmarks with \e argc / \e argv (Google Benchmark's flags); 1 for a flag it does
        not know. \e before runs first, after the allocator settings. */
    template <typename Before>
    int runGoogleBenchmarks(int argc, char **argv, const Before &before)
    {
        ompl_ip::keepAllocatorWorkspace();
        before();
        benchmark::Initialize(&argc, argv);
        if (benchmark::ReportUnrecognizedArguments(argc, argv))
            return 1;
        benchmark::RunSpecifiedBenchmarks();
        benchmark::Shutdown();
        return 0;
    }
}  // namespace benchmark_common

#endif
