#ifndef OMPL_IP_OPTIMIZATION_COST_TERM_
#define OMPL_IP_OPTIMIZATION_COST_TERM_

#include "ompl_ip/optimization/TermData.h"
#include "ompl_ip/optimization/TrajectoryEvaluation.h"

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
    class CostTerm
    {
    public:
        /** \brief A term called \e name with weight \e weight (>= 0). */
        CostTerm(std::string name, double weight);
        virtual ~CostTerm() = default;

        /** \brief The term's name (for messages and tests). */
        const std::string &name() const { return name_; }

        /** \brief The weight w. */
        double weight() const { return weight_; }

        /** \brief The number of residuals. */
        virtual unsigned int residualCount() const = 0;

        /** \brief Append the Jacobian's entries as (residual row, variable column) pairs, in the order
            evaluate() writes their values. */
        virtual void pattern(std::vector<int> &rows, std::vector<int> &columns) const = 0;

        /** \brief The term's data for one NLP (TermData): its scratch, passed to every evaluate() of that NLP. */
        virtual std::unique_ptr<TermData> createData() const { return std::make_unique<TermData>(); }

        /** \brief Write the residuals and, when \e jacobian is not null, the Jacobian values in pattern order;
            \e data is what createData() made. */
        virtual void evaluate(const TrajectoryEvaluation &evaluation, TermData &data, double *residuals,
                              double *jacobian) const = 0;

        /** \brief evaluate() with data of its own (allocates it: for one-off evaluations and tests). */
        void evaluateOnce(const TrajectoryEvaluation &evaluation, double *residuals, double *jacobian) const
        {
            const std::unique_ptr<TermData> data = createData();
            evaluate(evaluation, *data, residuals, jacobian);
        }

    private:
        /** \brief Name. */
        std::string name_;

        /** \brief Weight. */
        double weight_;
    };

    /** \brief Shared pointer to a cost term. */
    using CostTermPtr = std::shared_ptr<const CostTerm>;
}  // namespace ompl_ip

#endif
