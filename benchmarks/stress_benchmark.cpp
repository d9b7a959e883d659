// Stress, as OMPL's own planner tests do: many solve/clear cycles per planner at short time limits, setup() again
// after changing parameters, and limits that stop a solve in every phase; how late each solve returns after its
// limit, how many exact paths fail the independent check. Run it under the sanitized build
// (tools/run_sanitizers.sh builds one) for leaks: LeakSanitizer reports at exit.
//
//   stress_benchmark [CYCLES=1000] [PROBLEM=benchmarks/problems/planar_narrow.cfg] [SWEEP=100]
//
// For each of InteriorPoint and SeededInteriorPoint: CYCLES cycles at 1 ms and CYCLES at 10 ms (clear(), every
// 100th cycle a parameter changed and setup() again, solve with a timed termination condition), then SWEEP
// solves with limits spread over 1..300 ms (stopped in setup's field, the seed, the refinement, the direct side,
// or done). Prints one line per planner and limit: cycles, exact, exact but invalid, median / 99.9th percentile /
// largest lateness (return time - limit, ms), and the share within limit + 50 ms. STRESS_VERBOSE=S prints every
// solve that returned more than S seconds late.

#include "ompl_ip/geometry/PathVerifier.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/planners/SeededInteriorPoint.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/AllocatorSettings.h"

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Tally
    {
        std::vector<double> lateness;  // seconds after the limit
        int exact{0}, invalid{0};
    };

    double percentile(std::vector<double> v, double q)
    {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
    }

    void report(const std::string &planner, const std::string &limits, const Tally &t)
    {
        const auto within =
            std::count_if(t.lateness.begin(), t.lateness.end(), [](double late) { return late <= 0.050; });
        std::printf("| %s | %s | %zu | %d | %d | %.2f | %.2f | %.2f | %.2f %% |\n", planner.c_str(), limits.c_str(),
                    t.lateness.size(), t.exact, t.invalid, 1e3 * percentile(t.lateness, 0.5),
                    1e3 * percentile(t.lateness, 0.999),
                    1e3 * (t.lateness.empty() ? 0.0 : *std::max_element(t.lateness.begin(), t.lateness.end())),
                    t.lateness.empty() ? 0.0 : 100.0 * within / t.lateness.size());
        std::fflush(stdout);
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl_ip::keepAllocatorWorkspace();  // opt-in, before any factorization (ompl_ip/util/AllocatorSettings.h)
    const int cycles = argc > 1 ? std::atoi(argv[1]) : 1000;
    const std::string cfg =
        argc > 2 ? argv[2] : std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/planar_narrow.cfg";
    const int sweep = argc > 3 ? std::atoi(argv[3]) : 100;
    if (cycles < 1 || sweep < 0)
    {
        std::fprintf(stderr, "usage: stress_benchmark [CYCLES >= 1] [PROBLEM.cfg] [SWEEP >= 0]\n");
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    try
    {
        const ompl_ip::Problem problem = ompl_ip::loadProblem(cfg);
        ompl_ip::validateProblem(problem);
        const unsigned int dim = problem.scene->dimension();
        auto si = ompl_ip::createSpaceInformation(problem.scene);
        const ompl_ip::PathVerifier verifier(si, problem.scene);
        auto definition = [&]
        {
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::ScopedState<> start(si), goal(si);
            ompl_ip::rigid_body::poseToState(problem.start, start.get(), dim);
            ompl_ip::rigid_body::poseToState(problem.goal, goal.get(), dim);
            pdef->setStartAndGoalStates(start, goal);
            return pdef;
        };
        std::printf("%s, %d cycles per limit, %d sweep solves\n\n", problem.name.c_str(), cycles, sweep);
        std::printf(
            "| planner | limit | solves | exact | exact but invalid | median lateness (ms) | 99.9th pct (ms) "
            "| largest (ms) | within limit + 50 ms |\n|---|---|---|---|---|---|---|---|---|\n");
        const ompl::time::point begin = ompl::time::now();
        ompl::RNG rng;
        for (const std::string name : {"InteriorPoint", "SeededInteriorPoint"})
        {
            ob::PlannerPtr planner;
            if (name == "InteriorPoint")
                planner = std::make_shared<ompl_ip::InteriorPoint>(si, problem.scene);
            else
                planner = std::make_shared<ompl_ip::SeededInteriorPoint>(si, problem.scene);
            planner->setProblemDefinition(definition());
            planner->setup();
            auto run = [&](double limit, Tally &tally, bool changeParameters, int cycle)
            {
                planner->clear();
                if (changeParameters && cycle % 100 == 99)
                {
                    // Another parameter set, a new problem definition, setup() again.
                    const bool odd = (cycle / 100) % 2 == 1;
                    planner->params().setParam("time_steps", odd ? "40" : "50");
                    planner->params().setParam("collision_sampling", odd ? "midpoints" : "swept");
                    planner->setProblemDefinition(definition());
                    planner->setup();
                }
                const ob::ProblemDefinitionPtr &pdef = planner->getProblemDefinition();
                pdef->clearSolutionPaths();
                const ompl::time::point start = ompl::time::now();
                const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(limit));
                tally.lateness.push_back(ompl::time::seconds(ompl::time::now() - start) - limit);
                if (std::getenv("STRESS_VERBOSE") && tally.lateness.back() > std::atof(std::getenv("STRESS_VERBOSE")))
                    std::fprintf(stderr, "%s: cycle %d, limit %.3f s: returned %.1f ms late (%s)\n", name.c_str(),
                                 cycle, limit, 1e3 * tally.lateness.back(), status.asString().c_str());
                if (status == ob::PlannerStatus::EXACT_SOLUTION)
                {
                    ++tally.exact;
                    if (!verifier.verify(*pdef->getSolutionPath()->as<og::PathGeometric>()).valid)
                        ++tally.invalid;
                }
            };
            for (double limit : {0.001, 0.010})
            {
                Tally tally;
                for (int c = 0; c < cycles; ++c)
                    run(limit, tally, true, c);
                report(name, std::to_string(static_cast<int>(limit * 1e3)) + " ms", tally);
            }
            Tally swept;
            for (int c = 0; c < sweep; ++c)
                run(rng.uniformReal(0.001, 0.300), swept, false, c);
            if (sweep > 0)
                report(name, "1-300 ms", swept);
        }
        std::printf("\nwall time %.1f s\n", ompl::time::seconds(ompl::time::now() - begin));
        return 0;
    }
    catch (const ompl::Exception &e)
    {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
}
