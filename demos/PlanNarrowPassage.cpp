// The first program to read: plan the planar narrow passage with OMPL's RRTConnect in an ompl_ip scene,
// check the path independently, and draw it.
//
//   demo_PlanNarrowPassage [problem.cfg] [picture.svg]

#include <ompl_ip/geometry/PathVerifier.h>
#include <ompl_ip/geometry/SceneSpaceInformation.h>
#include <ompl_ip/io/ProblemFile.h>
#include <ompl_ip/io/SvgWriter.h>
#include <ompl_ip/robot/RigidBodyState.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <iostream>

int main(int argc, char **argv)
{
    const std::string cfg = argc > 1 ? argv[1] : "benchmarks/problems/planar_narrow.cfg";
    const std::string svg = argc > 2 ? argv[2] : "planar_narrow.svg";
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        // The problem: an OMPL.app-style cfg with a box world and a bar of 10 keypoint spheres.
        const ompl_ip::Problem problem = ompl_ip::loadProblem(cfg);
        ompl_ip::validateProblem(problem);
        const unsigned int dim = problem.scene->dimension();

        // An SE(2) space with FCL validity checking, then OMPL as usual.
        ompl::geometric::SimpleSetup setup(ompl_ip::createSpaceInformation(problem.scene));
        ompl::base::ScopedState<> start(setup.getSpaceInformation()), goal(setup.getSpaceInformation());
        ompl_ip::rigid_body::poseToState(problem.start, start.get(), dim);
        ompl_ip::rigid_body::poseToState(problem.goal, goal.get(), dim);
        setup.setStartAndGoalStates(start, goal);
        setup.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup.getSpaceInformation()));
        if (setup.solve(30.0) != ompl::base::PlannerStatus::EXACT_SOLUTION)
        {
            std::cerr << "no solution within 30 s\n";
            return 1;
        }
        setup.simplifySolution(1.0);  // OMPL's shortcutting and smoothing
        const ompl::geometric::PathGeometric &path = setup.getSolutionPath();

        // The independent check: FCL on the true geometry along the whole motion.
        const ompl_ip::PathVerification check =
            ompl_ip::PathVerifier(setup.getSpaceInformation(), problem.scene).verify(path);
        std::cout << problem.name << ": solved in " << setup.getLastPlanComputationTime() << " s, length "
                  << path.length() << ", minimum clearance " << check.minClearance << ", "
                  << (check.valid ? "valid" : "INVALID: " + check.reason) << "\n";

        ompl_ip::SvgDrawing drawing;
        drawing.scene = problem.scene;
        drawing.start = problem.start;
        drawing.goal = problem.goal;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            drawing.path.push_back(ompl_ip::rigid_body::stateToPose(path.getState(i), dim));
        drawing.title = problem.name + ": RRTConnect + PathSimplifier";
        ompl_ip::writeSvg(svg, drawing);
        std::cout << "wrote " << svg << "\n";
        return check.valid ? 0 : 1;
    }
    catch (const ompl::Exception &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
}
