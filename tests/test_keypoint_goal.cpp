#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/planners/KeypointGoal.h"
#include "ompl_ip/robot/RigidBodyState.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>
#include <vector>

using namespace ompl_ip;

namespace
{
    /** \brief A time limit far above what these solves need (they end when they have their path): tests assert on
        what happened, not on how fast (a sanitized build is several times slower). */
    constexpr double kLimit = 120.0;
    // The bar robot: 10 spheres of radius 0.05 along the body x axis from -0.45 to 0.45; the end effector is
    // sphere 5, at body (0.05, 0, 0).
    const Eigen::Vector3d barEndEffector(0.05, 0.0, 0.0);

    // The target of the scenes below: a box above it blocks the orientations near the y axis.
    const Eigen::Vector3d sceneTarget(1.2, 1.0, 0.0);

    /** Bounds [-2, 2]^2, a 1 x 1 box at the centre between start and target, and a 0.4 x 0.4 box whose lower edge
        is 0.4 above the target, so that the bar (reaching 0.5 either side of the end effector) cannot stand
        upright there. */
    ScenePtr planarScene()
    {
        std::vector<OrientedBox> boxes{OrientedBox::planar(0.0, 0.0, 1.0, 1.0),
                                       OrientedBox::planar(1.2, 1.6, 0.4, 0.4)};
        return std::make_shared<Scene>(2, Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 0), boxes,
                                       KeypointRobot::bar(2, 1.0, 0.1, 10));
    }

    /** The spatial counterpart of planarScene(): a unit cube at the centre and a 0.4 cube above the target. */
    ScenePtr spatialScene()
    {
        std::vector<OrientedBox> boxes{
            OrientedBox::spatial(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(1.0)),
            OrientedBox::spatial(Eigen::Vector3d(1.2, 1.6, 0.0), Eigen::Vector3d::Constant(0.4))};
        return std::make_shared<Scene>(3, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2), boxes,
                                       KeypointRobot::bar(3, 1.0, 0.1, 10));
    }

    /** The world position of the end effector at \e state, computed here from the robot. */
    Eigen::Vector3d endEffectorAt(const Scene &scene, const ompl::base::State *state)
    {
        const KeypointRobot &robot = scene.robot();
        return rigid_body::stateToPose(state, scene.dimension()) * robot.keypoints()[robot.endEffector()].position;
    }

    /** The length of the mean of unit vectors: 1 when they all agree, near 0 when they are spread out. */
    double meanResultantLength(const std::vector<Eigen::Vector3d> &directions)
    {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (const Eigen::Vector3d &d : directions)
            sum += d;
        return sum.norm() / static_cast<double>(directions.size());
    }

    /** Sample \e count goals of \e goal; check each is valid, in bounds and exactly on the target; return the
        world directions of the body x and z axes. */
    void sampleAndCheck(const ompl::base::SpaceInformationPtr &si, const KeypointGoal &goal, int count,
                        std::vector<Eigen::Vector3d> &xAxes, std::vector<Eigen::Vector3d> &zAxes)
    {
        const Scene &scene = *goal.scene();
        ompl::base::ScopedState<> state(si);
        for (int i = 0; i < count; ++i)
        {
            goal.sampleGoal(state.get());
            EXPECT_TRUE(si->satisfiesBounds(state.get())) << "sample " << i;
            EXPECT_TRUE(si->isValid(state.get())) << "sample " << i;
            const Eigen::Vector3d ee = endEffectorAt(scene, state.get());
            EXPECT_LT((ee - goal.target()).norm(), 1e-9) << "sample " << i;
            EXPECT_LT(goal.distanceGoal(state.get()), 1e-9);
            EXPECT_TRUE(goal.isSatisfied(state.get()));
            const Eigen::Matrix3d R = rigid_body::stateToPose(state.get(), scene.dimension()).linear();
            xAxes.push_back(R.col(0));
            zAxes.push_back(R.col(2));
        }
    }

    /** Solve from \e start to \e goal with \e planner in 5 s; expect an exact solution that starts at \e start and
        whose last state satisfies the goal. */
    void expectExactSolution(const ompl::base::PlannerPtr &planner, const ompl::base::SpaceInformationPtr &si,
                             const ompl::base::ScopedState<> &start, const std::shared_ptr<KeypointGoal> &goal)
    {
        ASSERT_TRUE(si->isValid(start.get()));
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        pdef->addStartState(start);
        pdef->setGoal(goal);
        planner->setProblemDefinition(pdef);
        planner->setup();
        const ompl::base::PlannerStatus status = planner->solve(kLimit);
        ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION) << planner->getName() << ": " << status.asString();
        ASSERT_TRUE(pdef->hasExactSolution());
        auto *path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        ASSERT_GE(path->getStateCount(), 2u);
        EXPECT_EQ(si->distance(path->getState(0), start.get()), 0.0);
        const ompl::base::State *last = path->getStates().back();
        EXPECT_TRUE(goal->isSatisfied(last)) << planner->getName() << ": distance " << goal->distanceGoal(last);
        EXPECT_TRUE(si->isValid(last));
        EXPECT_TRUE(path->check()) << planner->getName();
    }
}  // namespace

