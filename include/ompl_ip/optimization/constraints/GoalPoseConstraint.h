#ifndef OMPL_IP_OPTIMIZATION_CONSTRAINTS_GOAL_POSE_CONSTRAINT_
#define OMPL_IP_OPTIMIZATION_CONSTRAINTS_GOAL_POSE_CONSTRAINT_

#include "ompl_ip/optimization/ConstraintTerm.h"

namespace ompl_ip
{
    /** \brief The final configuration equals a goal state (OMPL's GoalState): the full pose, so the trajectory
        ends exactly where OMPL asked.

        SE(2): \f$ q_T - q^* = 0 \f$ (3 rows; the goal angle unwrapped to the winding of the trajectory).
        SE(3): \f$ p_T - p^* = 0 \f$ and \f$ \omega_T = 0 \f$ (6 rows), which is the goal orientation because the
        chart of step T is centred on it (the planner sets \f$ R^0_T = R^* \f$ and never re-centres it). Linear.
        With \e orientationOnly, only the rotation rows (1 in 2D, 3 in 3D): the position is then left to an
        attractor on the end effector, which with the orientation fixes the pose. */
    class GoalPoseConstraint : public ConstraintTerm
    {
    public:
        /** \brief The goal \e goal for trajectories like \e evaluation's; in 2D the goal angle is taken as
            \e goalAngle, an unwrapped value of the goal's yaw. Throws if, in 3D, R^0_T is not the goal's
            rotation. */
        GoalPoseConstraint(const TrajectoryEvaluation &evaluation, const Eigen::Isometry3d &goal, double goalAngle,
                           bool orientationOnly = false);

        unsigned int rowCount() const override;
        void bounds(double *lower, double *upper) const override;
        void pattern(std::vector<int> &rows, std::vector<int> &columns) const override;
        void evaluate(const TrajectoryEvaluation &evaluation, TermData &data, double *values,
                      double *jacobian) const override;

    private:
        /** \brief The goal configuration in chart coordinates (omega = 0 in 3D). */
        Eigen::VectorXd goal_;

        /** \brief First column of step T that is constrained. */
        int column_;

        /** \brief Offset of the first constrained coordinate in the configuration. */
        int offset_;
    };
}  // namespace ompl_ip

#endif
