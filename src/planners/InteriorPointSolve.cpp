// InteriorPoint's solve: reading the goal, the solve loop, and what it does with a path the checker rejects.

#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geodesic/HeatMethodDistance.h"
#include "ompl_ip/optimization/TrustRegionSolver.h"
#include "ompl_ip/optimization/constraints/MeshClearanceConstraint.h"
#include "ompl_ip/planners/KeypointGoal.h"
#include "ompl_ip/planners/PathPlannerData.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::optional<ob::PlannerStatus> ompl_ip::InteriorPoint::readGoal(const ob::State *start, MotionGoal &goal,
                                                                  Eigen::Isometry3d &goalPose)
{
    const unsigned int d = scene_->dimension();
    const ob::Goal *g = pdef_->getGoal().get();
    if (const auto *keypoint = dynamic_cast<const KeypointGoal *>(g))
    {
        goal.type = MotionGoal::Type::KEYPOINT;
        goal.point = keypoint->target();
        // Aim the initial trajectory at the start's orientation with the end effector on the target.
        goalPose = rigid_body::stateToPose(start, d);
        goalPose.translation() +=
            goal.point - goalPose * scene_->robot().keypoints()[scene_->robot().endEffector()].position;
        return std::nullopt;
    }
    const ob::State *goalState = nullptr;
    if (const auto *state = dynamic_cast<const ob::GoalState *>(g))
        goalState = state->getState();
    else if (dynamic_cast<const ob::GoalSampleableRegion *>(g))
        goalState = pis_.nextGoal();
    else
    {
        OMPL_ERROR("%s: unsupported goal type (GoalState, KeypointGoal or a GoalSampleableRegion)", getName().c_str());
        return ob::PlannerStatus(ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
    }
    if (!goalState || !si_->isValid(goalState))
    {
        OMPL_ERROR("%s: the goal state is invalid", getName().c_str());
        return ob::PlannerStatus(ob::PlannerStatus::INVALID_GOAL);
    }
    goal.type = MotionGoal::Type::POSE;
    goalPose = goal.pose = rigid_body::stateToPose(goalState, d);
    return std::nullopt;
}

ompl_ip::OptimizationResult ompl_ip::InteriorPoint::optimizeTrajectory(Trajectory &trajectory,
                                                                       const MotionProblemSettings &settings,
                                                                       const MotionGoal &goal,
                                                                       const ob::PlannerTerminationCondition &ptc,
                                                                       const TrustRegionSolver::Anchor &anchor,
                                                                       const TrustRegionSolver::Accept &accept)
{
    const auto progress = [this](unsigned int, double, double violation)
    {
        ++iterations_;
        constraintViolation_ = violation;
    };
    const TrustRegionSolver solver(scene_, settings, goal, ipopt_, scaledTrustRegion());
    OptimizationResult result = solver.solve(trajectory, ptc, progress, anchor, accept);
    rounds_ += result.rounds;
    return result;
}

bool ompl_ip::InteriorPoint::pathIsValid(const og::PathGeometric &path, std::string &reason) const
{
    if (!acceptance_)
        throw Exception(getName() + ": pathIsValid() needs setup()");
    const PathCheck check = acceptance_->check(path);
    reason = check.reason;
    return check.accepted;
}

double ompl_ip::InteriorPoint::coverBlockedFraction(const Trajectory &trajectory, double margin) const
{
    const TrajectoryEvaluation evaluation(scene_->robot(), trajectory);
    unsigned int blocked = 0;
    for (unsigned int t = 0; t <= trajectory.steps(); ++t)
        blocked += scene_->keypointClearance(MeshClearanceConstraint::pose(evaluation, t)) < margin ? 1 : 0;
    return static_cast<double>(blocked) / (trajectory.steps() + 1);
}

bool ompl_ip::InteriorPoint::adaptToChecker(const og::PathGeometric &path, const PathCheck &check,
                                            MotionProblemSettings &settings, bool &warned) const
{
    const bool motion = check.defect == PathCheck::Defect::MOTION;
    // The mesh model keeps its margin at the steps and halfway between them: a motion it lets clip an obstacle
    // between those is what a larger margin there fixes. The sphere model disagreeing with the checker at a place
    // it finds blocked itself is no case for a larger margin.
    if ((!motion && check.defect != PathCheck::Defect::STATE) || path.getStateCount() < 2 ||
        (!settings.meshClearance && !acceptance_->modelAccepts(path)))
        return false;
    const std::size_t T = path.getStateCount() - 1;
    if (settings.stepMargins.size() != T + 1)
        settings.stepMargins.assign(T + 1, settings.margin);
    // The stretch: the rejected state or segment and a step either side.
    const std::size_t first = check.index > 0 ? check.index - 1 : 0, last = std::min(T, check.index + (motion ? 2 : 1));
    const double cap = kMaxAdaptedMargin * lengthUnit();
    double raised = 0.0;
    for (std::size_t t = first; t <= last; ++t)
    {
        const double margin = std::min(cap, 2.0 * std::max(settings.stepMargins[t], settings.margin));
        if (margin > settings.stepMargins[t])
        {
            settings.stepMargins[t] = margin;
            raised = std::max(raised, margin);
        }
    }
    ob::ScopedState<> where(si_);
    acceptance_->stateAlong(path, check.index, motion ? check.invalidFraction : 0.0, where.get());
    const double clearance = acceptance_->modelClearance(where.get());
    const std::string what = motion ? "motion " + std::to_string(check.index) + "-" + std::to_string(check.index + 1)
                                    : "state " + std::to_string(check.index);
    const std::string action = raised > 0.0 ? "solving again with the margin at steps " + std::to_string(first) + "-" +
                                                  std::to_string(last) + " raised to " + std::to_string(raised)
                                            : "the margin there is at its cap (" + std::to_string(cap) + ")";
    // With ompl_ip's own checker the two differ only by its safety margin (MotionChecking::Certified): no news.
    if (!warned && !acceptance_->checkerIsOurs())
        OMPL_WARN(
            "%s: the optimizer's model (the scene) finds its path free, but the SpaceInformation's validity "
            "checker rejects %s of %zu (the model's clearance there: %g): the scene does not fit the checker's "
            "robot or world; %s (further disagreements in this solve at debug level)",
            getName().c_str(), what.c_str(), T, clearance, action.c_str());
    else
        OMPL_DEBUG("%s: the checker rejects %s (the model's clearance %g); %s", getName().c_str(), what.c_str(),
                   clearance, action.c_str());
    warned = true;
    return raised > 0.0;
}

namespace
{
    /** Keeps the goal where the optimizer needs it: the last chart on the goal orientation (SE(3)), the goal angle
        at the trajectory's winding (SE(2), written into \e goal). */
    void anchorToGoal(ompl_ip::Trajectory &trajectory, ompl_ip::MotionGoal &goal, const Eigen::Isometry3d &goalPose,
                      unsigned int d)
    {
        if (goal.type != ompl_ip::MotionGoal::Type::POSE)
            return;
        const unsigned int T = trajectory.steps();
        if (d == 3)
        {
            trajectory.references()[T] = goalPose.linear();
            trajectory.configurations().col(T).tail<3>().setZero();
        }
        else  // the goal yaw at the trajectory's winding, exactly
        {
            const double yaw = ompl_ip::rigid_body::yaw(goalPose), last = trajectory.configurations()(2, T);
            goal.angle = yaw + 2.0 * M_PI * std::round((last - yaw) / (2.0 * M_PI));
            trajectory.configurations()(2, T) = goal.angle;
        }
    }

    /** \e settings with swept rows relaxed, for \e relax, to rows at the steps and midpoints: the swept rows'
        barrier keeps every iterate off every wall along the whole motion, and an elongated body that must turn
        inside a passage (wall_hole_L's L) can get stuck on that where the relaxation reaches a path the independent
        check accepts (InteriorPoint::nextStart() says when). */
    ompl_ip::MotionProblemSettings relaxedIf(const ompl_ip::MotionProblemSettings &settings, bool relax)
    {
        ompl_ip::MotionProblemSettings s = settings;
        if (settings.collisionSampling == ompl_ip::CollisionSampling::SWEPT && relax)
            s.collisionSampling = ompl_ip::CollisionSampling::MIDPOINTS;
        return s;
    }

    /** The margins raised where the checker disagreed with the model, for \e steps steps: each new step the larger
        of its old neighbours' (empty stays empty). */
    std::vector<double> resampledMargins(const std::vector<double> &old, unsigned int steps)
    {
        if (old.empty())
            return old;
        std::vector<double> margins(steps + 1);
        const double ratio = static_cast<double>(old.size() - 1) / steps;
        for (unsigned int t = 0; t <= steps; ++t)
        {
            const double at = t * ratio;
            margins[t] = std::max(old[static_cast<std::size_t>(std::floor(at))],
                                  old[std::min(old.size() - 1, static_cast<std::size_t>(std::ceil(at)))]);
        }
        return margins;
    }
}  // namespace

ompl_ip::InteriorPoint::Candidate ompl_ip::InteriorPoint::examine(const Trajectory &result, const MotionGoal &goal,
                                                                  const Eigen::Isometry3d &goalPose) const
{
    Candidate c{result.toPath(si_), false, 0.0, PathCheck()};
    if (goal.type == MotionGoal::Type::POSE)  // end exactly at the goal state OMPL asked for
        rigid_body::poseToState(goalPose, c.path.getState(c.path.getStateCount() - 1), scene_->dimension());
    c.reached = pdef_->getGoal()->isSatisfied(c.path.getState(c.path.getStateCount() - 1), &c.distance);
    c.acceptance = acceptance_->check(c.path);
    return c;
}

std::optional<ob::PlannerStatus> ompl_ip::InteriorPoint::solveSettings(const ob::PlannerTerminationCondition &ptc,
                                                                       const MotionGoal &goal,
                                                                       const Eigen::Isometry3d &goalPose,
                                                                       MotionProblemSettings &settings)
{
    settings = scaledSettings();
    if (scene_->meshes().robot && collisionModel_ != "spheres")
    {
        if (!meshClearance_)
            meshClearance_ = std::make_shared<MeshClearance>(scene_, meshPatches_);
        settings.meshClearance = meshClearance_;
    }
    settings.posturalPose = goalPose;  // the goal state, or for a keypoint goal the start's orientation there
    if (!needsGeodesicField())
        return std::nullopt;
    // The geodesic field, towards the end effector's goal.
    const Eigen::Vector3d &effector = scene_->robot().keypoints()[scene_->robot().endEffector()].position;
    const Eigen::Vector3d target =
        goal.type == MotionGoal::Type::POSE ? Eigen::Vector3d(goalPose * effector) : goal.point;
    try
    {
        settings.field = geodesicField(target, [&ptc] { return ptc(); });
    }
    catch (const Interrupted &)
    {
        return ob::PlannerStatus::TIMEOUT;
    }
    catch (const ompl::Exception &e)
    {
        OMPL_ERROR("%s: no geodesic field to the goal: %s", getName().c_str(), e.what());
        return ob::PlannerStatus::INVALID_GOAL;
    }
    return std::nullopt;
}

ompl_ip::Trajectory ompl_ip::InteriorPoint::firstSolveTrajectory(const Eigen::Isometry3d &start,
                                                                 const Eigen::Isometry3d &goalPose,
                                                                 const MotionGoal &goal,
                                                                 MotionProblemSettings &settings,
                                                                 std::vector<Trajectory> &alternatives)
{
    const unsigned int d = scene_->dimension();
    // Automatic: the sphere cover, unless it penetrates the world along much of a spatial path given (it blocks the
    // passage the path passes). In the plane the cover's trust-region rounds push it out of the few states where
    // it blocks OMPL.app's reference paths, faster than the mesh model (benchmarks/README.md).
    // On the mesh model the path given keeps its vertices as steps: its rows are exact on the path, and no step or
    // halfway pose cuts one of its corners.
    std::optional<Trajectory> kept;
    if (settings.meshClearance && initialPath_)
        kept = Trajectory::fromPath(*initialPath_, d, stepsAlong(*initialPath_, true), true);
    if (settings.meshClearance && collisionModel_ == "auto")
    {
        const double blocked = kept && d == 3 ? coverBlockedFraction(*kept, 0.0) : 0.0;
        OMPL_DEBUG("%s: the sphere cover penetrates the world at %.1f %% of the steps of the path given: the %s model",
                   getName().c_str(), 100.0 * blocked, blocked > kCoverBlockedFraction ? "mesh" : "sphere");
        if (blocked <= kCoverBlockedFraction)
            settings.meshClearance = nullptr;
    }
    Trajectory trajectory = settings.meshClearance && kept ? *std::move(kept)
                            : initialPath_ ? Trajectory::fromPath(*initialPath_, d, stepsAlong(*initialPath_))
                                           : initialTrajectory(start, goalPose, goal, false, &alternatives);
    return trajectory;
}

void ompl_ip::InteriorPoint::fitMarginToPath(const Trajectory &trajectory, MotionProblemSettings &settings) const
{
    // The margin fits the passages of the path to refine: at most half its smallest clearance on the real geometry
    // (the default margin of a robot 395 across is 3.95; alpha-1.5's passage keeps 0.26).
    double clearance = std::numeric_limits<double>::infinity();
    std::size_t where = 0;
    const std::vector<ClearanceWitness> witnesses =
        MeshClearanceConstraint::witnesses(*settings.meshClearance, TrajectoryEvaluation(scene_->robot(), trajectory),
                                           settings.collisionSampling != CollisionSampling::STEPS);
    for (std::size_t i = 0; i < witnesses.size(); ++i)
        if (witnesses[i].distance < clearance)
        {
            clearance = witnesses[i].distance;
            where = i / settings.meshClearance->patchCount();
        }
    const double margin = std::max(kSmallestMargin * lengthUnit(), std::min(settings.margin, 0.5 * clearance));
    if (margin < settings.margin)
        OMPL_DEBUG("%s: margin %g (the initial path keeps %g, least at %s %zu of %u)", getName().c_str(), margin,
                   clearance, where < trajectory.steps() ? "step" : "halfway pose",
                   where < trajectory.steps() ? where + 1 : where - trajectory.steps() + 1, trajectory.steps());
    settings.margin = margin;
}

std::optional<ompl_ip::Trajectory> ompl_ip::InteriorPoint::refinedAfterRejection(const Trajectory &result,
                                                                                 const Candidate &candidate,
                                                                                 bool converged,
                                                                                 MotionProblemSettings &settings,
                                                                                 bool &warned) const
{
    const unsigned int d = scene_->dimension();
    if (settings.meshClearance && result.steps() < maxTimeSteps_)
    {
        // The mesh model's rows hold at the steps and halfway between them only: where the checker finds the path
        // clipping between those, the steps are too long for the passage. Twice the steps, from the path given
        // (valid, where the result is not) or else from the result.
        const unsigned int steps =
            std::max(std::min(2 * result.steps(), maxTimeSteps_),
                     initialPath_ ? static_cast<unsigned int>(initialPath_->getStateCount() - 1) : 0u);
        Trajectory more = initialPath_ ? Trajectory::fromPath(*initialPath_, d, steps, true) : result.resampled(steps);
        settings.stepMargins = resampledMargins(settings.stepMargins, more.steps());
        return more;
    }
    // The checker's robot does not fit the model at this stretch: the same trajectory, a larger margin there.
    if (adaptToChecker(candidate.path, candidate.acceptance, settings, warned))
        return result;
    // The optimum clips an obstacle between steps: refine the same trajectory rather than report it.
    if (converged && result.steps() < maxTimeSteps_)
    {
        Trajectory more = result.resampled(std::min(2 * result.steps(), maxTimeSteps_));
        settings.stepMargins = resampledMargins(settings.stepMargins, more.steps());
        return more;
    }
    return std::nullopt;
}

ompl_ip::Trajectory ompl_ip::InteriorPoint::nextStart(Restarts &restarts, const Eigen::Isometry3d &startPose,
                                                      const Eigen::Isometry3d &goalPose, const MotionGoal &goal,
                                                      const MotionProblemSettings &settings)
{
    // The first restart is the swept rows' relaxation from the first trajectory; then the flow's other candidates
    // and other routes, then random perturbations. Every other restart is relaxed (OMPL.app's Barriers is solved
    // from its first other route, relaxed, at twice the steps).
    ++restarts.count;
    restarts.relaxed = restarts.count % 2 == 1;
    if (restarts.count == 1 && settings.collisionSampling == CollisionSampling::SWEPT)
        return restarts.first;
    if (restarts.nextAlternative < restarts.alternatives.size())
        return restarts.alternatives[restarts.nextAlternative++];
    if (std::optional<Trajectory> other = anotherRoute(restarts.routes, startPose, goalPose, settings.field))
        return *std::move(other);
    return initialTrajectory(startPose, goalPose, goal, true);
}

ob::PlannerStatus ompl_ip::InteriorPoint::solve(const ob::PlannerTerminationCondition &ptc)
{
    checkValidity();
    const ob::State *start = pis_.nextStart();
    if (!start || !si_->isValid(start))
    {
        OMPL_ERROR("%s: no valid start state", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    const unsigned int d = scene_->dimension();
    const Eigen::Isometry3d startPose = rigid_body::stateToPose(start, d);
    MotionGoal goal;
    Eigen::Isometry3d goalPose;
    if (auto status = readGoal(start, goal, goalPose))
        return *status;
    if (!rng_)
        rng_ = randomSeed_ ? std::make_unique<ompl::RNG>(randomSeed_) : std::make_unique<ompl::RNG>();
    bestPath_.reset();
    bestCost_ = std::numeric_limits<double>::infinity();
    solves_ = 0;
    rounds_ = 0;
    iterations_ = 0;
    breakdown_ = TimeBreakdown();
    std::optional<og::PathGeometric> approximate;
    double approximateDistance = std::numeric_limits<double>::infinity();
    const auto anchor = [&](Trajectory &trajectory) { anchorToGoal(trajectory, goal, goalPose, d); };
    MotionProblemSettings settings;
    if (auto status = solveSettings(ptc, goal, goalPose, settings))
        return *status;
    std::vector<Trajectory> alternatives;  // the flow's other candidates, solved before random restarts
    Trajectory trajectory = firstSolveTrajectory(startPose, goalPose, goal, settings, alternatives);
    anchor(trajectory);
    if (settings.meshClearance && ptc())
        return ob::PlannerStatus::TIMEOUT;  // FCL's witnesses below are not interruptible
    if (settings.meshClearance && initialPath_)
        fitMarginToPath(trajectory, settings);
    const auto accept = [&](const Trajectory &result)
    {
        const Candidate c = examine(result, goal, goalPose);
        return c.reached && c.acceptance.accepted;
    };

    Restarts restarts;  // where the next solve starts when this one fails (nextStart())
    restarts.first = trajectory;
    restarts.alternatives = std::move(alternatives);
    bool warnedDisagreement = false;
    while (!ptc())
    {
        Trajectory result = trajectory;
        lastResult_ = optimizeTrajectory(result, relaxedIf(settings, restarts.relaxed), goal, ptc, anchor, accept);
        recordSolve();
        // Interrupted by the termination condition: the unconverged trajectory is not worth the time of checking it
        // (the check would run past the time limit).
        if (lastResult_.status == OptimizationStatus::STOPPED && ptc())
            break;
        const Candidate c = examine(result, goal, goalPose);
        const bool valid = c.acceptance.accepted;
        recordCandidate(c, result.steps());
        if (valid && c.reached)
        {
            if (lastResult_.objective < bestCost_)
            {
                bestPath_ = c.path;
                bestCost_ = lastResult_.objective;
            }
            if (!anytime_)
                break;
        }
        else if (valid && c.distance < approximateDistance)
        {
            approximate = c.path;
            approximateDistance = c.distance;
        }
        if (!valid && c.reached)
            if (std::optional<Trajectory> again = refinedAfterRejection(
                    result, c, endsAtUsableIterate(lastResult_.status), settings, warnedDisagreement))
            {
                trajectory = *std::move(again);
                anchor(trajectory);
                continue;
            }
        if (restarts.count >= restarts_)
            break;
        settings.stepMargins.clear();  // another trajectory: the model's margins as they were
        trajectory = nextStart(restarts, startPose, goalPose, goal, settings);
        anchor(trajectory);
    }
    return reportSolution(approximate, approximateDistance, ptc);
}

void ompl_ip::InteriorPoint::recordSolve()
{
    ++solves_;
    breakdown_.optimization += lastResult_.time;
    breakdown_.evaluation += lastResult_.evaluationTime;
    breakdown_.linearSolver += lastResult_.linearSolverTime;
    breakdown_.build += lastResult_.buildTime;
    breakdown_.nlpBuilds += lastResult_.nlpBuilds;
    constraintViolation_ = lastResult_.constraintViolation;
}

void ompl_ip::InteriorPoint::recordCandidate(const Candidate &candidate, unsigned int steps)
{
    lastPath_ = candidate.path;
    lastPathValid_ = candidate.acceptance.accepted;
    lastPathReached_ = candidate.reached;
    OMPL_DEBUG("%s: solve %u (T = %u): %s after %u iterations, %.1f ms; path %s%s", getName().c_str(), solves_, steps,
               toString(lastResult_.status), lastResult_.iterations, 1e3 * lastResult_.time,
               lastPathValid_ ? "valid" : "invalid: ", candidate.acceptance.reason.c_str());
}

ob::PlannerStatus ompl_ip::InteriorPoint::reportSolution(const std::optional<og::PathGeometric> &approximate,
                                                         double approximateDistance,
                                                         const ob::PlannerTerminationCondition &ptc)
{
    if (bestPath_)
    {
        pdef_->addSolutionPath(std::make_shared<og::PathGeometric>(*bestPath_), false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
    }
    if (approximate)
    {
        pdef_->addSolutionPath(std::make_shared<og::PathGeometric>(*approximate), true, approximateDistance, getName());
        return ob::PlannerStatus::APPROXIMATE_SOLUTION;
    }
    return ptc() ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
}