TEST(KeypointGoal, DistanceIsTheEndEffectorDistanceInThePlane)
{
    const ScenePtr scene = planarScene();
    auto si = createSpaceInformation(scene);
    ompl::base::ScopedState<> state(si);
    // Origin (-1, 1), bar along +y: the end effector is at (-1, 1.05).
    rigid_body::poseToState(rigid_body::planarPose(-1.0, 1.0, M_PI / 2), state.get(), 2);
    EXPECT_NEAR(KeypointGoal(si, scene, Eigen::Vector3d(-1.0, 1.05, 0.0)).distanceGoal(state.get()), 0.0, 1e-15);
    // z of a planar target is ignored.
    KeypointGoal lifted(si, scene, Eigen::Vector3d(-1.0, 1.05, 5.0));
    EXPECT_NEAR(lifted.distanceGoal(state.get()), 0.0, 1e-15);
    EXPECT_EQ(lifted.target().z(), 0.0);
    // Offset (0.3, 0.4): distance 0.5.
    EXPECT_NEAR(KeypointGoal(si, scene, Eigen::Vector3d(-0.7, 1.45, 0.0)).distanceGoal(state.get()), 0.5, 1e-12);
    // Bar along -x, origin (0.8, -1): the end effector is at (0.75, -1); target (0.75 - 1.2, -1 + 0.5): 1.3.
    rigid_body::poseToState(rigid_body::planarPose(0.8, -1.0, M_PI), state.get(), 2);
    EXPECT_NEAR(KeypointGoal(si, scene, Eigen::Vector3d(-0.45, -0.5, 0.0)).distanceGoal(state.get()), 1.3, 1e-12);
}

TEST(KeypointGoal, DistanceIsTheEndEffectorDistanceInSpace)
{
    const ScenePtr scene = spatialScene();
    auto si = createSpaceInformation(scene);
    ompl::base::ScopedState<> state(si);
    // Origin (0.5, -0.5, 1), turned 90 degrees about y: the body x axis points along -z, the end effector is at
    // (0.5, -0.5, 0.95).
    rigid_body::poseToState(
        rigid_body::axisAnglePose(Eigen::Vector3d(0.5, -0.5, 1.0), Eigen::Vector3d::UnitY(), M_PI / 2), state.get(), 3);
    EXPECT_NEAR(KeypointGoal(si, scene, Eigen::Vector3d(0.5, -0.5, 0.95)).distanceGoal(state.get()), 0.0, 1e-12);
    // Offset (0.2, -0.3, 0.6): distance 0.7.
    EXPECT_NEAR(KeypointGoal(si, scene, Eigen::Vector3d(0.7, -0.8, 1.55)).distanceGoal(state.get()), 0.7, 1e-12);
    // A target differing in z only is not ignored in space.
    EXPECT_NEAR(KeypointGoal(si, scene, Eigen::Vector3d(0.5, -0.5, 0.0)).distanceGoal(state.get()), 0.95, 1e-12);
}

