#include "ompl_ip/planners/SeededInteriorPoint.h"
#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/planners/PathPlannerData.h"
#include "ompl_ip/planners/PathRepair.h"
#include "ompl_ip/planners/PlannerRegistry.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace ob = ompl::base;
namespace og = ompl::geometric;

ompl_ip::SeededInteriorPoint::SeededInteriorPoint(const ob::SpaceInformationPtr &si, ScenePtr scene)
    : ob::Planner(si, "SeededInteriorPoint"), scene_(std::move(scene))
{
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = true;
    specs_.directed = true;
    if (!scene_)
    {
        auto checker = std::dynamic_pointer_cast<FclStateValidityChecker>(si_->getStateValidityChecker());
        if (!checker)
            throw Exception(
                "SeededInteriorPoint: the SpaceInformation must come from "
                "ompl_ip::createSpaceInformation(), or the scene be given to the constructor");
        scene_ = checker->scene();
    }
    requireSceneSpace(*si_, *scene_, getName());
    refiner_ = std::make_unique<InteriorPointSimplifier>(si_, nullptr, nullptr, scene_);
    repair_ = std::make_unique<PathRepair>(si_, scene_);

    // The refinement's parameters by their InteriorPoint names, then our own (which win on a clash).
    params_.include(refiner_->params());
    using P = SeededInteriorPoint;
    declareParam<std::string>("seed_planner", this, &P::setSeedPlanner, &P::getSeedPlanner);
    declareParam<bool>("anytime", this, &P::setAnytime, &P::getAnytime, "0,1");
    declareParam<bool>("portfolio", this, &P::setPortfolio, &P::getPortfolio, "0,1");
    declareParam<std::string>("initialization", this, &P::setInitialization, &P::getInitialization,
                              "straight,stationary,flow");
    declareParam<double>("seed_patience", this, &P::setSeedPatience, &P::getSeedPatience, "0.:0.5:60.");
    declareParam<double>("seed_patience_ratio", this, &P::setSeedPatienceRatio, &P::getSeedPatienceRatio,
                         "0.:0.25:100.");

    const ob::Planner::PlannerProgressProperties &inner = refiner_->optimizer().getPlannerProgressProperties();
    for (const char *name : {"iterations INTEGER", "constraint violation REAL"})
        addPlannerProgressProperty(name, inner.at(name));
    addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(bestCost_.load()); });
    addPlannerProgressProperty("seed time REAL", [this] { return std::to_string(seedTime_.load()); });
}

ompl_ip::SeededInteriorPoint::~SeededInteriorPoint() = default;

void ompl_ip::SeededInteriorPoint::setSeedPlanner(const std::string &spec)
{
    const PlannerSpec parsed = PlannerSpec::parse(spec);
    if (!PlannerRegistry::instance().has(parsed.name))
        throw InputError("SeededInteriorPoint: unknown seed planner '" + parsed.name + "'");
    seedPlanner_ = spec;
}

void ompl_ip::SeededInteriorPoint::setInitialization(const std::string &initialization)
{
    if (initialization != "straight" && initialization != "stationary" && initialization != "flow")
        throw InputError("SeededInteriorPoint: initialization is straight, stationary or flow, not '" + initialization +
                         "'");
    directInitialization_ = initialization;
}

void ompl_ip::SeededInteriorPoint::setup()
{
    ob::Planner::setup();
    // A seed planner that cannot be made (bad parameters) fails here, before any time is spent.
    PlannerRegistry::instance().create(PlannerSpec::parse(seedPlanner_), si_);
    if (!refiner_->optimizer().isSetup())
        refiner_->optimizer().setup();
    if (portfolio_ && pdef_)
        prepareDirect();
}

