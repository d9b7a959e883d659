// InteriorPointSimplifier and SeededInteriorPoint: refinement of sampling-based paths (valid, start and goal
// kept, smoother), refusal of invalid input and of no improvement, parameters by name, SimpleSetup,
// termination, repeated solves and progress properties read from another thread.

#include "common/ProblemDefinition.h"

#include "ompl_ip/geometry/PathVerifier.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/optimization/PathMetrics.h"
#include "ompl_ip/planners/InteriorPointSimplifier.h"
#include "ompl_ip/planners/PlannerRegistry.h"
#include "ompl_ip/planners/SeededInteriorPoint.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Time.h>

#include <gtest/gtest.h>

#include <limits>

#include <atomic>
#include <thread>

using namespace ompl_ip;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    /** An RRTConnect path of \e problem (unsimplified: jumpy, many detours). */
    og::PathGeometric rrtConnectPath(const ob::SpaceInformationPtr &si, const Problem &problem)
    {
        auto pdef = problemDefinition(si, problem);
        og::RRTConnect rrt(si);
        rrt.setProblemDefinition(pdef);
        rrt.setup();
        EXPECT_EQ(static_cast<ob::Planner &>(rrt).solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
        return *pdef->getSolutionPath()->as<og::PathGeometric>();
    }
}  // namespace

TEST(InteriorPointSimplifier, RefinesAnRrtConnectPathKeepingItsEnds)
{
    for (const char *file : {"planar_narrow.cfg", "cartesian_two_holes.cfg"})
    {
        const Problem problem = loadProblem(problems + file);
        auto si = createSpaceInformation(problem.scene);
        const og::PathGeometric seed = rrtConnectPath(si, problem);
        og::PathGeometric path = seed;
        InteriorPointSimplifier refiner(si);
        ASSERT_TRUE(refiner.refine(path, 30.0)) << file << ": " << refiner.lastResult().reason;
        const RefinementResult &result = refiner.lastResult();
        EXPECT_TRUE(result.refined);
        EXPECT_LT(result.costAfter, result.costBefore);
        EXPECT_NEAR(result.costAfter, path.length(), 1e-9);
        EXPECT_GT(result.iterations, 0u);
        EXPECT_LT(si->distance(path.getState(0), seed.getState(0)), 1e-9) << file;
        EXPECT_LT(si->distance(path.getState(path.getStateCount() - 1), seed.getState(seed.getStateCount() - 1)), 1e-9)
            << file;
        const PathMetrics before = measurePath(si, problem.scene, seed), after = measurePath(si, problem.scene, path);
        EXPECT_TRUE(after.valid) << after.reason;
        EXPECT_LT(after.length, before.length);
        EXPECT_LT(after.accelerationCost, before.accelerationCost);
        // It started from the path: no geodesic field was computed for it.
        EXPECT_FALSE(refiner.optimizer().problemField()) << file;
    }
}

TEST(InteriorPointSimplifier, FallsBackToOmplsShortcutWhenTheOptimizerFails)
{
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    auto si = createSpaceInformation(problem.scene);
    const og::PathGeometric seed = rrtConnectPath(si, problem);
    og::PathGeometric path = seed;
    InteriorPointSimplifier refiner(si);
    // Four steps along the seed's way through the slot, and one iteration: the optimizer's path cuts the slot's
    // corners (the seed's own states at four times are not connected by free motions), nothing valid comes out.
    refiner.optimizer().setMaxIterations(1);
    refiner.optimizer().setTimeSteps(4);
    refiner.optimizer().setMaxTimeSteps(4);
    ASSERT_TRUE(refiner.refine(path, 30.0)) << refiner.lastResult().reason;
    const RefinementResult &result = refiner.lastResult();
    EXPECT_TRUE(result.refined);
    EXPECT_FALSE(result.optimized);
    EXPECT_NE(result.reason.find("shortcut"), std::string::npos) << result.reason;
    EXPECT_LT(result.costAfter, result.costBefore);
    EXPECT_NEAR(result.costAfter, path.length(), 1e-9);
    EXPECT_TRUE(PathVerifier(si, problem.scene).verify(path).valid);
    EXPECT_LT(si->distance(path.getState(0), seed.getState(0)), 1e-9);
    EXPECT_LT(si->distance(path.getState(path.getStateCount() - 1), seed.getState(seed.getStateCount() - 1)), 1e-9);
    // Without the shortcut there is nothing to fall back to: the input is kept.
    og::PathGeometric kept = seed;
    refiner.setShortcut(false);
    EXPECT_FALSE(refiner.refine(kept, 30.0));
    EXPECT_FALSE(refiner.lastResult().optimized);
    EXPECT_EQ(kept.getStateCount(), seed.getStateCount());
}

