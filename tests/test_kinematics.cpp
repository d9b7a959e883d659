#include "ompl_ip/robot/KeypointKinematics.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/robot/Rotation.h"

#include "FiniteDifference.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

#include <random>

using namespace ompl_ip;

TEST(KeypointKinematics, PlanarMatchesThePoseTransform)
{
    const KeypointRobot robot = KeypointRobot::bar(2, 1.0, 0.1, 10);
    const KeypointKinematics fk(robot);
    Eigen::VectorXd q(3);
    q << 0.3, -1.2, 2.5;
    Eigen::VectorXd x(fk.outputDimension());
    fk.evaluate(q, x);
    const Eigen::Isometry3d pose = rigid_body::planarPose(q[0], q[1], q[2]);
    for (unsigned int k = 0; k < robot.keypointCount(); ++k)
        EXPECT_TRUE(x.segment<2>(2 * k).isApprox((pose * robot.keypoints()[k].position).head<2>(), 1e-12));
    // Angles are plain reals: theta + 2 pi gives the same positions, no wrapping inside the map.
    Eigen::VectorXd q2 = q;
    q2[2] += 2 * M_PI;
    Eigen::VectorXd x2(fk.outputDimension());
    fk.evaluate(q2, x2);
    EXPECT_TRUE(x.isApprox(x2, 1e-12));
}

TEST(KeypointKinematics, SpatialHasNoSingularityAtGimbalLock)
{
    // Pitch of 90 degrees is where Euler angles lose a degree of freedom; the chart around R0 does not.
    const KeypointRobot robot = KeypointRobot::bar(3, 1.0, 0.1, 10);
    const Eigen::Matrix3d gimbal = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const KeypointKinematics fk(robot, gimbal);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
    Eigen::MatrixXd J(fk.outputDimension(), 6);
    fk.jacobian(q, J);
    // Rotations about the bar's own axis do not move its keypoints, so rank 5, never less.
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
    EXPECT_EQ(svd.rank(), 5);
    EXPECT_TRUE(test::jacobianMatches(fk, q));
}

TEST(KeypointKinematics, SpatialMatchesThePoseOfTheState)
{
    auto space = rigid_body::createStateSpace(3, Eigen::Vector3d::Constant(-5), Eigen::Vector3d::Constant(5));
    ompl::base::ScopedState<> state(space);
    const KeypointRobot robot = KeypointRobot::bar(3, 1.0, 0.1, 4);
    std::mt19937 rng(5);
    std::normal_distribution<double> normal;
    for (int trial = 0; trial < 20; ++trial)
    {
        state.random();
        const Eigen::Isometry3d pose = rigid_body::stateToPose(state.get(), 3);
        // Chart centred elsewhere, evaluated at the increment that reaches the state's rotation.
        const Eigen::Matrix3d reference =
            rotation::exp(Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * 0.3) * pose.linear();
        const KeypointKinematics fk(robot, reference);
        Eigen::VectorXd q(6);
        q.head<3>() = pose.translation();
        q.tail<3>() = rotation::log(reference.transpose() * pose.linear());
        Eigen::VectorXd x(fk.outputDimension());
        fk.evaluate(q, x);
        for (unsigned int k = 0; k < robot.keypointCount(); ++k)
            EXPECT_TRUE(x.segment<3>(3 * k).isApprox(pose * robot.keypoints()[k].position, 1e-9));
    }
}

TEST(RigidBodyState, PoseRoundTrip)
{
    for (unsigned int dim : {2u, 3u})
    {
        auto space = rigid_body::createStateSpace(dim, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
        ompl::base::ScopedState<> a(space), b(space);
        for (int i = 0; i < 20; ++i)
        {
            a.random();
            rigid_body::poseToState(rigid_body::stateToPose(a.get(), dim), b.get(), dim);
            EXPECT_LT(space->distance(a.get(), b.get()), 1e-9);
        }
    }
}

TEST(RigidBodyState, AHalfTurnIsWithinOmplsAngleBounds)
{
    // OMPL's SO(2) bounds are [-pi, pi): a yaw of pi (OMPL.app's Barriers.path ends with one) is stored as -pi.
    auto space = rigid_body::createStateSpace(2, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
    ompl::base::ScopedState<> state(space);
    for (double theta : {M_PI, -M_PI, 3 * M_PI})
    {
        rigid_body::poseToState(rigid_body::planarPose(0.0, 0.0, theta), state.get(), 2);
        EXPECT_TRUE(space->satisfiesBounds(state.get())) << theta;
        EXPECT_NEAR(std::abs(state[2]), M_PI, 1e-12) << theta;
    }
}

TEST(RigidBodyState, DisplacementBoundHoldsAlongInterpolation)
{
    // No keypoint may move farther than displacementPerUnitDistance * distance along OMPL's interpolation.
    for (unsigned int dim : {2u, 3u})
    {
        auto space = rigid_body::createStateSpace(dim, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
        const KeypointRobot robot = KeypointRobot::bar(dim, 1.0, 0.1, 10);
        const double factor = rigid_body::displacementPerUnitDistance(*space, dim, robot.leverArm());
        ompl::base::ScopedState<> a(space), b(space), m(space);
        for (int i = 0; i < 200; ++i)
        {
            a.random();
            b.random();
            space->interpolate(a.get(), b.get(), 0.01, m.get());
            const double d = space->distance(a.get(), m.get());
            const Eigen::Isometry3d pa = rigid_body::stateToPose(a.get(), dim),
                                    pm = rigid_body::stateToPose(m.get(), dim);
            for (const Keypoint &k : robot.keypoints())
                EXPECT_LE((pa * k.position - pm * k.position).norm(), factor * d * (1 + 1e-6) + 1e-12);
        }
    }
}

TEST(Rotation, WrapAngle)
{
    EXPECT_NEAR(rotation::wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
    EXPECT_NEAR(rotation::wrapAngle(-3 * M_PI / 2), M_PI / 2, 1e-12);
    EXPECT_NEAR(rotation::wrapAngle(0.3), 0.3, 1e-15);
    EXPECT_TRUE(rotation::exp(rotation::log(rotation::exp(Eigen::Vector3d(0.1, -2.0, 0.5))))
                    .isApprox(rotation::exp(Eigen::Vector3d(0.1, -2.0, 0.5)), 1e-12));
}