void ompl_ip::SeededInteriorPoint::prepareDirect()
{
    if (!direct_)
        direct_ = std::make_shared<InteriorPoint>(si_, scene_);
    // The refinement's configuration (the user's parameters and C++ settings), but the direct solve keeps its own
    // restarts and attractor (InteriorPoint's defaults: the refiner has none and the Euclidean one, for a path
    // that already found its way) and takes our initialization: it has no path to follow, and restarts and its
    // first trajectory are how it looks for one.
    const unsigned int restarts = direct_->getRestarts();
    const std::string attractor = direct_->getAttractor();
    direct_->copyConfiguration(refiner_->optimizer());
    direct_->setRestarts(restarts);
    direct_->setAttractor(attractor);
    direct_->setInitialization(directInitialization_);
    direct_->setName(getName() + " (direct)");
    directProblem_ = pdef_->clone();
    directProblem_->clearSolutionPaths();
    directSource_ = pdef_.get();
    direct_->clear();
    direct_->setProblemDefinition(directProblem_);
    // Set up once (the heat method's factorization, and the field to the first problem's goal); for a later
    // problem's goal, solve() computes the field inside its time, as InteriorPoint itself does.
    if (!direct_->isSetup())
        direct_->setup();
}

bool ompl_ip::SeededInteriorPoint::offer(const std::shared_ptr<og::PathGeometric> &path, double cost,
                                         const std::string &source)
{
    const std::lock_guard<std::mutex> lock(bestMutex_);
    OMPL_DEBUG("%s: %s path of cost %g (best so far %g)", getName().c_str(), source.c_str(), cost, bestCost_.load());
    if (bestPath_ && !refiner_->better(cost, bestCost_))
        return false;
    bestPath_ = path;
    bestCost_ = cost;
    source_ = source;
    pdef_->addSolutionPath(path, false, 0.0, source == "refinement" ? getName() : getName() + " (" + source + ")");
    return true;
}

std::string ompl_ip::SeededInteriorPoint::lastSource() const
{
    const std::lock_guard<std::mutex> lock(bestMutex_);
    return source_;
}

void ompl_ip::SeededInteriorPoint::clear()
{
    ob::Planner::clear();
    bestPath_.reset();
    bestCost_ = std::numeric_limits<double>::infinity();
    seedTime_ = refineTime_ = 0.0;
    source_.clear();
    if (direct_)
        direct_->clear();
}

void ompl_ip::SeededInteriorPoint::getPlannerData(ob::PlannerData &data) const
{
    ob::Planner::getPlannerData(data);
    if (bestPath_)
        addPathToPlannerData(*bestPath_, data);
}

void ompl_ip::SeededInteriorPoint::solveDirect(const ob::PlannerTerminationCondition &stop,
                                               const ob::PlannerTerminationCondition &seedStop, Portfolio &portfolio)
{
    try
    {
        if (direct_->solve(stop) != ob::PlannerStatus::EXACT_SOLUTION || !directProblem_->getSolutionPath())
            return;
        auto path = std::make_shared<og::PathGeometric>(*directProblem_->getSolutionPath()->as<og::PathGeometric>());
        offer(path, refiner_->cost(*path), "direct");
        const double directTime = ompl::time::seconds(ompl::time::now() - portfolio.begin);
        portfolio.seedDeadline = directTime + std::min(seedPatience_, seedPatienceRatio_ * directTime);
        portfolio.directFound = true;
        // The optimizer's path is smooth, not shortest: OMPL's shortcut of it is offered too, and kept when it
        // passes the checks and is better in the objective (length without one). The shortcut ends with the direct
        // solve's own condition too: once the seed side has its path (or the solve is over), a shorter direct path
        // is not worth waiting for.
        if (!refiner_->getShortcut() || stop())
            return;
        auto shortcut = std::make_shared<og::PathGeometric>(*path);
        og::PathSimplifier simplifier(si_, pdef_->getGoal(), pdef_->getOptimizationObjective());
        simplifier.simplify(*shortcut,
                            ob::plannerOrTerminationCondition(ob::plannerOrTerminationCondition(seedStop, stop),
                                                              ob::timedPlannerTerminationCondition(0.5)));
        // OMPL's shortcuts are checked at the space's resolution only: one that clips a corner is repaired (a detour
        // for the clipped segment, within a second), not dropped.
        const RepairResult repaired = repair_->repairSimplified(
            *shortcut, og::PathGeometric(si_),
            [&stop] { return ob::plannerOrTerminationCondition(stop, ob::timedPlannerTerminationCondition(1.0)); });
        if (repaired.valid)
            offer(shortcut, refiner_->cost(*shortcut), "direct, shortcut");
    }
    catch (const std::exception &e)
    {
        OMPL_ERROR("%s: InteriorPoint alone failed: %s", getName().c_str(), e.what());
    }
}

