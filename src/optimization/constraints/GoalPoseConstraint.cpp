#include "ompl_ip/optimization/constraints/GoalPoseConstraint.h"
#include "ompl_ip/util/Exception.h"

ompl_ip::GoalPoseConstraint::GoalPoseConstraint(const TrajectoryEvaluation &evaluation, const Eigen::Isometry3d &goal,
                                                double goalAngle)
    : ConstraintTerm("goal pose"), goal_(evaluation.configurationSize()), column_(evaluation.column(evaluation.steps()))
{
    if (evaluation.dimension() == 2)
        goal_ << goal.translation().x(), goal.translation().y(), goalAngle;
    else
    {
        OMPL_IP_REQUIRE(evaluation.trajectory().references().back().isApprox(goal.linear(), 1e-9),
                        "The chart of the last step must be centred on the goal orientation");
        goal_ << goal.translation(), Eigen::Vector3d::Zero();
    }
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

void ompl_ip::GoalPoseConstraint::evaluate(const TrajectoryEvaluation &evaluation, double *values,
                                           double *jacobian) const
{
    Eigen::Map<Eigen::VectorXd>(values, goal_.size()) = evaluation.q(evaluation.steps()) - goal_;
    if (jacobian)
        Eigen::Map<Eigen::VectorXd>(jacobian, goal_.size()).setOnes();
}
