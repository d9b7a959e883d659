#include "ompl_ip/optimization/Trajectory.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/robot/Rotation.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <cmath>
#include <functional>

ompl_ip::Trajectory::Trajectory(unsigned int dimension, unsigned int steps)
    : dimension_(dimension),
      q_(Eigen::MatrixXd::Zero(dimension == 2 ? 3 : 6, steps + 1)),
      references_(steps + 1, Eigen::Matrix3d::Identity())
{
    OMPL_IP_REQUIRE(dimension == 2 || dimension == 3, "A trajectory is planar (2) or spatial (3)");
    OMPL_IP_REQUIRE(steps >= 1, "A trajectory needs at least one time step");
}

Eigen::Isometry3d ompl_ip::Trajectory::pose(unsigned int t) const
{
    if (dimension_ == 2)
        return rigid_body::planarPose(q_(0, t), q_(1, t), q_(2, t));
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = q_.col(t).head<3>();
    pose.linear() = references_[t] * rotation::exp(q_.col(t).tail<3>());
    return pose;
}

void ompl_ip::Trajectory::setPose(unsigned int t, const Eigen::Isometry3d &pose, double nearAngle)
{
    if (dimension_ == 2)
    {
        const double yaw = rigid_body::yaw(pose);
        q_.col(t) << pose.translation().x(), pose.translation().y(), nearAngle + rotation::wrapAngle(yaw - nearAngle);
        return;
    }
    q_.col(t).head<3>() = pose.translation();
    q_.col(t).tail<3>().setZero();
    references_[t] = pose.linear();
}

void ompl_ip::Trajectory::rebase()
{
    if (dimension_ == 2)
        return;
    for (Eigen::Index t = 0; t < q_.cols(); ++t)
    {
        references_[t] = references_[t] * rotation::exp(q_.col(t).tail<3>());
        q_.col(t).tail<3>().setZero();
    }
}

namespace
{
    /** Geodesic interpolation between two poses: linear position, shortest rotation (as OMPL interpolates). */
    Eigen::Isometry3d interpolate(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, double s)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = (1.0 - s) * a.translation() + s * b.translation();
        pose.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
        return pose;
    }
}  // namespace

ompl_ip::Trajectory ompl_ip::Trajectory::straightLine(const Eigen::Isometry3d &start, const Eigen::Isometry3d &goal,
                                                      unsigned int dimension, unsigned int steps)
{
    Trajectory trajectory(dimension, steps);
    double angle = rigid_body::yaw(start);
    for (unsigned int t = 0; t <= steps; ++t)
    {
        trajectory.setPose(t, interpolate(start, goal, static_cast<double>(t) / steps), angle);
        if (dimension == 2)
            angle = trajectory.q_(2, t);
    }
    return trajectory;
}

ompl_ip::Trajectory ompl_ip::Trajectory::resampled(unsigned int steps) const
{
    Trajectory out(dimension_, steps);
    const unsigned int T = this->steps();
    double angle = q_(2, 0);
    for (unsigned int t = 0; t <= steps; ++t)
    {
        const double s = static_cast<double>(t) * T / steps;
        const unsigned int i = std::min(static_cast<unsigned int>(std::floor(s)), T - 1);
        out.setPose(t, interpolate(pose(i), pose(i + 1), s - i), angle);
        if (dimension_ == 2)
        {
            // Keep the winding of the source, which interpolate() (shortest rotation) would lose.
            out.q_(2, t) = (1.0 - (s - i)) * q_(2, i) + (s - i) * q_(2, i + 1);
            angle = out.q_(2, t);
        }
    }
    return out;
}

ompl_ip::Trajectory ompl_ip::Trajectory::fromPath(const ompl::geometric::PathGeometric &path, unsigned int dimension,
                                                  unsigned int steps, bool keepVertices)
{
    OMPL_IP_REQUIRE(path.getStateCount() >= 1, "Cannot make a trajectory of an empty path");
    const ompl::base::SpaceInformationPtr &si = path.getSpaceInformation();
    // Cumulative length along the path, in the state space's metric.
    std::vector<double> cumulative(1, 0.0);
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        cumulative.push_back(cumulative.back() + si->distance(path.getState(i), path.getState(i + 1)));
    const double total = cumulative.back();
    const std::size_t segments = path.getStateCount() - 1;
    if (keepVertices && segments >= 1 && steps >= segments && total > 0.0)
    {
        // Steps per segment: one each, the rest by the largest remainders of the lengths' shares.
        std::vector<unsigned int> share(segments, 1);
        std::vector<std::pair<double, std::size_t>> remainders;
        unsigned int given = static_cast<unsigned int>(segments);
        for (std::size_t i = 0; i < segments; ++i)
        {
            const double exact = (steps - segments) * (cumulative[i + 1] - cumulative[i]) / total;
            share[i] += static_cast<unsigned int>(std::floor(exact));
            given += static_cast<unsigned int>(std::floor(exact));
            remainders.emplace_back(exact - std::floor(exact), i);
        }
        std::sort(remainders.begin(), remainders.end(), std::greater<>());
        for (std::size_t k = 0; given < steps; ++k, ++given)
            ++share[remainders[k % segments].second];
        Trajectory trajectory(dimension, steps);
        ompl::base::ScopedState<> state(si);
        double angle = rigid_body::yaw(rigid_body::stateToPose(path.getState(0), dimension));
        unsigned int t = 0;
        for (std::size_t i = 0; i < segments; ++i)
            for (unsigned int k = 0; k < share[i] + (i + 1 == segments ? 1 : 0); ++k, ++t)
            {
                si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1),
                                                 static_cast<double>(k) / share[i], state.get());
                trajectory.setPose(t, rigid_body::stateToPose(state.get(), dimension), angle);
                if (dimension == 2)
                    angle = trajectory.q_(2, t);
            }
        return trajectory;
    }

    Trajectory trajectory(dimension, steps);
    ompl::base::ScopedState<> state(si);
    double angle = rigid_body::yaw(rigid_body::stateToPose(path.getState(0), dimension));
    std::size_t segment = 0;
    for (unsigned int t = 0; t <= steps; ++t)
    {
        const double target = total * t / steps;
        while (segment + 2 < cumulative.size() && cumulative[segment + 1] < target)
            ++segment;
        if (path.getStateCount() == 1 || total == 0.0)
            si->copyState(state.get(), path.getState(0));
        else if (t == steps)
            si->copyState(state.get(), path.getState(path.getStateCount() - 1));
        else
        {
            const double length = cumulative[segment + 1] - cumulative[segment];
            const double s = length > 0.0 ? (target - cumulative[segment]) / length : 0.0;
            si->getStateSpace()->interpolate(path.getState(segment), path.getState(segment + 1), std::min(1.0, s),
                                             state.get());
        }
        trajectory.setPose(t, rigid_body::stateToPose(state.get(), dimension), angle);
        if (dimension == 2)
            angle = trajectory.q_(2, t);
    }
    return trajectory;
}

ompl::geometric::PathGeometric ompl_ip::Trajectory::toPath(const ompl::base::SpaceInformationPtr &si) const
{
    ompl::geometric::PathGeometric path(si);
    ompl::base::ScopedState<> state(si);
    for (unsigned int t = 0; t <= steps(); ++t)
    {
        rigid_body::poseToState(pose(t), state.get(), dimension_);
        si->enforceBounds(state.get());
        path.append(state.get());
    }
    return path;
}
