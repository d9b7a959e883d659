#include "CommandLine.h"
#include "Commands.h"

#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/optimization/PathMetrics.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/tools/IsolatedBenchmark.h"
#include "ompl_ip/planners/PathRepair.h"
#include "ompl_ip/planners/PlannerRegistry.h"
#include "ompl_ip/planners/SeededInteriorPoint.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>

namespace po = boost::program_options;

namespace
{
    /** Planner specifications separated by commas outside brackets: `A,B[x=1,y=2],C`. */
    std::vector<std::string> splitSpecs(const std::string &text)
    {
        std::vector<std::string> specs(1);
        int depth = 0;
        for (char c : text)
        {
            if (c == '[')
                ++depth;
            else if (c == ']')
                --depth;
            if (c == ',' && depth == 0)
                specs.emplace_back();
            else
                specs.back() += c;
        }
        std::vector<std::string> nonEmpty;
        for (const std::string &s : specs)
            if (!s.empty())
                nonEmpty.push_back(s);
        return nonEmpty;
    }

    std::string text(double value)
    {
        char buffer[64];
        std::snprintf(buffer, sizeof(buffer), "%.9g", value);
        return buffer;
    }

    bool ours(const ompl::base::PlannerPtr &planner)
    {
        return std::dynamic_pointer_cast<ompl_ip::InteriorPoint>(planner) ||
               std::dynamic_pointer_cast<ompl_ip::SeededInteriorPoint>(planner);
    }

    /** The planners to run: --planners, else the cfg's [planner] section (an entry no planner of ours or OMPL's
        makes is skipped with a warning, as OMPL.app's benchmark skips it); each named by its full specification so
        that the log tells configurations apart. */
    std::vector<ompl_ip::PlannerSpec> benchmarkPlanners(const ompl_ip::Problem &problem, const po::variables_map &vm)
    {
        using namespace ompl_ip;
        std::vector<PlannerSpec> specs;
        if (vm.count("planners"))
        {
            for (const std::string &s : splitSpecs(vm["planners"].as<std::string>()))
                specs.push_back(PlannerSpec::parse(s));
        }
        else
            for (const PlannerConfiguration &configuration : problem.planners)
            {
                // As OMPL.app's benchmark, a [planner] entry it cannot make is skipped (with a warning here).
                if (!PlannerRegistry::instance().has(configuration.planner))
                {
                    OMPL_WARN("%s:%d: [planner] %s: not a geometric planner ompl_ip knows, skipped",
                              problem.file.c_str(), configuration.line, configuration.planner.c_str());
                    continue;
                }
                PlannerSpec spec;
                spec.name = PlannerRegistry::instance().canonicalName(configuration.planner);
                spec.parameters = configuration.parameters;
                spec.label = configuration.label;
                specs.push_back(spec);
            }
        return specs;
    }

    /** Our properties of one run: the optimizer's iterations and phases; for an exact solution, OMPL's simplifier
        on OMPL's planners' paths (\e simplify), the repair of what discrete checking let clip a corner, and every
        metric of the final path. */
    void recordRun(const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run,
                   const ompl::base::SpaceInformationPtr &si, const ompl_ip::Problem &problem,
                   const ompl_ip::PathRepair &repairer, bool simplify, double timeLimit)
    {
        using namespace ompl_ip;
        const ompl::base::ProblemDefinitionPtr &pdef = planner->getProblemDefinition();
        const bool exact = pdef->hasExactSolution();
        run["independently valid BOOLEAN"] = "0";
        if (auto ip = std::dynamic_pointer_cast<InteriorPoint>(planner))
            run["ipopt iterations INTEGER"] = ip->getPlannerProgressProperties().at("iterations INTEGER")();
        if (auto seeded = std::dynamic_pointer_cast<SeededInteriorPoint>(planner))
        {
            run["ipopt iterations INTEGER"] = seeded->getPlannerProgressProperties().at("iterations INTEGER")();
            run["seed time REAL"] = text(seeded->phaseTimes().first);
            run["refine time REAL"] = text(seeded->phaseTimes().second);
        }
        if (!exact || !pdef->getSolutionPath())
            return;
        ompl::geometric::PathGeometric path = *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        ompl::geometric::PathGeometric unsimplified(si);  // empty unless simplified
        double simplifyTime = 0.0;
        if (simplify && !ours(planner))
        {
            unsimplified = path;
            const ompl::time::point begin = ompl::time::now();
            ompl::geometric::PathSimplifier(si, pdef->getGoal()).simplify(path, timeLimit);
            simplifyTime = ompl::time::seconds(ompl::time::now() - begin);
        }
        // A path OMPL's discrete motion checking accepted may clip a corner between its checked states: such
        // stretches get exactly checked detours (as `ompl_ip plan` does), then every metric is measured.
        const RepairResult repair = repairer.repairSimplified(
            path, unsimplified,
            [&] { return ompl::base::timedPlannerTerminationCondition(std::max(1.0, 0.1 * timeLimit)); });
        const PathMetrics metrics = measurePath(si, problem.scene, path);
        run["repair time REAL"] = text(repair.time);
        run["repaired segments INTEGER"] = std::to_string(repair.repairedSegments);
        run["unsimplified BOOLEAN"] = repair.reverted ? "1" : "0";
        run["postprocessing time REAL"] = text(simplifyTime);
        run["final length REAL"] = text(metrics.length);
        run["final smoothness REAL"] = text(metrics.smoothness);
        run["minimum clearance REAL"] = text(metrics.minClearance);
        run["acceleration cost REAL"] = text(metrics.accelerationCost);
        run["independently valid BOOLEAN"] = metrics.valid ? "1" : "0";
    }
}  // namespace

