#ifndef OMPL_IP_OPTIMIZATION_COSTS_FLOW_AGREEMENT_COST_
#define OMPL_IP_OPTIMIZATION_COSTS_FLOW_AGREEMENT_COST_

#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/optimization/CostTerm.h"

namespace ompl_ip
{
    /** \brief The geodesic flow agreement term (paper, Table I, \f$ c_{t3} \f$): the end effector's velocity
        should point along the geodesic flow \f$ f = -\nabla\phi_F / |\nabla\phi_F| \f$. The paper's
        \f$ \arccos(\dot x^T f) \f$ is replaced by a smooth surrogate in velocity units:
        \f[ r_t = \frac{v_t - |v_t|_\delta \, f(x_t)}{\sqrt{\Delta t}}, \quad v_t = x(q_t) - x(q_{t-1}),
            \quad |v|_\delta = \sqrt{|v|^2 + \delta^2} - \delta , \f]
        whose square is \f$ \approx 2 |v|^2 (1 - \cos\angle(v, f)) \f$: zero when the motion follows the flow,
        largest against it, smooth everywhere, and zero at rest (no singularity where the robot stops).

        Residuals: d per step, t = 1..T. Jacobian: d x n blocks for steps t and t - 1. */
    class FlowAgreementCost : public CostTerm
    {
    public:
        /** \brief The term with weight \e weight for keypoint \e keypoint along \e field. */
        FlowAgreementCost(double weight, GeodesicFieldPtr field, const TrajectoryEvaluation &evaluation,
                          unsigned int keypoint);

        unsigned int residualCount() const override;
        void pattern(std::vector<int> &rows, std::vector<int> &columns) const override;
        void evaluate(const TrajectoryEvaluation &evaluation, TermData &data, double *residuals,
                      double *jacobian) const override;

    private:
        /** \brief The geodesic field. */
        GeodesicFieldPtr field_;

        /** \brief The keypoint whose motion is measured. */
        unsigned int keypoint_;

        /** \brief T, d, n. */
        unsigned int steps_, dimension_, n_;

        /** \brief The smoothing delta of |v|. */
        double delta_;
    };
}  // namespace ompl_ip

#endif
