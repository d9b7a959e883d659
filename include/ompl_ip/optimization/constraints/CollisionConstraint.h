#ifndef OMPL_IP_OPTIMIZATION_CONSTRAINTS_COLLISION_CONSTRAINT_
#define OMPL_IP_OPTIMIZATION_CONSTRAINTS_COLLISION_CONSTRAINT_

#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/optimization/ConstraintTerm.h"

#include <limits>

namespace ompl_ip
{
    /** \brief Where CollisionConstraint keeps the robot's keypoints off the obstacles. */
    enum class CollisionSampling
    {
        STEPS,      //!< at the time steps only (the paper's constraint)
        MIDPOINTS,  //!< at the time steps and at the midpoints between them
        SWEPT       //!< along the whole motion between steps: every keypoint's swept segment (no wall is tunnelled)
    };

    /** \brief "steps", "midpoints" or "swept". */
    const char *toString(CollisionSampling sampling);

    /** \brief The sampling named \e name (toString()'s names); throws ompl::Exception naming it otherwise. */
    CollisionSampling collisionSamplingFromString(const std::string &name);

    /** \brief One collision inequality per time step (paper, Table II):
        \f[ g_t = \mathrm{softmin}_\beta \{ \sigma_j(x_k(q_t)) - r_k \}_{k, j} \ge m , \quad t = 1..T, \f]
        over every keypoint k (radius \f$ r_k \f$) and obstacle j (exact signed distance \f$ \sigma_j \f$), with
        the numerically stable Softmin. Optionally also one row per interval (t - 1, t) at the keypoints'
        midpoints \f$ \tfrac12 (x_k(q_{t-1}) + x_k(q_t)) \f$, so that the optimum cannot clip a corner between
        time steps.

        Swept (CollisionSampling::SWEPT): instead, one row per interval (t - 1, t) over the keypoints' whole motion
        between the steps, with the clearance of keypoint k from obstacle j
        \f[ d_{kj} = D_j(x_k(q_{t-1}), x_k(q_t)) - r_k - \tfrac18 |b_k| \varphi_t^2 , \f]
        where \f$ D_j \f$ is the swept distance along the segment (SegmentSignedDistance: exact for boxes), and the
        last term bounds how far the keypoint's true path bends away from its chord: OMPL interpolates the body's
        origin linearly and its rotation along the geodesic, by the angle \f$ \varphi_t = |\log(R_{t-1}^T R_t)| \f$,
        so a keypoint at \f$ b_k \f$ in the body frame runs on an arc that is never farther than
        \f$ |b_k| \varphi_t^2 / 8 \f$ from the point of the chord with the same parameter (the sagitta). Hence a
        row \f$ \ge m \f$ keeps the margin m along the whole interpolated motion, at the steps included (the
        segments' ends), so no optimum passes through a wall thinner than a step. With
        \f$ v = \log(R_{t-1}^T R_t) \f$: \f$ \partial \varphi^2 / \partial \omega_t = 2 v^T J_r(\omega_t) \f$ and
        \f$ \partial \varphi^2 / \partial \omega_{t-1} = -2 v^T J_r(\omega_{t-1}) \f$.

        Per obstacle (optional): one row per step (and midpoint) and obstacle j, the softmin over the keypoints
        only. One scalar per step cannot hold a body between opposite walls (inside a hole the closest pairs
        pull in opposite directions and their weighted gradient nearly cancels, so the linearization sees no
        walls); one row per obstacle keeps each wall's own half-space. A field that covers many obstacles at
        once (SignedDistanceField::coversManyObstacles(), a world mesh) gets one row per keypoint instead.

        Reach (optional): rows whose obstacles are all farther than \e reach from every keypoint at the initial
        trajectory are left out (a trust region bounds how far keypoints can move, so they cannot matter). Skipped
        steps (optional, indexed 0..T): the steps another constraint covers get no rows, nor do the midpoints next
        to them.

        Rows: up to G T (plus G T with midpoints), G = 1 or the obstacle count; step rows first (t major, obstacle
        minor), then midpoint rows; swept: G T interval rows. Jacobian: n entries per step row, 2n per midpoint or
        interval row (n for the first, whose q_0 is fixed); the pattern does not depend on which pair is closest.

        Curvature (optional): with pair distances \f$ d_p \f$, softmin weights \f$ w_p \f$ and
        \f$ \nabla g = \sum_p w_p \nabla d_p \f$, the Hessian is
        \f$ \nabla^2 g = \sum_p w_p \nabla^2 d_p - \beta \sum_p w_p (\nabla d_p - \nabla g)(\nabla d_p - \nabla g)^T
       \f$. The second part is the softmin's concavity, which is large (beta) exactly where the closest pair switches;
       it is added exactly, weighted by \f$ \min(\lambda, 0) \f$ (Ipopt's multipliers of lower-bounded rows), so the
       Lagrangian's Hessian stays positive semidefinite. The first part (box and kinematic curvature, bounded near
       edges) is left out. */
    class CollisionConstraint : public ConstraintTerm
    {
    public:
        /** \brief The constraint for the obstacles of \e scene, margin \e margin, softmin temperature
            \e temperature, for trajectories shaped like \e evaluation's. With \e stepMargins (T + 1 entries, for
            the steps 0..T) the rows of step t keep stepMargins[t] instead, and the rows between steps t - 1 and t
            the larger of both. */
        CollisionConstraint(const ScenePtr &scene, const TrajectoryEvaluation &evaluation, double margin,
                            double temperature, CollisionSampling sampling, bool curvature = true,
                            bool perObstacle = false, double reach = std::numeric_limits<double>::infinity(),
                            const std::vector<bool> &skippedSteps = {}, const std::vector<double> &stepMargins = {});

