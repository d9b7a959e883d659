#ifndef OMPL_IP_OPTIMIZATION_TRAJECTORY_TERM_
#define OMPL_IP_OPTIMIZATION_TRAJECTORY_TERM_

#include "ompl_ip/optimization/TermData.h"
#include "ompl_ip/optimization/TrajectoryEvaluation.h"

#include <memory>
#include <string>
#include <vector>

namespace ompl_ip
{
    /** \brief What a cost term (CostTerm) and a constraint block (ConstraintTerm) of the trajectory NLP share: a
        name, a Jacobian pattern declared once, and an evaluation of its outputs (residuals or rows) and their
        Jacobian values in that pattern's order, with its scratch in the TermData it creates (the model/data split). */
    class TrajectoryTerm
    {
    public:
        /** \brief A term called \e name. */
        explicit TrajectoryTerm(std::string name) : name_(std::move(name)) {}
        virtual ~TrajectoryTerm() = default;

        /** \brief The term's name (for messages and tests). */
        const std::string &name() const { return name_; }

        /** \brief Append the Jacobian's entries as (output row, variable column) pairs, in the order evaluate()
            writes their values. */
        virtual void pattern(std::vector<int> &rows, std::vector<int> &columns) const = 0;

        /** \brief The term's data for one NLP (TermData): its scratch and caches, passed to every evaluate() (and a
            constraint's curvature()) of that NLP. */
        virtual std::unique_ptr<TermData> createData() const { return std::make_unique<TermData>(); }

        /** \brief Write the outputs and, when \e jacobian is not null, the Jacobian values in pattern order; \e data
            is what createData() made. */
        virtual void evaluate(const TrajectoryEvaluation &evaluation, TermData &data, double *outputs,
                              double *jacobian) const = 0;

        /** \brief evaluate() with data of its own (allocates it: for one-off evaluations and tests). */
        void evaluateOnce(const TrajectoryEvaluation &evaluation, double *outputs, double *jacobian) const
        {
            const std::unique_ptr<TermData> data = createData();
            evaluate(evaluation, *data, outputs, jacobian);
        }

    private:
        /** \brief Name. */
        std::string name_;
    };
}  // namespace ompl_ip

#endif
