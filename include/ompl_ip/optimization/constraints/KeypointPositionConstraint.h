#ifndef OMPL_IP_OPTIMIZATION_CONSTRAINTS_KEYPOINT_POSITION_CONSTRAINT_
#define OMPL_IP_OPTIMIZATION_CONSTRAINTS_KEYPOINT_POSITION_CONSTRAINT_

#include "ompl_ip/optimization/constraints/EndEffectorGoalConstraint.h"

namespace ompl_ip
{
    /** \brief A keypoint at a workspace point (the paper's Euclidean goal, and OMPL's KeypointGoal):
        \f$ x_k(q_T) - x^* = 0 \f$, 2 or 3 rows, orientation free. */
    class KeypointPositionConstraint : public EndEffectorGoalConstraint
    {
    public:
        /** \brief Keypoint \e keypoint at \e target at the last step. */
        KeypointPositionConstraint(const TrajectoryEvaluation &evaluation, unsigned int keypoint,
                                   const Eigen::Vector3d &target);

        Eigen::Vector3d residual(const Eigen::Vector3d &x, TermData &data, Eigen::Matrix3d *jacobian) const override;

    private:
        /** \brief Where the keypoint must be. */
        Eigen::Vector3d target_;
    };
}  // namespace ompl_ip

#endif
