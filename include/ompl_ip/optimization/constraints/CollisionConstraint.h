#ifndef OMPL_IP_OPTIMIZATION_CONSTRAINTS_COLLISION_CONSTRAINT_
#define OMPL_IP_OPTIMIZATION_CONSTRAINTS_COLLISION_CONSTRAINT_

#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/optimization/ConstraintTerm.h"

namespace ompl_ip
{
    /** \brief One collision inequality per time step (paper, Table II):
        \f[ g_t = \mathrm{softmin}_\beta \{ \sigma_j(x_k(q_t)) - r_k \}_{k, j} \ge m , \quad t = 1..T, \f]
        over every keypoint k (radius \f$ r_k \f$) and obstacle j (exact signed distance \f$ \sigma_j \f$), with
        the numerically stable Softmin. Optionally also one row per interval (t - 1, t) at the keypoints'
        midpoints \f$ \tfrac12 (x_k(q_{t-1}) + x_k(q_t)) \f$, so that the optimum cannot clip a corner between
        time steps.

        Rows: T (plus T with midpoints). Jacobian: n entries per step row, 2n per midpoint row (n for the first,
        whose q_0 is fixed); the pattern does not depend on which pair is closest. */
    class CollisionConstraint : public ConstraintTerm
    {
    public:
        /** \brief The constraint for the obstacles of \e scene, margin \e margin, softmin temperature
            \e temperature, for trajectories shaped like \e evaluation's. */
        CollisionConstraint(const ScenePtr &scene, const TrajectoryEvaluation &evaluation, double margin,
                            double temperature, bool midpoints);

        unsigned int rowCount() const override;
        void bounds(double *lower, double *upper) const override;
        void pattern(std::vector<int> &rows, std::vector<int> &columns) const override;
        void evaluate(const TrajectoryEvaluation &evaluation, double *values, double *jacobian) const override;

        /** \brief The softmin clearance of the keypoints at \e points (one per keypoint), and when
            \e gradients is not null, d/d point for each keypoint. */
        double clearance(const std::vector<Eigen::Vector3d> &points, std::vector<Eigen::Vector3d> *gradients) const;

    private:
        /** \brief The scene. */
        ScenePtr scene_;

        /** \brief T. */
        unsigned int steps_;

        /** \brief n. */
        unsigned int n_;

        /** \brief Lower bound m. */
        double margin_;

        /** \brief Softmin temperature. */
        double temperature_;

        /** \brief Whether midpoint rows exist. */
        bool midpoints_;

        /** \brief Scratch: pair values, softmin weights, keypoint points and gradients. */
        mutable Eigen::VectorXd values_, weights_;
        mutable std::vector<Eigen::Vector3d> pairGradients_, points_, gradients_;
    };
}  // namespace ompl_ip

#endif
