#include "ompl_ip/planners/InteriorPointSimplifier.h"
#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/util/OmplCompatibility.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>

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

ompl_ip::InteriorPoint &ompl_ip::InteriorPointSimplifier::meshOptimizer(const og::PathGeometric &initial)
{
    if (!meshOptimizer_)
    {
        meshOptimizer_ = std::make_shared<InteriorPoint>(si_, scene_);
        meshOptimizer_->setName("InteriorPointSimplifier (mesh)");
    }
    meshOptimizer_->copyConfiguration(*optimizer_);  // the user's settings of optimizer(), as they are now
    meshOptimizer_->setCollisionModel("mesh");
    meshOptimizer_->clear();
    const ob::ProblemDefinitionPtr pdef = optimizer_->getProblemDefinition()->clone();
    pdef->clearSolutionPaths();
    meshOptimizer_->setProblemDefinition(pdef);
    meshOptimizer_->setInitialPath(initial);
    if (!meshOptimizer_->isSetup())
        meshOptimizer_->setup();
    return *meshOptimizer_;
}

ob::PlannerStatus ompl_ip::InteriorPointSimplifier::solveByModel(const ob::PlannerTerminationCondition &ptc,
                                                                 const ompl::time::point &begin,
                                                                 const og::PathGeometric &initial)
{
    solvedBy_ = optimizer_.get();
    if (optimizer_->getCollisionModel() != "auto" || scene_->dimension() != 3 || !scene_->meshes().robot)
        return optimizer_->solve(ptc);
    // With collision_model auto, a spatial mesh robot is optimized on its sphere cover and on its mesh at once, a
    // thread each: the cover refines in a second or two the paths it does not block, and sometimes those it does
    // (where the path can move away from the walls); the mesh model refines those it blocks (the alpha puzzles,
    // Apartment), slowly. Which one succeeds is not known before. The first valid path ends the other solve.
    InteriorPoint &mesh = meshOptimizer(initial);
    std::atomic<bool> coverSolved{false}, meshSolved{false};
    // The checks after a solve (FCL's distances of a mesh round, the acceptance of a path, the shortcuts of the
    // result) are not interruptible: both solves end kCheckReserve of the time before the limit.
    ob::PlannerTerminationCondition limit = ptc;
    if (std::isfinite(timeLimit_))
    {
        const double left = (1.0 - kCheckReserve) * timeLimit_ - ompl::time::seconds(ompl::time::now() - begin);
        limit = ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(std::max(0.0, left)));
    }
    const ob::PlannerTerminationCondition coverPtc =
        ob::plannerOrTerminationCondition(limit, ob::PlannerTerminationCondition([&] { return meshSolved.load(); }));
    const ob::PlannerTerminationCondition meshPtc =
        ob::plannerOrTerminationCondition(limit, ob::PlannerTerminationCondition([&] { return coverSolved.load(); }));
    optimizer_->setCollisionModel("spheres");
    ob::PlannerStatus coverStatus, meshStatus;
    std::exception_ptr coverError, meshError;
    std::thread cover(
        [&]
        {
            try
            {
                coverStatus = optimizer_->solve(coverPtc);
            }
            catch (...)
            {
                coverError = std::current_exception();
            }
            coverSolved = coverStatus == ob::PlannerStatus::EXACT_SOLUTION;
        });
    try
    {
        meshStatus = mesh.solve(meshPtc);
    }
    catch (...)
    {
        meshError = std::current_exception();
    }
    meshSolved = meshStatus == ob::PlannerStatus::EXACT_SOLUTION;
    cover.join();
    optimizer_->setCollisionModel("auto");
    mesh.clearInitialPath();
    if (coverError)
        std::rethrow_exception(coverError);
    if (meshError)
        std::rethrow_exception(meshError);
    OMPL_DEBUG("InteriorPointSimplifier: the sphere cover's solve: %s; the mesh's: %s", coverStatus.asString().c_str(),
               meshStatus.asString().c_str());
    // Both can have finished before either saw the other's end: the better path.
    const auto costOf = [this](const InteriorPoint &planner)
    { return cost(*planner.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>()); };
    if (meshSolved && (!coverSolved || better(costOf(mesh), costOf(*optimizer_))))
    {
        solvedBy_ = &mesh;
        return meshStatus;
    }
    return coverSolved || meshStatus == ob::PlannerStatus::TIMEOUT ? coverStatus : meshStatus;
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
    const og::PathGeometric &start = fallback ? shortcut : (shortcut_ ? path : initial);
    optimizer_->setInitialPath(start);
    ob::PlannerStatus status;
    try
    {
        status = solveByModel(ptc, begin, start);
    }
    catch (...)
    {
        optimizer_->clearInitialPath();
        throw;
    }
    optimizer_->clearInitialPath();
    result_.iterations = solvedBy_->lastResult().iterations;
    result_.steps = solvedBy_->lastPath() ? static_cast<unsigned int>(solvedBy_->lastPath()->getStateCount() - 1) : 0;
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
        return fallBack(path, fallback, std::string("the optimizer found no valid path (") + status.asString() + ")");
    const auto refined = *solvedBy_->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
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
