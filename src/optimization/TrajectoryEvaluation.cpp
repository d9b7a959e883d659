#include "ompl_ip/optimization/TrajectoryEvaluation.h"
#include "ompl_ip/robot/Rotation.h"

#include <cmath>

ompl_ip::TrajectoryEvaluation::TrajectoryEvaluation(const KeypointRobot &robot, const Trajectory &seed)
    : robot_(robot),
      dimension_(seed.dimension()),
      n_(seed.configurationSize()),
      steps_(seed.steps()),
      trajectory_(seed),
      rotations_(seed.steps() + 1),
      rightJacobians_(seed.steps() + 1, Eigen::Matrix3d::Identity()),
      keypoints_((seed.steps() + 1) * robot.keypointCount()),
      jacobians_((seed.steps() + 1) * robot.keypointCount(),
                 Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6>::Zero(3, seed.configurationSize()))
{
    for (unsigned int t = 0; t <= steps_; ++t)
        updateStep(t);
}

void ompl_ip::TrajectoryEvaluation::update(const double *x)
{
    Eigen::MatrixXd &q = trajectory_.configurations();
    q.rightCols(steps_) = Eigen::Map<const Eigen::MatrixXd>(x, n_, steps_);
    for (unsigned int t = 1; t <= steps_; ++t)
        updateStep(t);
}

void ompl_ip::TrajectoryEvaluation::updateStep(unsigned int t)
{
    const auto q = trajectory_.configurations().col(t);
    Eigen::Vector3d origin;
    if (dimension_ == 2)
    {
        rotations_[t] = Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
        origin = Eigen::Vector3d(q[0], q[1], 0.0);
    }
    else
    {
        const Eigen::Vector3d omega = q.tail<3>();
        rotations_[t] = trajectory_.references()[t] * rotation::exp(omega);
        rightJacobians_[t] = rotation::rightJacobian(omega);
        origin = q.head<3>();
    }
    const unsigned int K = robot_.keypointCount();
    for (unsigned int k = 0; k < K; ++k)
    {
        const Eigen::Vector3d &b = robot_.keypoints()[k].position;
        keypoints_[t * K + k] = origin + rotations_[t] * b;
        auto &J = jacobians_[t * K + k];
        J.leftCols(dimension_).setIdentity();
        J.rightCols(n_ - dimension_) = rotatedVectorJacobian(t, b).rightCols(n_ - dimension_);
    }
}

Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6> ompl_ip::TrajectoryEvaluation::rotatedVectorJacobian(
    unsigned int t, const Eigen::Vector3d &v) const
{
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6> J =
        Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6>::Zero(3, n_);
    const Eigen::Vector3d rotated = rotations_[t] * v;
    if (dimension_ == 2)
        J.col(2) = Eigen::Vector3d(-rotated.y(), rotated.x(), 0.0);
    else
        J.rightCols<3>() = -rotations_[t] * rotation::skew(v) * rightJacobians_[t];
    return J;
}
