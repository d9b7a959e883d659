#ifndef OMPL_IP_SRC_OPTIMIZATION_IPOPT_ADAPTER_
#define OMPL_IP_SRC_OPTIMIZATION_IPOPT_ADAPTER_

// Private to the library: the only place that includes Ipopt's headers besides TrajectoryOptimizer.cpp.

#include "ompl_ip/optimization/TrajectoryOptimizer.h"

#include <IpTNLP.hpp>

#include <chrono>
#include <vector>

namespace ompl_ip
{
    /** \brief Pure translation of Ipopt's TNLP calls to TrajectoryNlp calls: a new point enters only when Ipopt
        says new_x, the termination condition is polled in intermediate_callback, and the time spent in our
        evaluations is measured. */
    class IpoptAdapter : public Ipopt::TNLP
    {
    public:
        /** \brief Solves \e nlp (which must outlive the adapter), keeping its own copies of the termination
            condition, the progress callback, the options and the budget (any of them may be a temporary);
            \e warmStart, when not null, must outlive the solve. */
        IpoptAdapter(TrajectoryNlp &nlp, ompl::base::PlannerTerminationCondition ptc,
                     TrajectoryOptimizer::Progress progress, IpoptOptions options, const Multipliers *warmStart,
                     TrajectoryOptimizer::Budget budget);

        bool get_nlp_info(Ipopt::Index &n, Ipopt::Index &m, Ipopt::Index &nnz_jac_g, Ipopt::Index &nnz_h_lag,
                          IndexStyleEnum &index_style) override;
        bool get_bounds_info(Ipopt::Index n, Ipopt::Number *x_l, Ipopt::Number *x_u, Ipopt::Index m, Ipopt::Number *g_l,
                             Ipopt::Number *g_u) override;
        bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number *x, bool init_z, Ipopt::Number *z_L,
                                Ipopt::Number *z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number *lambda) override;
        bool eval_f(Ipopt::Index n, const Ipopt::Number *x, bool new_x, Ipopt::Number &obj_value) override;
        bool eval_grad_f(Ipopt::Index n, const Ipopt::Number *x, bool new_x, Ipopt::Number *grad_f) override;
        bool eval_g(Ipopt::Index n, const Ipopt::Number *x, bool new_x, Ipopt::Index m, Ipopt::Number *g) override;
        bool eval_jac_g(Ipopt::Index n, const Ipopt::Number *x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                        Ipopt::Index *iRow, Ipopt::Index *jCol, Ipopt::Number *values) override;
        bool eval_h(Ipopt::Index n, const Ipopt::Number *x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
                    const Ipopt::Number *lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index *iRow,
                    Ipopt::Index *jCol, Ipopt::Number *values) override;
        bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                                   Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                                   Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                                   Ipopt::Index ls_trials, const Ipopt::IpoptData *ip_data,
                                   Ipopt::IpoptCalculatedQuantities *ip_cq) override;
        void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number *x,
                               const Ipopt::Number *z_L, const Ipopt::Number *z_U, Ipopt::Index m,
                               const Ipopt::Number *g, const Ipopt::Number *lambda, Ipopt::Number obj_value,
                               const Ipopt::IpoptData *ip_data, Ipopt::IpoptCalculatedQuantities *ip_cq) override;

        /** \brief Iterations seen by the callback. */
        unsigned int iterations() const { return iterations_; }

        /** \brief Seconds spent in our evaluation callbacks. */
        double evaluationTime() const { return evaluationTime_; }

        /** \brief Whether the solve was stopped because it was feasible and its objective had stalled. */
        bool stalled() const { return stalled_; }

        /** \brief Whether the solve was ended by its budget (TrajectoryOptimizer::Budget). */
        bool budgetEnded() const { return budgetEnded_; }

        /** \brief Whether finalize_solution() delivered a point. */
        bool finalized() const { return finalized_; }

        /** \brief The multipliers finalize_solution() delivered. */
        Multipliers &multipliers() { return multipliers_; }

        /** \brief The barrier parameter at the last iteration. */
        double barrier() const { return barrier_; }

        /** \brief Seconds Ipopt spent in its linear solver (factorization and back-solves), at finalize. */
        double linearSolverTime() const { return linearSolverTime_; }

    private:
        /** \brief Enter x when Ipopt says it is new. */
        void enter(const Ipopt::Number *x, bool new_x);

        /** \brief Measures one callback's duration into evaluationTime_. */
        struct Timer
        {
            explicit Timer(double &total) : total_(total), begin_(std::chrono::steady_clock::now()) {}
            ~Timer() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count(); }
            double &total_;
            std::chrono::steady_clock::time_point begin_;
        };

        TrajectoryNlp &nlp_;
        ompl::base::PlannerTerminationCondition ptc_;
        TrajectoryOptimizer::Progress progress_;
        unsigned int iterations_{0};
        double evaluationTime_{0.0};
        bool finalized_{false};
        IpoptOptions options_;
        std::vector<double> objectives_;  //!< objective of every feasible iteration in a row
        bool stalled_{false};
        TrajectoryOptimizer::Budget budget_;
        bool budgetEnded_{false};
        const Multipliers *warmStart_;  //!< the multipliers to start from, or null
        Multipliers multipliers_;       //!< the final point's
        double linearSolverTime_{0.0};
        double barrier_{0.0};
    };
}  // namespace ompl_ip

#endif
