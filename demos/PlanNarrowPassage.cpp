// The first program to read: plan the planar narrow passage with ompl_ip's InteriorPoint (by class),
// SeededInteriorPoint (by name, as any OMPL planner) and OMPL's RRTConnect + PathSimplifier, all through OMPL's
// SimpleSetup; compare them and check every path independently; draw the three paths over the geodesic field.
//
//   demo_PlanNarrowPassage [problem.cfg] [picture.svg] [time limit, s]

#include <ompl_ip/geometry/PathVerifier.h>
#include <ompl_ip/geometry/SceneSpaceInformation.h>
#include <ompl_ip/io/ProblemFile.h>
#include <ompl_ip/optimization/PathMetrics.h>
#include <ompl_ip/planners/InteriorPoint.h>
#include <ompl_ip/planners/PlannerRegistry.h>
#include <ompl_ip/robot/RigidBodyState.h>
#include <ompl_ip/util/AllocatorSettings.h>
#include <ompl_ip/viz/SvgWriter.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <cstdio>
#include <iostream>

namespace
{
    /** What one planner did. */
    struct Outcome
    {
        std::string planner;
        bool exact{false};
        double time{0.0};
        ompl_ip::PathVerification check;
        double length{0.0}, accelerationCost{0.0};
        std::vector<Eigen::Isometry3d> poses;
    };

    /** Solve \e setup's problem with \e planner within \e seconds; with \e simplify, OMPL's PathSimplifier after. */
    Outcome plan(ompl::geometric::SimpleSetup &setup, const ompl::base::PlannerPtr &planner,
                 const ompl_ip::Problem &problem, double seconds, bool simplify)
    {
        setup.clear();
        setup.setPlanner(planner);
        setup.setup();  // what the planner computes per problem (for ours: the geodesic field) is built here
        Outcome outcome;
        outcome.planner = planner->getName() + (simplify ? " + PathSimplifier" : "");
        outcome.exact = setup.solve(seconds) == ompl::base::PlannerStatus::EXACT_SOLUTION;
        outcome.time = setup.getLastPlanComputationTime();
        if (!outcome.exact)
            return outcome;
        if (simplify)
        {
            setup.simplifySolution(1.0);  // OMPL's shortcutting and B-spline smoothing
            outcome.time += setup.getLastSimplificationTime();
        }
        const ompl::geometric::PathGeometric &path = setup.getSolutionPath();
        // The independent check: FCL on the true geometry along the whole motion, at a certified resolution.
        outcome.check = ompl_ip::PathVerifier(setup.getSpaceInformation(), problem.scene).verify(path);
        outcome.length = path.length();
        outcome.accelerationCost = ompl_ip::accelerationCost(path, *problem.scene);
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            outcome.poses.push_back(ompl_ip::rigid_body::stateToPose(path.getState(i), problem.scene->dimension()));
        return outcome;
    }
}  // namespace

int main(int argc, char **argv)
{
    // Opt-in, before any factorization: blocks of the solver's size come from glibc's heap and are reused
    // (ompl_ip/util/AllocatorSettings.h); the library leaves the process's allocator as it is otherwise.
    ompl_ip::keepAllocatorWorkspace();
    const std::string cfg = argc > 1 ? argv[1] : "benchmarks/problems/planar_narrow.cfg";
    const std::string svg = argc > 2 ? argv[2] : "planar_narrow.svg";
    const double seconds = argc > 3 ? std::atof(argv[3]) : 10.0;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        // The problem: an OMPL.app-style cfg with a box world and a bar of 10 keypoint spheres.
        const ompl_ip::Problem problem = ompl_ip::loadProblem(cfg);
        ompl_ip::validateProblem(problem);
        const unsigned int dim = problem.scene->dimension();

        // An SE(2) space with FCL validity checking, then OMPL as usual.
        ompl::geometric::SimpleSetup setup(ompl_ip::createSpaceInformation(problem.scene));
        const ompl::base::SpaceInformationPtr &si = setup.getSpaceInformation();
        ompl::base::ScopedState<> start(si), goal(si);
        ompl_ip::rigid_body::poseToState(problem.start, start.get(), dim);
        ompl_ip::rigid_body::poseToState(problem.goal, goal.get(), dim);
        setup.setStartAndGoalStates(start, goal);

        // Our planner by class (its parameters are OMPL ParamSet entries: interiorPoint->params()) ...
        auto interiorPoint = std::make_shared<ompl_ip::InteriorPoint>(si, problem.scene);
        // ... ours by name, as ompl_ip plan --planner and ompl_ip benchmark make any planner ...
        const ompl::base::PlannerPtr seeded =
            ompl_ip::PlannerRegistry::instance().create(ompl_ip::PlannerSpec::parse("SeededInteriorPoint"), si);
        // ... and OMPL's RRTConnect, simplified as SimpleSetup users do.
        const auto rrtConnect = std::make_shared<ompl::geometric::RRTConnect>(si);

        std::vector<Outcome> outcomes;
        outcomes.push_back(plan(setup, interiorPoint, problem, seconds, false));
        const ompl_ip::GeodesicFieldPtr field = interiorPoint->problemField();  // the field it planned with
        outcomes.push_back(plan(setup, seeded, problem, seconds, false));
        outcomes.push_back(plan(setup, rrtConnect, problem, seconds, true));

        std::printf("%s, %.0f s per planner:\n", problem.name.c_str(), seconds);
        std::printf("  %-30s %-8s %8s %8s %12s  %s\n", "planner", "solved", "time (s)", "length", "accel. cost",
                    "independent check");
        bool allValid = true;
        for (const Outcome &o : outcomes)
        {
            const std::string check = !o.exact ? "-" : o.check.valid ? "valid" : "INVALID: " + o.check.reason;
            std::printf("  %-30s %-8s %8.3f %8.3f %12.1f  %s\n", o.planner.c_str(), o.exact ? "exact" : "no", o.time,
                        o.length, o.accelerationCost, check.c_str());
            allValid = allValid && o.exact && o.check.valid;
        }

        // One picture: the three paths over the geodesic field InteriorPoint planned with.
        ompl_ip::SvgDrawing drawing;
        drawing.scene = problem.scene;
        drawing.start = problem.start;
        drawing.goal = problem.goal;
        drawing.field = field;
        drawing.title = problem.name + ": three planners over the geodesic field";
        const char *colours[] = {"#1f77b4", "#9467bd", "#d62728"};
        for (std::size_t k = 0; k < outcomes.size(); ++k)
        {
            char label[160];
            std::snprintf(label, sizeof(label), "%s: %.2f s, length %.2f", outcomes[k].planner.c_str(),
                          outcomes[k].time, outcomes[k].length);
            drawing.comparedPaths.push_back({label, colours[k], outcomes[k].poses});
        }
        ompl_ip::writeSvg(svg, drawing);
        std::cout << "wrote " << svg << "\n";
        return allValid ? 0 : 1;
    }
    catch (const ompl::Exception &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
}
