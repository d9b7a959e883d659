#include "ompl_ip/optimization/constraints/KeypointPositionConstraint.h"
#include "ompl_ip/util/Exception.h"

ompl_ip::KeypointPositionConstraint::KeypointPositionConstraint(const TrajectoryEvaluation &evaluation,
                                                                unsigned int keypoint, const Eigen::Vector3d &target)
    : ConstraintTerm("keypoint position"),
      keypoint_(keypoint),
      target_(target),
      dimension_(evaluation.dimension()),
      n_(evaluation.configurationSize()),
      steps_(evaluation.steps())
{
    OMPL_IP_REQUIRE(keypoint < evaluation.keypointCount(), "No such keypoint");
    if (dimension_ == 2)
        target_.z() = 0.0;
}

unsigned int ompl_ip::KeypointPositionConstraint::rowCount() const
{
    return dimension_;
}

void ompl_ip::KeypointPositionConstraint::bounds(double *lower, double *upper) const
{
    for (unsigned int i = 0; i < dimension_; ++i)
        lower[i] = upper[i] = 0.0;
}

void ompl_ip::KeypointPositionConstraint::pattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    const int base = static_cast<int>((steps_ - 1) * n_);
    for (int i = 0; i < static_cast<int>(dimension_); ++i)
        for (int j = 0; j < static_cast<int>(n_); ++j)
        {
            rows.push_back(i);
            columns.push_back(base + j);
        }
}

void ompl_ip::KeypointPositionConstraint::evaluate(const TrajectoryEvaluation &evaluation, double *values,
                                                   double *jacobian) const
{
    const Eigen::Vector3d error = evaluation.keypoint(steps_, keypoint_) - target_;
    const auto &J = evaluation.keypointJacobian(steps_, keypoint_);
    for (unsigned int i = 0; i < dimension_; ++i)
    {
        values[i] = error[i];
        if (jacobian)
            for (unsigned int j = 0; j < n_; ++j)
                jacobian[i * n_ + j] = J(i, j);
    }
}