std::shared_ptr<og::PathGeometric> ompl_ip::SeededInteriorPoint::runSeedPlanner(
    const ob::PlannerTerminationCondition &seedStop, bool seeded, double &approximateDifference,
    ob::PlannerStatus &status, ob::PlannerStatus &seedStatus)
{
    // The seed, on a clone of the problem (the inner planner's solutions must not land in ours).
    ob::PlannerPtr seeder;
    try
    {
        seeder = PlannerRegistry::instance().create(PlannerSpec::parse(seedPlanner_), si_);
    }
    catch (const ompl::Exception &e)  // the seed planner's name or parameters
    {
        OMPL_ERROR("%s: %s", getName().c_str(), e.what());
        seedStatus = ob::PlannerStatus::ABORT;
        return nullptr;
    }
    ob::ProblemDefinitionPtr clone = pdef_->clone();
    clone->clearSolutionPaths();
    seeder->setProblemDefinition(clone);
    seeder->setup();
    const ompl::time::point seedBegin = ompl::time::now();
    seedStatus = seeder->solve(seedStop);
    seedTime_ = seedTime_ + ompl::time::seconds(ompl::time::now() - seedBegin);
    if (seedStatus == ob::PlannerStatus::EXACT_SOLUTION && clone->getSolutionPath())
        return std::make_shared<og::PathGeometric>(*clone->getSolutionPath()->as<og::PathGeometric>());
    if (seedStatus == ob::PlannerStatus::INVALID_START || seedStatus == ob::PlannerStatus::INVALID_GOAL ||
        seedStatus == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE || seeded)
        return nullptr;
    // The seed planner's approximate path is ours too (the closest one so far): a status without a path would say
    // nothing.
    if (seedStatus == ob::PlannerStatus::APPROXIMATE_SOLUTION && clone->getSolutionPath() &&
        clone->getSolutionDifference() < approximateDifference)
    {
        approximateDifference = clone->getSolutionDifference();
        pdef_->addSolutionPath(std::make_shared<og::PathGeometric>(*clone->getSolutionPath()->as<og::PathGeometric>()),
                               true, approximateDifference, getName() + " (approximate seed)");
    }
    if (approximateDifference < std::numeric_limits<double>::infinity())
        status = ob::PlannerStatus::APPROXIMATE_SOLUTION;
    else if (seedStatus == ob::PlannerStatus::APPROXIMATE_SOLUTION)
        status = ob::PlannerStatus::TIMEOUT;
    else
        status = seedStatus;
    return nullptr;
}

bool ompl_ip::SeededInteriorPoint::shortcutSeed(og::PathGeometric &seed, const og::PathGeometric &unsimplified,
                                                const ob::PlannerTerminationCondition &seedStop)
{
    // OMPL's whole simplifier (shortcuts and B-spline smoothing, at most 1 s and within the seed side's patience), as
    // a user runs it on RRTConnect's path: the answer when the refinement does not improve on it, and a shorter start
    // for the refinement (OMPL.app's Home, seeds 1-3: refined paths 8-13 % shorter than from the partial shortcut
    // alone). The seed planner checked motions at the space's resolution; a clip between its checks is repaired
    // before the seed counts as a solution (never a path the independent check refuses).
    og::PathSimplifier shortcutter(si_, pdef_->getGoal(), pdef_->getOptimizationObjective());
    shortcutter.simplify(seed, ob::plannerOrTerminationCondition(seedStop, ob::timedPlannerTerminationCondition(1.0)));
    return repair_->repairSimplified(seed, unsimplified, [&] { return seedStop; }).valid;
}

