#include "ompl_ip/optimization/constraints/GoalPoseConstraint.h"
#include "ompl_ip/util/Exception.h"

ompl_ip::GoalPoseConstraint::GoalPoseConstraint(const TrajectoryEvaluation &evaluation, const Eigen::Isometry3d &goal,
                                                double goalAngle, bool orientationOnly)
    : ConstraintTerm(orientationOnly ? "goal orientation" : "goal pose"),
      column_(evaluation.column(evaluation.steps())),
      offset_(0)
{
    Eigen::VectorXd full(evaluation.configurationSize());
    if (evaluation.dimension() == 2)
        full << goal.translation().x(), goal.translation().y(), goalAngle;
    else
    {
        OMPL_IP_REQUIRE(evaluation.trajectory().references().back().isApprox(goal.linear(), 1e-9),
                        "The chart of the last step must be centred on the goal orientation");
        full << goal.translation(), Eigen::Vector3d::Zero();
    }
    if (orientationOnly)
        offset_ = static_cast<int>(evaluation.dimension());
    goal_ = full.tail(full.size() - offset_);
    column_ += offset_;
}

unsigned int ompl_ip::GoalPoseConstraint::rowCount() const
{
    return static_cast<unsigned int>(goal_.size());
}

void ompl_ip::GoalPoseConstraint::bounds(double *lower, double *upper) const
{
    for (unsigned int i = 0; i < rowCount(); ++i)
        lower[i] = upper[i] = 0.0;
}

void ompl_ip::GoalPoseConstraint::pattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    for (int i = 0; i < static_cast<int>(goal_.size()); ++i)
    {
        rows.push_back(i);
        columns.push_back(column_ + i);
    }
}

void ompl_ip::GoalPoseConstraint::evaluate(const TrajectoryEvaluation &evaluation, TermData & /*data*/, double *values,
                                           double *jacobian) const
{
    Eigen::Map<Eigen::VectorXd>(values, goal_.size()) = evaluation.q(evaluation.steps()).tail(goal_.size()) - goal_;
    if (jacobian)
        Eigen::Map<Eigen::VectorXd>(jacobian, goal_.size()).setOnes();
}
