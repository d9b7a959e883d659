// Private to the library: one TrustRegionSolver::solve()'s sequence of rounds (TrustRegionSequence.cpp).
#ifndef OMPL_IP_OPTIMIZATION_TRUST_REGION_SEQUENCE_
#define OMPL_IP_OPTIMIZATION_TRUST_REGION_SEQUENCE_

#include "ompl_ip/optimization/TrustRegionSolver.h"
#include "ompl_ip/optimization/constraints/MeshClearanceConstraint.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

/** The state of one solve() between its rounds, and the steps of a round. */
class ompl_ip::TrustRegionSolver::Sequence
{
public:
    Sequence(const TrustRegionSolver &solver, Trajectory &trajectory,
             const ompl::base::PlannerTerminationCondition &ptc, const TrajectoryOptimizer::Progress &progress,
             const Anchor &anchor, const Accept &accept)
        : solver_(solver),
          trustRegion_(solver.trustRegion_),
          trajectory_(trajectory),
          ptc_(ptc),
          progress_(progress),
          anchor_(anchor),
          accept_(accept),
          d_(solver.scene_->dimension()),
          scale_(solver.settings_.rotationScale > 0.0 ? solver.settings_.rotationScale
                                                      : std::max(solver.scene_->robot().leverArm(), 1e-3))
    {
        radius_ = solver.firstRadius(trajectory);
        sequence_ = radius_ > 0.0;
        largestRadius_ = trustRegion_.growthLimit * radius_;
        smallestRadius_ = radius_ / 64.0;
        // Rows linearized at FCL's witnesses (MeshClearanceConstraint) are a model only near their centre: a round's
        // end is accepted when FCL's own distances keep half the margin there (or, from an infeasible centre, when
        // they fall short by less than before), and otherwise the round is undone and the region halved, as
        // TrajOpt's trust region shrinks after a step its model mispredicted.
        linearized_ = sequence_ && solver.settings_.meshClearance != nullptr;
        meshTolerance_ = 0.5 * solver.settings_.margin;
    }

    OptimizationResult run();

private:
    using Witnesses = std::vector<ClearanceWitness>;

    /** The largest margin of any step. */
    double largestMargin() const
    {
        const auto &margins = solver_.settings_.stepMargins;
        return margins.empty() ? solver_.settings_.margin : *std::max_element(margins.begin(), margins.end());
    }

    /** How far a keypoint can move inside the region. */
    double reach() const { return TrustRegionSolver::reach(radius_); }

    /** FCL's witnesses at \e at; asked only where a patch can have come within the next round's reach since
        \e known was asked at \e centre (the lower bound of the rest is their distance). */
    std::shared_ptr<const Witnesses> witnessesAt(const Trajectory &at, const Trajectory *centre,
                                                 const Witnesses *known) const
    {
        const MeshClearance &clearance = *solver_.settings_.meshClearance;
        const bool halfway = solver_.settings_.collisionSampling != CollisionSampling::STEPS;
        const TrajectoryEvaluation evaluation(solver_.scene_->robot(), at);
        if (!centre || !known || centre->steps() != at.steps())
            return std::make_shared<const Witnesses>(
                MeshClearanceConstraint::witnesses(clearance, evaluation, halfway));
        const double grownReach = trustRegion_.growth * reach() + largestMargin();
        return std::make_shared<const Witnesses>(
            MeshClearanceConstraint::witnesses(clearance, evaluation, halfway, *known,
                                               TrajectoryEvaluation(solver_.scene_->robot(), *centre), grownReach));
    }

    /** How far FCL's distances at \e witnesses fall short of the margins. */
    double meshViolation(const Witnesses &witnesses, const Trajectory &at) const
    {
        return MeshClearanceConstraint::meshViolation(witnesses, at.steps(),
                                                      solver_.settings_.meshClearance->patchCount(),
                                                      solver_.settings_.margin, solver_.settings_.stepMargins);
    }

    /** The NLP of this round, from the (anchored) centre: the one of the sequence moved to the round's region, or
        for the mesh model a new one on the centre's witnesses. */
    void prepareProblem();

    /** The iteration budget and Ipopt's options of this round (warm or cold), and its warm start. */
    TrajectoryOptimizer::Budget prepareRound(IpoptOptions &options, Multipliers &warm, bool &warmStart);

    /** Adds \e round to the sequence's totals. */
    void accumulate(OptimizationResult &&round, bool warmStart, double build);

    /** The mesh model's check of a round's end by FCL: false when the round is undone (the region halved). */
    bool meshRoundAccepted(const Trajectory &result, double moved);

    /** After the last round: a kept feasible round end when the sequence ended worse. */
    void fallBack();

    const TrustRegionSolver &solver_;
    const TrustRegionSettings &trustRegion_;
    Trajectory &trajectory_;
    const ompl::base::PlannerTerminationCondition &ptc_;
    const TrajectoryOptimizer::Progress &progress_;
    const Anchor &anchor_;
    const Accept &accept_;
    const unsigned int d_;
    const double scale_;
    double radius_{0.0}, largestRadius_{0.0}, smallestRadius_{0.0}, meshTolerance_{0.0};
    bool sequence_{false}, linearized_{false};

    std::unique_ptr<TrajectoryNlp> nlp_;
    OptimizationResult total_;
    unsigned int rounds_{0};

    /** A feasible round end, for when the sequence ends worse than one of them. */
    struct FeasibleEnd
    {
        double objective, violation;
        Trajectory trajectory;
    };
    std::vector<FeasibleEnd> feasibleEnds_;

    std::shared_ptr<const Witnesses> centreWitnesses_;  //!< FCL's witnesses at the centre: the next round's rows
    double centreViolation_{0.0}, centreObjective_{0.0};
    bool rebuild_{true};                        //!< the mesh model's witnesses changed: its rows must be built again
    std::vector<std::uint64_t> collisionKeys_;  //!< the sphere model's collision rows in nlp_
    std::size_t collisionFirstRow_{0};          //!< the first of them in nlp_

    Multipliers previous_;
    std::vector<std::uint64_t> previousKeys_;
    double barrier_{0.0}, previousViolation_{0.0};
    double violationBefore_{std::numeric_limits<double>::infinity()};  //!< the round before the last one's
    int coldRounds_{0};                                                //!< cold rounds so far
    bool polish_{false};  //!< the last round: converged loosely inside its region, now to the full tolerance
};

#endif
