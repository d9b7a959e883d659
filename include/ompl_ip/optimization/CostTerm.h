#ifndef OMPL_IP_OPTIMIZATION_COST_TERM_
#define OMPL_IP_OPTIMIZATION_COST_TERM_

#include "ompl_ip/optimization/TrajectoryTerm.h"

#include <memory>
#include <string>
#include <vector>

namespace ompl_ip
{
    /** \brief A weighted least-squares term of the trajectory objective: \f$ \frac{w}{2} \| r(x) \|^2 \f$.

        A term reports how many residuals it has, declares once the (residual row, variable column) entries of
        its Jacobian, and then writes residuals and Jacobian values into preallocated storage, in that order,
        structural zeros included, so that the sparsity pattern never changes. The NLP assembles the gradient
        \f$ w J^T r \f$ and the banded Gauss-Newton Hessian \f$ w J^T J \f$ from these blocks. Terms are
        immutable once built; they read the shared TrajectoryEvaluation and keep their scratch in their TermData. */
    class CostTerm : public TrajectoryTerm
    {
    public:
        /** \brief A term called \e name with weight \e weight (>= 0). */
        CostTerm(std::string name, double weight);

        /** \brief The weight w. */
        double weight() const { return weight_; }

        /** \brief The number of residuals. */
        virtual unsigned int residualCount() const = 0;

    private:
        /** \brief Weight. */
        double weight_;
    };

    /** \brief Shared pointer to a cost term. */
    using CostTermPtr = std::shared_ptr<const CostTerm>;
}  // namespace ompl_ip

#endif
