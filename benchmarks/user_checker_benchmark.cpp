// ompl_ip's planners and refiner in an OMPL user's own program: the user's validity checker (a lambda over FCL on a
// robot of their own, common/UserCheckers.h) is the judge, the problem's scene only the optimizer's model.
//
//   user_checker_benchmark refine [--calls N] [--time S] [--extension E] [--seed N]
//       N refine calls (default 40) per scene on fresh RRTConnect paths of the user's space, the user's robot
//       stretched by E robot lengths at each end (default 0.05; stricter than the scene): how many were refined,
//       by the optimizer itself, and how many returned paths fail the user's PathGeometric::check() (must be 0).
//   user_checker_benchmark plan [--runs N] [--time S] [--extension E] [--seed N]
//       InteriorPoint, N runs (default 10) per scene within S seconds (default 10), with ompl_ip's own checker and
//       with the user's checker whose robot is E longer at each end: success, median time, and the ratio.
//   user_checker_benchmark overhead [--calls N]
//   (--problem FILE, repeatable, instead of a mode's own problems; --verbose for OMPL's debug messages)
//       What PathAcceptance::check() costs per call on InteriorPoint's path with ompl_ip's checker (the
//       SpaceInformation's checks and the independent one) and with the user's (the user's checks alone).

#include "common/Arguments.h"
#include "common/ProblemDefinition.h"
#include "common/UserCheckers.h"

#include "ompl_ip/geometry/PathAcceptance.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/planners/InteriorPointSimplifier.h"
#include "ompl_ip/util/AllocatorSettings.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <vector>
#include <vector>