TEST(InteriorPointSimplifier, LeavesAnOptimalPathAsItIs)
{
    const Problem problem = loadProblem(problems + "planar_easy.cfg");
    auto si = createSpaceInformation(problem.scene);
    // The straight line from start to goal is free in this scene, and no path is shorter.
    og::PathGeometric path(si);
    ob::ScopedState<> start(si), goal(si);
    rigid_body::poseToState(problem.start, start.get(), 2);
    rigid_body::poseToState(problem.goal, goal.get(), 2);
    path.append(start.get());
    path.append(goal.get());
    ASSERT_TRUE(PathVerifier(si, problem.scene).verify(path).valid);
    InteriorPointSimplifier refiner(si);
    EXPECT_FALSE(refiner.refine(path, 10.0));
    EXPECT_FALSE(refiner.lastResult().reason.empty());
    ASSERT_EQ(path.getStateCount(), 2u);
    EXPECT_LT(si->distance(path.getState(1), goal.get()), 1e-12);
}

TEST(InteriorPointSimplifier, RefusesAnInvalidPathAndLeavesIt)
{
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    auto si = createSpaceInformation(problem.scene);
    og::PathGeometric path(si);  // straight through the wall
    ob::ScopedState<> start(si), goal(si);
    rigid_body::poseToState(problem.start, start.get(), 2);
    rigid_body::poseToState(problem.goal, goal.get(), 2);
    path.append(start.get());
    path.append(goal.get());
    InteriorPointSimplifier refiner(si);
    EXPECT_FALSE(refiner.refine(path, 5.0));
    EXPECT_NE(refiner.lastResult().reason.find("invalid"), std::string::npos) << refiner.lastResult().reason;
    EXPECT_EQ(path.getStateCount(), 2u);
    EXPECT_LT(refiner.lastResult().time, 1.0);
    // Too short a path is refused as well, and a space information without a scene at construction.
    og::PathGeometric single(si);
    single.append(start.get());
    EXPECT_FALSE(refiner.refine(single, 1.0));
    auto bare = std::make_shared<ob::SpaceInformation>(si->getStateSpace());
    EXPECT_THROW(InteriorPointSimplifier{bare}, ompl::Exception);
}

TEST(SeededInteriorPoint, EveryParameterIsSettableByNameAndUnknownOnesAreRejected)
{
    const Problem problem = loadProblem(problems + "planar_easy.cfg");
    auto si = createSpaceInformation(problem.scene);
    SeededInteriorPoint planner(si);
    // Its own, and every InteriorPoint parameter by the same name.
    for (const auto &[key, value] :
         std::vector<std::pair<std::string, std::string>>{{"seed_planner", "RRTConnect[range=0.5]"},
                                                          {"anytime", "1"},
                                                          {"time_steps", "40"},
                                                          {"margin", "0.02"},
                                                          {"preset", "paper"},
                                                          {"seed_patience", "2"},
                                                          {"seed_patience_ratio", "0.25"}})
        EXPECT_TRUE(planner.params().setParam(key, value)) << key;
    EXPECT_EQ(planner.getSeedPlanner(), "RRTConnect[range=0.5]");
    EXPECT_DOUBLE_EQ(planner.getSeedPatience(), 2.0);
    EXPECT_DOUBLE_EQ(planner.getSeedPatienceRatio(), 0.25);
    EXPECT_THROW(planner.setSeedPatienceRatio(-1.0), InputError);
    EXPECT_THROW(planner.setSeedPatienceRatio(std::numeric_limits<double>::quiet_NaN()), InputError);
    EXPECT_DOUBLE_EQ(planner.getSeedPatienceRatio(), 0.25);
    EXPECT_EQ(planner.refiner().optimizer().getTimeSteps(), 40u);
    EXPECT_DOUBLE_EQ(planner.refiner().optimizer().getMargin(), 0.02);
    EXPECT_DOUBLE_EQ(planner.refiner().optimizer().getTrustRegion(), 0.0) << "the paper's preset";
    EXPECT_FALSE(planner.params().setParam("no_such_parameter", "1"));
    EXPECT_THROW(planner.setSeedPlanner("NoSuchPlanner"), InputError);
    // `initialization` is the direct solve's: the refinement starts from the seed's path, without a geodesic field.
    EXPECT_EQ(planner.getInitialization(), "flow");
    EXPECT_TRUE(planner.params().setParam("initialization", "straight"));
    EXPECT_EQ(planner.getInitialization(), "straight");
    EXPECT_EQ(planner.refiner().optimizer().getInitialization(), "straight");
    EXPECT_THROW(planner.setInitialization("random"), InputError);
    EXPECT_EQ(planner.getInitialization(), "straight");
    EXPECT_THROW(planner.params().setParam("seed_planner", "NoSuchPlanner"), InputError);
    // Through the registry, as the command line and the benchmark make it.
    EXPECT_THROW(PlannerRegistry::instance().create(PlannerSpec::parse("SeededInteriorPoint[bogus=1]"), si),
                 InputError);
    EXPECT_NO_THROW(PlannerRegistry::instance().create(
        PlannerSpec::parse("SeededInteriorPoint[seed_planner=RRT,time_steps=30]"), si));
}

