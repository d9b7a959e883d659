#ifndef OMPL_IP_OPTIMIZATION_CONSTRAINTS_STEP_BOUND_CONSTRAINT_
#define OMPL_IP_OPTIMIZATION_CONSTRAINTS_STEP_BOUND_CONSTRAINT_

#include "ompl_ip/optimization/ConstraintTerm.h"

namespace ompl_ip
{
    /** \brief Bounds on how far the robot moves in one time step, so that no keypoint can jump across a thin
        obstacle between two collision-checked points (tunnelling):
        \f$ |p_{t,i} - p_{t-1,i}| \le \delta \f$ for every position coordinate i, and in the plane also
        \f$ |\theta_t - \theta_{t-1}| \le \delta / L \f$ (L the lever arm), t = 1..T.

        Linear: rows d (or 3 in 2D) per step, Jacobian entries +-1. */
    class StepBoundConstraint : public ConstraintTerm
    {
    public:
        /** \brief Steps of at most \e step in position (and \e step / \e leverArm in planar rotation). */
        StepBoundConstraint(const TrajectoryEvaluation &evaluation, double step, double leverArm);

        unsigned int rowCount() const override;
        void bounds(double *lower, double *upper) const override;
        void pattern(std::vector<int> &rows, std::vector<int> &columns) const override;
        void evaluate(const TrajectoryEvaluation &evaluation, TermData &data, double *values,
                      double *jacobian) const override;

    private:
        /** \brief Bounded coordinates per step. */
        unsigned int coordinates_;

        /** \brief n. */
        unsigned int n_;

        /** \brief T. */
        unsigned int steps_;

        /** \brief The bound of each bounded coordinate. */
        Eigen::VectorXd limit_;
    };
}  // namespace ompl_ip

#endif
