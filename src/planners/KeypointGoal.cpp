#include "ompl_ip/planners/KeypointGoal.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/util/Console.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace ob = ompl::base;

namespace
{
    /** The position bounds of the SE(2)/SE(3) space of \e si, or nullptr when it is not the space of a scene of
        dimension \e dimension. */
    const ob::RealVectorBounds *positionBounds(const ob::SpaceInformation &si, unsigned int dimension)
    {
        const ob::StateSpace *space = si.getStateSpace().get();
        if (dimension == 2)
        {
            const auto *se2 = dynamic_cast<const ob::SE2StateSpace *>(space);
            return se2 != nullptr ? &se2->getBounds() : nullptr;
        }
        const auto *se3 = dynamic_cast<const ob::SE3StateSpace *>(space);
        return se3 != nullptr ? &se3->getBounds() : nullptr;
    }
}  // namespace

ompl_ip::KeypointGoal::KeypointGoal(const ob::SpaceInformationPtr &si, ScenePtr scene, const Eigen::Vector3d &target,
                                    double threshold)
    : ob::GoalSampleableRegion(si), scene_(std::move(scene)), target_(target)
{
    OMPL_IP_REQUIRE(si_ != nullptr, "KeypointGoal needs a SpaceInformation");
    OMPL_IP_REQUIRE(scene_ != nullptr, "KeypointGoal needs a scene");
    const unsigned int dimension = scene_->dimension();
    const ob::RealVectorBounds *bounds = positionBounds(*si_, dimension);
    OMPL_IP_REQUIRE(bounds != nullptr, "KeypointGoal: the space must be the SE(" + std::to_string(dimension) +
                                           ") space of the scene (dimension " + std::to_string(dimension) + ")");
    OMPL_IP_REQUIRE(target.allFinite(), "KeypointGoal: the target must be finite");
    OMPL_IP_REQUIRE(threshold > 0.0 && std::isfinite(threshold), "KeypointGoal: the threshold must be positive");
    setThreshold(threshold);

    const KeypointRobot &robot = scene_->robot();
    endEffector_ = robot.keypoints()[robot.endEffector()].position;
    if (dimension == 2)
    {
        target_.z() = 0.0;
        endEffector_.z() = 0.0;
    }

    // The origins that put the end effector at the target form the circle (2D) or sphere (3D) of radius |b|
    // about the target. It meets the box of bounds iff the box's nearest point is no farther than |b| and its
    // farthest corner no nearer (the box is connected and the distance from the target continuous on it).
    double nearest = 0.0, farthest = 0.0;
    for (unsigned int i = 0; i < dimension; ++i)
    {
        const double below = bounds->low[i] - target_[i], above = target_[i] - bounds->high[i];
        const double outside = std::max({below, above, 0.0});
        const double far = std::max(std::abs(below), std::abs(above));
        nearest += outside * outside;
        farthest += far * far;
    }
    const double radius = endEffector_.norm();
    reachable_ = std::sqrt(nearest) <= radius && radius <= std::sqrt(farthest);
}

double ompl_ip::KeypointGoal::distanceGoal(const ob::State *state) const
{
    const Eigen::Isometry3d pose = rigid_body::stateToPose(state, scene_->dimension());
    Eigen::Vector3d offset = pose * endEffector_ - target_;
    if (scene_->dimension() == 2)
        offset.z() = 0.0;
    return offset.norm();
}

Eigen::Isometry3d ompl_ip::KeypointGoal::samplePose() const
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (scene_->dimension() == 2)
    {
        double theta;
        {
            std::lock_guard<std::mutex> lock(rngMutex_);
            theta = rng_.uniformReal(-M_PI, M_PI);
        }
        pose = rigid_body::planarPose(0.0, 0.0, theta);
    }
    else
    {
        double q[4];  // x, y, z, w
        {
            std::lock_guard<std::mutex> lock(rngMutex_);
            rng_.quaternion(q);
        }
        pose.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
    }
    pose.translation() = target_ - pose.linear() * endEffector_;
    return pose;
}

void ompl_ip::KeypointGoal::sampleGoal(ob::State *state) const
{
    const unsigned int dimension = scene_->dimension();
    for (unsigned int attempt = 0; attempt < maxSampleAttempts(); ++attempt)
    {
        rigid_body::poseToState(samplePose(), state, dimension);
        if (si_->satisfiesBounds(state) && si_->isValid(state))
            return;
    }
    OMPL_WARN(
        "KeypointGoal: no valid goal state for the end-effector target (%g, %g, %g) in %u attempts; "
        "returning an invalid one",
        target_.x(), target_.y(), target_.z(), maxSampleAttempts());
}

unsigned int ompl_ip::KeypointGoal::maxSampleCount() const
{
    return reachable_ ? std::numeric_limits<unsigned int>::max() : 0u;
}