TEST(KeypointGoal, IsSatisfiedAgreesWithTheThreshold)
{
    for (const ScenePtr &scene : {planarScene(), spatialScene()})
    {
        auto si = createSpaceInformation(scene);
        ompl::base::ScopedState<> state(si);
        // Identity orientation at the origin (-1, 1, 0): the end effector is at (-0.95, 1, 0).
        rigid_body::poseToState(rigid_body::planarPose(-1.0, 1.0, 0.0), state.get(), scene->dimension());
        EXPECT_EQ(KeypointGoal(si, scene, Eigen::Vector3d::Zero()).getThreshold(), 1e-3);

        KeypointGoal goal(si, scene, Eigen::Vector3d(-0.95, 1.0, 0.0), 0.1);
        EXPECT_EQ(goal.getThreshold(), 0.1);
        double distance = -1.0;
        EXPECT_TRUE(goal.isSatisfied(state.get(), &distance));
        EXPECT_NEAR(distance, 0.0, 1e-15);

        KeypointGoal near(si, scene, Eigen::Vector3d(-0.95, 1.09, 0.0), 0.1);
        EXPECT_TRUE(near.isSatisfied(state.get(), &distance));
        EXPECT_NEAR(distance, 0.09, 1e-12);

        KeypointGoal far(si, scene, Eigen::Vector3d(-0.95, 1.11, 0.0), 0.1);
        EXPECT_FALSE(far.isSatisfied(state.get(), &distance));
        EXPECT_NEAR(distance, 0.11, 1e-12);
        // The same state, the same target, a threshold just above: satisfied.
        EXPECT_TRUE(KeypointGoal(si, scene, Eigen::Vector3d(-0.95, 1.11, 0.0), 0.12).isSatisfied(state.get()));
    }
}

TEST(KeypointGoal, PlanarSamplesAreValidGoalsOfVaryingOrientation)
{
    const ScenePtr scene = planarScene();
    auto si = createSpaceInformation(scene);
    KeypointGoal goal(si, scene, sceneTarget);
    ASSERT_TRUE(goal.canSample());
    EXPECT_EQ(goal.maxSampleCount(), std::numeric_limits<unsigned int>::max());

    // The sampler has to reject orientations here: upright, in either direction, the bar hits the upper box.
    ompl::base::ScopedState<> upright(si);
    for (double theta : {M_PI / 2, -M_PI / 2})
    {
        Eigen::Isometry3d pose = rigid_body::planarPose(0.0, 0.0, theta);
        pose.translation() = sceneTarget - pose.linear() * barEndEffector;
        rigid_body::poseToState(pose, upright.get(), 2);
        ASSERT_LT(goal.distanceGoal(upright.get()), 1e-12);
        ASSERT_FALSE(si->isValid(upright.get()));
    }

    std::vector<Eigen::Vector3d> xAxes, zAxes;
    sampleAndCheck(si, goal, 300, xAxes, zAxes);
    EXPECT_LT(meanResultantLength(xAxes), 0.6);
    int pointingLeft = 0, pointingRight = 0;
    for (const Eigen::Vector3d &x : xAxes)
        (x.x() < 0.0 ? pointingLeft : pointingRight)++;
    EXPECT_GT(pointingLeft, 60);
    EXPECT_GT(pointingRight, 60);
}

TEST(KeypointGoal, SpatialSamplesAreValidGoalsOfVaryingOrientation)
{
    const ScenePtr scene = spatialScene();
    auto si = createSpaceInformation(scene);
    KeypointGoal goal(si, scene, sceneTarget);
    ASSERT_TRUE(goal.canSample());

    ompl::base::ScopedState<> upright(si);
    Eigen::Isometry3d pose = rigid_body::axisAnglePose(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), M_PI / 2);
    pose.translation() = sceneTarget - pose.linear() * barEndEffector;
    rigid_body::poseToState(pose, upright.get(), 3);
    ASSERT_LT(goal.distanceGoal(upright.get()), 1e-12);
    ASSERT_FALSE(si->isValid(upright.get()));

    std::vector<Eigen::Vector3d> xAxes, zAxes;
    sampleAndCheck(si, goal, 300, xAxes, zAxes);
    // Both the bar's direction and the roll about it vary (uniform SO(3) minus the blocked orientations).
    EXPECT_LT(meanResultantLength(xAxes), 0.5);
    EXPECT_LT(meanResultantLength(zAxes), 0.5);
    double widest = 0.0;
    for (const Eigen::Vector3d &x : xAxes)
        widest = std::max(widest, std::acos(std::clamp(x.dot(xAxes.front()), -1.0, 1.0)));
    EXPECT_GT(widest, M_PI / 2);
}

