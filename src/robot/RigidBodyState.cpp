#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;

ob::StateSpacePtr ompl_ip::rigid_body::createStateSpace(unsigned int dimension, const Eigen::Vector3d &lower,
                                                        const Eigen::Vector3d &upper)
{
    OMPL_IP_REQUIRE(dimension == 2 || dimension == 3, "Rigid bodies move in SE(2) or SE(3)");
    ob::RealVectorBounds bounds(dimension);
    for (unsigned int i = 0; i < dimension; ++i)
    {
        bounds.setLow(i, lower[i]);
        bounds.setHigh(i, upper[i]);
    }
    bounds.check();
    if (dimension == 2)
    {
        auto space = std::make_shared<ob::SE2StateSpace>();
        space->setBounds(bounds);
        return space;
    }
    auto space = std::make_shared<ob::SE3StateSpace>();
    space->setBounds(bounds);
    return space;
}

Eigen::Isometry3d ompl_ip::rigid_body::stateToPose(const ob::State *state, unsigned int dimension)
{
    if (dimension == 2)
    {
        const auto *s = state->as<ob::SE2StateSpace::StateType>();
        return planarPose(s->getX(), s->getY(), s->getYaw());
    }
    const auto *s = state->as<ob::SE3StateSpace::StateType>();
    const ob::SO3StateSpace::StateType &r = s->rotation();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
    pose.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
    return pose;
}

void ompl_ip::rigid_body::poseToState(const Eigen::Isometry3d &pose, ob::State *state, unsigned int dimension)
{
    const Eigen::Vector3d &p = pose.translation();
    if (dimension == 2)
    {
        auto *s = state->as<ob::SE2StateSpace::StateType>();
        s->setXY(p.x(), p.y());
        // OMPL's SO(2) bounds are [-pi, pi): atan2's +pi (a half turn) is -pi there.
        const double theta = yaw(pose);
        s->setYaw(theta >= M_PI ? theta - 2.0 * M_PI : theta);
        return;
    }
    auto *s = state->as<ob::SE3StateSpace::StateType>();
    s->setXYZ(p.x(), p.y(), p.z());
    const Eigen::Quaterniond q(pose.linear());
    s->rotation().x = q.x();
    s->rotation().y = q.y();
    s->rotation().z = q.z();
    s->rotation().w = q.w();
}

Eigen::Isometry3d ompl_ip::rigid_body::planarPose(double x, double y, double theta)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(x, y, 0.0);
    pose.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return pose;
}

Eigen::Isometry3d ompl_ip::rigid_body::axisAnglePose(const Eigen::Vector3d &position, const Eigen::Vector3d &axis,
                                                     double angle)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = position;
    if (axis.norm() > 0.0)
        pose.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    return pose;
}

double ompl_ip::rigid_body::yaw(const Eigen::Isometry3d &pose)
{
    return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0));
}

double ompl_ip::rigid_body::displacementPerUnitDistance(const ob::StateSpace &space, unsigned int dimension,
                                                        double leverArm)
{
    const auto &compound = dynamic_cast<const ob::CompoundStateSpace &>(space);
    const double translationWeight = compound.getSubspaceWeight(0);
    const double rotationWeight = compound.getSubspaceWeight(1);
    // Keypoint displacement <= |dp| + leverArm * angle, and angle = dtheta (SE(2)) or 2 d_SO3 (SE(3)).
    const double anglePerRotationDistance = dimension == 2 ? 1.0 : 2.0;
    return std::max(1.0 / translationWeight, leverArm * anglePerRotationDistance / rotationWeight);
}

double ompl_ip::rigid_body::displacementBound(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, double leverArm)
{
    return (b.translation() - a.translation()).norm() +
           leverArm * Eigen::Quaterniond(a.linear()).angularDistance(Eigen::Quaterniond(b.linear()));
}
