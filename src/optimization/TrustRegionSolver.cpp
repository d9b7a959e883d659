#include "ompl_ip/optimization/TrustRegionSolver.h"
#include "ompl_ip/optimization/constraints/MeshClearanceConstraint.h"

#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace
{
    /** The warm start of \e nlp from the last round: the constraint multipliers of \e previous (rows keyed by
        \e previousKeys) where \e nlp has the same rows, 0 for new rows; the bound multipliers on the central path of
        \e nlp's bounds at its initial point (mu / slack), since the region moved and the old region's active bounds
        would otherwise look like a complementarity gap to the barrier. */
    ompl_ip::Multipliers warmMultipliers(const ompl_ip::TrajectoryNlp &nlp, const std::vector<std::uint64_t> &keys,
                                         const ompl_ip::Multipliers &previous,
                                         const std::vector<std::uint64_t> &previousKeys, double mu)
    {
        ompl_ip::Multipliers warm;
        warm.constraints.assign(keys.size(), 0.0);
        std::unordered_map<std::uint64_t, double> byKey;
        byKey.reserve(previousKeys.size());
        for (std::size_t i = 0; i < previousKeys.size() && i < previous.constraints.size(); ++i)
            byKey.emplace(previousKeys[i], previous.constraints[i]);
        for (std::size_t i = 0; i < keys.size(); ++i)
            if (auto it = byKey.find(keys[i]); it != byKey.end())
                warm.constraints[i] = it->second;
        std::vector<double> x(nlp.variableCount()), lower(x.size()), upper(x.size());
        nlp.initialPoint(x.data());
        nlp.variableBounds(lower.data(), upper.data());
        warm.lower.resize(x.size());
        warm.upper.resize(x.size());
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            warm.lower[i] = std::isfinite(lower[i]) ? mu / std::max(x[i] - lower[i], 1e-9) : 0.0;
            warm.upper[i] = std::isfinite(upper[i]) ? mu / std::max(upper[i] - x[i], 1e-9) : 0.0;
        }
        return warm;
    }

    /** How far \e to is from \e from, the centre of a region: the largest change of a position coordinate or of a
        rotation coordinate times \e scale (the lever arm). No allocation: a round's budget asks it every iteration. */
    double distanceMoved(const ompl_ip::Trajectory &from, const ompl_ip::Trajectory &to, unsigned int d, double scale)
    {
        const auto change = to.configurations() - from.configurations();
        const Eigen::Index rotations = change.rows() - d;
        return std::max(change.topRows(d).cwiseAbs().maxCoeff(),
                        scale * change.bottomRows(rotations).cwiseAbs().maxCoeff());
    }
}  // namespace

ompl_ip::TrustRegionSolver::TrustRegionSolver(ScenePtr scene, MotionProblemSettings settings, MotionGoal goal,
                                              IpoptOptions options, TrustRegionSettings trustRegion)
    : scene_(std::move(scene)),
      settings_(std::move(settings)),
      goal_(std::move(goal)),
      options_(std::move(options)),
      trustRegion_(trustRegion)
{
}

