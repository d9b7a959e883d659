// Solve time and success of InteriorPoint and RRTConnect on the goal sets of the paper scenes, in one run on
// one core, each run checked independently. Prints a Markdown table (the figures of benchmarks/README.md).
//
//   goal_set_benchmark [TIME_LIMIT=5] [--scene NAME]... [PLANNER_SPEC...]
//   (default: the three paper scenes; planners InteriorPoint RRTConnect)

#include "common/GoalSetRuns.h"
#include "ompl_ip/geometry/PathVerifier.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/planners/PlannerRegistry.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/AllocatorSettings.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

using ompl_ip::benchmarks::median;

int main(int argc, char **argv)
{
    ompl_ip::keepAllocatorWorkspace();  // opt-in, before any factorization (ompl_ip/util/AllocatorSettings.h)
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(1);
    const std::optional<double> limitArgument = ompl_ip::benchmarks::timeLimitArgument(
        argc, argv, 5.0, "goal_set_benchmark [TIME_LIMIT=5] [--scene NAME]... [PLANNER_SPEC]...");
    if (!limitArgument)
        return 2;
    const double limit = *limitArgument;
    std::vector<std::string> planners, scenes;
    for (int i = 2; i < argc; ++i)
    {
        if (std::string(argv[i]) == "--scene" && i + 1 < argc)
            scenes.push_back(argv[++i]);
        else
            planners.push_back(argv[i]);
    }
    if (scenes.empty())
        scenes = {"planar_narrow", "cartesian_narrow", "cartesian_maze"};
    if (planners.empty())
        planners = {"InteriorPoint", "RRTConnect"};

    std::printf(
        "| scene | planner | goals | success | median time (s) | 90th pct time (s) | median setup (s) | median length "
        "| "
        "Ipopt iterations (median) | evaluation share |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string &scene : scenes)
    {
        const ompl_ip::Problem problem =
            ompl_ip::loadProblem(std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/" + scene + ".cfg");
        for (const std::string &name : planners)
        {
            std::vector<double> times, setups, lengths, iterations;
            double optimization = 0.0, evaluation = 0.0;
            unsigned int successes = 0;
            for (const Eigen::Isometry3d &goalPose : problem.goalSet)
            {
                auto si = ompl_ip::createSpaceInformation(problem.scene);
                auto pdef = ompl_ip::benchmarks::goalProblem(si, problem, goalPose);
                auto planner = ompl_ip::PlannerRegistry::instance().create(ompl_ip::PlannerSpec::parse(name), si);
                planner->setProblemDefinition(pdef);
                const ompl::time::point setupBegin = ompl::time::now();
                planner->setup();  // InteriorPoint: the heat method and the geodesic field to this goal
                setups.push_back(ompl::time::seconds(ompl::time::now() - setupBegin));
                const ompl::time::point begin = ompl::time::now();
                const ompl::base::PlannerStatus status = planner->solve(limit);
                const double elapsed = ompl::time::seconds(ompl::time::now() - begin);
                bool ok = false;
                if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
                {
                    const auto &path = *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
                    ok = ompl_ip::PathVerifier(si, problem.scene).verify(path).valid;
                    if (ok)
                        lengths.push_back(path.length());
                }
                successes += ok;
                times.push_back(ok ? elapsed : limit);  // a failure counts as the whole limit
                if (auto ip = std::dynamic_pointer_cast<ompl_ip::InteriorPoint>(planner))
                {
                    iterations.push_back(std::stod(ip->getPlannerProgressProperties().at("iterations INTEGER")()));
                    optimization += ip->optimizationTime().first;
                    evaluation += ip->optimizationTime().second;
                }
            }
            std::vector<double> sorted = times;
            std::sort(sorted.begin(), sorted.end());
            const double p90 = sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(0.9 * sorted.size()))];
            char iterationText[32] = "-", shareText[32] = "-";
            if (!iterations.empty())
            {
                std::snprintf(iterationText, sizeof(iterationText), "%.0f", median(iterations));
                std::snprintf(shareText, sizeof(shareText), "%.0f %%",
                              100.0 * evaluation / std::max(optimization, 1e-12));
            }
            std::printf("| %s | %s | %zu | %.2f | %.3f | %.3f | %.3f | %.3f | %s | %s |\n", scene.c_str(), name.c_str(),
                        problem.goalSet.size(), static_cast<double>(successes) / problem.goalSet.size(), median(times),
                        p90, median(setups), median(lengths), iterationText, shareText);
            std::fflush(stdout);
        }
    }
    return 0;
}
