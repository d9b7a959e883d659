// IsolatedBenchmark: OMPL's Benchmark with a child process per run, so that a crashing planner loses only its runs.

#include "CliRunner.h"

#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/tools/IsolatedBenchmark.h"
#include "ompl_ip/robot/RigidBodyState.h"

#include <ompl/base/Planner.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_ip;
using ompl_ip::test::readText;
using ompl_ip::test::temporaryDirectory;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    /** A planner that takes the process down in every run (as OMPL 1.5.2's kBITstar does under Benchmark on some
        problems). It aborts rather than segfaults so that a sanitized build reports nothing. */
    class CrashingPlanner : public ob::Planner
    {
    public:
        explicit CrashingPlanner(const ob::SpaceInformationPtr &si) : ob::Planner(si, "Crashing") {}
        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &) override { std::abort(); }
    };

    /** The planar easy problem in a SimpleSetup. */
    og::SimpleSetup easySetup()
    {
        const Problem problem = loadProblem(problems + "planar_easy.cfg");
        og::SimpleSetup setup(createSpaceInformation(problem.scene));
        ob::ScopedState<> start(setup.getSpaceInformation()), goal(setup.getSpaceInformation());
        rigid_body::poseToState(problem.start, start.get(), 2);
        rigid_body::poseToState(problem.goal, goal.get(), 2);
        setup.setStartAndGoalStates(start, goal);
        return setup;
    }
}  // namespace

TEST(IsolatedBenchmark, ACrashingPlannerLosesOnlyItsRunsWhichAreRecordedAsCrashed)
{
    og::SimpleSetup setup = easySetup();
    IsolatedBenchmark benchmark(setup, "easy");
    benchmark.addPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));
    benchmark.addPlanner(std::make_shared<CrashingPlanner>(setup.getSpaceInformation()));
    benchmark.addPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));
    std::vector<std::size_t> seen;
    benchmark.setPreRunEvent([&](const ob::PlannerPtr &) { seen.push_back(benchmark.completedRuns()); });
    benchmark.setPostRunEvent([](const ob::PlannerPtr &, ompl::tools::Benchmark::RunProperties &run)
                              { run["from the post-run event INTEGER"] = "7"; });
    benchmark.benchmark(ompl::tools::Benchmark::Request(5.0, 4096.0, 3, 0.05, false, false, false));

    EXPECT_EQ(benchmark.crashedRuns(), 3u);
    EXPECT_EQ(benchmark.completedRuns(), 9u);
    EXPECT_TRUE(seen.empty());  // the events ran in the children
    const auto &experiment = benchmark.getRecordedExperimentData();
    ASSERT_EQ(experiment.planners.size(), 3u);
    const std::string crash = std::to_string(static_cast<int>(ob::PlannerStatus::CRASH));
    const std::string exact = std::to_string(static_cast<int>(ob::PlannerStatus::EXACT_SOLUTION));
    for (std::size_t p = 0; p < 3; ++p)
    {
        const auto &planner = experiment.planners[p];
        ASSERT_EQ(planner.runs.size(), 3u) << planner.name;
        ASSERT_EQ(planner.runsProgressData.size(), 3u) << planner.name;
        std::set<std::string> lengths;
        for (const auto &run : planner.runs)
        {
            if (p == 1)
            {
                EXPECT_EQ(run.at("status ENUM"), crash);
                EXPECT_EQ(run.at("solved BOOLEAN"), "0");
                EXPECT_EQ(run.at("crashed BOOLEAN"), "1");
                EXPECT_GE(std::stod(run.at("time REAL")), 0.0);
                continue;
            }
            // The runs after the crash are there, whole: OMPL's properties and the post-run event's.
            EXPECT_EQ(run.at("status ENUM"), exact) << planner.name;
            EXPECT_EQ(run.at("crashed BOOLEAN"), "0");
            EXPECT_EQ(run.at("from the post-run event INTEGER"), "7");
            lengths.insert(run.at("solution length REAL"));
        }
        if (p != 1)
        {
            // Every run is a sample of its own (the seed generator advances between children).
            EXPECT_EQ(lengths.size(), 3u) << planner.name;
        }
    }

    // The log names the crash as Planner Arena shows it.
    const std::string dir = temporaryDirectory();
    ASSERT_TRUE(benchmark.saveResultsToFile((dir + "/easy.log").c_str()));
    const std::string log = readText(dir + "/easy.log");
    EXPECT_NE(log.find("Crash"), std::string::npos);
    EXPECT_NE(log.find("crashed BOOLEAN"), std::string::npos);
    EXPECT_NE(log.find("3 planners"), std::string::npos);
}

TEST(IsolatedBenchmark, RefusesWhatItCannotRun)
{
    og::SimpleSetup setup = easySetup();
    IsolatedBenchmark empty(setup, "easy");
    EXPECT_THROW(empty.benchmark(ompl::tools::Benchmark::Request(1.0, 4096.0, 1)), ompl::Exception);
    IsolatedBenchmark noRuns(setup, "easy");
    noRuns.addPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));
    EXPECT_THROW(noRuns.benchmark(ompl::tools::Benchmark::Request(1.0, 4096.0, 0)), ompl::Exception);
}