int ompl_ip::cli::benchmark(const std::vector<std::string> &arguments)
{
    po::options_description options("ompl_ip benchmark FILE.cfg [options]");
    // clang-format off
    options.add_options()
        ("help,h", "this help")
        ("motion-checking", po::value<std::string>()->default_value("auto"), kMotionCheckingHelp)
        ("problem", po::value<std::string>(), "the problem file (.cfg)")
        ("planners", po::value<std::string>(), "planners, comma separated, NAME or NAME[key=value,...] (default: the cfg's [planner] section)")
        ("runs", po::value<unsigned int>(), "runs per planner (default: [benchmark] run_count, else 10)")
        ("time", po::value<double>(), "time limit per run, seconds (default: [benchmark] time_limit, else 10)")
        ("memory", po::value<double>(), "memory limit per run, MB (default: [benchmark] mem_limit, else 4096)")
        ("simplify", po::value<bool>(), "OMPL's path simplifier on OMPL's planners' paths, 0 or 1 (default: [benchmark] simplify, else 1)")
        ("log", po::value<std::string>(), "the log file (default: [benchmark] output, else NAME.log)")
        ("seed", po::value<unsigned long>(), "random seed (default: OMPL picks one)")
        ("verbose,v", "print OMPL's informational messages on stderr");
    // clang-format on
    const std::optional<po::variables_map> parsed =
        parseCommand(arguments, options, "benchmark", "ompl_ip benchmark FILE.cfg");
    if (!parsed)
        return SUCCESS;
    const po::variables_map &vm = *parsed;
    ompl::msg::setLogLevel(vm.count("verbose") ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_WARN);
    if (vm.count("seed"))
        ompl::RNG::setSeed(vm["seed"].as<unsigned long>());

    const Problem problem = loadProblem(vm["problem"].as<std::string>());
    validateProblem(problem);
    const BenchmarkSettings &settings = problem.benchmark;
    const double timeLimit = vm.count("time") ? vm["time"].as<double>() : settings.timeLimit.value_or(10.0);
    const double memoryLimit = vm.count("memory") ? vm["memory"].as<double>() : settings.memoryLimit.value_or(4096.0);
    const unsigned int runs = vm.count("runs") ? vm["runs"].as<unsigned int>() : settings.runCount.value_or(10);
    const bool simplify = vm.count("simplify") ? vm["simplify"].as<bool>() : settings.simplify.value_or(true);
    if (!std::isfinite(timeLimit) || timeLimit <= 0.0)
        throw InputError("--time " + text(timeLimit) + ": must be a positive number of seconds");
    if (!std::isfinite(memoryLimit) || memoryLimit <= 0.0)
        throw InputError("--memory " + text(memoryLimit) + ": must be a positive number of MB");
    if (runs == 0)
        throw InputError("--runs 0: at least one run per planner");
    std::string log = problem.name + ".log";
    if (vm.count("log"))
        log = vm["log"].as<std::string>();
    else if (settings.output)
        log = (std::filesystem::path(problem.file).parent_path() / *settings.output).string();

    const std::vector<PlannerSpec> specs = benchmarkPlanners(problem, vm);
    if (specs.empty())
        throw InputError(problem.file + ": no planners (give --planners or a [planner] section)");

    const unsigned int dim = problem.scene->dimension();
    auto si = spaceInformation(problem, vm);
    ompl::geometric::SimpleSetup setup(si);
    ompl::base::ScopedState<> start(si), goal(si);
    rigid_body::poseToState(problem.start, start.get(), dim);
    rigid_body::poseToState(problem.goal, goal.get(), dim);
    setup.setStartAndGoalStates(start, goal, problem.threshold.value_or(std::numeric_limits<double>::epsilon()));
    if (const ompl::base::OptimizationObjectivePtr objective = problemObjective(problem, si))
        setup.setOptimizationObjective(objective);

    // Every run in a child process of its own: a planner that crashes loses that run only, recorded as crashed.
    IsolatedBenchmark benchmark(setup, problem.name);
    for (const PlannerSpec &spec : specs)
    {
        ompl::base::PlannerPtr planner = PlannerRegistry::instance().create(spec, si);
        planner->setName(spec.label.empty() ? spec.str() : spec.label);
        benchmark.addPlanner(planner);
    }

    const PathRepair repairer(si, problem.scene);
    // Progress on the terminal, and our run properties after every run: OMPL's planners get OMPL's simplifier
    // (as OMPL.app does) unless --simplify 0; ours refine themselves. Then the same metrics for every planner.
    const std::size_t total = specs.size() * runs;
    benchmark.setPreRunEvent(
        [&](const ompl::base::PlannerPtr &planner)
        {
            std::fprintf(stderr, "\r[%zu/%zu] %s                    ", benchmark.completedRuns() + 1, total,
                         planner->getName().c_str());
            std::fflush(stderr);
        });
    benchmark.setPostRunEvent([&](const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
                              { recordRun(planner, run, si, problem, repairer, simplify, timeLimit); });

    ompl::tools::Benchmark::Request request(timeLimit, memoryLimit, runs, 0.05, false, false, false);
    benchmark.benchmark(request);
    std::fprintf(stderr, "\n");
    if (!benchmark.saveResultsToFile(log.c_str()))
        throw InputError(log + ": cannot write the benchmark log");
    if (benchmark.crashedRuns() > 0)
        std::cerr << benchmark.crashedRuns() << " of " << total << " runs crashed (status Crash in the log)\n";
    std::cerr << "wrote " << log << " (" << total << " runs); ompl_benchmark_statistics " << log
              << " -d results.db makes the Planner Arena database\n";
    return SUCCESS;
}
