#ifndef OMPL_IP_OPTIMIZATION_CONSTRAINTS_MESH_CLEARANCE_CONSTRAINT_
#define OMPL_IP_OPTIMIZATION_CONSTRAINTS_MESH_CLEARANCE_CONSTRAINT_

#include "ompl_ip/geometry/MeshClearance.h"
#include "ompl_ip/optimization/ConstraintTerm.h"

#include <limits>

namespace ompl_ip
{
    /** \brief Collision inequalities on the robot's real geometry, linearized at their witnesses as TrajOpt does
        (J. Schulman et al., IJRR 33(9), 2014): for every patch of the robot mesh (MeshClearance) at every time step
        t and at the pose halfway between steps t - 1 and t, FCL's signed distance \f$ \sigma_0 \f$, witness point
        b (body frame) and unit normal n at the initial trajectory give the row
        \f[ g(q) = \sigma_0 + n^T (w(q) - w_0) \ge m, \qquad w(q) = p(q) + R(q) b, \f]
        the distance of the patch's witness point, carried rigidly by the body, from the contact's tangent plane.
        It equals the signed distance at the initial trajectory, and its gradient is the signed distance's
        (\f$ n^T J_b \f$) wherever the nearest features do not switch; away from there it is only a model, valid
        within a trust region: the rows are built again, at FCL's witnesses, around every round's centre
        (TrustRegionSolver), which accepts a round only where FCL's distances agree (meshViolation()). No FCL
        query is made while Ipopt iterates: evaluations cost a rotation per row.

        The halfway pose is OMPL's interpolation at 1/2: the mean of the origins and, in SE(3),
        \f$ M = R_{t-1} \mathrm{Exp}(v / 2) \f$ with \f$ v = \mathrm{Log}(R_{t-1}^T R_t) \f$ (the mean yaw in
        SE(2)). With right perturbations, \f$ \partial (M b) / \partial \delta_t = -M [b]_\times \tfrac12
        J_r(v/2) J_r^{-1}(v) \f$ and \f$ \partial (M b) / \partial \delta_{t-1} = -M [b]_\times
        (\mathrm{Exp}(v/2)^T - \tfrac12 J_r(v/2) J_l^{-1}(v)) \f$, each times the step's \f$ J_r(\omega) \f$.

        Reach (optional): rows whose distance at the initial trajectory exceeds \e reach are left out (a trust
        region bounds how far they can move), as are rows without a normal (FCL gave no direction). Rows:
        (step t, patch) for t = 1..T, then (halfway t, patch), in base-major order; Jacobian: n entries per step
        row, 2n per halfway row (n for the first, whose q_0 is fixed). No curvature. */
    class MeshClearanceConstraint : public ConstraintTerm
    {
    public:
        /** \brief Rows of margin \e margin for trajectories shaped like \e evaluation's (its current point is the
            initial trajectory the reach is measured at), halfway between steps too unless \e halfway is false.
            With \e stepMargins (T + 1 entries) the rows of step t keep stepMargins[t] instead, and the rows
            halfway between t - 1 and t the larger of both. */
        MeshClearanceConstraint(MeshClearancePtr clearance, const TrajectoryEvaluation &evaluation, double margin,
                                double reach = std::numeric_limits<double>::infinity(), bool halfway = true,
                                const std::vector<double> &stepMargins = {});

        /** \brief As above, with FCL's \e witnesses at \e evaluation's trajectory computed already (witnesses()). */
        MeshClearanceConstraint(MeshClearancePtr clearance, const TrajectoryEvaluation &evaluation,
                                const std::vector<ClearanceWitness> &witnesses, double margin, double reach,
                                bool halfway, const std::vector<double> &stepMargins = {});

        /** \brief FCL's witness of every patch at every step 1..T of \e evaluation and (with \e halfway) halfway
            between steps: base-major (steps, then halfway poses), patch-minor. */
        static std::vector<ClearanceWitness> witnesses(const MeshClearance &clearance,
                                                       const TrajectoryEvaluation &evaluation, bool halfway);

