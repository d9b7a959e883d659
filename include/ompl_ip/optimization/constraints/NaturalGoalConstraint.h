#ifndef OMPL_IP_OPTIMIZATION_CONSTRAINTS_NATURAL_GOAL_CONSTRAINT_
#define OMPL_IP_OPTIMIZATION_CONSTRAINTS_NATURAL_GOAL_CONSTRAINT_

#include "ompl_ip/geometry/WorkspaceGeometryMap.h"
#include "ompl_ip/optimization/constraints/EndEffectorGoalConstraint.h"

namespace ompl_ip
{
    /** \brief The natural attractor (paper, Table II, \f$ c_{t7} \f$): the goal error measured through the
        workspace geometry map, \f$ \|\phi_{WS}(x(q_T)) - \phi_{WS}(x^*)\| = 0 \f$. As a norm its gradient vanishes
        at the solution; here it is the equivalent, well-posed vector form
        \f[ c(x) = J_\phi(x^*)^T \big(\phi_{WS}(x) - \phi_{WS}(x^*)\big) = 0 , \f]
        the natural gradient of the squared error at the goal: its Jacobian there is the pullback metric
        \f$ J^T J \f$ (positive definite thanks to the identity block), and it pulls along the metric's
        geodesics elsewhere.

        Rows: d. Jacobian: d x n on step T. */
    class NaturalGoalConstraint : public EndEffectorGoalConstraint
    {
    public:
        /** \brief Keypoint \e keypoint to \e target through \e map. */
        NaturalGoalConstraint(const TrajectoryEvaluation &evaluation, std::shared_ptr<const WorkspaceGeometryMap> map,
                              unsigned int keypoint, const Eigen::Vector3d &target);

        std::unique_ptr<TermData> createData() const override;
        Eigen::Vector3d residual(const Eigen::Vector3d &x, TermData &data, Eigen::Matrix3d *jacobian) const override;

    private:
        std::shared_ptr<const WorkspaceGeometryMap> map_;
        Eigen::VectorXd targetValues_;    //!< phi_WS(x*)
        Eigen::MatrixXd targetJacobian_;  //!< J_phi(x*), (M + d) x 3
        /** \brief The scratch of one NLP: phi_WS at the keypoint and its Jacobian. */
        struct Data : TermData
        {
            Eigen::VectorXd values;
            Eigen::MatrixXd jacobian;
        };
    };
}  // namespace ompl_ip

#endif
