// InteriorPoint's initial trajectories: the straight line, the stationary start, the geodesic flow's
// streamline (or descent), the perturbed restarts, and the time steps along a given path.

#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/robot/Rotation.h"

#include <ompl/util/Console.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::optional<ompl_ip::Trajectory> ompl_ip::InteriorPoint::flowTrajectory(const Eigen::Isometry3d &start,
                                                                          const Eigen::Isometry3d &goalPose,
                                                                          const MotionGoal & /*goal*/)
{
    const unsigned int d = scene_->dimension(), T = timeSteps_;
    const Eigen::Vector3d &b = scene_->robot().keypoints()[scene_->robot().endEffector()].position;
    const GeodesicFieldPtr field = geodesicField(goalPose * b);
    std::vector<Eigen::Vector3d> points = field->streamline(start * b, 0.5 * field->spacing());
    if (points.size() < 2 || (points.back() - field->goal()).norm() > 1e-9)
        points = field->descent(start * b);  // the spline misled the streamline: down the node values instead
    if (points.size() < 2 || (points.back() - field->goal()).norm() > 1e-9)
        return std::nullopt;
    std::vector<double> arc(1, 0.0);
    for (std::size_t i = 1; i < points.size(); ++i)
        arc.push_back(arc.back() + (points[i] - points[i - 1]).norm());
    // The robot's principal axis (largest spread of its keypoints), which is turned along the flow in the
    // middle of the motion, so that elongated bodies enter passages lengthwise.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Keypoint &k : scene_->robot().keypoints())
        mean += k.position / scene_->robot().keypointCount();
    Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
    for (const Keypoint &k : scene_->robot().keypoints())
        spread += (k.position - mean) * (k.position - mean).transpose();
    const Eigen::Vector3d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvectors().col(2);

    // The end effector along the streamline by arc length; the orientation from the slerp between start and goal
    // towards the principal axis along the flow's tangent, fully so in the middle.
    auto pointAt = [&](double s)
    {
        std::size_t i = 0;
        while (i + 2 < arc.size() && arc[i + 1] < s)
            ++i;
        const double length = arc[i + 1] - arc[i];
        const double a = length > 0.0 ? std::clamp((s - arc[i]) / length, 0.0, 1.0) : 0.0;
        return Eigen::Vector3d((1.0 - a) * points[i] + a * points[i + 1]);
    };
    Trajectory trajectory = Trajectory::straightLine(start, goalPose, d, T);
    double angle = d == 2 ? trajectory.configurations()(2, 0) : 0.0;
    Eigen::Vector3d heading = Eigen::Vector3d::Zero();  // the flow direction the body axis was last turned to
    for (unsigned int t = 1; t < T; ++t)
    {
        const double s = static_cast<double>(t) / T;
        const Eigen::Vector3d ee = pointAt(arc.back() * s);
        Eigen::Vector3d tangent =
            pointAt(arc.back() * std::min(1.0, s + 1.0 / T)) - pointAt(arc.back() * std::max(0.0, s - 1.0 / T));
        const Eigen::Quaterniond reference(trajectory.pose(t).linear());
        Eigen::Quaterniond orientation = reference;
        if (tangent.norm() > 1e-12 && axis.allFinite())
        {
            tangent.normalize();
            const Eigen::Vector3d current = reference * axis;
            // A body axis has two ends: turn the nearer one, and once chosen keep turning the same one, so that
            // the orientation does not flip by half a turn between steps where the flow is across the axis.
            if (heading.isZero() ? current.dot(tangent) < 0.0 : heading.dot(tangent) < 0.0)
                tangent = -tangent;
            heading = tangent;
            const Eigen::Quaterniond aligned = Eigen::Quaterniond::FromTwoVectors(current, tangent) * reference;
            orientation = reference.slerp(std::min(1.0, 2.5 * std::sin(M_PI * s)), aligned);
        }
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = orientation.toRotationMatrix();
        pose.translation() = ee - pose.linear() * b;
        trajectory.setPose(t, pose, angle);
        if (d == 2)
            angle = trajectory.configurations()(2, t);
    }
    if (d == 2)  // keep the winding continuous to the goal angle
        trajectory.configurations()(2, T) = angle + rotation::wrapAngle(trajectory.configurations()(2, T) - angle);
    for (unsigned int t = 1; t < T; ++t)
        trajectory.configurations().col(t).head(d) = trajectory.configurations()
                                                         .col(t)
                                                         .head(d)
                                                         .cwiseMax(scene_->lowerBound().head(d))
                                                         .cwiseMin(scene_->upperBound().head(d));
    return trajectory;
}