TEST(SeededInteriorPoint, SolvesInsideSimpleSetupWithTheSeedFirstAndItsRefinementAfterWhenShorter)
{
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    auto si = createSpaceInformation(problem.scene);
    og::SimpleSetup setup(si);
    ob::ScopedState<> start(si), goal(si);
    rigid_body::poseToState(problem.start, start.get(), 2);
    rigid_body::poseToState(problem.goal, goal.get(), 2);
    setup.setStartAndGoalStates(start, goal, 1e-6);
    auto planner = std::make_shared<SeededInteriorPoint>(si);
    // The seed and its refinement alone: with the portfolio, InteriorPoint's own path may come first or be the
    // best (ThePortfolioSolvesWhatTheSeedPlannerCannot tests that side).
    planner->setPortfolio(false);
    setup.setPlanner(planner);
    ASSERT_EQ(setup.solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto solutions = setup.getProblemDefinition()->getSolutions();
    ASSERT_GE(solutions.size(), 1u);
    const og::PathGeometric &best = *setup.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
    EXPECT_TRUE(PathVerifier(si, problem.scene).verify(best).valid);
    EXPECT_GT(planner->phaseTimes().first, 0.0);
    const RefinementResult &refinement = planner->lastRefinement();
    EXPECT_GT(refinement.iterations, 0u);  // the optimizer ran on the seed
    if (refinement.refined)
    {
        // The refined path was added after the seed and is the best one.
        EXPECT_GE(solutions.size(), 2u);
        EXPECT_NEAR(best.length(), refinement.costAfter, 1e-9);
        // The optimizer's path, or where it gave nothing better OMPL's shortcut of the seed: not the optimizer's.
        EXPECT_EQ(planner->lastSource(), refinement.optimized ? "refinement" : "seed, shortcut");
        EXPECT_LT(accelerationCost(best, *problem.scene),
                  accelerationCost(*solutions.back().path_->as<og::PathGeometric>(), *problem.scene) + 1e-9);
    }
    else
    {
        // Not shorter than the shortcut seed: the seed stays the answer, and the refinement says why.
        EXPECT_FALSE(refinement.reason.empty());
        EXPECT_EQ(solutions.size(), 1u);
        EXPECT_LE(best.length(), refinement.costAfter + 1e-9);
    }
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
}

TEST(SeededInteriorPoint, AStraightSeedToTheGoalStateIsNotRefined)
{
    // planar_easy: one wall far from the straight line between start and goal, which RRTConnect's shortcut seed
    // becomes. No path to the goal state is shorter, so the seed is the answer: no refinement runs (with the
    // portfolio or without), and the path is the one segment.
    const Problem problem = loadProblem(problems + "planar_easy.cfg");
    auto si = createSpaceInformation(problem.scene);
    for (const bool portfolio : {false, true})
    {
        SeededInteriorPoint planner(si);
        planner.setPortfolio(portfolio);
        auto pdef = problemDefinition(si, problem);
        planner.setProblemDefinition(pdef);
        planner.setup();
        ASSERT_EQ(planner.solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
        const og::PathGeometric &path = *pdef->getSolutionPath()->as<og::PathGeometric>();
        EXPECT_TRUE(PathVerifier(si, problem.scene).verify(path).valid);
        ASSERT_EQ(path.getStateCount(), 2u) << "the shortcut seed should be the straight segment";
        EXPECT_NEAR(path.length(), si->distance(path.getState(0), path.getState(1)), 1e-12);
        EXPECT_EQ(planner.phaseTimes().second, 0.0) << "a straight seed was refined";
        EXPECT_EQ(planner.lastRefinement().iterations, 0u);
    }
}

TEST(SeededInteriorPoint, StopsOnATrueConditionSolvesRepeatedlyAndReportsProgressFromAnotherThread)
{
    const Problem problem = loadProblem(problems + "cartesian_maze.cfg");
    auto si = createSpaceInformation(problem.scene);
    auto planner = std::make_shared<SeededInteriorPoint>(si);
    auto pdef = problemDefinition(si, problem);
    planner->setProblemDefinition(pdef);
    planner->setup();
    // A condition that is already true: the seed, the refinement and the direct side all stop at their first
    // check, nothing is reported (how fast is measured in benchmarks/, not here).
    const ob::PlannerStatus status = planner->solve(ob::plannerAlwaysTerminatingCondition());
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT) << status.asString();
    EXPECT_FALSE(pdef->hasSolution());

    // An easy problem, solved while another thread polls the progress properties; then clear and again.
    const Problem easy = loadProblem(problems + "planar_narrow.cfg");
    auto easySi = createSpaceInformation(easy.scene);
    auto seeded = std::make_shared<SeededInteriorPoint>(easySi);
    for (int round = 0; round < 2; ++round)
    {
        auto easyPdef = problemDefinition(easySi, easy);
        seeded->clear();
        seeded->setProblemDefinition(easyPdef);
        std::atomic<bool> stop{false};
        std::atomic<int> polls{0};
        long long lastIterations = 0;
        std::thread poller(
            [&]
            {
                while (!stop)
                {
                    for (const auto &[name, property] : seeded->getPlannerProgressProperties())
                    {
                        // Every property reads as one number while the planner works ("nan" before it has one).
                        const std::string value = property();
                        std::size_t used = 0;
                        try
                        {
                            std::stod(value, &used);
                        }
                        catch (const std::exception &)
                        {
                            used = 0;
                        }
                        EXPECT_TRUE(!value.empty() && used == value.size()) << name << " = \"" << value << "\"";
                        if (name == "iterations INTEGER")  // and the iteration count never goes back
                        {
                            const long long iterations = std::stoll(value);
                            EXPECT_GE(iterations, lastIterations) << name;
                            lastIterations = iterations;
                        }
                    }
                    ++polls;
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                }
            });
        const ob::PlannerStatus solved = seeded->solve(60.0);
        stop = true;
        poller.join();
        EXPECT_EQ(solved, ob::PlannerStatus::EXACT_SOLUTION) << "round " << round;
        EXPECT_GT(polls.load(), 0);
        for (const char *name : {"iterations INTEGER", "best cost REAL", "constraint violation REAL", "seed time REAL"})
            EXPECT_EQ(seeded->getPlannerProgressProperties().count(name), 1u) << name;
        EXPECT_TRUE(
            PathVerifier(easySi, easy.scene).verify(*easyPdef->getSolutionPath()->as<og::PathGeometric>()).valid);
    }
}

TEST(SeededInteriorPoint, ThePortfolioSolvesWhatTheSeedPlannerCannot)
{
    // A seed planner that cannot get through the slot in the time (steps of a thousandth of the scene): alone, the
    // seed side finds nothing; with the portfolio, InteriorPoint's own solve is the answer, and it is valid.
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    auto si = createSpaceInformation(problem.scene);
    for (const bool portfolio : {false, true})
    {
        SCOPED_TRACE(portfolio ? "portfolio" : "seed only");
        SeededInteriorPoint planner(si);
        planner.setSeedPlanner("RRTConnect[range=0.005]");
        planner.setPortfolio(portfolio);
        auto pdef = problemDefinition(si, problem);
        planner.setProblemDefinition(pdef);
        planner.setup();
        const ob::PlannerStatus status = planner.ob::Planner::solve(3.0);
        if (!portfolio)
        {
            EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
            EXPECT_EQ(planner.lastSource(), "");
            continue;
        }
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(planner.lastSource().rfind("direct", 0), 0u) << planner.lastSource();
        EXPECT_TRUE(PathVerifier(si, problem.scene).verify(*pdef->getSolutionPath()->as<og::PathGeometric>()).valid);
    }
}

TEST(SeededInteriorPoint, AnApproximateSeedIsReportedWithItsPath)
{
    // The goal sits in a closed box: no exact solution exists, RRTConnect ends with an approximate one.
    const std::vector<OrientedBox> walls{
        OrientedBox::planar(1.0, 0.6, 1.2, 0.2), OrientedBox::planar(1.0, -0.6, 1.2, 0.2),
        OrientedBox::planar(0.5, 0.0, 0.2, 1.4), OrientedBox::planar(1.5, 0.0, 0.2, 1.4)};
    auto scene = std::make_shared<Scene>(2, Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 0), walls,
                                         KeypointRobot::bar(2, 0.3, 0.1, 3));
    auto si = createSpaceInformation(scene);
    Problem problem;
    problem.scene = scene;
    problem.start = rigid_body::planarPose(-1.0, 0.0, 0.0);
    problem.goal = rigid_body::planarPose(1.0, 0.0, 0.0);
    auto pdef = problemDefinition(si, problem);
    SeededInteriorPoint planner(si, scene);
    planner.setProblemDefinition(pdef);
    planner.setup();
    const ob::PlannerStatus status = planner.ob::Planner::solve(0.5);
    ASSERT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
    if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
    {
        ASSERT_TRUE(pdef->hasApproximateSolution());
        ASSERT_NE(pdef->getSolutionPath(), nullptr);
        EXPECT_GT(pdef->getSolutionPath()->as<og::PathGeometric>()->getStateCount(), 0u);
    }
    else
        EXPECT_FALSE(pdef->hasSolution());
}
