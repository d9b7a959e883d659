#include "IpoptAdapter.h"

#include <IpIpoptData.hpp>
#include <IpTimingStatistics.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

ompl_ip::IpoptAdapter::IpoptAdapter(TrajectoryNlp &nlp, ompl::base::PlannerTerminationCondition ptc,
                                    TrajectoryOptimizer::Progress progress, IpoptOptions options,
                                    const Multipliers *warmStart, TrajectoryOptimizer::Budget budget)
    : nlp_(nlp),
      ptc_(std::move(ptc)),
      progress_(std::move(progress)),
      options_(std::move(options)),
      budget_(std::move(budget)),
      warmStart_(warmStart)
{
}

void ompl_ip::IpoptAdapter::enter(const Ipopt::Number *x, bool new_x)
{
    if (new_x)
        nlp_.setVariables(x);
}

bool ompl_ip::IpoptAdapter::get_nlp_info(Ipopt::Index &n, Ipopt::Index &m, Ipopt::Index &nnz_jac_g,
                                         Ipopt::Index &nnz_h_lag, IndexStyleEnum &index_style)
{
    n = static_cast<Ipopt::Index>(nlp_.variableCount());
    m = static_cast<Ipopt::Index>(nlp_.constraintCount());
    nnz_jac_g = static_cast<Ipopt::Index>(nlp_.jacobianNonzeroCount());
    nnz_h_lag = static_cast<Ipopt::Index>(nlp_.hessianNonzeroCount());
    index_style = C_STYLE;
    return true;
}

bool ompl_ip::IpoptAdapter::get_bounds_info(Ipopt::Index /*n*/, Ipopt::Number *x_l, Ipopt::Number *x_u,
                                            Ipopt::Index /*m*/, Ipopt::Number *g_l, Ipopt::Number *g_u)
{
    nlp_.variableBounds(x_l, x_u);
    nlp_.constraintBounds(g_l, g_u);
    return true;
}

bool ompl_ip::IpoptAdapter::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number *x, bool init_z,
                                               Ipopt::Number *z_L, Ipopt::Number *z_U, Ipopt::Index m, bool init_lambda,
                                               Ipopt::Number *lambda)
{
    if (init_z || init_lambda)
    {
        if (!warmStart_ || !warmStart_->fits(static_cast<std::size_t>(n), static_cast<std::size_t>(m)))
            return false;  // asked for multipliers that were not given
        if (init_z)
        {
            std::copy(warmStart_->lower.begin(), warmStart_->lower.end(), z_L);
            std::copy(warmStart_->upper.begin(), warmStart_->upper.end(), z_U);
        }
        if (init_lambda)
            std::copy(warmStart_->constraints.begin(), warmStart_->constraints.end(), lambda);
    }
    if (init_x)
        nlp_.initialPoint(x);
    return true;
}

bool ompl_ip::IpoptAdapter::eval_f(Ipopt::Index /*n*/, const Ipopt::Number *x, bool new_x, Ipopt::Number &obj_value)
{
    Timer timer(evaluationTime_);
    enter(x, new_x);
    obj_value = nlp_.objective();
    return std::isfinite(obj_value);
}

bool ompl_ip::IpoptAdapter::eval_grad_f(Ipopt::Index /*n*/, const Ipopt::Number *x, bool new_x, Ipopt::Number *grad_f)
{
    Timer timer(evaluationTime_);
    enter(x, new_x);
    nlp_.gradient(grad_f);
    return true;
}

bool ompl_ip::IpoptAdapter::eval_g(Ipopt::Index /*n*/, const Ipopt::Number *x, bool new_x, Ipopt::Index /*m*/,
                                   Ipopt::Number *g)
{
    Timer timer(evaluationTime_);
    enter(x, new_x);
    nlp_.constraints(g);
    return true;
}