TEST(KeypointGoal, OrientationsAreUniformWithoutObstacles)
{
    // Without obstacles and away from the bounds every orientation is accepted, so the samples follow the uniform
    // (Haar) distribution of SO(2) / SO(3): every entry of R has mean 0 and mean square 1/2 (2D, the rotation
    // block) or 1/3 (3D). With 2000 samples the standard error of a mean is below 0.016.
    for (unsigned int dimension : {2u, 3u})
    {
        auto scene = std::make_shared<Scene>(dimension, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2),
                                             std::vector<OrientedBox>{}, KeypointRobot::bar(dimension, 1.0, 0.1, 10));
        auto si = createSpaceInformation(scene);
        KeypointGoal goal(si, scene, Eigen::Vector3d(0.3, -0.2, 0.1));
        ompl::base::ScopedState<> state(si);
        const int count = 2000;
        Eigen::Matrix3d mean = Eigen::Matrix3d::Zero(), meanSquare = Eigen::Matrix3d::Zero();
        for (int i = 0; i < count; ++i)
        {
            goal.sampleGoal(state.get());
            ASSERT_LT(goal.distanceGoal(state.get()), 1e-9);
            const Eigen::Matrix3d R = rigid_body::stateToPose(state.get(), dimension).linear();
            mean += R / count;
            meanSquare += R.cwiseAbs2() / count;
        }
        const double expectedSquare = dimension == 2 ? 0.5 : 1.0 / 3.0;
        for (unsigned int i = 0; i < dimension; ++i)
            for (unsigned int j = 0; j < dimension; ++j)
            {
                EXPECT_NEAR(mean(i, j), 0.0, 0.08) << "dimension " << dimension << ", R(" << i << ", " << j << ")";
                EXPECT_NEAR(meanSquare(i, j), expectedSquare, 0.05) << "dimension " << dimension;
            }
    }
}

TEST(KeypointGoal, SamplesOutOfBoundsAreRejected)
{
    // Targets 0.02 inside an upper x bound: with the bar pointing towards -x the origin would be 0.03 outside, so
    // the orientations with cos(angle to +x) < -0.4 must be rejected. Targets 0.04 outside the bound: only a small
    // cone of orientations (cos > 0.8) keeps the origin inside.
    for (const ScenePtr &scene : {planarScene(), spatialScene()})
        for (double x : {1.98, 2.04})
        {
            auto si = createSpaceInformation(scene);
            KeypointGoal goal(si, scene, Eigen::Vector3d(x, -1.5, 0.0));
            ASSERT_TRUE(goal.reachableWithinBounds());
            ASSERT_TRUE(goal.canSample());
            std::vector<Eigen::Vector3d> xAxes, zAxes;
            sampleAndCheck(si, goal, 100, xAxes, zAxes);
            for (const Eigen::Vector3d &axis : xAxes)
                EXPECT_GT(axis.x(), x < 2.0 ? -0.4 : 0.8);
        }
}

TEST(KeypointGoal, TargetsOutOfReachOfTheBoundsCannotBeSampled)
{
    for (const ScenePtr &scene : {planarScene(), spatialScene()})
    {
        auto si = createSpaceInformation(scene);
        // 0.06 beyond the bound, farther than the end effector is from the origin (0.05).
        KeypointGoal goal(si, scene, Eigen::Vector3d(2.06, 0.0, 0.0));
        EXPECT_FALSE(goal.reachableWithinBounds());
        EXPECT_EQ(goal.maxSampleCount(), 0u);
        EXPECT_FALSE(goal.canSample());
        // sampleGoal() still terminates (with a warning) and writes a state on the target.
        ompl::base::ScopedState<> state(si);
        goal.sampleGoal(state.get());
        EXPECT_LT(goal.distanceGoal(state.get()), 1e-9);
        EXPECT_FALSE(si->satisfiesBounds(state.get()));

        ompl::base::PlannerPtr planner = std::make_shared<ompl::geometric::RRTConnect>(si);
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        ompl::base::ScopedState<> start(si);
        rigid_body::poseToState(rigid_body::planarPose(-1.5, 0.0, 0.0), start.get(), scene->dimension());
        pdef->addStartState(start);
        pdef->setGoal(std::make_shared<KeypointGoal>(si, scene, Eigen::Vector3d(2.06, 0.0, 0.0)));
        planner->setProblemDefinition(pdef);
        EXPECT_EQ(planner->solve(1.0), ompl::base::PlannerStatus::INVALID_GOAL);

        // A target 0.04 beyond the bound in a corner is still reachable within the bounds, and in a corner that
        // 0.04 beyond both bounds is not (0.04 * sqrt(2) > 0.05).
        EXPECT_TRUE(KeypointGoal(si, scene, Eigen::Vector3d(2.04, 1.9, 0.0)).reachableWithinBounds());
        EXPECT_FALSE(KeypointGoal(si, scene, Eigen::Vector3d(2.04, 2.04, 0.0)).reachableWithinBounds());
    }
}

