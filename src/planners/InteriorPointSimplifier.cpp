#include "ompl_ip/planners/InteriorPointSimplifier.h"
#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/util/OmplCompatibility.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <cmath>
#include <limits>

namespace ob = ompl::base;
namespace og = ompl::geometric;

ompl_ip::InteriorPointSimplifier::InteriorPointSimplifier(const ob::SpaceInformationPtr &si, const ob::GoalPtr &goal,
                                                          const ob::OptimizationObjectivePtr &objective, ScenePtr scene)
    : si_(si), goal_(goal), objective_(objective), scene_(std::move(scene))
{
    OMPL_IP_REQUIRE(si_, "InteriorPointSimplifier needs a SpaceInformation");
    if (!scene_)
    {
        auto checker = std::dynamic_pointer_cast<FclStateValidityChecker>(si_->getStateValidityChecker());
        OMPL_IP_REQUIRE(checker,
                        "InteriorPointSimplifier: the SpaceInformation must come from "
                        "ompl_ip::createSpaceInformation(), or the scene be given");
        scene_ = checker->scene();
    }
    requireSceneSpace(*si_, *scene_, "InteriorPointSimplifier");
    optimizer_ = std::make_shared<InteriorPoint>(si_, scene_);
    optimizer_->setName("InteriorPointSimplifier");
    optimizer_->setAttractor("euclidean");
    optimizer_->setRestarts(0);
    // It always starts from the path it is given: no flow route, so no geodesic field (the Euclidean attractor and
    // no flow term need none either), and setup() builds no heat method.
    optimizer_->setInitialization("straight");
    repair_ = std::make_unique<PathRepair>(si_, scene_);
}

ompl_ip::InteriorPointSimplifier::~InteriorPointSimplifier() = default;

double ompl_ip::InteriorPointSimplifier::cost(const og::PathGeometric &path) const
{
    return objective_ ? path.cost(objective_).value() : path.length();
}

bool ompl_ip::InteriorPointSimplifier::refuse(const std::string &reason)
{
    result_.refined = false;
    result_.reason = reason;
    result_.costAfter = result_.costBefore;
    return false;
}

bool ompl_ip::InteriorPointSimplifier::better(double after, double before) const
{
    const double tolerance = 1e-6 * std::max(1.0, std::abs(before));
    return objective_
               ? objective_->isCostBetterThan(ob::Cost(after), ob::Cost(before)) && std::abs(after - before) > tolerance
               : after < before - tolerance;
}

bool ompl_ip::InteriorPointSimplifier::prepareFallback(og::PathGeometric &shortcut,
                                                       const ob::PlannerTerminationCondition &ptc)
{
    if (!shortcut_ || ptc())
        return false;
    // OMPL's B-spline smoothing rounds the shortcut's corners (fewer sharp turns, lower acceleration) where its
    // motion checks allow; kept when it stays independently valid and no worse.
    og::PathGeometric smoothed = shortcut;
    og::PathSimplifier(si_, goal_, objective_).smoothBSpline(smoothed);
    if (repair_->repair(smoothed, ptc).valid && !better(cost(shortcut), cost(smoothed)))
        shortcut = smoothed;
    else if (ptc() || !repair_->repair(shortcut, ptc).valid)
        return false;  // (a repair checks its path even when ptc has ended: not a second time then)
    return better(cost(shortcut), result_.costBefore) &&
           (!goal_ || goal_->isSatisfied(shortcut.getState(shortcut.getStateCount() - 1)));
}

bool ompl_ip::InteriorPointSimplifier::fallBack(og::PathGeometric &path, const og::PathGeometric *shortcut,
                                                const std::string &reason)
{
    if (!shortcut)
        return refuse(reason);
    path = *shortcut;
    result_.refined = true;
    result_.optimized = false;
    result_.costAfter = cost(path);
    result_.reason = reason + "; OMPL's shortcut of the input is used";
    return true;
}

bool ompl_ip::InteriorPointSimplifier::refine(og::PathGeometric &path, double maxTime)
{
    timeLimit_ = maxTime;
    struct Reset  // the limit belongs to this call only
    {
        double &limit;
        ~Reset() { limit = std::numeric_limits<double>::infinity(); }
    } reset{timeLimit_};
    return refine(path, ob::timedPlannerTerminationCondition(maxTime));
}

