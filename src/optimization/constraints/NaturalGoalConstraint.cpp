#include "ompl_ip/optimization/constraints/NaturalGoalConstraint.h"
#include "ompl_ip/util/Exception.h"

ompl_ip::NaturalGoalConstraint::NaturalGoalConstraint(const TrajectoryEvaluation &evaluation,
                                                      std::shared_ptr<const WorkspaceGeometryMap> map,
                                                      unsigned int keypoint, const Eigen::Vector3d &target)
    : EndEffectorGoalConstraint("natural goal", evaluation, keypoint),
      map_(std::move(map)),
      targetValues_(map_->outputDimension()),
      targetJacobian_(map_->outputDimension(), 3)
{
    Eigen::Vector3d p = target;
    if (dimension_ == 2)
        p.z() = 0.0;
    Eigen::Ref<Eigen::MatrixXd> J(targetJacobian_);
    map_->compute(p, targetValues_, &J);
}

std::unique_ptr<ompl_ip::TermData> ompl_ip::NaturalGoalConstraint::createData() const
{
    auto data = std::make_unique<Data>();
    data->values.resize(map_->outputDimension());
    data->jacobian.resize(map_->outputDimension(), 3);
    return data;
}

Eigen::Vector3d ompl_ip::NaturalGoalConstraint::residual(const Eigen::Vector3d &x, TermData &termData,
                                                         Eigen::Matrix3d *jacobian) const
{
    Data &d = static_cast<Data &>(termData);
    Eigen::Ref<Eigen::MatrixXd> J(d.jacobian);
    map_->compute(x, d.values, jacobian ? &J : nullptr);
    if (jacobian)
        *jacobian = targetJacobian_.transpose() * d.jacobian;
    return targetJacobian_.transpose() * (d.values - targetValues_);
}