TEST(KeypointGoal, ConcurrentSamplingIsSafe)
{
    for (const ScenePtr &scene : {planarScene(), spatialScene()})
    {
        auto si = createSpaceInformation(scene);
        KeypointGoal goal(si, scene, sceneTarget);
        std::vector<int> failures(4, 0);
        std::vector<std::thread> threads;
        for (std::size_t t = 0; t < failures.size(); ++t)
            threads.emplace_back(
                [&, t]
                {
                    ompl::base::ScopedState<> state(si);
                    for (int i = 0; i < 200; ++i)
                    {
                        goal.sampleGoal(state.get());
                        if (!si->isValid(state.get()) || !(goal.distanceGoal(state.get()) < 1e-9))
                            ++failures[t];
                    }
                });
        for (std::thread &thread : threads)
            thread.join();
        for (int f : failures)
            EXPECT_EQ(f, 0);
    }
}

TEST(KeypointGoal, RRTConnectAndPRMSolveToIt)
{
    for (const ScenePtr &scene : {planarScene(), spatialScene()})
    {
        auto si = createSpaceInformation(scene);
        ompl::base::ScopedState<> start(si);
        rigid_body::poseToState(rigid_body::planarPose(-1.5, 0.0, 0.0), start.get(), scene->dimension());
        // The straight line from the start to the target crosses the central box.
        {
            SCOPED_TRACE("RRTConnect, dimension " + std::to_string(scene->dimension()));
            expectExactSolution(std::make_shared<ompl::geometric::RRTConnect>(si), si, start,
                                std::make_shared<KeypointGoal>(si, scene, sceneTarget));
        }
        {
            SCOPED_TRACE("PRM, dimension " + std::to_string(scene->dimension()));
            expectExactSolution(std::make_shared<ompl::geometric::PRM>(si), si, start,
                                std::make_shared<KeypointGoal>(si, scene, sceneTarget));
        }
    }
}

TEST(KeypointGoal, RejectsMisuse)
{
    const ScenePtr planar = planarScene(), spatial = spatialScene();
    auto si = createSpaceInformation(planar);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    EXPECT_THROW(KeypointGoal(si, planar, Eigen::Vector3d(nan, 0.0, 0.0)), ompl::Exception);
    EXPECT_THROW(KeypointGoal(si, planar, Eigen::Vector3d(0.0, inf, 0.0)), ompl::Exception);
    EXPECT_THROW(KeypointGoal(si, planar, Eigen::Vector3d(0.0, 0.0, -inf)), ompl::Exception);
    EXPECT_THROW(KeypointGoal(si, planar, Eigen::Vector3d::Zero(), 0.0), ompl::Exception);
    EXPECT_THROW(KeypointGoal(si, planar, Eigen::Vector3d::Zero(), -1e-3), ompl::Exception);
    EXPECT_THROW(KeypointGoal(si, planar, Eigen::Vector3d::Zero(), nan), ompl::Exception);
    EXPECT_THROW(KeypointGoal(si, nullptr, Eigen::Vector3d::Zero()), ompl::Exception);
    EXPECT_THROW(KeypointGoal(nullptr, planar, Eigen::Vector3d::Zero()), ompl::Exception);
    EXPECT_THROW(KeypointGoal(si, spatial, Eigen::Vector3d::Zero()), ompl::Exception);  // SE(2) space, 3D scene
    EXPECT_NO_THROW(KeypointGoal(si, planar, Eigen::Vector3d::Zero(), 0.5));
}