using namespace ompl_ip;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace po = boost::program_options;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    double median(std::vector<double> values)
    {
        if (values.empty())
            return std::nan("");
        std::sort(values.begin(), values.end());
        const std::size_t n = values.size();
        return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    }

    void refine(const std::vector<std::string> &files, unsigned int calls, double seconds, double extension)
    {
        std::printf(
            "| problem | refine calls | refined | by the optimizer | OMPL's shortcut | kept as given | "
            "failing the user's check | median refine time (s) |\n|---|---|---|---|---|---|---|---|\n");
        unsigned int allCalls = 0, allFailing = 0, allOptimized = 0;
        for (const std::string &file : files)
        {
            const Problem problem = loadProblem(file.front() == '/' ? file : problems + file);
            const ScenePtr user = user_checker::stretchedScene(*problem.scene, extension);
            const ob::SpaceInformationPtr si = user_checker::userSpaceInformation(*problem.scene, user);
            InteriorPointSimplifier refiner(si, nullptr, nullptr, problem.scene);
            unsigned int refined = 0, optimized = 0, failing = 0, done = 0;
            std::vector<double> times;
            for (unsigned int call = 0; call < calls; ++call)
            {
                auto pdef = problemDefinition(si, problem);
                og::RRTConnect rrt(si);
                rrt.setProblemDefinition(pdef);
                rrt.setup();
                if (rrt.ob::Planner::solve(60.0) != ob::PlannerStatus::EXACT_SOLUTION)
                    continue;
                og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
                ++done;
                if (refiner.refine(path, seconds))
                {
                    ++refined;
                    optimized += refiner.lastResult().optimized ? 1 : 0;
                }
                failing += path.check() ? 0 : 1;
                times.push_back(refiner.lastResult().time);
            }
            std::printf("| %s | %u | %u | %u | %u | %u | %u | %.3f |\n", problem.name.c_str(), done, refined, optimized,
                        refined - optimized, done - refined, failing, median(times));
            std::fflush(stdout);
            allCalls += done;
            allFailing += failing;
            allOptimized += optimized;
        }
        std::printf(
            "\n%u refine calls, %u refined by the optimizer (%.2f), %u returned paths failing the user's "
            "check\n",
            allCalls, allOptimized, allCalls ? static_cast<double>(allOptimized) / allCalls : 0.0, allFailing);
    }

    /** InteriorPoint on \e problem in \e si, \e runs times: successes and their times. */
    std::pair<unsigned int, std::vector<double>> planRuns(const Problem &problem, const ob::SpaceInformationPtr &si,
                                                          unsigned int runs, double seconds, unsigned int &failing)
    {
        unsigned int solved = 0;
        std::vector<double> times;
        for (unsigned int run = 1; run <= runs; ++run)
        {
            auto pdef = problemDefinition(si, problem);
            InteriorPoint planner(si, problem.scene);
            planner.setRandomSeed(run);
            planner.setProblemDefinition(pdef);
            planner.setup();
            const ompl::time::point begin = ompl::time::now();
            if (planner.solve(ob::timedPlannerTerminationCondition(seconds)) != ob::PlannerStatus::EXACT_SOLUTION)
                continue;
            times.push_back(ompl::time::seconds(ompl::time::now() - begin));
            ++solved;
            failing += pdef->getSolutionPath()->as<og::PathGeometric>()->check() ? 0 : 1;
        }
        return {solved, times};
    }

    void plan(const std::vector<std::string> &files, unsigned int runs, double seconds, double extension)
    {
        std::printf(
            "| problem | ompl_ip's checker: solved | median (s) | the user's, %.2f longer at each end: solved | "
            "median (s) | ratio | failing the user's check |\n|---|---|---|---|---|---|---|\n",
            extension);
        for (const std::string &file : files)
        {
            const Problem problem = loadProblem(file.front() == '/' ? file : problems + file);
            unsigned int failing = 0;
            const auto own = planRuns(problem, createSpaceInformation(problem.scene), runs, seconds, failing);
            const ob::SpaceInformationPtr si = user_checker::userSpaceInformation(
                *problem.scene, user_checker::stretchedScene(*problem.scene, extension));
            const auto theirs = planRuns(problem, si, runs, seconds, failing);
            std::printf("| %s | %u/%u | %.3f | %u/%u | %.3f | %.2f | %u |\n", problem.name.c_str(), own.first, runs,
                        median(own.second), theirs.first, runs, median(theirs.second),
                        own.first ? static_cast<double>(theirs.first) / own.first : 0.0, failing);
            std::fflush(stdout);
        }
    }

    void overhead(const std::vector<std::string> &files, unsigned int calls)
    {
        std::printf(
            "| problem | path states | ompl_ip's checker: PathAcceptance::check (ms) | of which the independent "
            "check (ms) | the user's checker (ms) |\n|---|---|---|---|---|\n");
        for (const std::string &file : files)
        {
            const Problem problem = loadProblem(file.front() == '/' ? file : problems + file);
            const ob::SpaceInformationPtr ours = createSpaceInformation(problem.scene);
            auto pdef = problemDefinition(ours, problem);
            InteriorPoint planner(ours, problem.scene);
            planner.setProblemDefinition(pdef);
            planner.setup();
            if (planner.solve(ob::timedPlannerTerminationCondition(10.0)) != ob::PlannerStatus::EXACT_SOLUTION)
                continue;
            const og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
            const ob::SpaceInformationPtr theirs =
                user_checker::userSpaceInformation(*problem.scene, user_checker::trimmedScene(*problem.scene));
            og::PathGeometric userPath(theirs);
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                userPath.append(path.getState(i));
            const PathAcceptance own(ours, problem.scene), user(theirs, problem.scene);
            auto perCall = [calls](const auto &f)
            {
                const ompl::time::point begin = ompl::time::now();
                for (unsigned int i = 0; i < calls; ++i)
                    f();
                return 1e3 * ompl::time::seconds(ompl::time::now() - begin) / calls;
            };
            const double ownTime = perCall([&] { own.check(path); });
            const double verifierTime = perCall([&] { own.verifier().verify(path); });
            const double userTime = perCall([&] { user.check(userPath); });
            std::printf("| %s | %zu | %.3f | %.3f | %.3f |\n", problem.name.c_str(), path.getStateCount(), ownTime,
                        verifierTime, userTime);
            std::fflush(stdout);
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    po::options_description options("user_checker_benchmark refine|plan|overhead [options]");
    options.add_options()("help", "this message")("calls", po::value<unsigned int>()->default_value(40),
                                                  "refine: calls per problem; overhead: repetitions")(
        "runs", po::value<unsigned int>()->default_value(10), "plan: runs per problem and checker")(
        "time", po::value<double>()->default_value(10.0), "seconds per refine call or plan run")(
        "extension", po::value<double>()->default_value(0.05),
        "how much farther the user's robot reaches at each end, in robot lengths")(
        "seed", po::value<unsigned long>()->default_value(1), "OMPL's random seed")(
        "problem", po::value<std::vector<std::string>>(),
        "a problem file, absolute or under benchmarks/problems/ (repeatable; default: the mode's own list)")(
        "verbose", "OMPL's debug messages")("mode", po::value<std::string>(), "refine, plan or overhead");
    const std::optional<po::variables_map> parsed =
        benchmark_arguments::parse(argc, argv, options, "user_checker_benchmark", "mode", 1);
    if (!parsed)
        return 2;
    const po::variables_map &vm = *parsed;
    const std::string mode = vm.count("mode") ? vm["mode"].as<std::string>() : "";
    if (vm.count("help") || (mode != "refine" && mode != "plan" && mode != "overhead"))
    {
        std::cerr << options << "\n";
        return vm.count("help") ? 0 : 2;
    }
    const double seconds = vm["time"].as<double>(), extension = vm["extension"].as<double>();
    if (!(seconds > 0.0) || !(extension >= 0.0))
    {
        std::cerr << "--time must be > 0 and --extension >= 0\n";
        return 2;
    }
    ompl::RNG::setSeed(vm["seed"].as<unsigned long>());
    ompl::msg::setLogLevel(vm.count("verbose") ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_ERROR);
    keepAllocatorWorkspace();
    auto files = [&vm](std::vector<std::string> defaults)
    { return vm.count("problem") ? vm["problem"].as<std::vector<std::string>>() : defaults; };
    if (mode == "refine")
        refine(files({"planar_narrow.cfg", "planar_bugtrap.cfg", "cartesian_two_holes.cfg", "meshes/rod_trap.cfg",
                      "meshes/wall_hole_L.cfg"}),
               vm["calls"].as<unsigned int>(), seconds, extension);
    else if (mode == "plan")
        plan(files({"planar_narrow.cfg", "cartesian_narrow.cfg", "meshes/wall_hole_L.cfg", "meshes/rod_trap.cfg"}),
             vm["runs"].as<unsigned int>(), seconds, extension);
    else
        overhead(files({"planar_narrow.cfg", "cartesian_narrow.cfg", "meshes/wall_hole_L.cfg", "meshes/rod_trap.cfg"}),
                 vm["calls"].as<unsigned int>());
    return 0;
}
