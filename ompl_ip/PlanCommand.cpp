#include "CommandLine.h"
#include "Commands.h"

#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/JsonObject.h"
#include "ompl_ip/io/PathFile.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/viz/SvgWriter.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/planners/PathRepair.h"
#include "ompl_ip/planners/SeededInteriorPoint.h"
#include "ompl_ip/planners/PlannerRegistry.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

namespace po = boost::program_options;

namespace
{
    const char *const kPlannerHelp =
        "planner, NAME or NAME[key=value,...]: OMPL's geometric planners and ours (InteriorPoint, "
        "SeededInteriorPoint). The default, SeededInteriorPoint, runs InteriorPoint beside RRTConnect and refines "
        "RRTConnect's path; InteriorPoint alone is faster where it succeeds (benchmarks/README.md has both on "
        "OMPL.app's problems)";

    /** The geodesic field for a picture of \e planner's problem: InteriorPoint's own when it has one, else the one an
        InteriorPoint set up on the same problem computes (its grid, inflation and resolution rule). */
    ompl_ip::GeodesicFieldPtr pictureField(const ompl::base::PlannerPtr &planner, const ompl_ip::ScenePtr &scene)
    {
        if (auto interiorPoint = std::dynamic_pointer_cast<ompl_ip::InteriorPoint>(planner))
            if (interiorPoint->problemField())
                return interiorPoint->problemField();
        auto builder = std::make_shared<ompl_ip::InteriorPoint>(planner->getSpaceInformation(), scene);
        builder->setProblemDefinition(planner->getProblemDefinition());
        builder->setup();
        if (!builder->problemField())
            OMPL_WARN("--svg-field: no geodesic field to this goal (see the messages above); the picture has none");
        return builder->problemField();
    }

    double positiveSeconds(const std::string &option, double value)
    {
        if (!std::isfinite(value) || value <= 0.0)
            throw ompl_ip::InputError("--" + option + " " + std::to_string(value) +
                                      ": must be a positive number of seconds");
        return value;
    }

    /** The integer progress property \e name ("iterations INTEGER") of \e planner, when it has one. */
    std::optional<long long> integerProperty(const ompl::base::Planner &planner, const std::string &name)
    {
        const auto &properties = planner.getPlannerProgressProperties();
        auto it = properties.find(name);
        if (it == properties.end())
            return std::nullopt;
        try
        {
            return std::stoll(it->second());
        }
        catch (const std::exception &)
        {
            return std::nullopt;
        }
    }

    /** What one plan call found, for its outputs. */
    struct PlanReport
    {
        const ompl_ip::Problem &problem;
        const ompl::base::PlannerPtr &planner;
        const ompl_ip::PlannerSpec &spec;
        const ompl::base::ProblemDefinitionPtr &pdef;
        ompl::base::PlannerStatus status;
        bool exact, valid;
        double loadTime, setupTime, solveTime, simplifyDuration;
        const ompl::geometric::PathGeometric &path;
        const ompl_ip::RepairResult &repair;
    };

    /** The picture of --svg: the scene, the goal (set), the path, and with --svg-field the planner's field. */
    void drawPlan(const PlanReport &r, const po::variables_map &vm, const Eigen::Isometry3d &goalPose)
    {
        using namespace ompl_ip;
        SvgDrawing drawing;
        if (vm.count("svg-field"))
            drawing.field = pictureField(r.planner, r.problem.scene);
        drawing.scene = r.problem.scene;
        drawing.start = r.problem.start;
        drawing.goal = goalPose;
        drawing.goalSet = r.problem.goalSet;
        for (std::size_t i = 0; i < r.path.getStateCount(); ++i)
            drawing.path.push_back(rigid_body::stateToPose(r.path.getState(i), r.problem.scene->dimension()));
        char title[256];
        std::snprintf(title, sizeof(title), "%s: %s, %s, %.3f s, length %.3f", r.problem.name.c_str(),
                      r.planner->getName().c_str(), r.valid ? "exact, valid" : r.status.asString().c_str(), r.solveTime,
                      r.path.getStateCount() ? r.path.length() : 0.0);
        drawing.title = title;
        writeSvg(vm["svg"].as<std::string>(), drawing);
    }