ompl_ip::OptimizationResult ompl_ip::TrustRegionSolver::solve(Trajectory &trajectory,
                                                              const ompl::base::PlannerTerminationCondition &ptc,
                                                              const TrajectoryOptimizer::Progress &progress,
                                                              const Anchor &anchor, const Accept &accept) const
{
    unsigned int rounds = 0;
    // The feasible round ends so far, for when the sequence ends worse than one of them.
    struct FeasibleEnd
    {
        double objective, violation;
        Trajectory trajectory;
    };
    std::vector<FeasibleEnd> feasibleEnds;
    OptimizationResult total;
    const unsigned int d = scene_->dimension();
    // The trust region protects the linearized collision constraints; without obstacles there are none.
    MotionProblemSettings roundSettings = settings_;
    if (!scene_->hasObstacles())
        roundSettings.trustRadius = 0.0;
    const bool sequence = roundSettings.trustRadius > 0.0;
    const double scale =
        settings_.rotationScale > 0.0 ? settings_.rotationScale : std::max(scene_->robot().leverArm(), 1e-3);
    // A region smaller than the spacing of the steps would let a round move each step by less than its own length:
    // on a long route (OMPL.app's cubicles, 20 robot lengths in 50 steps) the trajectory could barely change shape.
    if (sequence)
    {
        double travel = 0.0;
        for (unsigned int t = 1; t <= trajectory.steps(); ++t)
            travel += (trajectory.configurations().col(t) - trajectory.configurations().col(t - 1)).head(d).norm();
        roundSettings.trustRadius = std::max(roundSettings.trustRadius, 1.25 * travel / trajectory.steps());
    }
    const double largestRadius = trustRegion_.growthLimit * roundSettings.trustRadius;
    // Rows linearized at FCL's witnesses (MeshClearanceConstraint) are a model only near their centre: a round's
    // end is accepted when FCL's own distances keep half the margin there (or, from an infeasible centre, when they
    // fall short by less than before), and otherwise the round is undone and the region halved, as TrajOpt's
    // trust region shrinks after a step its model mispredicted.
    const bool linearized = sequence && settings_.meshClearance != nullptr;
    const bool halfway = settings_.collisionSampling != CollisionSampling::STEPS;
    using Witnesses = std::vector<ClearanceWitness>;
    // FCL is asked only where a patch can have come within the next round's reach since it was last asked (the
    // lower bound of the rest is their distance).
    auto witnessesAt = [&](const Trajectory &at, const Trajectory *centre, const Witnesses *known)
    {
        const TrajectoryEvaluation evaluation(scene_->robot(), at);
        if (!centre || !known || centre->steps() != at.steps())
            return std::make_shared<const Witnesses>(
                MeshClearanceConstraint::witnesses(*settings_.meshClearance, evaluation, halfway));
        const double reach = 2.0 * std::sqrt(3.0) * trustRegion_.growth * roundSettings.trustRadius +
                             (roundSettings.stepMargins.empty() ? roundSettings.margin
                                                                : *std::max_element(roundSettings.stepMargins.begin(),
                                                                                    roundSettings.stepMargins.end()));
        return std::make_shared<const Witnesses>(
            MeshClearanceConstraint::witnesses(*settings_.meshClearance, evaluation, halfway, *known,
                                               TrajectoryEvaluation(scene_->robot(), *centre), reach));
    };
    auto meshViolation = [&](const Witnesses &witnesses, const Trajectory &at)
    {
        return MeshClearanceConstraint::meshViolation(witnesses, at.steps(), settings_.meshClearance->patchCount(),
                                                      roundSettings.margin, roundSettings.stepMargins);
    };
    const double meshTolerance = 0.5 * roundSettings.margin;
    const double smallestRadius = roundSettings.trustRadius / 64.0;
    // FCL's witnesses at the centre, the rows of the next round.
    if (linearized && ptc())
    {
        total.status = OptimizationStatus::STOPPED;  // FCL's witnesses are not interruptible: none past the limit
        total.rounds = rounds;
        return total;
    }
    std::shared_ptr<const Witnesses> centreWitnesses = linearized ? witnessesAt(trajectory, nullptr, nullptr) : nullptr;
    double centreViolation = linearized ? meshViolation(*centreWitnesses, trajectory) : 0.0, centreObjective = 0.0;
    Multipliers previous;
    double barrier = 0.0, previousViolation = 0.0;
    double violationBefore = std::numeric_limits<double>::infinity();  // the round before the last one's
    std::vector<std::uint64_t> previousKeys;
    int coldRounds = 0;   // cold rounds so far
    bool polish = false;  // the last round: converged loosely inside its region, now to the full tolerance
    while (!ptc())
    {
        if (anchor)
            anchor(trajectory);
        const auto buildBegin = std::chrono::steady_clock::now();
        roundSettings.meshWitnesses = centreWitnesses;
        auto nlp = buildMotionProblem(scene_, trajectory, roundSettings, goal_);
        const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - buildBegin).count();
        IpoptOptions options = options_;
        const std::vector<std::uint64_t> keys = nlp->rowKeys();
        // A round continues the last one unless the rounds have stopped restoring feasibility (infeasible, and the
        // violation not halved by the last round): the small barrier then cannot get out, so the round starts the
        // homotopy again (cold, with the cold round budget).
        const bool restoring =
            previousViolation <= trustRegion_.warmViolation || previousViolation <= 0.5 * violationBefore;
        const bool warmStart = trustRegion_.warmStart && previous.lower.size() == nlp->variableCount() && restoring;
        TrajectoryOptimizer::Budget budget;
        const bool goOnInside = trustRegion_.warmStart && trustRegion_.interiorFraction > 0.0;
        if (sequence && !polish)
        {
            // A round only has to get across its region: a few iterations, then re-centre. A cold round (the first,
            // or a restart out of rounds that stopped restoring feasibility) runs a barrier homotopy, and every cold
            // round gets twice the budget of the one before, so that a trap the barrier needs long to leave is left.
            const int cold = trustRegion_.coldRoundIterations << (trustRegion_.warmStart ? std::min(coldRounds, 4) : 0);
            const int roundBudget = warmStart ? trustRegion_.roundIterations : cold;
            if (!warmStart)
                ++coldRounds;
            if (goOnInside)
            {
                // The round's budget ends it only while it travels (or is infeasible); converging inside its region,
                // it goes on to the full tolerance and is the last round.
                const double inside = trustRegion_.interiorFraction * roundSettings.trustRadius;
                const double violationLimit = trustRegion_.warmViolation;
                // Ipopt's own primal infeasibility counts the slacks' gap too; the NLP's is the rows' violation.
                const double edge = 0.95 * roundSettings.trustRadius;
                const int edgeLimit = trustRegion_.edgeIterations;
                // atEdge: iterations in a row the round's iterate has been feasible at its region's edge.
                budget = [&nlp, &trajectory, atEdge = 0, roundBudget, inside, edge, edgeLimit, violationLimit, scale,
                          d](unsigned int iteration, double /*violation*/) mutable
                {
                    if (iteration < static_cast<unsigned int>(roundBudget))
                    {
                        // At the region's edge and feasible for edgeLimit iterations in a row: the region has
                        // been crossed; re-centring goes on faster than iterating against the box.
                        if (edgeLimit <= 0 || iteration == 0)
                            return true;
                        const bool crossed = nlp->constraintViolation() <= violationLimit &&
                                             distanceMoved(trajectory, nlp->trajectory(), d, scale) >= edge;
                        atEdge = crossed ? atEdge + 1 : 0;
                        return atEdge < edgeLimit;
                    }
                    if (nlp->constraintViolation() > violationLimit)
                        return false;
                    return distanceMoved(trajectory, nlp->trajectory(), d, scale) < inside;
                };
            }
            else
            {
                options.maxIterations = std::min(options.maxIterations, roundBudget);
                if (trustRegion_.warmStart)  // loose inside the sequence, as a polish ends it
                    options.tolerance = std::max(options.tolerance, trustRegion_.innerTolerance);
            }
        }
        Multipliers warm;
        if (warmStart)
        {
            // The barrier continues where the last round left it: its homotopy is what keeps the iterates off
            // the walls' bad local minima, so a warm round neither restarts it nor skips it.
            const double mu = std::max(barrier, trustRegion_.warmMuInit);
            warm = warmMultipliers(*nlp, keys, previous, previousKeys, mu);
            options.numericOptions.emplace("mu_init", mu);
            // How far the warm iterate is pushed off its bounds and the multipliers off zero (warmPush): near
            // enough to keep the last round's point. Larger pushes shorten the first Newton steps' cut by the
            // fraction-to-the-boundary rule on some scenes and lose others (benchmarks/README.md).
            const double push = trustRegion_.warmPush;
            options.numericOptions.emplace("warm_start_bound_push", push);
            options.numericOptions.emplace("warm_start_bound_frac", push);
            options.numericOptions.emplace("warm_start_slack_bound_push", push);
            options.numericOptions.emplace("warm_start_slack_bound_frac", push);
            options.numericOptions.emplace("warm_start_mult_bound_push", push);
        }
        OptimizationResult round =
            TrajectoryOptimizer::optimize(*nlp, ptc, options, progress, warmStart ? &warm : nullptr, budget);
        ++rounds;
        const unsigned int iterations = total.iterations + round.iterations, roundIterations = round.iterations;
        const double time = total.time + round.time, evaluation = total.evaluationTime + round.evaluationTime,
                     linear = total.linearSolverTime + round.linearSolverTime, built = total.buildTime + build;
        previous = std::move(round.multipliers);
        barrier = round.barrier;
        violationBefore = warmStart ? previousViolation : std::numeric_limits<double>::infinity();
        previousViolation = round.constraintViolation;
        previousKeys = keys;
        total = std::move(round);
        total.iterations = iterations;
        total.time = time;
        total.evaluationTime = evaluation;
        total.linearSolverTime = linear;
        total.buildTime = built;
        Trajectory result = nlp->trajectory();
        // How far the result moved from the centre of its region (positions; rotations times the lever arm).
        const double moved = distanceMoved(trajectory, result, d, scale);
        if (linearized && ptc())
        {
            // Out of time: FCL's check of the round would run past the limit; the centre is the answer.
            total.objective = centreObjective;
            total.constraintViolation = centreViolation <= meshTolerance ? 0.0 : centreViolation;
            break;
        }
        if (linearized && total.status != OptimizationStatus::STOPPED && total.status != OptimizationStatus::FAILED)
        {
            auto witnesses = witnessesAt(result, &trajectory, centreWitnesses.get());
            const double violation = meshViolation(*witnesses, result);
            const bool accepted =
                violation <= meshTolerance || (centreViolation > meshTolerance && violation < 0.9 * centreViolation);
            OMPL_DEBUG("TrustRegionSolver: round %u (radius %g) moved %g; FCL's distances fall short by %g (%s)",
                       rounds, roundSettings.trustRadius, moved, violation, accepted ? "accepted" : "undone");
            if (!accepted)
            {
                // The centre stays; the next round starts cold in half the region.
                total.objective = centreObjective;
                total.constraintViolation = centreViolation <= meshTolerance ? 0.0 : centreViolation;
                previous = Multipliers();
                roundSettings.trustRadius *= 0.5;
                if (polish || roundSettings.trustRadius < smallestRadius)
                    break;
                continue;
            }
            centreWitnesses = std::move(witnesses);
            centreViolation = violation;
            centreObjective = total.objective;
            total.constraintViolation = violation <= meshTolerance ? 0.0 : violation;
        }
        result.rebase();
        trajectory = result;
        if (accept && sequence && total.constraintViolation <= options_.constraintTolerance)
            feasibleEnds.push_back({total.objective, total.constraintViolation, trajectory});
        OMPL_DEBUG(
            "TrustRegionSolver: round %u (radius %g, %s, %zu rows): %s after %u iterations, moved %g, "
            "objective %g, violation %g (ipopt %d)",
            rounds, roundSettings.trustRadius, warmStart ? "warm" : "cold", keys.size(), toString(total.status),
            roundIterations, moved, total.objective, total.constraintViolation, total.ipoptStatus);
        if (!sequence || polish || total.status == OptimizationStatus::STOPPED ||
            total.status == OptimizationStatus::FAILED)
            break;
        const bool converged = endsAtUsableIterate(total.status);
        const bool feasible = total.constraintViolation <= options_.constraintTolerance;
        // Done when a round converged inside its region; a round that could not reach the goal (infeasible or
        // out of iterations) within its region continues from where it got, while it still gets somewhere. The
        // last round is a polish to the full tolerance, with the whole iteration budget, when the rounds stopped at
        // a loose tolerance or, feasible, on a round's iteration limit.
        if ((converged && moved < 0.9 * roundSettings.trustRadius) || moved < 0.1 * roundSettings.trustRadius)
        {
            const bool loose = converged && options.tolerance > options_.tolerance;
            const bool unfinished = !converged && feasible && total.status == OptimizationStatus::ITERATION_LIMIT;
            if (!trustRegion_.warmStart || !(loose || unfinished))
                break;
            polish = true;
            continue;
        }
        // A round that went to the edge of its region and still got somewhere: the linearization held that far, so
        // the next region is larger (as TrajOpt's trust region expands after a successful step), up to a limit.
        if (moved >= 0.9 * roundSettings.trustRadius && total.status != OptimizationStatus::INFEASIBLE)
            roundSettings.trustRadius = std::min(trustRegion_.growth * roundSettings.trustRadius, largestRadius);
    }
    total.multipliers = Multipliers();
    // Linearized rows keep their margin at the steps and halfway between them only: the sequence's end may still
    // clip an obstacle between, where a feasible round end before it did not.
    const bool lost = total.status == OptimizationStatus::STOPPED || total.status == OptimizationStatus::FAILED ||
                      total.constraintViolation > options_.constraintTolerance ||
                      (linearized && accept && !feasibleEnds.empty() && !accept(trajectory));
    if (accept && lost && !feasibleEnds.empty())
    {
        std::stable_sort(feasibleEnds.begin(), feasibleEnds.end(),
                         [](const FeasibleEnd &a, const FeasibleEnd &b) { return a.objective < b.objective; });
        // Past the time limit, only the best: each check costs a PathAcceptance of the whole path.
        const std::size_t checks = ptc() ? 1 : kFallbackChecks;
        for (std::size_t i = 0; i < feasibleEnds.size() && i < checks; ++i)
            if (accept(feasibleEnds[i].trajectory))
            {
                OMPL_DEBUG(
                    "TrustRegionSolver: the sequence ended %s (violation %g); returning a feasible round end "
                    "(objective %g)",
                    toString(total.status), total.constraintViolation, feasibleEnds[i].objective);
                trajectory = feasibleEnds[i].trajectory;
                total.status = OptimizationStatus::FEASIBLE;
                total.objective = feasibleEnds[i].objective;
                total.constraintViolation = feasibleEnds[i].violation;
                total.fellBack = true;
                break;
            }
    }
    total.rounds = rounds;
    return total;
}