bool ompl_ip::IpoptAdapter::eval_jac_g(Ipopt::Index /*n*/, const Ipopt::Number *x, bool new_x, Ipopt::Index /*m*/,
                                       Ipopt::Index /*nele_jac*/, Ipopt::Index *iRow, Ipopt::Index *jCol,
                                       Ipopt::Number *values)
{
    Timer timer(evaluationTime_);
    if (!values)
    {
        nlp_.jacobianStructure(iRow, jCol);
        return true;
    }
    enter(x, new_x);
    nlp_.jacobianValues(values);
    return true;
}

bool ompl_ip::IpoptAdapter::eval_h(Ipopt::Index /*n*/, const Ipopt::Number *x, bool new_x, Ipopt::Number obj_factor,
                                   Ipopt::Index /*m*/, const Ipopt::Number *lambda, bool /*new_lambda*/,
                                   Ipopt::Index /*nele_hess*/, Ipopt::Index *iRow, Ipopt::Index *jCol,
                                   Ipopt::Number *values)
{
    Timer timer(evaluationTime_);
    if (!values)
    {
        nlp_.hessianStructure(iRow, jCol);
        return true;
    }
    enter(x, new_x);
    nlp_.hessianValues(obj_factor, lambda, values);
    return true;
}

bool ompl_ip::IpoptAdapter::intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                                                  Ipopt::Number inf_pr, Ipopt::Number /*inf_du*/, Ipopt::Number mu,
                                                  Ipopt::Number /*d_norm*/, Ipopt::Number /*regularization_size*/,
                                                  Ipopt::Number /*alpha_du*/, Ipopt::Number /*alpha_pr*/,
                                                  Ipopt::Index /*ls_trials*/, const Ipopt::IpoptData * /*ip_data*/,
                                                  Ipopt::IpoptCalculatedQuantities * /*ip_cq*/)
{
    iterations_ = static_cast<unsigned int>(iter);
    barrier_ = mu;
    if (progress_)
        progress_(iterations_, obj_value, inf_pr);
    // Feasible and no longer improving: what remains is Ipopt polishing multipliers; the path is final. Feasible
    // in the rows' own sense: Ipopt's inf_pr also counts the gap between the rows and their slacks, which stays
    // above the tolerance while an interior-point iterate slides along an active row.
    if (mode == Ipopt::RegularMode && nlp_.constraintViolation() <= options_.constraintTolerance)
        objectives_.push_back(obj_value);
    else
        objectives_.clear();
    const std::size_t window = static_cast<std::size_t>(std::max(options_.stallIterations, 1));
    if (options_.stallTolerance > 0.0 && objectives_.size() > window)
    {
        const double then = objectives_[objectives_.size() - 1 - window];
        if (std::abs(then - obj_value) <= options_.stallTolerance * std::max(1.0, std::abs(obj_value)))
        {
            stalled_ = true;
            return false;
        }
    }
    if (budget_ && !budget_(iterations_, inf_pr))
    {
        budgetEnded_ = true;
        return false;
    }
    return !ptc_();
}

void ompl_ip::IpoptAdapter::finalize_solution(Ipopt::SolverReturn /*status*/, Ipopt::Index n, const Ipopt::Number *x,
                                              const Ipopt::Number *z_L, const Ipopt::Number *z_U, Ipopt::Index m,
                                              const Ipopt::Number * /*g*/, const Ipopt::Number *lambda,
                                              Ipopt::Number /*obj_value*/, const Ipopt::IpoptData *ip_data,
                                              Ipopt::IpoptCalculatedQuantities * /*ip_cq*/)
{
    nlp_.setVariables(x);
    finalized_ = true;
    multipliers_.lower.assign(z_L, z_L + n);
    multipliers_.upper.assign(z_U, z_U + n);
    multipliers_.constraints.assign(lambda, lambda + m);
    if (ip_data)
    {
        Ipopt::TimingStatistics &timing = const_cast<Ipopt::IpoptData *>(ip_data)->TimingStats();
        // The primal-dual system solver: MUMPS's analysis, factorizations (inertia corrections included) and
        // back-solves, with Ipopt's iterative refinement around them.
        linearSolverTime_ = timing.PDSystemSolverTotal().TotalWallclockTime();
    }
}
