#ifndef OMPL_IP_OPTIMIZATION_CONSTRAINTS_END_EFFECTOR_GOAL_CONSTRAINT_
#define OMPL_IP_OPTIMIZATION_CONSTRAINTS_END_EFFECTOR_GOAL_CONSTRAINT_

#include "ompl_ip/optimization/ConstraintTerm.h"

namespace ompl_ip
{
    /** \brief The shape every attractor shares: d equality rows c(x_k(q_T)) = 0 on one keypoint at the last
        step, a dense d x n Jacobian block on step T. Subclasses give c and dc/dx; this class does the rows,
        bounds, pattern and the chain rule through the keypoint's Jacobian. */
    class EndEffectorGoalConstraint : public ConstraintTerm
    {
    public:
        /** \brief A goal block called \e name on keypoint \e keypoint of trajectories like \e evaluation's. */
        EndEffectorGoalConstraint(std::string name, const TrajectoryEvaluation &evaluation, unsigned int keypoint);

        unsigned int rowCount() const override;
        void bounds(double *lower, double *upper) const override;
        void pattern(std::vector<int> &rows, std::vector<int> &columns) const override;
        void evaluate(const TrajectoryEvaluation &evaluation, TermData &data, double *values,
                      double *jacobian) const override;

        /** \brief The goal residual at the keypoint's world position \e x (z = 0 in 2D) and, when not null, its
            derivative with respect to x (3 x 3); \e data is what createData() made. */
        virtual Eigen::Vector3d residual(const Eigen::Vector3d &x, TermData &data, Eigen::Matrix3d *jacobian) const = 0;

        /** \brief residual() with data of its own (allocates it: for one-off evaluations and tests). */
        Eigen::Vector3d residualOnce(const Eigen::Vector3d &x, Eigen::Matrix3d *jacobian) const
        {
            const std::unique_ptr<TermData> data = createData();
            return residual(x, *data, jacobian);
        }

    protected:
        /** \brief The keypoint, 2 or 3, n, T. */
        unsigned int keypoint_, dimension_, n_, steps_;
    };
}  // namespace ompl_ip

#endif
