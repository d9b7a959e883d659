#ifndef OMPL_IP_OPTIMIZATION_COSTS_GEODESIC_TERM_COST_
#define OMPL_IP_OPTIMIZATION_COSTS_GEODESIC_TERM_COST_

#include "ompl_ip/geometry/WorkspaceGeometryMap.h"
#include "ompl_ip/optimization/CostTerm.h"

namespace ompl_ip
{
    /** \brief The geodesic term of the paper (Table I, \f$ c_{t2} \f$): the velocity of every keypoint through the
        workspace geometry map,
        \f[ r_{t,k} = \frac{\phi_{WS}(x_k(q_t)) - \phi_{WS}(x_k(q_{t-1}))}{\sqrt{\Delta t}}, \quad t = 1..T, \f]
        so that \f$ \sum \|r\|^2 \approx \int_0^1 \dot x^T J_\phi^T J_\phi \dot x \, dt \f$, the keypoints' kinetic
        energy in the pullback metric: paths that hug obstacles cost more.

        Residuals: T K (M + d). Jacobian: (M + d) x n blocks for steps t and t - 1. */
    class GeodesicTermCost : public CostTerm
    {
    public:
        /** \brief The term with weight \e weight, map \e map, for trajectories like \e evaluation's. */
        GeodesicTermCost(double weight, std::shared_ptr<const WorkspaceGeometryMap> map,
                         const TrajectoryEvaluation &evaluation);

        unsigned int residualCount() const override;
        std::unique_ptr<TermData> createData() const override;
        void pattern(std::vector<int> &rows, std::vector<int> &columns) const override;
        void evaluate(const TrajectoryEvaluation &evaluation, TermData &data, double *residuals,
                      double *jacobian) const override;

    private:
        /** \brief phi_WS. */
        std::shared_ptr<const WorkspaceGeometryMap> map_;

        /** \brief T, K, n, M + d. */
        unsigned int steps_, keypoints_, n_, outputs_;

        /** \brief The scratch of one NLP, filled once per evaluation: phi_WS of every keypoint at every step (one
            column each, step-major), the map's Jacobian at one point, and d phi_WS(x_k(q_t)) / d q_t of every
            keypoint at every step (an outputs x n block each, side by side). */
        struct Data : TermData
        {
            Eigen::MatrixXd values, mapJacobian, blocks;
        };
    };
}  // namespace ompl_ip

#endif