    /** One line of text, or with --json one JSON object, on standard output. */
    void printPlan(const PlanReport &r, const po::variables_map &vm)
    {
        using namespace ompl_ip;
        if (!vm.count("json"))
            std::printf(
                "%s: %s, %s; load %.3f s, setup %.3f s (before the limit), solve %.3f s, simplify %.3f s, repair "
                "%.3f s; length %.4g, minimum clearance %.4g, %zu states\n",
                r.problem.name.c_str(), r.planner->getName().c_str(),
                r.valid   ? "exact, independently valid"
                : r.exact ? ("exact but INVALID: " + r.repair.reason).c_str()
                          : r.status.asString().c_str(),
                r.loadTime, r.setupTime, r.solveTime, r.simplifyDuration, r.repair.time,
                r.path.getStateCount() ? r.path.length() : NAN, r.repair.verification.minClearance,
                r.path.getStateCount());
        else
        {
            JsonObject json;
            json.add("problem", r.problem.name)
                .add("planner", r.planner->getName())
                .add("planner_spec", r.spec.str())
                .add("status", r.status.asString())
                .add("solved", static_cast<bool>(r.status))
                .add("exact", r.exact)
                .add("valid", r.valid)
                .add("time", r.solveTime)
                .add("load_time", r.loadTime)
                .add("setup_time", r.setupTime)
                .add("simplify_time", r.simplifyDuration)
                .add("repair_time", r.repair.time)
                .add("repaired_segments", static_cast<long long>(r.repair.repairedSegments))
                .add("unsimplified", r.repair.reverted)
                .add("length", r.path.getStateCount() ? r.path.length() : NAN)
                .add("smoothness",
                     r.path.getStateCount() > 2 ? r.path.smoothness() : (r.path.getStateCount() ? 0.0 : NAN))
                .add("clearance_min", r.repair.verification.minClearance)
                .add("states", static_cast<long long>(r.path.getStateCount()))
                .add("iterations", integerProperty(*r.planner, "iterations INTEGER"))
                .add("rounds", integerProperty(*r.planner, "rounds INTEGER"))
                .add("goal_distance", r.pdef->hasSolution() ? r.pdef->getSolutionDifference() : NAN)
                .add("seed", static_cast<long long>(ompl::RNG::getSeed()));
            // Which part gave the path: SeededInteriorPoint's lastSource() ("seed", "refinement", "direct", ...);
            // InteriorPoint's is "direct"; another planner's its own name.
            if (auto seeded = std::dynamic_pointer_cast<SeededInteriorPoint>(r.planner))
                json.add("source", seeded->lastSource());
            else if (std::dynamic_pointer_cast<InteriorPoint>(r.planner))
                json.add("source", r.exact ? "direct" : "");
            else
                json.add("source", r.planner->getName());
            if (!r.repair.reason.empty())
                json.add("invalid_reason", r.repair.reason);
            std::cout << json.str() << std::endl;
        }
    }

    /** The problem definition of \e problem in \e si, to \e goalPose, with the cfg's objective. */
    ompl::base::ProblemDefinitionPtr problemDefinition(const ompl_ip::Problem &problem,
                                                       const ompl::base::SpaceInformationPtr &si,
                                                       const Eigen::Isometry3d &goalPose)
    {
        const unsigned int dim = problem.scene->dimension();
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        ompl::base::ScopedState<> start(si), goal(si);
        ompl_ip::rigid_body::poseToState(problem.start, start.get(), dim);
        ompl_ip::rigid_body::poseToState(goalPose, goal.get(), dim);
        pdef->setStartAndGoalStates(start, goal, problem.threshold.value_or(std::numeric_limits<double>::epsilon()));
        if (const ompl::base::OptimizationObjectivePtr objective = ompl_ip::problemObjective(problem, si))
            pdef->setOptimizationObjective(objective);
        return pdef;
    }

    /** The solution of \e pdef into \e path, simplified by OMPL's simplifier for \e simplifyTime when it is exact
        and the planner is OMPL's, or ours and \e asked (our optimizer's paths are smooth already: OMPL's
        shortcutting would make them polylines again); the path before it in \e unsimplified. The seconds it
        took. */
    double solutionPath(const ompl::base::PlannerPtr &planner, const ompl::base::ProblemDefinitionPtr &pdef, bool exact,
                        double simplifyTime, bool asked, ompl::geometric::PathGeometric &path,
                        ompl::geometric::PathGeometric &unsimplified)
    {
        path = *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        const bool ours = std::dynamic_pointer_cast<ompl_ip::InteriorPoint>(planner) != nullptr ||
                          std::dynamic_pointer_cast<ompl_ip::SeededInteriorPoint>(planner) != nullptr;
        if (!exact || !(simplifyTime > 0.0) || (ours && !asked))
            return 0.0;
        unsimplified = path;
        const ompl::time::point begin = ompl::time::now();
        ompl::geometric::PathSimplifier(planner->getSpaceInformation(), pdef->getGoal()).simplify(path, simplifyTime);
        return ompl::time::seconds(ompl::time::now() - begin);
    }

}  // namespace

