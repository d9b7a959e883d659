#ifndef OMPL_IP_OPTIMIZATION_TRUST_REGION_SOLVER_
#define OMPL_IP_OPTIMIZATION_TRUST_REGION_SOLVER_

#include "ompl_ip/optimization/MotionProblem.h"
#include "ompl_ip/optimization/TrajectoryOptimizer.h"

#include <functional>

namespace ompl_ip
{
    /** \brief How TrustRegionSolver drives its rounds. */
    struct TrustRegionSettings
    {
        /** \brief The first round's region, in the scene's length unit: every position within this of the
            trajectory the round starts from, every rotation coordinate within this over the lever arm (0: one
            solve, no region). A region is never smaller than 1.25 times the trajectory's mean step. */
        double radius{0.0};

        /** \brief Ipopt iterations of one round (at most the options' max_iter): a round only has to make progress
            inside its region before it is re-centred; warm-started, the next round continues from there. */
        int roundIterations{10};

        /** \brief Ipopt iterations of the first cold round (the first round); each later cold round (a restart
            after rounds that stopped restoring feasibility) gets twice the last one's, up to 16 times this. */
        int coldRoundIterations{10};

        /** \brief A round continues the last one warm when that ended with at most this constraint violation, or
            at least halved the violation of the round before. */
        double warmViolation{1e-3};

        /** \brief How much the region grows after a round that reached its edge without becoming infeasible. */
        double growth{1.5};

        /** \brief The largest region, as a multiple of the first. */
        double growthLimit{8.0};

        /** \brief Whether a round starts from the last one's multipliers (x, z_L, z_U, lambda) with a small
            barrier parameter, instead of from x alone at Ipopt's default barrier. */
        bool warmStart{true};

        /** \brief The smallest mu_init of a warm-started round, which starts at the barrier parameter the last round
            ended with (so the barrier's homotopy continues across rounds instead of restarting or being skipped). */
        double warmMuInit{1e-9};

        /** \brief Ipopt's warm_start_bound_push, _bound_frac, _slack_bound_push, _slack_bound_frac and
            _mult_bound_push of a warm round. */
        double warmPush{1e-6};

        /** \brief Ipopt's tolerance (tol) in a round that is not the last: the full one only at the end. */
        double innerTolerance{1e-2};

        /** \brief A round that has used its iterations goes on, to the full tolerance, while it is feasible and its
            iterate stays within this fraction of the radius from the region's centre: it is converging inside its
            region, and re-centring would only restart Ipopt there (0: every round stops at its budget, with
            innerTolerance). */
        double interiorFraction{0.5};

        /** \brief A round ends before its iteration budget once its iterate has been feasible and at the edge of
            its region (95 % of the radius) for this many iterations in a row (0: rounds use their whole budget). */
        int edgeIterations{2};
    };

    /** \brief Solves a motion problem (buildMotionProblem()) as a sequence of trust-region rounds: every
        variable within a box around the trajectory the round starts from (TrustRegionSettings::radius), so that no
        step jumps a wall and the linearized rows stay near their model; the box is re-centred on the result and
        grows while the rounds reach its edge.

        With the sphere model the NLP of the first round serves the sequence while its rows do: each round moves
        it to its region in place (TrajectoryNlp::recentre(): the bounds, the start, and in SE(3) the re-based
        charts) and leaves out, as free rows (TrajectoryNlp::setActiveRows()), its collision rows of obstacles
        beyond the round's reach; it is built again only when a round's reach has rows it lacks. Rows beyond
        reach are not kept in the NLP on purpose: taking part, inactive as they are, they change Ipopt's path
        (Twistycool: 375 iterations instead of 76), and left out they still cost their evaluation and their place
        in MUMPS's factorization (cartesian_maze with every step's rows: 134 ms instead of 82). Each round is a new
        Ipopt solve, warm-started: Ipopt's re-solve of one application (ReOptimizeTNLP) keeps the first round's
        gradient scaling, with which cubicles took 169 iterations instead of 60. The mesh model
        (MotionProblemSettings::meshClearance) builds a new NLP per round: its rows are FCL's witnesses at the
        round's centre, linearized there.

        Each round after the first is warm-started from the last in primal and dual (the multipliers of the rows
        that persist, matched by TrajectoryNlp::rowKeys(); a small mu_init), so a round costs a few Newton steps
        instead of Ipopt's whole barrier homotopy; inner rounds stop at a loose tolerance. Without a radius, or
        without obstacles, it is one Ipopt solve. */
    class TrustRegionSolver
    {
    public:
        /** \brief Re-centres the goal's chart of a trajectory before each round. */
        using Anchor = std::function<void(Trajectory &)>;

        /** \brief Whether a trajectory is one the caller would keep as a solution (e.g. a valid path to the goal). */
        using Accept = std::function<bool(const Trajectory &)>;

        /** \brief A solver for the problem of \e scene, \e settings and \e goal, with Ipopt's \e options. */
        TrustRegionSolver(ScenePtr scene, MotionProblemSettings settings, MotionGoal goal, IpoptOptions options,
                          TrustRegionSettings trustRegion = TrustRegionSettings());

        /** \brief Optimizes \e trajectory (replaced by the result, rebased): the report of the sequence (its
            iterations, times, rounds, the last round's status, and whether a kept round end was returned).

            With \e accept: a round is stopped by its iteration budget, so an inner round can end feasible and a
            later one lose that again (a warm round is not a feasible-path method). The feasible round ends are
            kept; when the sequence ends infeasible or stopped, the kept ones are offered to \e accept in the order
            of their objective (at most kFallbackChecks of them), and the first accepted is the result (status
            FEASIBLE, its objective and violation). */
        OptimizationResult solve(Trajectory &trajectory, const ompl::base::PlannerTerminationCondition &ptc,
                                 const TrajectoryOptimizer::Progress &progress = TrajectoryOptimizer::Progress(),
                                 const Anchor &anchor = Anchor(), const Accept &accept = Accept()) const;

        /** \brief The first round's radius from \e initial: TrustRegionSettings::radius, at least 1.25 times the
            mean step (0: one solve, without obstacles or without a radius). */
        double firstRadius(const Trajectory &initial) const;

        /** \brief How far a keypoint can move inside a region of \e radius (infinite for 0): the collision rows of
            obstacles farther than that plus the margin cannot become active in the round. */
        static double reach(double radius);

        /** \brief How many kept feasible round ends solve() offers to its \e accept at most. */
        static constexpr unsigned int kFallbackChecks = 3;

    private:
        /** \brief One solve()'s sequence: its state between rounds. */
        class Sequence;

        /** \brief The scene. */
        ScenePtr scene_;

        /** \brief The problem. */
        MotionProblemSettings settings_;

        /** \brief The goal. */
        MotionGoal goal_;

        /** \brief Ipopt's options of the last round (inner rounds loosen them). */
        IpoptOptions options_;

        /** \brief How the rounds are driven. */
        TrustRegionSettings trustRegion_;
    };
}  // namespace ompl_ip

#endif
