// Plans through a gap with OMPL's RRTConnect in a scene built with ompl_ip, from an installed ompl_ip, and draws the
// scene with ompl_ip_viz.

#include <ompl_ip/geometry/PathVerifier.h>
#include <ompl_ip/geometry/SceneSpaceInformation.h>
#include <ompl_ip/robot/RigidBodyState.h>
#include <ompl_ip/viz/SvgWriter.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <iostream>

int main()
{
    auto scene = std::make_shared<ompl_ip::Scene>(
        2, Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 0),
        std::vector<ompl_ip::OrientedBox>{ompl_ip::OrientedBox::planar(0.0, 1.5, 0.2, 2.0)},
        ompl_ip::KeypointRobot::bar(2, 0.5, 0.1, 5));
    auto si = ompl_ip::createSpaceInformation(scene);
    ompl::base::ScopedState<> start(si), goal(si);
    ompl_ip::rigid_body::poseToState(ompl_ip::rigid_body::planarPose(-1, 0, 0), start.get(), 2);
    ompl_ip::rigid_body::poseToState(ompl_ip::rigid_body::planarPose(1, 0, 0), goal.get(), 2);
    auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);
    ompl::base::PlannerPtr planner = std::make_shared<ompl::geometric::RRTConnect>(si);
    planner->setProblemDefinition(pdef);
    if (planner->solve(5.0) != ompl::base::PlannerStatus::EXACT_SOLUTION)
        return 1;
    const auto verification =
        ompl_ip::PathVerifier(si, scene).verify(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
    ompl_ip::SvgDrawing drawing;
    drawing.scene = scene;
    const bool drawn = ompl_ip::renderSvg(drawing).find("<svg") != std::string::npos;
    std::cout << "consumer: solved, valid = " << verification.valid << ", drawn = " << drawn << "\n";
    if (!drawn)
        return 1;
    return verification.valid ? 0 : 1;
}
