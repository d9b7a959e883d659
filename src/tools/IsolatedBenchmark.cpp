#include "ompl_ip/tools/IsolatedBenchmark.h"
#include "ompl_ip/util/ChildProcess.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/PlannerStatus.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>

namespace
{
    using ompl::tools::Benchmark;

    /** \brief A string, length first: the child's results go through a pipe. */
    void put(std::string &out, const std::string &text)
    {
        const std::uint64_t size = text.size();
        out.append(reinterpret_cast<const char *>(&size), sizeof(size));
        out.append(text);
    }

    void put(std::string &out, const std::map<std::string, std::string> &map)
    {
        put(out, std::to_string(map.size()));
        for (const auto &[key, value] : map)
        {
            put(out, key);
            put(out, value);
        }
    }

    /** \brief Reads what put() wrote; every read fails (returns false) past the end. */
    class Reader
    {
    public:
        explicit Reader(const std::string &data) : data_(data) {}

        bool get(std::string &text)
        {
            std::uint64_t size = 0;
            if (data_.size() - at_ < sizeof(size))
                return false;
            std::memcpy(&size, data_.data() + at_, sizeof(size));
            at_ += sizeof(size);
            if (data_.size() - at_ < size)
                return false;
            text.assign(data_, at_, size);
            at_ += size;
            return true;
        }

        bool get(std::map<std::string, std::string> &map)
        {
            std::string count, key, value;
            if (!get(count))
                return false;
            for (unsigned long i = 0, n = std::stoul(count); i < n; ++i)
            {
                if (!get(key) || !get(value))
                    return false;
                map[key] = value;
            }
            return true;
        }

        bool atEnd() const { return at_ == data_.size(); }

    private:
        const std::string &data_;
        std::size_t at_{0};
    };

    /** \brief What one run of one planner in the child gives back: the run, its progress data, the planner's
        common properties and progress property names. */
    std::string serialize(const Benchmark::PlannerExperiment &experiment)
    {
        std::string out;
        put(out, experiment.runs.at(0));
        put(out, experiment.common);
        put(out, std::to_string(experiment.progressPropertyNames.size()));
        for (const std::string &name : experiment.progressPropertyNames)
            put(out, name);
        const Benchmark::RunProgressData progress =
            experiment.runsProgressData.empty() ? Benchmark::RunProgressData{} : experiment.runsProgressData[0];
        put(out, std::to_string(progress.size()));
        for (const auto &entry : progress)
            put(out, entry);
        return out;
    }

    bool deserialize(const std::string &data, Benchmark::RunProperties &run, Benchmark::RunProperties &common,
                     std::vector<std::string> &progressNames, Benchmark::RunProgressData &progress)
    {
        Reader in(data);
        std::string count;
        if (!in.get(run) || !in.get(common) || !in.get(count))
            return false;
        progressNames.assign(std::stoul(count), "");
        for (std::string &name : progressNames)
            if (!in.get(name))
                return false;
        if (!in.get(count))
            return false;
        progress.assign(std::stoul(count), {});
        for (auto &entry : progress)
            if (!in.get(entry))
                return false;
        return in.atEnd();
    }
}  // namespace

void ompl_ip::IsolatedBenchmark::benchmark(const Request &request)
{
    OMPL_IP_REQUIRE(gsetup_, "IsolatedBenchmark: only geometric planning (a geometric::SimpleSetup) is supported");
    OMPL_IP_REQUIRE(!planners_.empty(), "IsolatedBenchmark: no planners added");
    OMPL_IP_REQUIRE(request.runCount > 0, "IsolatedBenchmark: the request has no runs");
    completed_ = crashed_ = 0;

    // What Benchmark::benchmark records about the experiment.
    exp_.planners.clear();
    exp_.maxTime = request.maxTime;
    exp_.maxMem = request.maxMem;
    exp_.runCount = request.runCount;
    exp_.host = ompl::machine::getHostname();
    exp_.cpuInfo = ompl::machine::getCPUInfo();
    exp_.seed = ompl::RNG::getSeed();
    exp_.startTime = ompl::time::now();
    std::stringstream setupInfo;
    gsetup_->setup();
    gsetup_->print(setupInfo);
    exp_.setupInfo = setupInfo.str();

    Request single = request;
    single.runCount = 1;
    single.displayProgress = false;
    for (const ompl::base::PlannerPtr &planner : planners_)
    {
        PlannerExperiment experiment;
        experiment.name = "geometric_" + planner->getName();  // as Benchmark names it
        for (unsigned int r = 0; r < request.runCount; ++r)
        {
            // The child's planners draw their random numbers from the generator's next seeds: advanced here, so
            // every run is another sample (and the same ones again for the same --seed).
            {
                ompl::RNG advance;
            }
            const ompl::time::point begin = ompl::time::now();
            const ChildProcessResult child = runInChildProcess(
                [&]
                {
                    // The child: OMPL's Benchmark of this planner for one run; its record goes to the parent.
                    Benchmark one(*gsetup_, exp_.name);
                    one.addPlanner(planner);
                    one.setPlannerSwitchEvent(plannerSwitch_);
                    one.setPreRunEvent(preRun_);
                    one.setPostRunEvent(postRun_);
                    one.benchmark(single);
                    return serialize(one.getRecordedExperimentData().planners.at(0));
                });
            const double elapsed = ompl::time::seconds(ompl::time::now() - begin);

            RunProperties run, common;
            std::vector<std::string> progressNames;
            RunProgressData progress;
            const bool ok = child.completed && deserialize(child.output, run, common, progressNames, progress);
            if (ok)
            {
                run["crashed BOOLEAN"] = "0";
                if (experiment.common.empty())
                    experiment.common = common;
                if (experiment.progressPropertyNames.empty())
                    experiment.progressPropertyNames = progressNames;
            }
            else
            {
                ++crashed_;
                OMPL_ERROR("IsolatedBenchmark: run %u of %s crashed (%s); recorded as crashed, going on", r + 1,
                           experiment.name.c_str(), child.ending.c_str());
                run.clear();
                run["status ENUM"] = std::to_string(static_cast<int>(ompl::base::PlannerStatus::CRASH));
                run["solved BOOLEAN"] = "0";
                run["crashed BOOLEAN"] = "1";
                run["time REAL"] = std::to_string(elapsed);
                progress.clear();
            }
            experiment.runs.push_back(run);
            experiment.runsProgressData.push_back(progress);
            ++completed_;
        }
        exp_.planners.push_back(experiment);
    }
    exp_.totalDuration = ompl::time::seconds(ompl::time::now() - exp_.startTime);
}