        unsigned int rowCount() const override;
        /** \brief Base (step or midpoint) and obstacle group: the same whichever rows the reach left out. */
        std::uint64_t rowKey(unsigned int row) const override
        {
            return static_cast<std::uint64_t>(rows_[row].base) * groups_.size() + rows_[row].group;
        }
        void bounds(double *lower, double *upper) const override;
        void pattern(std::vector<int> &rows, std::vector<int> &columns) const override;
        std::unique_ptr<TermData> createData() const override;
        void evaluate(const TrajectoryEvaluation &evaluation, TermData &data, double *values,
                      double *jacobian) const override;
        bool hasCurvature() const override { return curvature_; }
        void curvaturePattern(std::vector<int> &rows, std::vector<int> &columns) const override;
        void curvature(const TrajectoryEvaluation &evaluation, TermData &data, const double *multipliers,
                       double *values) const override;

        /** \brief The softmin clearance of the keypoints at \e points (one per keypoint) from the obstacles of
            group \e group (all obstacles unless per obstacle), and when \e gradients is not null, d/d point for
            each keypoint; \e data is what createData() made. */
        double clearance(const std::vector<Eigen::Vector3d> &points, std::vector<Eigen::Vector3d> *gradients,
                         TermData &data, std::size_t group = 0) const;

    private:
        /** \brief The scratch of one NLP, and what curvature() reuses from evaluate() at the same point. */
        struct Data : TermData
        {
            /** \brief Swept rows with curvature: what evaluate() computed for the Jacobian (each row's pair
                gradients, pairs per row columns apart, and softmin weights), so that curvature() at the same point
                (Ipopt asks for the Hessian where it last asked for the Jacobian) does not query the distances
                again. */
            Eigen::MatrixXd cachedPairQ, cachedWeights;

            /** \brief The revision of the evaluation the cache holds (cached: whether it holds one). */
            std::uint64_t cachedRevision{0};
            bool cached{false};

            /** \brief Scratch of softminCurvature(). */
            Eigen::VectorXd mean, deviation;

            /** \brief Per-pair gradients in configuration space. */
            Eigen::MatrixXd pairQ;

            /** \brief Swept rows: d phi^2 / d q_{t-1} and d phi^2 / d q_t; one row's curvature block. */
            Eigen::VectorXd turnPrevious, turnNext;
            Eigen::MatrixXd block;

            /** \brief Pair values, softmin weights, keypoint points and gradients. */
            Eigen::VectorXd values, weights;
            std::vector<Eigen::Vector3d> pairGradients, points, gradients;
        };

        /** \brief Data with its scratch sized (and, with \e cache, the curvature cache for the rows). */
        std::unique_ptr<Data> makeData(bool cache) const;

        /** \brief Keypoint-obstacle pairs of the largest group (K M). */
        std::size_t pairs_{0};
        /** \brief The scene. */
        ScenePtr scene_;

        /** \brief T. */
        unsigned int steps_;

        /** \brief n. */
        unsigned int n_;

        /** \brief Lower bound m of each row, in the order of rows_. */
        std::vector<double> rowMargins_;

        /** \brief Softmin temperature. */
        double temperature_;

        /** \brief Where the rows are. */
        CollisionSampling sampling_;

        /** \brief Whether rows between steps (midpoint or interval rows) exist. */
        bool between_;

        /** \brief |b_k| / 8 per keypoint: the sagitta bound's factor of swept rows. */
        std::vector<double> sagitta_;

        /** \brief Whether curvature() contributes. */
        bool curvature_;

        /** \brief The obstacles and keypoints whose pairs one row's softmin covers. */
        struct Group
        {
            std::vector<std::size_t> obstacles;
            std::vector<unsigned int> keypoints;
        };

        /** \brief The row groups: all pairs in one, or one per obstacle (per obstacle and keypoint for fields
            that cover many obstacles). */
        std::vector<Group> groups_;

        /** \brief A row: its base (step t - 1 for t = 1..T, then T + t - 1 for the midpoint of (t - 1, t) or, swept,
            the interval (t - 1, t)) and its obstacle group. */
        struct Row
        {
            unsigned int base;
            std::size_t group;
        };

        /** \brief The rows, by base then group. */
        std::vector<Row> rows_;

        /** \brief The keypoints of row base \e base into \e points. */
        void basePoints(const TrajectoryEvaluation &evaluation, unsigned int base,
                        std::vector<Eigen::Vector3d> &points) const;

        /** \brief The variable steps a row depends on (first, last; first = last for step rows). */
        std::pair<unsigned int, unsigned int> rowSteps(unsigned int row) const;

        /** \brief The pair values of swept row \e row into data.values and their gradients with respect to the
            row's variables into the columns of data.pairQ (width as rowSteps()); the number of pairs. */
        Eigen::Index sweptPairs(const TrajectoryEvaluation &evaluation, unsigned int row, Data &data) const;

        /** \brief The softmin curvature of one row (points at the given steps and factors) into data.block. */
        void rowCurvature(const TrajectoryEvaluation &evaluation, unsigned int row, Data &data) const;

        /** \brief The softmin's concave part, -beta sum_p w_p (grad d_p - grad g)(grad d_p - grad g)^T, of pair
            gradients \e pairQ (columns, \e width rows) and weights \e weights, into the top-left of data.block. */
        void softminCurvature(const Eigen::Ref<const Eigen::MatrixXd> &pairQ,
                              const Eigen::Ref<const Eigen::VectorXd> &weights, Eigen::Index width, Data &data) const;
    };
}  // namespace ompl_ip

#endif
