#include "ompl_ip/optimization/constraints/StepBoundConstraint.h"
#include "ompl_ip/util/Exception.h"

ompl_ip::StepBoundConstraint::StepBoundConstraint(const TrajectoryEvaluation &evaluation, double step, double leverArm)
    : ConstraintTerm("step bound"),
      coordinates_(3),
      n_(evaluation.configurationSize()),
      steps_(evaluation.steps()),
      limit_(Eigen::VectorXd::Constant(coordinates_, step))
{
    OMPL_IP_REQUIRE(step > 0.0 && leverArm > 0.0, "Step bounds must be positive");
    if (evaluation.dimension() == 2)
        limit_[2] = step / leverArm;
}

unsigned int ompl_ip::StepBoundConstraint::rowCount() const
{
    return coordinates_ * steps_;
}

void ompl_ip::StepBoundConstraint::bounds(double *lower, double *upper) const
{
    for (unsigned int t = 0; t < steps_; ++t)
        for (unsigned int i = 0; i < coordinates_; ++i)
        {
            lower[t * coordinates_ + i] = -limit_[i];
            upper[t * coordinates_ + i] = limit_[i];
        }
}

void ompl_ip::StepBoundConstraint::pattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    for (unsigned int t = 1; t <= steps_; ++t)
        for (unsigned int i = 0; i < coordinates_; ++i)
        {
            const int row = static_cast<int>((t - 1) * coordinates_ + i);
            if (t > 1)
            {
                rows.push_back(row);
                columns.push_back(static_cast<int>((t - 2) * n_ + i));
            }
            rows.push_back(row);
            columns.push_back(static_cast<int>((t - 1) * n_ + i));
        }
}

void ompl_ip::StepBoundConstraint::evaluate(const TrajectoryEvaluation &evaluation, TermData & /*data*/, double *values,
                                            double *jacobian) const
{
    std::size_t entry = 0;
    for (unsigned int t = 1; t <= steps_; ++t)
        for (unsigned int i = 0; i < coordinates_; ++i)
        {
            values[(t - 1) * coordinates_ + i] = evaluation.q(t)[i] - evaluation.q(t - 1)[i];
            if (!jacobian)
                continue;
            if (t > 1)
                jacobian[entry++] = -1.0;
            jacobian[entry++] = 1.0;
        }
}
