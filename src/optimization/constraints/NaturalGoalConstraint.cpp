#include "ompl_ip/optimization/constraints/NaturalGoalConstraint.h"
#include "ompl_ip/util/Exception.h"

ompl_ip::NaturalGoalConstraint::NaturalGoalConstraint(const TrajectoryEvaluation &evaluation,
                                                      std::shared_ptr<const WorkspaceGeometryMap> map,
                                                      unsigned int keypoint, const Eigen::Vector3d &target)
    : EndEffectorGoalConstraint("natural goal", evaluation, keypoint),
      map_(std::move(map)),
      targetValues_(map_->outputDimension()),
      targetJacobian_(map_->outputDimension(), 3),
      values_(map_->outputDimension()),
      jacobian_(map_->outputDimension(), 3)
{
    Eigen::Vector3d p = target;
    if (dimension_ == 2)
        p.z() = 0.0;
    Eigen::Ref<Eigen::MatrixXd> J(targetJacobian_);
    map_->compute(p, targetValues_, &J);
}

Eigen::Vector3d ompl_ip::NaturalGoalConstraint::residual(const Eigen::Vector3d &x, Eigen::Matrix3d *jacobian) const
{
    Eigen::Ref<Eigen::MatrixXd> J(jacobian_);
    map_->compute(x, values_, jacobian ? &J : nullptr);
    if (jacobian)
        *jacobian = targetJacobian_.transpose() * jacobian_;
    return targetJacobian_.transpose() * (values_ - targetValues_);
}
