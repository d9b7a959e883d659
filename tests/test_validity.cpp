#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geometry/PathVerifier.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/robot/RigidBodyState.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

using namespace ompl_ip;

namespace
{
    /** A wall at x = 0 with a slot of width 0.14 at y = 0, for a bar 1.0 long and 0.1 thick. */
    ScenePtr slotScene()
    {
        std::vector<OrientedBox> boxes{OrientedBox::planar(0.0, 1.035, 0.5, 1.93),
                                       OrientedBox::planar(0.0, -1.035, 0.5, 1.93)};
        return std::make_shared<Scene>(2, Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 0), boxes,
                                       KeypointRobot::bar(2, 1.0, 0.1, 10));
    }

    ScenePtr holeScene()
    {
        // A wall at x = 0, 0.2 thick, with a 0.35 x 0.35 hole at the centre.
        const double h = 0.175, outer = 2.0;
        std::vector<OrientedBox> boxes{
            OrientedBox::spatial(Eigen::Vector3d(0, (h + outer) / 2, 0), Eigen::Vector3d(0.2, outer - h, 2 * outer)),
            OrientedBox::spatial(Eigen::Vector3d(0, -(h + outer) / 2, 0), Eigen::Vector3d(0.2, outer - h, 2 * outer)),
            OrientedBox::spatial(Eigen::Vector3d(0, 0, (h + outer) / 2), Eigen::Vector3d(0.2, 2 * h, outer - h)),
            OrientedBox::spatial(Eigen::Vector3d(0, 0, -(h + outer) / 2), Eigen::Vector3d(0.2, 2 * h, outer - h))};
        return std::make_shared<Scene>(3, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2), boxes,
                                       KeypointRobot::bar(3, 1.0, 0.1, 10));
    }
}  // namespace

TEST(FclStateValidityChecker, AgreesWithTheAnalyticClearance)
{
    for (const ScenePtr &scene : {slotScene(), holeScene()})
        for (double margin : {0.0, 0.01})
        {
            auto si = createSpaceInformation(scene);
            auto checker = std::make_shared<FclStateValidityChecker>(si, scene, margin);
            ompl::base::ScopedState<> state(si);
            int valid = 0, invalid = 0;
            for (int i = 0; i < 2000; ++i)
            {
                state.random();
                const double analytic =
                    scene->keypointClearance(rigid_body::stateToPose(state.get(), scene->dimension()));
                if (std::abs(analytic - margin) < 1e-6 || std::abs(analytic) < 1e-6)
                    continue;
                const bool isValid = checker->isValid(state.get());
                EXPECT_EQ(isValid, analytic > margin) << "analytic clearance " << analytic << ", margin " << margin;
                if (analytic > 0.0)
                    EXPECT_NEAR(checker->clearance(state.get()), analytic, 1e-6);
                else
                    EXPECT_LT(checker->clearance(state.get()), 0.0);
                (isValid ? valid : invalid)++;
            }
            EXPECT_GT(valid, 100);
            EXPECT_GT(invalid, 100);
        }
}

TEST(FclStateValidityChecker, AcceptedMotionsAreCollisionFreeInContinuousTime)
{
    // The safety margin and the motion resolution chosen together make OMPL's discrete motion check exact: every
    // motion it accepts must pass the independent, finer verifier, including motions that graze corners.
    for (const ScenePtr &scene : {slotScene(), holeScene()})
    {
        auto si = createSpaceInformation(scene);
        PathVerifier verifier(si, scene);
        ompl::base::ScopedState<> a(si), b(si);
        int accepted = 0;
        for (int i = 0; i < 3000 && accepted < 300; ++i)
        {
            a.random();
            b.random();
            si->getStateSpace()->interpolate(a.get(), b.get(), 0.2, b.get());  // short motions, near obstacles
            if (!si->isValid(a.get()) || !si->isValid(b.get()) || !si->checkMotion(a.get(), b.get()))
                continue;
            ++accepted;
            ompl::geometric::PathGeometric path(si, a.get(), b.get());
            const PathVerification result = verifier.verify(path);
            EXPECT_TRUE(result.valid) << result.reason;
            EXPECT_GT(result.minClearance, 0.0);
        }
        EXPECT_GT(accepted, 100);
    }
}

TEST(FclStateValidityChecker, ChecksBounds)
{
    const ScenePtr scene = slotScene();
    auto si = createSpaceInformation(scene);
    ompl::base::ScopedState<> state(si);
    rigid_body::poseToState(rigid_body::planarPose(-1.0, 0.0, 0.0), state.get(), 2);
    EXPECT_TRUE(si->isValid(state.get()));
    rigid_body::poseToState(rigid_body::planarPose(-2.5, 0.0, 0.0), state.get(), 2);
    EXPECT_FALSE(si->isValid(state.get()));
}

TEST(SceneSpaceInformation, MotionResolutionFollowsTheRobot)
{
    const ScenePtr scene = slotScene();
    auto si = createSpaceInformation(scene);
    const double segment = si->getStateValidityCheckingResolution() * si->getMaximumExtent();
    // A quarter of the keypoint radius (0.0125), divided by the lever arm over the SO(2) weight (0.45 / 0.5).
    EXPECT_NEAR(segment, 0.0125, 1e-12);
    auto checker = std::dynamic_pointer_cast<FclStateValidityChecker>(si->getStateValidityChecker());
    ASSERT_TRUE(checker);
    EXPECT_NEAR(checker->safetyMargin(), 0.00625, 1e-15);
    auto fine = createSpaceInformation(scene, 0.005);
    EXPECT_NEAR(fine->getStateValidityCheckingResolution() * fine->getMaximumExtent(), 0.005, 1e-12);
}

TEST(PathVerifier, FindsACollisionBetweenValidVertices)
{
    const ScenePtr scene = slotScene();
    auto si = createSpaceInformation(scene);
    PathVerifier verifier(si, scene);
    ompl::geometric::PathGeometric path(si);
    ompl::base::ScopedState<> a(si), b(si), c(si);
    // Straight through the slot, bar aligned with the passage: valid.
    rigid_body::poseToState(rigid_body::planarPose(-1.0, 0.0, 0.0), a.get(), 2);
    rigid_body::poseToState(rigid_body::planarPose(1.0, 0.0, 0.0), b.get(), 2);
    path.append(a.get());
    path.append(b.get());
    PathVerification result = verifier.verify(path);
    EXPECT_TRUE(result.valid) << result.reason;
    EXPECT_GT(result.statesChecked, 20u);
    EXPECT_TRUE(result.certified);                 // clearance 0.02 everywhere, far above the fine step
    EXPECT_NEAR(result.minClearance, 0.02, 1e-6);  // (0.14 - 0.1) / 2 on each side

    // Across the wall with the bar upright: both vertices are valid, the motion is not.
    rigid_body::poseToState(rigid_body::planarPose(-1.0, 0.0, M_PI / 2), a.get(), 2);
    rigid_body::poseToState(rigid_body::planarPose(1.0, 0.0, M_PI / 2), c.get(), 2);
    ompl::geometric::PathGeometric blocked(si, a.get(), c.get());
    ASSERT_TRUE(si->isValid(a.get()));
    ASSERT_TRUE(si->isValid(c.get()));
    result = verifier.verify(blocked);
    EXPECT_FALSE(result.valid);
    EXPECT_EQ(result.firstInvalidSegment, 0u);
    EXPECT_LT(result.minClearance, 0.0);
    EXPECT_FALSE(si->checkMotion(a.get(), c.get()));
}
