#include "CommandLine.h"
#include "Commands.h"

#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/JsonObject.h"
#include "ompl_ip/io/PathFile.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/optimization/PathMetrics.h"
#include "ompl_ip/planners/InteriorPointSimplifier.h"
#include "ompl_ip/planners/PathRepair.h"
#include "ompl_ip/planners/PlannerRegistry.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <iostream>

namespace po = boost::program_options;

int ompl_ip::cli::refine(const std::vector<std::string> &arguments)
{
    po::options_description options("ompl_ip refine FILE.cfg --path-in F [options]");
    // clang-format off
    options.add_options()
        ("help,h", "this help")
        ("motion-checking", po::value<std::string>()->default_value("auto"), kMotionCheckingHelp)
        ("problem", po::value<std::string>(), "the problem file (.cfg)")
        ("path-in", po::value<std::string>(), "the path to refine, in OMPL.app's path format")
        ("time", po::value<double>()->default_value(10.0), "time limit, seconds")
        ("params", po::value<std::string>(), "optimizer parameters, key=value,... (InteriorPoint's names)")
        ("path-out", po::value<std::string>(), "write the refined path (the input when it was not refined)")
        ("json", "print a JSON summary on stdout")
        ("verbose,v", "print OMPL's informational messages on stderr");
    // clang-format on
    const std::optional<po::variables_map> parsed =
        parseCommand(arguments, options, "refine", "ompl_ip refine FILE.cfg --path-in F");
    if (!parsed)
        return SUCCESS;
    const po::variables_map &vm = *parsed;
    if (!vm.count("path-in"))
        throw InputError("refine: no path given (--path-in F)");
    if (vm.count("verbose"))
        ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
    const double timeLimit = vm["time"].as<double>();
    if (!std::isfinite(timeLimit) || timeLimit <= 0.0)
        throw InputError("--time " + std::to_string(timeLimit) + ": must be a positive number of seconds");

    const Problem problem = loadProblem(vm["problem"].as<std::string>());
    validateProblem(problem);
    const unsigned int dim = problem.scene->dimension();
    auto si = spaceInformation(problem, vm);
    ompl::geometric::PathGeometric path = path_file::read(vm["path-in"].as<std::string>(), si, dim);
    if (path.getStateCount() < 2)
        throw InputError(vm["path-in"].as<std::string>() + ": a path needs at least two states");

    InteriorPointSimplifier refiner(si);
    if (vm.count("params"))
        PlannerRegistry::setParameters(
            refiner.optimizer(),
            PlannerSpec::parse("InteriorPoint[" + vm["params"].as<std::string>() + "]").parameters);
    const ompl::time::point begin = ompl::time::now();
    // The input must be valid by the rules the planners plan by (OMPL.app's for a mesh robot: every state free
    // and every motion accepted by OMPL's discrete motion validator at its resolution).
    const std::string &pathFile = vm["path-in"].as<std::string>();
    const PathCheck input = PathAcceptance(si, problem.scene).check(path);
    if (input.defect == PathCheck::Defect::STATE)
        throw InputError(pathFile + ": state " + std::to_string(input.index) + " is " +
                         (si->satisfiesBounds(path.getState(input.index)) ? "in collision" : "out of bounds") + " in " +
                         problem.file);
    if (input.defect == PathCheck::Defect::MOTION)
        throw InputError(pathFile + ": the motion from state " + std::to_string(input.index) + " to " +
                         std::to_string(input.index + 1) + " collides in " + problem.file + " (" +
                         motionCheckingName(resolveMotionChecking(*problem.scene, checking(vm))) + " motion checking)");
    const PathMetrics before = measurePath(si, problem.scene, path);
    // A clip between the states OMPL's motion checking looked at is repaired first, so that whatever comes out,
    // refined or not, passes the independent check.
    const ompl::base::PlannerTerminationCondition ptc = ompl::base::timedPlannerTerminationCondition(timeLimit);
    RepairResult repair;
    if (!before.valid)
        repair = PathRepair(si, problem.scene).repair(path, ptc);
    // The refiner gets the time left as a limit (it plans its stages by it).
    const double left = timeLimit - ompl::time::seconds(ompl::time::now() - begin);
    const bool refined = (repair.valid || before.valid) && left > 0.0 ? refiner.refine(path, left) : false;
    const PathMetrics after = measurePath(si, problem.scene, path);
    const RefinementResult &result = refiner.lastResult();
    const double elapsed = ompl::time::seconds(ompl::time::now() - begin);

    if (vm.count("path-out"))
        path_file::write(vm["path-out"].as<std::string>(), path, dim);
    if (vm.count("json"))
    {
        JsonObject json;
        json.add("problem", problem.name)
            .add("refined", refined)
            .add("optimized", result.optimized)
            .add("shortcut_after", result.shortcutAfter)
            .add("reason", result.reason)
            .add("time", elapsed)
            .add("refine_time", result.time)
            .add("repaired_segments", static_cast<long long>(repair.repairedSegments))
            .add("iterations", static_cast<long long>(result.iterations))
            .add("steps", static_cast<long long>(result.steps));
        for (const auto &[prefix, m] : {std::pair<const char *, const PathMetrics &>{"before_", before},
                                        std::pair<const char *, const PathMetrics &>{"after_", after}})
            json.add(std::string(prefix) + "length", m.length)
                .add(std::string(prefix) + "smoothness", m.smoothness)
                .add(std::string(prefix) + "clearance_min", m.minClearance)
                .add(std::string(prefix) + "acceleration_cost", m.accelerationCost)
                .add(std::string(prefix) + "valid", m.valid);
        std::cout << json.str() << std::endl;
    }
    return after.valid ? SUCCESS : NO_SOLUTION;
}
