#include "ompl_ip/optimization/TrajectoryEvaluation.h"
#include "ompl_ip/util/Exception.h"

#include <cmath>

ompl_ip::TrajectoryEvaluation::TrajectoryEvaluation(const KeypointRobot &robot, const Trajectory &seed)
    : robot_(robot),
      kinematics_(robot),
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
    ++revision_;
}

void ompl_ip::TrajectoryEvaluation::reset(const Trajectory &trajectory)
{
    OMPL_IP_REQUIRE(trajectory.steps() == steps_ && trajectory.dimension() == dimension_,
                    "An evaluation is reset to a trajectory of its own shape");
    trajectory_ = trajectory;
    for (unsigned int t = 0; t <= steps_; ++t)
        updateStep(t);
    ++revision_;
}

void ompl_ip::TrajectoryEvaluation::updateStep(unsigned int t)
{
    if (dimension_ == 3)
        kinematics_.setReference(trajectory_.references()[t]);
    const KeypointKinematics::Frame frame = kinematics_.frame(trajectory_.configurations().col(t));
    rotations_[t] = frame.rotation;
    rightJacobians_[t] = frame.rightJacobian;
    const unsigned int K = robot_.keypointCount();
    for (unsigned int k = 0; k < K; ++k)
    {
        Eigen::Ref<Eigen::MatrixXd> J(jacobians_[t * K + k]);
        keypoints_[t * K + k] = kinematics_.keypoint(frame, k, &J);
    }
}

Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6> ompl_ip::TrajectoryEvaluation::rotatedVectorJacobian(
    unsigned int t, const Eigen::Vector3d &v) const
{
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6> J(3, n_);
    const KeypointKinematics::Frame frame{Eigen::Vector3d::Zero(), rotations_[t], rightJacobians_[t]};
    kinematics_.rotatedVectorJacobian(frame, v, J);
    return J;
}
