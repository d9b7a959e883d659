#include "ompl_ip/optimization/constraints/KeypointPositionConstraint.h"

ompl_ip::KeypointPositionConstraint::KeypointPositionConstraint(const TrajectoryEvaluation &evaluation,
                                                                unsigned int keypoint, const Eigen::Vector3d &target)
    : EndEffectorGoalConstraint("keypoint position", evaluation, keypoint), target_(target)
{
    if (dimension_ == 2)
        target_.z() = 0.0;
}

Eigen::Vector3d ompl_ip::KeypointPositionConstraint::residual(const Eigen::Vector3d &x, TermData & /*data*/,
                                                              Eigen::Matrix3d *jacobian) const
{
    if (jacobian)
        jacobian->setIdentity();
    return x - target_;
}
