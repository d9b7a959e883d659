#include "ompl_ip/optimization/constraints/EndEffectorGoalConstraint.h"
#include "ompl_ip/util/Exception.h"

ompl_ip::EndEffectorGoalConstraint::EndEffectorGoalConstraint(std::string name, const TrajectoryEvaluation &evaluation,
                                                              unsigned int keypoint)
    : ConstraintTerm(std::move(name)),
      keypoint_(keypoint),
      dimension_(evaluation.dimension()),
      n_(evaluation.configurationSize()),
      steps_(evaluation.steps())
{
    OMPL_IP_REQUIRE(keypoint < evaluation.keypointCount(), "No such keypoint");
}

unsigned int ompl_ip::EndEffectorGoalConstraint::rowCount() const
{
    return dimension_;
}

void ompl_ip::EndEffectorGoalConstraint::bounds(double *lower, double *upper) const
{
    for (unsigned int i = 0; i < dimension_; ++i)
        lower[i] = upper[i] = 0.0;
}

void ompl_ip::EndEffectorGoalConstraint::pattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    const int base = static_cast<int>((steps_ - 1) * n_);
    for (int i = 0; i < static_cast<int>(dimension_); ++i)
        for (int j = 0; j < static_cast<int>(n_); ++j)
        {
            rows.push_back(i);
            columns.push_back(base + j);
        }
}

void ompl_ip::EndEffectorGoalConstraint::evaluate(const TrajectoryEvaluation &evaluation, TermData &data,
                                                  double *values, double *jacobian) const
{
    Eigen::Matrix3d dcdx;
    const Eigen::Vector3d c = residual(evaluation.keypoint(steps_, keypoint_), data, jacobian ? &dcdx : nullptr);
    const auto &J = evaluation.keypointJacobian(steps_, keypoint_);
    for (unsigned int i = 0; i < dimension_; ++i)
    {
        values[i] = c[i];
        if (jacobian)
            for (unsigned int j = 0; j < n_; ++j)
                jacobian[i * n_ + j] = dcdx.row(i).dot(J.col(j));
    }
}
