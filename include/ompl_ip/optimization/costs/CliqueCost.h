#ifndef OMPL_IP_OPTIMIZATION_COSTS_CLIQUE_COST_
#define OMPL_IP_OPTIMIZATION_COSTS_CLIQUE_COST_

#include "ompl_ip/optimization/CostTerm.h"

#include <utility>

namespace ompl_ip
{
    /** \brief C-space finite-difference terms over KOMO-style cliques: C-space acceleration, C-space velocity
        and the joint postural term.

        Each clique c is a linear combination of time steps, and its residual is
        \f[ r_c = \sum_s a_{c,s} \, \phi(q_s) - \phi^*_c , \f]
        with the configuration features \f$ \phi \f$ (a metric on C-space in units of length):
        SE(2): \f$ \phi(q) = (x, y, L\theta) \f$; SE(3): \f$ \phi(q) = (p, \tfrac{L}{\sqrt 2} R e_1,
        \tfrac{L}{\sqrt 2} R e_2, \tfrac{L}{\sqrt 2} R e_3) \f$, the rotation matrix's columns, so that
        \f$ \|\Delta\phi\|^2 \approx |\Delta p|^2 + L^2 \theta^2 \f$ for a small rotation by \f$ \theta \f$ in both
        spaces and no angle ever wraps. L is the rotation scale (the robot's lever arm by default): a keypoint at
        distance L from the origin moves by \f$ L\theta \f$.

        Acceleration: cliques \f$ (q_{t+1} - 2 q_t + q_{t-1}) / \Delta t^2 \f$ for t = 0..T with
        \f$ q_{-1} = q_0 \f$ and \f$ q_{T+1} = q_T \f$ (the robot rests at both ends), times
        \f$ \sqrt{\Delta t} \f$, with \f$ \Delta t = 1/T \f$ (the motion takes unit time): the sum of squares is
        the integral \f$ \int_0^1 \|\ddot\phi\|^2 dt \f$, so weights mean the same whatever T is. Velocity:
        \f$ (q_t - q_{t-1}) / \sqrt{\Delta t} \f$, t = 1..T, likewise \f$ \int_0^1 \|\dot\phi\|^2 dt \f$.
        Postural: the single clique \f$ \phi(q_T) - \phi(q_{default}) \f$.

        Residuals: F per clique (F = 3 in 2D, 12 in 3D). */
    class CliqueCost : public CostTerm
    {
    public:
        /** \brief One clique: (time step, coefficient) pairs, steps in 0..T. */
        using Clique = std::vector<std::pair<unsigned int, double>>;

        /** \brief A term called \e name over \e cliques for trajectories like \e evaluation's, features
            \e targets (one per clique, size F, empty for zero). */
        CliqueCost(std::string name, double weight, const TrajectoryEvaluation &evaluation, std::vector<Clique> cliques,
                   double rotationScale, std::vector<Eigen::VectorXd> targets = {});

        /** \brief C-space acceleration with rest at both ends. */
        static std::shared_ptr<CliqueCost> acceleration(double weight, const TrajectoryEvaluation &evaluation,
                                                        double rotationScale);

        /** \brief C-space velocity. */
        static std::shared_ptr<CliqueCost> velocity(double weight, const TrajectoryEvaluation &evaluation,
                                                    double rotationScale);

        /** \brief Joint postural: the final configuration towards \e pose. */
        static std::shared_ptr<CliqueCost> postural(double weight, const TrajectoryEvaluation &evaluation,
                                                    double rotationScale, const Eigen::Isometry3d &pose);

        /** \brief The features \f$ \phi \f$ of a pose (size F), for targets. */
        static Eigen::VectorXd features(const Eigen::Isometry3d &pose, unsigned int dimension, double rotationScale);

        unsigned int residualCount() const override;
        void pattern(std::vector<int> &rows, std::vector<int> &columns) const override;
        void evaluate(const TrajectoryEvaluation &evaluation, TermData &data, double *residuals,
                      double *jacobian) const override;

    private:
        /** \brief 2 or 3. */
        unsigned int dimension_;

        /** \brief Configuration size n. */
        unsigned int n_;

        /** \brief Features per clique F. */
        unsigned int features_;

        /** \brief The cliques, with duplicate steps merged and zero coefficients dropped. */
        std::vector<Clique> cliques_;

        /** \brief Rotation scale L (times 1/sqrt(2) in 3D). */
        double scale_;

        /** \brief Feature targets, one per clique (zero when not given). */
        std::vector<Eigen::VectorXd> targets_;
    };
}  // namespace ompl_ip

#endif
