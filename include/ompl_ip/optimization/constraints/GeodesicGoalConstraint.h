#ifndef OMPL_IP_OPTIMIZATION_CONSTRAINTS_GEODESIC_GOAL_CONSTRAINT_
#define OMPL_IP_OPTIMIZATION_CONSTRAINTS_GEODESIC_GOAL_CONSTRAINT_

#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/optimization/constraints/EndEffectorGoalConstraint.h"

namespace ompl_ip
{
    /** \brief The geodesic attractor (paper, Table II, \f$ c_{t8} \f$): the end effector at geodesic distance
        zero from the goal, \f$ \phi_F(x(q_T)) = 0 \f$, as a vector equality that is well posed at its solution:
        \f[ c(x) = s(\rho)\,(x - x^*) + (1 - s(\rho))\, \phi_F(x)\, n(x) = 0, \quad
            n = \nabla\phi_F / |\nabla\phi_F|, \quad \rho = |x - x^*| , \f]
        the "geodesic displacement" (length: the geodesic distance; direction: against the flow), blended C1
        (smoothstep s, 1 within r0 of the goal, 0 beyond r1) into the Euclidean displacement near the goal,
        where the heat method's distance is least accurate (the paper blends the same way). Its Jacobian is
        the identity at the goal (full rank d), so Ipopt converges to the goal exactly.

        Rows: d. Jacobian: d x n on step T. */
    class GeodesicGoalConstraint : public EndEffectorGoalConstraint
    {
    public:
        /** \brief Keypoint \e keypoint to the goal of \e field, blended between radii \e r0 < \e r1. */
        GeodesicGoalConstraint(const TrajectoryEvaluation &evaluation, GeodesicFieldPtr field, unsigned int keypoint,
                               double r0, double r1);

        /** \brief c(x) at a world point, with dc/dx (3 x 3) when not null. */
        Eigen::Vector3d residual(const Eigen::Vector3d &x, TermData &data, Eigen::Matrix3d *jacobian) const override;

    private:
        GeodesicFieldPtr field_;
        double r0_, r1_;
    };
}  // namespace ompl_ip

#endif
