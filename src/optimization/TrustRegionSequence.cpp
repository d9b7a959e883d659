#include "TrustRegionSequence.h"

#include <ompl/util/Console.h>

#include <chrono>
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
        std::vector<double> rowLower(keys.size()), rowUpper(keys.size());
        nlp.constraintBounds(rowLower.data(), rowUpper.data());
        for (std::size_t i = 0; i < keys.size(); ++i)
            if (auto it = byKey.find(keys[i]);
                it != byKey.end() && (std::isfinite(rowLower[i]) || std::isfinite(rowUpper[i])))
                warm.constraints[i] = it->second;  // a free row (left out of the round) has none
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

    /** Whether \e part is \e whole with some entries left out, the order kept. */
    bool isSubsequence(const std::vector<std::uint64_t> &part, const std::vector<std::uint64_t> &whole)
    {
        std::size_t next = 0;
        for (std::size_t i = 0; i < whole.size() && next < part.size(); ++i)
            next += whole[i] == part[next] ? 1 : 0;
        return next == part.size();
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

void ompl_ip::TrustRegionSolver::Sequence::prepareProblem()
{
    const unsigned int n = trajectory_.configurationSize(), T = trajectory_.steps();
    const double inf = std::numeric_limits<double>::infinity();
    // The region: positions within r, rotations within r / L, around the centre.
    Eigen::VectorXd radius(n);
    radius.head(d_).setConstant(sequence_ ? radius_ : inf);
    radius.tail(n - d_).setConstant(sequence_ ? radius_ / scale_ : inf);
    const Eigen::VectorXd centre = Eigen::Map<const Eigen::VectorXd>(trajectory_.configurations().data() + n, T * n);
    const Eigen::VectorXd r = radius.replicate(T, 1);
    MotionProblemSettings settings = solver_.settings_;
    settings.meshWitnesses = centreWitnesses_;
    if (linearized_)
    {
        // The mesh model's rows are FCL's witnesses at the centre, linearized there: a new NLP when they change.
        settings.collisionReach = reach();
        if (rebuild_ || !nlp_)
        {
            nlp_ = buildMotionProblem(solver_.scene_, trajectory_, settings, solver_.goal_);
            ++total_.nlpBuilds;
            rebuild_ = false;
        }
        nlp_->recentre(trajectory_, centre - r, centre + r);
        return;
    }
    // The sphere model: one NLP with the rows of the obstacles within the first round's reach, moved to each
    // round's region (recentre()), the rows beyond a round's reach left out as free rows (setActiveRows()); built
    // again only when a round's reach has rows the NLP lacks. Rows that take part while beyond reach, inactive as
    // they are, change Ipopt's path (Twistycool: 375 iterations with every row, 76 without), and rows left out
    // still cost their evaluation and their place in MUMPS's factorization (cartesian_maze with every step's rows:
    // 134 ms instead of 82; with the rows of 1.5 times the reach, 103 ms), so the NLP has no rows beyond the reach
    // it was built for.
    settings.collisionReach = sequence_ ? reach() : inf;
    std::vector<std::uint64_t> near = collisionRowKeys(solver_.scene_, trajectory_, settings);
    if (!nlp_ || !isSubsequence(near, collisionKeys_))
    {
        nlp_ = buildMotionProblem(solver_.scene_, trajectory_, settings, solver_.goal_);
        ++total_.nlpBuilds;
        collisionKeys_ = near;
        for (const auto &[name, first, count] : nlp_->constraintBlocks())
            if (name == "collision")
                collisionFirstRow_ = first;
    }
    nlp_->recentre(trajectory_, centre - r, centre + r);
    if (near.size() == collisionKeys_.size())
    {
        nlp_->setActiveRows({});
        return;
    }
    // The round's rows are a subsequence of the NLP's.
    std::vector<bool> active(nlp_->constraintCount(), true);
    std::size_t next = 0;
    for (std::size_t row = 0; row < collisionKeys_.size(); ++row)
    {
        const bool within = next < near.size() && near[next] == collisionKeys_[row];
        next += within ? 1 : 0;
        active[collisionFirstRow_ + row] = within;
    }
    nlp_->setActiveRows(active);
}

ompl_ip::TrajectoryOptimizer::Budget ompl_ip::TrustRegionSolver::Sequence::prepareRound(IpoptOptions &options,
                                                                                        Multipliers &warm,
                                                                                        bool &warmStart)
{
    options = solver_.options_;
    // A round continues the last one unless the rounds have stopped restoring feasibility (infeasible, and the
    // violation not halved by the last round): the small barrier then cannot get out, so the round starts the
    // homotopy again (cold, with the cold round budget).
    const bool restoring =
        previousViolation_ <= trustRegion_.warmViolation || previousViolation_ <= 0.5 * violationBefore_;
    warmStart = trustRegion_.warmStart && previous_.lower.size() == nlp_->variableCount() && restoring;
    if (warmStart)
    {
        // The barrier continues where the last round left it: its homotopy is what keeps the iterates off the
        // walls' bad local minima, so a warm round neither restarts it nor skips it.
        const double mu = std::max(barrier_, trustRegion_.warmMuInit);
        warm = warmMultipliers(*nlp_, nlp_->rowKeys(), previous_, previousKeys_, mu);
        options.numericOptions.emplace("mu_init", mu);
        // How far the warm iterate is pushed off its bounds and the multipliers off zero (warmPush): near enough
        // to keep the last round's point. Larger pushes shorten the first Newton steps' cut by the
        // fraction-to-the-boundary rule on some scenes and lose others (benchmarks/README.md).
        const double push = trustRegion_.warmPush;
        for (const char *key : {"warm_start_bound_push", "warm_start_bound_frac", "warm_start_slack_bound_push",
                                "warm_start_slack_bound_frac", "warm_start_mult_bound_push"})
            options.numericOptions.emplace(key, push);
    }
    if (!sequence_ || polish_)
        return TrajectoryOptimizer::Budget();
    // A round only has to get across its region: a few iterations, then re-centre. A cold round (the first, or a
    // restart out of rounds that stopped restoring feasibility) runs a barrier homotopy, and every cold round gets
    // twice the budget of the one before, so that a trap the barrier needs long to leave is left.
    const int cold = trustRegion_.coldRoundIterations << (trustRegion_.warmStart ? std::min(coldRounds_, 4) : 0);
    const int roundBudget = warmStart ? trustRegion_.roundIterations : cold;
    if (!warmStart)
        ++coldRounds_;
    if (!trustRegion_.warmStart || trustRegion_.interiorFraction <= 0.0)
    {
        options.maxIterations = std::min(options.maxIterations, roundBudget);
        if (trustRegion_.warmStart)  // loose inside the sequence, as a polish ends it
            options.tolerance = std::max(options.tolerance, trustRegion_.innerTolerance);
        return TrajectoryOptimizer::Budget();
    }
    // The round's budget ends it only while it travels (or is infeasible); converging inside its region, it goes
    // on to the full tolerance and is the last round. Ipopt's own primal infeasibility counts the slacks' gap too;
    // the NLP's is the rows' violation.
    const double inside = trustRegion_.interiorFraction * radius_, edge = 0.95 * radius_;
    const double violationLimit = trustRegion_.warmViolation;
    const int edgeLimit = trustRegion_.edgeIterations;
    TrajectoryNlp &nlp = *nlp_;
    const Trajectory &centre = trajectory_;
    // atEdge: iterations in a row the round's iterate has been feasible at its region's edge.
    return [&nlp, &centre, atEdge = 0, roundBudget, inside, edge, edgeLimit, violationLimit, scale = scale_, d = d_](
               unsigned int iteration, double /*violation*/) mutable
    {
        if (iteration < static_cast<unsigned int>(roundBudget))
        {
            // At the region's edge and feasible for edgeLimit iterations in a row: the region has been crossed;
            // re-centring goes on faster than iterating against the box.
            if (edgeLimit <= 0 || iteration == 0)
                return true;
            const bool crossed = nlp.constraintViolation() <= violationLimit &&
                                 distanceMoved(centre, nlp.trajectory(), d, scale) >= edge;
            atEdge = crossed ? atEdge + 1 : 0;
            return atEdge < edgeLimit;
        }
        if (nlp.constraintViolation() > violationLimit)
            return false;
        return distanceMoved(centre, nlp.trajectory(), d, scale) < inside;
    };
}

void ompl_ip::TrustRegionSolver::Sequence::accumulate(OptimizationResult &&round, bool warmStart, double build)
{
    ++rounds_;
    const unsigned int iterations = total_.iterations + round.iterations;
    const double time = total_.time + round.time, evaluation = total_.evaluationTime + round.evaluationTime,
                 linear = total_.linearSolverTime + round.linearSolverTime, built = total_.buildTime + build;
    const unsigned int builds = total_.nlpBuilds;
    previous_ = std::move(round.multipliers);
    barrier_ = round.barrier;
    violationBefore_ = warmStart ? previousViolation_ : std::numeric_limits<double>::infinity();
    previousViolation_ = round.constraintViolation;
    previousKeys_ = nlp_->rowKeys();
    total_ = std::move(round);
    total_.iterations = iterations;
    total_.time = time;
    total_.evaluationTime = evaluation;
    total_.linearSolverTime = linear;
    total_.buildTime = built;
    total_.nlpBuilds = builds;
}

bool ompl_ip::TrustRegionSolver::Sequence::meshRoundAccepted(const Trajectory &result, double moved)
{
    auto witnesses = witnessesAt(result, &trajectory_, centreWitnesses_.get());
    const double violation = meshViolation(*witnesses, result);
    const bool accepted =
        violation <= meshTolerance_ || (centreViolation_ > meshTolerance_ && violation < 0.9 * centreViolation_);
    OMPL_DEBUG("TrustRegionSolver: round %u (radius %g) moved %g; FCL's distances fall short by %g (%s)", rounds_,
               radius_, moved, violation, accepted ? "accepted" : "undone");
    if (!accepted)
    {
        // The centre stays; the next round starts cold in half the region.
        total_.objective = centreObjective_;
        total_.constraintViolation = centreViolation_ <= meshTolerance_ ? 0.0 : centreViolation_;
        previous_ = Multipliers();
        radius_ *= 0.5;
        rebuild_ = true;  // the rows within the smaller reach
        return false;
    }
    centreWitnesses_ = std::move(witnesses);
    centreViolation_ = violation;
    centreObjective_ = total_.objective;
    total_.constraintViolation = violation <= meshTolerance_ ? 0.0 : violation;
    rebuild_ = true;  // linearized at the new centre
    return true;
}

ompl_ip::OptimizationResult ompl_ip::TrustRegionSolver::Sequence::run()
{
    // FCL's witnesses at the centre, the rows of the next round.
    if (linearized_ && ptc_())
    {
        total_.status = OptimizationStatus::STOPPED;  // FCL's witnesses are not interruptible: none past the limit
        return total_;
    }
    if (linearized_)
    {
        centreWitnesses_ = witnessesAt(trajectory_, nullptr, nullptr);
        centreViolation_ = meshViolation(*centreWitnesses_, trajectory_);
    }
    const double tolerance = solver_.options_.tolerance, constraintTolerance = solver_.options_.constraintTolerance;
    while (!ptc_())
    {
        if (anchor_)
            anchor_(trajectory_);
        const auto buildBegin = std::chrono::steady_clock::now();
        prepareProblem();
        const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - buildBegin).count();
        IpoptOptions options;
        Multipliers warm;
        bool warmStart = false;
        const TrajectoryOptimizer::Budget budget = prepareRound(options, warm, warmStart);
        OptimizationResult round =
            TrajectoryOptimizer::optimize(*nlp_, ptc_, options, progress_, warmStart ? &warm : nullptr, budget);
        const unsigned int roundIterations = round.iterations;
        accumulate(std::move(round), warmStart, build);
        Trajectory result = nlp_->trajectory();
        // How far the result moved from the centre of its region (positions; rotations times the lever arm).
        const double moved = distanceMoved(trajectory_, result, d_, scale_);
        if (linearized_ && ptc_())
        {
            // Out of time: FCL's check of the round would run past the limit; the centre is the answer.
            total_.objective = centreObjective_;
            total_.constraintViolation = centreViolation_ <= meshTolerance_ ? 0.0 : centreViolation_;
            break;
        }
        if (linearized_ && total_.status != OptimizationStatus::STOPPED &&
            total_.status != OptimizationStatus::FAILED && !meshRoundAccepted(result, moved))
        {
            if (polish_ || radius_ < smallestRadius_)
                break;
            continue;
        }
        result.rebase();
        trajectory_ = result;
        if (accept_ && sequence_ && total_.constraintViolation <= constraintTolerance)
            feasibleEnds_.push_back({total_.objective, total_.constraintViolation, trajectory_});
        OMPL_DEBUG(
            "TrustRegionSolver: round %u (radius %g, %s, %u rows): %s after %u iterations, moved %g, "
            "objective %g, violation %g (ipopt %d)",
            rounds_, radius_, warmStart ? "warm" : "cold", nlp_->constraintCount(), toString(total_.status),
            roundIterations, moved, total_.objective, total_.constraintViolation, total_.ipoptStatus);
        if (!sequence_ || polish_ || total_.status == OptimizationStatus::STOPPED ||
            total_.status == OptimizationStatus::FAILED)
            break;
        const bool converged = endsAtUsableIterate(total_.status);
        const bool feasible = total_.constraintViolation <= constraintTolerance;
        // Done when a round converged inside its region; a round that could not reach the goal (infeasible or out
        // of iterations) within its region continues from where it got, while it still gets somewhere. The last
        // round is a polish to the full tolerance, with the whole iteration budget, when the rounds stopped at a
        // loose tolerance or, feasible, on a round's iteration limit.
        if ((converged && moved < 0.9 * radius_) || moved < 0.1 * radius_)
        {
            const bool loose = converged && options.tolerance > tolerance;
            const bool unfinished = !converged && feasible && total_.status == OptimizationStatus::ITERATION_LIMIT;
            if (!trustRegion_.warmStart || !(loose || unfinished))
                break;
            polish_ = true;
            continue;
        }
        // A round that went to the edge of its region and still got somewhere: the linearization held that far, so
        // the next region is larger (as TrajOpt's trust region expands after a successful step), up to a limit.
        if (moved >= 0.9 * radius_ && total_.status != OptimizationStatus::INFEASIBLE)
        {
            radius_ = std::min(trustRegion_.growth * radius_, largestRadius_);
            rebuild_ = rebuild_ || linearized_;
        }
    }
    fallBack();
    total_.multipliers = Multipliers();
    total_.rounds = rounds_;
    return total_;
}

