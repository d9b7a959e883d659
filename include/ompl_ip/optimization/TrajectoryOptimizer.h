#ifndef OMPL_IP_OPTIMIZATION_TRAJECTORY_OPTIMIZER_
#define OMPL_IP_OPTIMIZATION_TRAJECTORY_OPTIMIZER_

#include "ompl_ip/optimization/IpoptOptions.h"
#include "ompl_ip/optimization/TrajectoryNlp.h"

#include <ompl/base/PlannerTerminationCondition.h>

#include <functional>
#include <string>
#include <vector>

namespace ompl_ip
{
    /** \brief What became of an optimization, from Ipopt's return status. */
    enum class OptimizationStatus
    {
        SOLVED,           //!< converged to the tolerance (Solve_Succeeded)
        ACCEPTABLE,       //!< converged to the acceptable tolerance (Solved_To_Acceptable_Level)
        STALLED,          //!< stopped early: feasible, and the objective had stopped improving (IpoptOptions::stall*)
        FEASIBLE,         //!< a feasible point without optimality (Feasible_Point_Found)
        INFEASIBLE,       //!< Ipopt found the constraints locally infeasible
        ITERATION_LIMIT,  //!< the iteration cap was reached
        STOPPED,          //!< the termination condition fired (or a CPU time limit)
        FAILED            //!< anything else: restoration failed, too few degrees of freedom, bad numbers, errors
    };

    /** \brief A readable name of a status. */
    const char *toString(OptimizationStatus status);

    /** \brief Whether a solve that ended with \e status left an iterate worth using: converged (SOLVED,
        ACCEPTABLE) or feasible and no longer improving (STALLED, FEASIBLE). Whoever uses it still checks it. */
    bool endsAtUsableIterate(OptimizationStatus status);

    /** \brief The multipliers of a solve's final point, in Ipopt's sign convention: of the lower and upper
        variable bounds (z_L, z_U >= 0, one per variable) and of the constraint rows (lambda). What the next solve
        of a sequence starts from (TrajectoryOptimizer::optimize()'s warm start). */
    struct Multipliers
    {
        std::vector<double> lower;        //!< z_L, one per variable
        std::vector<double> upper;        //!< z_U, one per variable
        std::vector<double> constraints;  //!< lambda, one per constraint row

        /** \brief Whether the multipliers fit an NLP of \e variables and \e rows. */
        bool fits(std::size_t variables, std::size_t rows) const
        {
            return lower.size() == variables && upper.size() == variables && constraints.size() == rows;
        }
    };

    /** \brief The outcome of TrajectoryOptimizer::optimize(). */
    struct OptimizationResult
    {
        OptimizationStatus status{OptimizationStatus::FAILED};  //!< our outcome
        int ipoptStatus{0};                                     //!< Ipopt's ApplicationReturnStatus
        unsigned int iterations{0};                             //!< Ipopt iterations
        double objective{0.0};                                  //!< objective at the final point
        double constraintViolation{0.0};                        //!< largest constraint violation there
        double time{0.0};                                       //!< wall time of the solve, s
        double evaluationTime{0.0};                             //!< of which in our callbacks, s
        double linearSolverTime{0.0};  //!< of which in MUMPS (Ipopt's factorizations and back-solves), s
        double buildTime{0.0};      //!< outside the solves: building a sequence's NLP and moving it to each region, s
        Multipliers multipliers;    //!< at the final point (empty when Ipopt did not deliver one)
        double barrier{0.0};        //!< Ipopt's barrier parameter mu at the last iteration
        std::string message;        //!< why Ipopt did not start, when it did not (empty otherwise)
        unsigned int rounds{0};     //!< trust-region rounds of a sequence (TrustRegionSolver; 0 for one solve)
        bool fellBack{false};       //!< a sequence's result is a kept feasible round end, not its last round's
        unsigned int nlpBuilds{0};  //!< NLPs a sequence built (TrustRegionSolver; 0 for one solve)
    };

    /** \brief Solves a TrajectoryNlp with Ipopt (interior point, sparse, MUMPS), silently unless asked.

        The termination condition is polled from Ipopt's intermediate callback after every iteration, so a
        planner's time limit stops a solve within one iteration (about a millisecond at T = 50). On return the
        NLP is at the final point (its trajectory() is the result). Only the options given are used: Ipopt's
        option file (ipopt.opt in the working directory) is never read. Ipopt's headers stay inside the library.

        Thread safety: optimize() may be called from several threads (two planners solving at once,
        SeededInteriorPoint's portfolio), but the solves run one at a time: MUMPS, Ipopt's linear solver on this
        stack, keeps process-wide state and crashes when two solves overlap. */
    class TrajectoryOptimizer
    {
    public:
        /** \brief Called after every iteration with (iteration, objective, constraint violation). */
        using Progress = std::function<void(unsigned int, double, double)>;

        /** \brief Asked after every iteration with (iteration, constraint violation) whether the solve may go on:
            false ends it as if at its iteration limit (ITERATION_LIMIT), e.g. a trust-region round that has used its
            budget while its iterate still travels across the region. */
        using Budget = std::function<bool(unsigned int, double)>;

        /** \brief Run Ipopt on \e nlp (set up) from its initial point. With \e warmStart (fitting the NLP), the
            multipliers start there too (Ipopt's warm_start_init_point), so a solve that continues another one
            does not pay the barrier's homotopy again; the options should then start mu small (mu_init). With
            \e budget, the solve also ends (ITERATION_LIMIT) after the first iteration at which it returns false. */
        static OptimizationResult optimize(TrajectoryNlp &nlp, const ompl::base::PlannerTerminationCondition &ptc,
                                           const IpoptOptions &options = IpoptOptions(),
                                           const Progress &progress = Progress(),
                                           const Multipliers *warmStart = nullptr, const Budget &budget = Budget());

        /** \brief Whether optimize() calls in several threads run at once. Sequential MUMPS is not thread-safe, and
            Ipopt 3.11 calls it without a lock, so the library takes one process-wide lock around each call into
            MUMPS (as Ipopt 3.14 does itself) by interposing dmumps_c, where the dynamic linker resolves Ipopt's
            calls to the library's definition (it comes before MUMPS in the lookup order). True once a solve has
            been seen to call MUMPS through that lock; until then, and for good where it is not reached, whole
            solves take turns. */
        static bool solvesRunAtOnce();
    };
}  // namespace ompl_ip

#endif