void ompl_ip::SeededInteriorPoint::resetSolve()
{
    {
        const std::lock_guard<std::mutex> lock(bestMutex_);
        bestPath_.reset();
        bestCost_ = std::numeric_limits<double>::infinity();
        source_.clear();
    }
    seedTime_ = refineTime_ = 0.0;
    refiner_->setObjective(pdef_->getOptimizationObjective());
    refiner_->setGoal(pdef_->getGoal());
}

bool ompl_ip::SeededInteriorPoint::isStraightToGoal(const og::PathGeometric &seed) const
{
    // A seed shortcut to one segment is the space's own interpolation from the start to the goal state: no path is
    // shorter (the metric's triangle inequality). (To a goal region another end could be nearer.)
    const ob::OptimizationObjectivePtr &objective = pdef_->getOptimizationObjective();
    const bool lengthObjective =
        !objective || dynamic_cast<const ob::PathLengthOptimizationObjective *>(objective.get()) != nullptr;
    return seed.getStateCount() == 2 && lengthObjective && pdef_->getGoal()->hasType(ob::GOAL_STATE);
}

bool ompl_ip::SeededInteriorPoint::refineSeed(const og::PathGeometric &seed,
                                              const ob::PlannerTerminationCondition &seedStop, Portfolio &portfolio)
{
    // A direct path ends a refinement under way (the patience is for finding a seed, not for refining it).
    auto refined = std::make_shared<og::PathGeometric>(seed);
    const ompl::time::point refineBegin = ompl::time::now();
    const bool improved = refiner_->refine(
        *refined, ob::plannerOrTerminationCondition(
                      seedStop, ob::PlannerTerminationCondition(
                                    [this, &portfolio] { return !anytime_ && portfolio.directFound.load(); })));
    refineTime_ = refineTime_ + ompl::time::seconds(ompl::time::now() - refineBegin);
    if (!improved)
    {
        OMPL_DEBUG("%s: refinement kept the seed: %s", getName().c_str(), refiner_->lastResult().reason.c_str());
        return false;
    }
    // Where the optimizer gave nothing better, the refiner's answer is OMPL's shortcut of the seed: not the
    // optimizer's path.
    return offer(refined, refiner_->lastResult().costAfter,
                 refiner_->lastResult().optimized ? "refinement" : "seed, shortcut");
}