void ompl_ip::TrustRegionSolver::Sequence::fallBack()
{
    // Linearized rows keep their margin at the steps and halfway between them only: the sequence's end may still
    // clip an obstacle between, where a feasible round end before it did not.
    const bool lost = total_.status == OptimizationStatus::STOPPED || total_.status == OptimizationStatus::FAILED ||
                      total_.constraintViolation > solver_.options_.constraintTolerance ||
                      (linearized_ && accept_ && !feasibleEnds_.empty() && !accept_(trajectory_));
    if (!accept_ || !lost || feasibleEnds_.empty())
        return;
    std::stable_sort(feasibleEnds_.begin(), feasibleEnds_.end(),
                     [](const FeasibleEnd &a, const FeasibleEnd &b) { return a.objective < b.objective; });
    // Past the time limit, only the best: each check costs a PathAcceptance of the whole path.
    const std::size_t checks = ptc_() ? 1 : kFallbackChecks;
    for (std::size_t i = 0; i < feasibleEnds_.size() && i < checks; ++i)
        if (accept_(feasibleEnds_[i].trajectory))
        {
            OMPL_DEBUG(
                "TrustRegionSolver: the sequence ended %s (violation %g); returning a feasible round end "
                "(objective %g)",
                toString(total_.status), total_.constraintViolation, feasibleEnds_[i].objective);
            trajectory_ = feasibleEnds_[i].trajectory;
            total_.status = OptimizationStatus::FEASIBLE;
            total_.objective = feasibleEnds_[i].objective;
            total_.constraintViolation = feasibleEnds_[i].violation;
            total_.fellBack = true;
            return;
        }
}