        /** \brief witnesses() at \e evaluation, knowing \e previous at \e before (a trajectory of as many steps):
            where a patch's distance there, less how far the patch can have moved since (the origin's displacement
            plus the rotation angle times the patch's reach from the origin), still exceeds \e cutoff, FCL is not
            asked and that lower bound is the distance (with a zero normal: no row is linearized there). */
        static std::vector<ClearanceWitness> witnesses(const MeshClearance &clearance,
                                                       const TrajectoryEvaluation &evaluation, bool halfway,
                                                       const std::vector<ClearanceWitness> &previous,
                                                       const TrajectoryEvaluation &before, double cutoff);

        /** \brief The largest amount by which \e witnesses (witnesses() of a trajectory of \e steps steps and
            \e patches patches) fall short of their margin (\e margin, or \e stepMargins as in the constructor); 0
            when all keep it. The check of a round's end. */
        static double meshViolation(const std::vector<ClearanceWitness> &witnesses, unsigned int steps,
                                    unsigned int patches, double margin, const std::vector<double> &stepMargins = {});

        unsigned int rowCount() const override { return static_cast<unsigned int>(rows_.size()); }
        /** \brief The row's base (step or halfway pose) and patch, the same whichever rows the reach left out. */
        std::uint64_t rowKey(unsigned int row) const override
        {
            return static_cast<std::uint64_t>(rows_[row].base) * clearance_->patchCount() + rows_[row].patch;
        }
        void bounds(double *lower, double *upper) const override;
        void pattern(std::vector<int> &rows, std::vector<int> &columns) const override;
        void evaluate(const TrajectoryEvaluation &evaluation, TermData &data, double *values,
                      double *jacobian) const override;

        /** \brief The robot's pose at step \e t of \e evaluation. */
        static Eigen::Isometry3d pose(const TrajectoryEvaluation &evaluation, unsigned int t);

        /** \brief The robot's pose halfway between steps \e t - 1 and \e t (1 <= t <= T) of \e evaluation, as
            OMPL interpolates it. */
        static Eigen::Isometry3d halfwayPose(const TrajectoryEvaluation &evaluation, unsigned int t);

    private:
        /** \brief The signed distance of the real geometry. */
        MeshClearancePtr clearance_;

        /** \brief T. */
        unsigned int steps_;

        /** \brief n. */
        unsigned int n_;

        /** \brief A row: its base (t - 1 for step t, T + t - 1 for halfway between t - 1 and t), its patch, its
            lower bound, and the linearization: the witness in the body frame, the normal, and the witness's
            distance from the tangent plane through the origin (sigma_0 - n^T w_0). */
        struct Row
        {
            unsigned int base;
            unsigned int patch;
            double margin;
            Eigen::Vector3d bodyPoint;
            Eigen::Vector3d normal;
            double offset;
        };

        /** \brief The rows, by base then patch. */
        std::vector<Row> rows_;

        /** \brief The first and last step (1..T) a row's variables belong to (first = last for one step). */
        std::pair<unsigned int, unsigned int> rowSteps(const Row &row) const;

        /** \brief The pose of base \e base (steps first, then halfway poses) of a trajectory of \e steps steps. */
        static Eigen::Isometry3d basePose(const TrajectoryEvaluation &evaluation, unsigned int steps,
                                          unsigned int base);

        /** \brief The margin of a row at base \e base: \e margin or, with \e stepMargins, its step's (halfway: the
            larger of both steps'). */
        static double baseMargin(unsigned int steps, unsigned int base, double margin,
                                 const std::vector<double> &stepMargins);

        /** \brief What every row of one halfway pose (t - 1, t) shares: the pose, and in SE(3) the factors F with
            d(M b)/d(omega) = -M [b]x F for the rotation coordinates of step t - 1 (previous) and t (next). */
        struct HalfwayFrame
        {
            Eigen::Isometry3d pose;
            Eigen::Matrix3d previous, next;
        };

        /** \brief The halfway frame of (t - 1, t) of \e evaluation. */
        static HalfwayFrame halfwayFrame(const TrajectoryEvaluation &evaluation, unsigned int t);

        /** \brief d(world point of body point \e b)/d(q_{t-1}, q_t) at \e frame: 3 x 2n, the first n columns for
            q_{t-1}. */
        Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 12> halfwayJacobian(const HalfwayFrame &frame,
                                                                           unsigned int dimension,
                                                                           const Eigen::Vector3d &b) const;
    };
}  // namespace ompl_ip

#endif