ob::PlannerStatus ompl_ip::InteriorPointSimplifier::solveByModel(const ob::PlannerTerminationCondition &ptc,
                                                                 const ompl::time::point &begin)
{
    // With collision_model auto, a spatial mesh robot is tried on its cheap sphere cover first, for a share of the
    // time, then on the optimizer's own choice (the mesh where the cover blocks the path): the cover refines most
    // of OMPL.app's paths in a second or two, where it does not block them, and fails slowly where it does.
    if (optimizer_->getCollisionModel() != "auto" || scene_->dimension() != 3 || !scene_->meshes().robot)
        return optimizer_->solve(ptc);
    const double share = std::isfinite(timeLimit_) ? kSphereShare * timeLimit_ : kSphereSeconds;
    optimizer_->setCollisionModel("spheres");
    ob::PlannerStatus status;
    try
    {
        status = optimizer_->solve(ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(share)));
    }
    catch (...)
    {
        optimizer_->setCollisionModel("auto");
        throw;
    }
    optimizer_->setCollisionModel("auto");
    if (status == ob::PlannerStatus::EXACT_SOLUTION || ptc())
        return status;
    OMPL_DEBUG("InteriorPointSimplifier: the sphere cover gave no valid path in %g s; the optimizer's own model next",
               share);
    optimizer_->clear();
    optimizer_->getProblemDefinition()->clearSolutionPaths();
    if (!std::isfinite(timeLimit_))
        return optimizer_->solve(ptc);
    // The mesh model's last checks (FCL's distances of a round, the acceptance of its path) are not interruptible:
    // its solve ends kCheckReserve of the time before the limit.
    const double left = (1.0 - kCheckReserve) * timeLimit_ - ompl::time::seconds(ompl::time::now() - begin);
    return optimizer_->solve(
        ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(std::max(0.0, left))));
}

bool ompl_ip::InteriorPointSimplifier::refine(og::PathGeometric &path, const ob::PlannerTerminationCondition &ptc)
{
    const ompl::time::point begin = ompl::time::now();
    result_ = RefinementResult();
    struct Timer  // the time of the call, whichever way it returns
    {
        RefinementResult &result;
        ompl::time::point begin;
        ~Timer() { result.time = ompl::time::seconds(ompl::time::now() - begin); }
    } timer{result_, begin};

    if (path.getStateCount() < 2)
        return refuse("the path has fewer than two states");
    if (path.getSpaceInformation() != si_)
        return refuse("the path belongs to another SpaceInformation");
    result_.costBefore = result_.costAfter = cost(path);
    if (!optimizer_->isSetup())
        optimizer_->setup();
    // As OMPL's PathSimplifier, the input is taken to be valid by the space's own checks; whatever comes out passes
    // PathAcceptance (InteriorPoint::solve, PathRepair), or the input is kept.
    const PathCheck input = repair_->acceptance().check(path);
    if (!input.accepted && input.defect != PathCheck::Defect::INDEPENDENT)
        return refuse("the input path is invalid: " + input.reason);

    auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
    pdef->addStartState(path.getState(0));
    auto end = std::make_shared<ob::GoalState>(si_);
    end->setState(path.getState(path.getStateCount() - 1));
    end->setThreshold(1e-9);
    pdef->setGoal(end);
    optimizer_->clear();
    optimizer_->setProblemDefinition(pdef);
    og::PathGeometric initial = path;
    if (shortcut_)
    {
        og::PathSimplifier simplifier(si_, goal_, objective_);
        simplifier.reduceVertices(initial);
        ompl_compatibility::partialShortcutPath(simplifier, initial);
    }
    // The answer when the optimizer gives nothing better, ready before it runs (it may run to the end of ptc).
    og::PathGeometric shortcut = initial;
    const og::PathGeometric *fallback = prepareFallback(shortcut, ptc) ? &shortcut : nullptr;
    // The optimizer starts from a path the acceptance passes: the repaired shortcut when there is one (OMPL's
    // shortcuts are checked at its resolution only, and clip corners the exact rows then start inside), else the
    // input.
    optimizer_->setInitialPath(fallback ? shortcut : (shortcut_ ? path : initial));
    ob::PlannerStatus status;
    try
    {
        status = solveByModel(ptc, begin);
    }
    catch (...)
    {
        optimizer_->clearInitialPath();
        throw;
    }
    optimizer_->clearInitialPath();
    result_.iterations = optimizer_->lastResult().iterations;
    result_.steps = optimizer_->lastPath() ? static_cast<unsigned int>(optimizer_->lastPath()->getStateCount() - 1) : 0;
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
        return fallBack(path, fallback, std::string("the optimizer found no valid path (") + status.asString() + ")");
    const auto refined = *pdef->getSolutionPath()->as<og::PathGeometric>();
    if (goal_ && !goal_->isSatisfied(refined.getState(refined.getStateCount() - 1)))
        return fallBack(path, fallback, "the refined path does not end in the goal");
    const double after = cost(refined);
    if (!better(after, result_.costBefore))
        return fallBack(path, fallback, "the refined path is no better in the objective");
    path = refined;
    result_.refined = true;
    result_.optimized = true;
    result_.costAfter = after;
    // The optimizer minimizes acceleration, not length: OMPL's shortcuts of its path, kept where they pass the
    // acceptance and are better.
    if (shortcut_ && !ptc())
    {
        og::PathGeometric shorter = refined;
        og::PathSimplifier simplifier(si_, goal_, objective_);
        simplifier.reduceVertices(shorter);
        ompl_compatibility::partialShortcutPath(simplifier, shorter);
        if (better(cost(shorter), after) && repair_->acceptance().check(shorter).accepted)
        {
            path = shorter;
            result_.costAfter = cost(shorter);
            result_.shortcutAfter = true;
        }
    }
    return true;
}