ob::PlannerStatus ompl_ip::SeededInteriorPoint::solve(const ob::PlannerTerminationCondition &ptc)
{
    checkValidity();
    resetSolve();
    // The portfolio: InteriorPoint alone in a thread of its own. Without anytime, a refined seed ends the direct
    // solve; a direct path found after t seconds leaves the seed side min(seed_patience, seed_patience_ratio t)
    // more to find a shorter path (the seed, shortcut, not refined), and then ends it and the direct path's own
    // shortcut too.
    Portfolio portfolio;
    portfolio.begin = ompl::time::now();
    const ob::PlannerTerminationCondition stop = ob::plannerOrTerminationCondition(
        ptc, ob::PlannerTerminationCondition(
                 [this, &portfolio] { return portfolio.quit.load() || (!anytime_ && portfolio.found.load()); }));
    const ob::PlannerTerminationCondition seedStop = ob::plannerOrTerminationCondition(
        ptc,
        ob::PlannerTerminationCondition(
            [this, &portfolio]
            {
                return portfolio.quit.load() ||
                       (!anytime_ && ompl::time::seconds(ompl::time::now() - portfolio.begin) > portfolio.seedDeadline);
            }));
    std::thread direct;
    if (portfolio_)
    {
        if (!direct_ || directSource_ != pdef_.get())
            prepareDirect();
        direct_->clear();
        directProblem_->clearSolutionPaths();
        direct = std::thread([this, &stop, &seedStop, &portfolio] { solveDirect(stop, seedStop, portfolio); });
    }
    struct Joiner  // the direct solve ends with this call, whichever way it returns
    {
        std::thread &thread;
        std::atomic<bool> &quit;
        ~Joiner()
        {
            quit = true;
            if (thread.joinable())
                thread.join();
        }
    } joiner{direct, portfolio.quit};

    ob::PlannerStatus status = ob::PlannerStatus::TIMEOUT;
    bool seeded = false;
    double approximateDifference = std::numeric_limits<double>::infinity();
    while (!seedStop())
    {
        ob::PlannerStatus seedStatus = ob::PlannerStatus::UNKNOWN;
        const std::shared_ptr<og::PathGeometric> seed =
            runSeedPlanner(seedStop, seeded, approximateDifference, status, seedStatus);
        if (seedStatus == ob::PlannerStatus::INVALID_START || seedStatus == ob::PlannerStatus::INVALID_GOAL ||
            seedStatus == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE || seedStatus == ob::PlannerStatus::ABORT)
            return seedStatus;
        if (!seed)
        {
            if (!anytime_ || seedStop())
                break;
            continue;
        }
        const og::PathGeometric unsimplified = *seed;
        const bool seedValid = shortcutSeed(*seed, unsimplified, seedStop);
        if (seedValid)
        {
            seeded = true;
            status = ob::PlannerStatus::EXACT_SOLUTION;
            offer(seed, refiner_->cost(*seed), "seed");
        }
        else
            OMPL_DEBUG("%s: the seed clips an obstacle and could not be repaired; refining it", getName().c_str());

        // After a direct path (without anytime), the shortcut seed was the seed side's last chance to be shorter.
        if (!anytime_ && portfolio.directFound)
            break;
        // Nothing is shorter than the straight segment: nothing to refine, nor for the direct solve to find.
        if (seedValid && isStraightToGoal(*seed))
        {
            OMPL_DEBUG("%s: the seed is the straight segment to the goal: nothing to refine", getName().c_str());
            portfolio.found = true;
            portfolio.quit = true;
            break;
        }
        if (refineSeed(*seed, seedStop, portfolio))
        {
            seeded = true;
            status = ob::PlannerStatus::EXACT_SOLUTION;
        }
        if (seeded)
            portfolio.found = true;
        if (!anytime_ && seeded)
            break;  // without a valid path yet, another seed gets the time that is left
    }
    if (direct.joinable())
        direct.join();
    const std::lock_guard<std::mutex> lock(bestMutex_);
    if (bestPath_)
        return ob::PlannerStatus::EXACT_SOLUTION;  // the direct solve's path, or the seed's side's
    if (status == ob::PlannerStatus::EXACT_SOLUTION)
        status = ob::PlannerStatus::TIMEOUT;
    return status;
}

void ompl_ip::SeededInteriorPoint::setSeedPatienceRatio(double ratio)
{
    if (!(ratio >= 0.0) || !std::isfinite(ratio))
        throw InputError("SeededInteriorPoint: seed_patience_ratio must be a number >= 0, not " +
                         std::to_string(ratio));
    seedPatienceRatio_ = ratio;
}

void ompl_ip::SeededInteriorPoint::setSeedPatience(double seconds)
{
    if (!(seconds >= 0.0))
        throw InputError("SeededInteriorPoint: seed_patience must be >= 0 seconds, not " + std::to_string(seconds));
    seedPatience_ = seconds;
}
