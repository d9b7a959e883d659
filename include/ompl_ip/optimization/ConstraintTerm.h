#ifndef OMPL_IP_OPTIMIZATION_CONSTRAINT_TERM_
#define OMPL_IP_OPTIMIZATION_CONSTRAINT_TERM_

#include "ompl_ip/optimization/TrajectoryTerm.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ompl_ip
{
    /** \brief A block of constraint rows \f$ l \le g(x) \le u \f$ of the trajectory NLP (equalities have l = u).

        Like CostTerm, a constraint declares its Jacobian entries once and writes values in that order, so the
        NLP's sparsity pattern is fixed (the active keypoint or obstacle may change; the pattern does not). */
    class ConstraintTerm : public TrajectoryTerm
    {
    public:
        /** \brief A constraint block called \e name. */
        explicit ConstraintTerm(std::string name) : TrajectoryTerm(std::move(name)) {}

        /** \brief The number of rows. */
        virtual unsigned int rowCount() const = 0;

        /** \brief A key of row \e row that names what it constrains, the same in every block built with the same
            settings for a trajectory of the same length (e.g. step and obstacle), so a sequence of solves can carry
            a row's multiplier to the next block even when the row set changes. The row index by default. */
        virtual std::uint64_t rowKey(unsigned int row) const { return row; }

        /** \brief Lower and upper bounds of every row (+-infinity allowed). */
        virtual void bounds(double *lower, double *upper) const = 0;

        /** \brief Whether the block adds curvature to the Hessian of the Lagrangian (curvature()). */
        virtual bool hasCurvature() const { return false; }

        /** \brief Append the lower-triangle (row >= column) variable pairs that curvature() writes, in order. */
        virtual void curvaturePattern(std::vector<int> & /*rows*/, std::vector<int> & /*columns*/) const {}

        /** \brief Write \f$ \sum_i \lambda_i C_i \f$ in curvature pattern order, where \f$ C_i \f$ is the block's
            approximation of \f$ \nabla^2 g_i \f$ and \e multipliers are Ipopt's (one per row of this block). Called
            after evaluate() at the same point with the same \e data. */
        virtual void curvature(const TrajectoryEvaluation & /*evaluation*/, TermData & /*data*/,
                               const double * /*multipliers*/, double * /*values*/) const
        {
        }
    };

    /** \brief Shared pointer to a constraint term. */
    using ConstraintTermPtr = std::shared_ptr<const ConstraintTerm>;
}  // namespace ompl_ip

#endif
