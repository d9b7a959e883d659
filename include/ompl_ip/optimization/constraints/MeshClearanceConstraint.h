#ifndef OMPL_IP_OPTIMIZATION_CONSTRAINTS_MESH_CLEARANCE_CONSTRAINT_
#define OMPL_IP_OPTIMIZATION_CONSTRAINTS_MESH_CLEARANCE_CONSTRAINT_

#include "ompl_ip/geometry/MeshClearance.h"
#include "ompl_ip/optimization/ConstraintTerm.h"

#include <limits>

namespace ompl_ip
{
    /** \brief One collision inequality per time step on the robot's real geometry, linearized as TrajOpt does:
        \f[ g_t = \sigma(q_t) \ge m, \quad \nabla_{q_t} \sigma = n_t^T J_{b_t}(q_t), \f]
        with \f$ \sigma \f$ the signed distance between the robot mesh at \f$ q_t \f$ and the obstacles
        (MeshClearance), \f$ b_t \f$ its witness point in the body frame, \f$ n_t \f$ the unit normal and
        \f$ J_b(q) = \partial (R(q) b + p(q)) / \partial q \f$ the Jacobian of that body point (3 x n). Exact
        wherever the nearest features do not switch; used where a sphere cover that contains the robot is too fat
        to pass a gap the robot itself passes.

        Reach (optional): only the steps whose clearance at the initial trajectory is at most \e reach get a row
        (a trust region bounds how far they can move). Rows: one per such step, in step order; Jacobian: n
        entries per row (the step's configuration). No curvature. */
    class MeshClearanceConstraint : public ConstraintTerm
    {
    public:
        /** \brief Rows of margin \e margin for trajectories shaped like \e evaluation's (its current point is the
            initial trajectory the reach is measured at). */
        MeshClearanceConstraint(MeshClearancePtr clearance, const TrajectoryEvaluation &evaluation, double margin,
                                double reach = std::numeric_limits<double>::infinity());

        /** \brief Rows of margin \e margin at the given \e steps (each in 1..T) only. */
        MeshClearanceConstraint(MeshClearancePtr clearance, const TrajectoryEvaluation &evaluation, double margin,
                                std::vector<unsigned int> steps);

        unsigned int rowCount() const override { return static_cast<unsigned int>(steps_.size()); }
        /** \brief The row's step. */
        std::uint64_t rowKey(unsigned int row) const override { return steps_[row]; }
        void bounds(double *lower, double *upper) const override;
        void pattern(std::vector<int> &rows, std::vector<int> &columns) const override;
        void evaluate(const TrajectoryEvaluation &evaluation, double *values, double *jacobian) const override;

        /** \brief The robot's pose at step \e t of \e evaluation. */
        static Eigen::Isometry3d pose(const TrajectoryEvaluation &evaluation, unsigned int t);

    private:
        /** \brief The signed distance of the real geometry. */
        MeshClearancePtr clearance_;

        /** \brief n. */
        unsigned int n_;

        /** \brief Lower bound m. */
        double margin_;

        /** \brief The constrained steps (1..T). */
        std::vector<unsigned int> steps_;
    };
}  // namespace ompl_ip

#endif
