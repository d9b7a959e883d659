#include "ompl_ip/optimization/constraints/NaturalGoalConstraint.h"
#include "ompl_ip/util/Exception.h"

ompl_ip::NaturalGoalConstraint::NaturalGoalConstraint(const TrajectoryEvaluation &evaluation,
                                                      std::shared_ptr<const WorkspaceGeometryMap> map,
                                                      unsigned int keypoint, const Eigen::Vector3d &target)
    : ConstraintTerm("natural goal"),
      map_(std::move(map)),
      keypoint_(keypoint),
      dimension_(evaluation.dimension()),
      n_(evaluation.configurationSize()),
      steps_(evaluation.steps()),
      targetValues_(map_->outputDimension()),
      targetJacobian_(map_->outputDimension(), 3),
      values_(map_->outputDimension()),
      jacobian_(map_->outputDimension(), 3)
{
    OMPL_IP_REQUIRE(keypoint < evaluation.keypointCount(), "No such keypoint");
    Eigen::Vector3d p = target;
    if (dimension_ == 2)
        p.z() = 0.0;
    Eigen::Ref<Eigen::MatrixXd> J(targetJacobian_);
    map_->compute(p, targetValues_, &J);
}

unsigned int ompl_ip::NaturalGoalConstraint::rowCount() const
{
    return dimension_;
}

void ompl_ip::NaturalGoalConstraint::bounds(double *lower, double *upper) const
{
    for (unsigned int i = 0; i < dimension_; ++i)
        lower[i] = upper[i] = 0.0;
}

void ompl_ip::NaturalGoalConstraint::pattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    const int base = static_cast<int>((steps_ - 1) * n_);
    for (int i = 0; i < static_cast<int>(dimension_); ++i)
        for (int j = 0; j < static_cast<int>(n_); ++j)
        {
            rows.push_back(i);
            columns.push_back(base + j);
        }
}

void ompl_ip::NaturalGoalConstraint::evaluate(const TrajectoryEvaluation &evaluation, double *values,
                                              double *jacobian) const
{
    Eigen::Ref<Eigen::MatrixXd> J(jacobian_);
    map_->compute(evaluation.keypoint(steps_, keypoint_), values_, jacobian ? &J : nullptr);
    const Eigen::Vector3d c = targetJacobian_.transpose() * (values_ - targetValues_);
    const auto &K = evaluation.keypointJacobian(steps_, keypoint_);
    for (unsigned int i = 0; i < dimension_; ++i)
    {
        values[i] = c[i];
        if (jacobian)
        {
            const Eigen::RowVector3d dcdx = targetJacobian_.col(i).transpose() * jacobian_;
            for (unsigned int j = 0; j < n_; ++j)
                jacobian[i * n_ + j] = dcdx.dot(K.col(j));
        }
    }
}
