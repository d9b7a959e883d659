#ifndef OMPL_IP_OPTIMIZATION_CONSTRAINTS_KEYPOINT_POSITION_CONSTRAINT_
#define OMPL_IP_OPTIMIZATION_CONSTRAINTS_KEYPOINT_POSITION_CONSTRAINT_

#include "ompl_ip/optimization/ConstraintTerm.h"

namespace ompl_ip
{
    /** \brief A keypoint at a workspace point (the paper's Euclidean goal, and OMPL's KeypointGoal):
        \f$ x_k(q_T) - x^* = 0 \f$, 2 or 3 rows, orientation free. */
    class KeypointPositionConstraint : public ConstraintTerm
    {
    public:
        /** \brief Keypoint \e keypoint at \e target at the last step. */
        KeypointPositionConstraint(const TrajectoryEvaluation &evaluation, unsigned int keypoint,
                                   const Eigen::Vector3d &target);

        unsigned int rowCount() const override;
        void bounds(double *lower, double *upper) const override;
        void pattern(std::vector<int> &rows, std::vector<int> &columns) const override;
        void evaluate(const TrajectoryEvaluation &evaluation, double *values, double *jacobian) const override;

    private:
        /** \brief The keypoint. */
        unsigned int keypoint_;

        /** \brief Where it must be. */
        Eigen::Vector3d target_;

        /** \brief 2 or 3. */
        unsigned int dimension_;

        /** \brief n. */
        unsigned int n_;

        /** \brief T. */
        unsigned int steps_;
    };
}  // namespace ompl_ip

#endif