ompl_ip::Trajectory ompl_ip::InteriorPoint::stationaryTrajectory(const Eigen::Isometry3d &start,
                                                                 const Eigen::Isometry3d &goalPose) const
{
    const unsigned int d = scene_->dimension(), T = timeSteps_;
    Trajectory trajectory = Trajectory::straightLine(start, goalPose, d, T);
    const double startAngle = d == 2 ? trajectory.configurations()(2, 0) : 0.0;
    for (unsigned int t = 1; t < T; ++t)
        trajectory.setPose(t, start, startAngle);
    Eigen::Isometry3d last = goalPose;
    last.translation() = start.translation();
    trajectory.setPose(T, last, d == 2 ? trajectory.configurations()(2, T) : 0.0);
    return trajectory;
}

ompl_ip::Trajectory ompl_ip::InteriorPoint::initialTrajectory(const Eigen::Isometry3d &start,
                                                              const Eigen::Isometry3d &goalPose, const MotionGoal &goal,
                                                              bool perturb)
{
    const unsigned int d = scene_->dimension(), T = timeSteps_;
    Trajectory trajectory = Trajectory::straightLine(start, goalPose, d, T);
    if (initialization_ == Initialization::STATIONARY)
        trajectory = stationaryTrajectory(start, goalPose);
    else if (initialization_ == Initialization::FLOW && !(perturb == false && straightLineIsFree(trajectory)))
    {
        if (auto flow = flowTrajectory(start, goalPose, goal))
            trajectory = *flow;
        else if (!perturb)
            OMPL_WARN("%s: the geodesic flow does not reach the goal; starting from the straight line",
                      getName().c_str());
    }
    if (!perturb || perturbation_ <= 0.0)
        return trajectory;
    // A smooth random bump, zero at both ends: positions by a fraction of the workspace, rotations of pi.
    const double extent = (scene_->upperBound() - scene_->lowerBound()).head(d).norm();
    Eigen::VectorXd amplitude(trajectory.configurationSize());
    for (unsigned int i = 0; i < trajectory.configurationSize(); ++i)
        amplitude[i] = rng_->gaussian(0.0, perturbation_ * (i < d ? extent : M_PI));
    // In the plane, also wind the other way round (or once more) now and then: another homotopy class.
    double winding = 0.0;
    if (d == 2 && goal.type == MotionGoal::Type::POSE)
    {
        const int draw = rng_->uniformInt(0, 3);  // half the time as it is, a quarter each way round
        winding = draw == 1 ? 2.0 * M_PI : draw == 2 ? -2.0 * M_PI : 0.0;
    }
    for (unsigned int t = 1; t <= T; ++t)
    {
        if (t < T)
            trajectory.configurations().col(t) += std::sin(M_PI * t / T) * amplitude;
        if (d == 2)
            trajectory.configurations()(2, t) += winding * t / T;
    }
    if (goal.type == MotionGoal::Type::KEYPOINT)  // the free final pose may move too
        trajectory.configurations().col(T).tail(trajectory.configurationSize() - d) +=
            0.5 * amplitude.tail(trajectory.configurationSize() - d);
    for (unsigned int t = 1; t <= T; ++t)
        trajectory.configurations().col(t).head(d) = trajectory.configurations()
                                                         .col(t)
                                                         .head(d)
                                                         .cwiseMax(scene_->lowerBound().head(d))
                                                         .cwiseMin(scene_->upperBound().head(d));
    trajectory.rebase();
    return trajectory;
}

bool ompl_ip::InteriorPoint::straightLineIsFree(const Trajectory &trajectory) const
{
    const og::PathGeometric path = trajectory.toPath(si_);
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        if (!si_->checkMotion(path.getState(i), path.getState(i + 1)))
            return false;
    return true;
}

unsigned int ompl_ip::InteriorPoint::stepsAlong(const og::PathGeometric &path) const
{
    const KeypointRobot &robot = scene_->robot();
    double travel = 0.0;  // how far the keypoints move along the path, at most
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        travel += rigid_body::displacementBound(rigid_body::stateToPose(path.getState(i), scene_->dimension()),
                                                rigid_body::stateToPose(path.getState(i + 1), scene_->dimension()),
                                                robot.leverArm());
    const double steps = std::ceil(travel / (4.0 * robot.minRadius()));
    return static_cast<unsigned int>(
        std::clamp(steps, static_cast<double>(timeSteps_), static_cast<double>(std::max(timeSteps_, maxTimeSteps_))));
}