int ompl_ip::cli::plan(const std::vector<std::string> &arguments)
{
    po::options_description options("ompl_ip plan FILE.cfg [options]");
    // clang-format off
    options.add_options()
        ("help,h", "this help")
        ("motion-checking", po::value<std::string>()->default_value("auto"), kMotionCheckingHelp)
        ("problem", po::value<std::string>(), "the problem file (.cfg)")
        ("planner", po::value<std::string>()->default_value("SeededInteriorPoint"), kPlannerHelp)
        ("time", po::value<double>()->default_value(10.0), "planning time limit, seconds")
        ("seed", po::value<unsigned long>(), "random seed (default: OMPL picks one)")
        ("goal-index", po::value<int>(), "plan to goal N of the [goal_set] instead of the cfg goal")
        ("simplify-time", po::value<double>()->default_value(1.0), "time for OMPL's path simplifier, 0 to skip it (our planners: only when given)")
        ("repair-time", po::value<double>()->default_value(1.0), "time to repair a path that fails the independent check (detours with exact motion checking), 0 to skip it")
        ("path-out", po::value<std::string>(), "write the path in OMPL.app's path format")
        ("svg", po::value<std::string>(), "write a picture of the scene and the path")
        ("svg-field", "with --svg: draw the geodesic field to the goal under the path (InteriorPoint's, or one built as InteriorPoint builds it)")
        ("json", "print a JSON summary on stdout")
        ("verbose,v", "print OMPL's informational messages on stderr");
    // clang-format on
    const std::optional<po::variables_map> parsed = parseCommand(arguments, options, "plan", "ompl_ip plan FILE.cfg");
    if (!parsed)
        return SUCCESS;
    const po::variables_map &vm = *parsed;
    if (vm.count("verbose"))
        ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
    if (vm.count("seed"))
        ompl::RNG::setSeed(vm["seed"].as<unsigned long>());
    const double timeLimit = positiveSeconds("time", vm["time"].as<double>());
    const double simplifyTime = vm["simplify-time"].as<double>();
    if (!std::isfinite(simplifyTime) || simplifyTime < 0.0)
        throw InputError("--simplify-time " + std::to_string(simplifyTime) + ": must be a number of seconds >= 0");
    if (vm.count("svg-field") && !vm.count("svg"))
        throw InputError("--svg-field draws under the path of --svg F: give --svg too");
    const double repairTime = vm["repair-time"].as<double>();
    if (!std::isfinite(repairTime) || repairTime < 0.0)
        throw InputError("--repair-time " + std::to_string(repairTime) + ": must be a number of seconds >= 0");

    // Everything that can be wrong with the input is checked before planning starts.
    const ompl::time::point loadBegin = ompl::time::now();
    const Problem problem = loadProblem(vm["problem"].as<std::string>());
    validateProblem(problem);
    const Eigen::Isometry3d goalPose = selectedGoal(problem, vm);
    const PlannerSpec spec = PlannerSpec::parse(vm["planner"].as<std::string>());
    const unsigned int dim = problem.scene->dimension();
    auto si = spaceInformation(problem, vm);
    ompl::base::PlannerPtr planner = PlannerRegistry::instance().create(spec, si);

    const ompl::base::ProblemDefinitionPtr pdef = problemDefinition(problem, si, goalPose);
    planner->setProblemDefinition(pdef);
    const double loadTime = ompl::time::seconds(ompl::time::now() - loadBegin);
    // What the planner builds per problem (heat method, distance grid) is built here, before the time limit.
    const ompl::time::point setupBegin = ompl::time::now();
    planner->setup();
    const double setupTime = ompl::time::seconds(ompl::time::now() - setupBegin);
    OMPL_INFORM("%s: problem loaded in %.3f s, %s set up in %.3f s", problem.file.c_str(), loadTime,
                planner->getName().c_str(), setupTime);

    const ompl::time::point begin = ompl::time::now();
    // Planner::solve(double) checks a limit of a second or more from a thread every 0.1 s; this condition reads the
    // clock at every check, so the planner stops as soon as it looks.
    const ompl::base::PlannerStatus status = planner->solve(ompl::base::timedPlannerTerminationCondition(timeLimit));
    const double solveTime = ompl::time::seconds(ompl::time::now() - begin);

    ompl::geometric::PathGeometric path(si), unsimplified(si);
    double simplifyDuration = 0.0;
    const bool exact = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
    if (pdef->hasSolution())
        simplifyDuration =
            solutionPath(planner, pdef, exact, simplifyTime, !vm["simplify-time"].defaulted(), path, unsimplified);
    // A path OMPL's discrete motion checking accepted may clip a corner between its checked states: the
    // independent check finds it, and the repair replaces such segments by exactly checked detours (or, where the
    // simplifier's shortcuts cannot be repaired, keeps the planner's own path if that passes).
    const PathRepair repairer(si, problem.scene);
    const RepairResult repair =
        path.getStateCount() > 0
            ? repairer.repairSimplified(
                  path, unsimplified,
                  [&] { return ompl::base::timedPlannerTerminationCondition(exact ? repairTime : 0.0); })
            : RepairResult{};
    const bool valid = exact && repair.valid;
    if (exact && !repair.valid)
        OMPL_WARN("%s reported an exact solution that is not accepted: %s", planner->getName().c_str(),
                  repair.reason.c_str());

    if (vm.count("path-out") && path.getStateCount() > 0)
        path_file::write(vm["path-out"].as<std::string>(), path, dim);
    const PlanReport report{problem,   planner,          spec, pdef,  status, exact, valid, loadTime, setupTime,
                            solveTime, simplifyDuration, path, repair};
    if (vm.count("svg"))
        drawPlan(report, vm, goalPose);
    printPlan(report, vm);
    return valid ? SUCCESS : NO_SOLUTION;
}
