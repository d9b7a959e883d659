// InteriorPoint as an OMPL planner: known solutions, the paper scenes, goals, termination, repeated solves,
// parameters, progress properties from another thread, and failure statuses.

#include "ompl_ip/geometry/PathVerifier.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/optimization/TrajectoryOptimizer.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/planners/KeypointGoal.h"
#include "ompl_ip/planners/PlannerRegistry.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/robot/Rotation.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/util/Time.h>

#include <gtest/gtest.h>

#include <map>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <functional>
#include <thread>

using namespace ompl_ip;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** \brief A time limit far above what these solves need (they end when they have their path): tests assert on
        what happened, not on how fast (a sanitized build is several times slower). */
    constexpr double kLimit = 120.0;
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    /** A problem definition from start to goal poses. */
    ob::ProblemDefinitionPtr definition(const ob::SpaceInformationPtr &si, const Eigen::Isometry3d &start,
                                        const Eigen::Isometry3d &goal, unsigned int d, double threshold = 1e-6)
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> s(si), g(si);
        rigid_body::poseToState(start, s.get(), d);
        rigid_body::poseToState(goal, g.get(), d);
        pdef->setStartAndGoalStates(s, g, threshold);
        return pdef;
    }

    struct Harness
    {
        ScenePtr scene;
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        std::shared_ptr<InteriorPoint> planner;
    };

    Harness plannerFor(const Problem &problem, const Eigen::Isometry3d &goal)
    {
        Harness s;
        s.scene = problem.scene;
        s.si = createSpaceInformation(problem.scene);
        s.pdef = definition(s.si, problem.start, goal, problem.scene->dimension());
        s.planner = std::make_shared<InteriorPoint>(s.si);
        s.planner->setProblemDefinition(s.pdef);
        s.planner->setup();
        return s;
    }

    ScenePtr emptyScene(unsigned int d)
    {
        return std::make_shared<Scene>(d, Eigen::Vector3d::Constant(-3), Eigen::Vector3d::Constant(3),
                                       std::vector<OrientedBox>{}, KeypointRobot::bar(d, 1.0, 0.1, 10));
    }

    /** Exact, and the independent check agrees. */
    void expectValidExact(const Harness &s, ob::PlannerStatus status)
    {
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
        const auto &path = *s.pdef->getSolutionPath()->as<og::PathGeometric>();
        const PathVerification check = PathVerifier(s.si, s.scene).verify(path);
        EXPECT_TRUE(check.valid) << check.reason;
        EXPECT_TRUE(s.pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
        EXPECT_LT(s.si->distance(path.getState(0), s.pdef->getStartState(0)), 1e-12);
    }
}  // namespace

TEST(InteriorPoint, FreeSpaceOptimumIsTheStraightLineInFewIterations)
{
    for (unsigned int d : {2u, 3u})
    {
        const ScenePtr scene = emptyScene(d);
        auto si = createSpaceInformation(scene);
        const Eigen::Isometry3d start =
            d == 2 ? rigid_body::planarPose(-1, -1, 0.3) : rigid_body::axisAnglePose({-1, -1, 0}, {1, 2, 3}, 0.4);
        const Eigen::Isometry3d goal =
            d == 2 ? rigid_body::planarPose(1.5, 0.5, 1.2) : rigid_body::axisAnglePose({1, 1, 1}, {0, 1, 0}, 1.0);
        // The default geodesic attractor solves free space as fast.
        {
            auto pdef = definition(si, start, goal, d);
            InteriorPoint planner(si);
            EXPECT_EQ(planner.getAttractor(), "geodesic");
            planner.setProblemDefinition(pdef);
            ASSERT_EQ(planner.solve(kLimit), ob::PlannerStatus::EXACT_SOLUTION);
            EXPECT_EQ(planner.solveCount(), 1u);
            EXPECT_LE(planner.lastResult().iterations, 20u);
        }
        // With the Euclidean attractor and no geodesic term (whose keypoint velocities weigh rotation against
        // translation differently) the optimum is the acceleration cost's alone.
        auto pdef = definition(si, start, goal, d);
        InteriorPoint planner(si);
        planner.setAttractor("euclidean");
        planner.setGeodesicWeight(0.0);
        planner.setProblemDefinition(pdef);
        ASSERT_EQ(planner.solve(kLimit), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(planner.solveCount(), 1u);
        EXPECT_LE(planner.lastResult().iterations, 20u);
        // Every state lies on the C-space straight line between start and goal (geodesic in SO(3)).
        const auto &path = *pdef->getSolutionPath()->as<og::PathGeometric>();
        ob::ScopedState<> onLine(si);
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const Eigen::Isometry3d pose = rigid_body::stateToPose(path.getState(i), d);
            const Eigen::Vector3d dp = goal.translation() - start.translation();
            const double s = (pose.translation() - start.translation()).dot(dp) / dp.squaredNorm();
            EXPECT_LT((pose.translation() - (start.translation() + s * dp)).norm(), 1e-4) << "state " << i;
            const Eigen::Quaterniond expected =
                Eigen::Quaterniond(start.linear()).slerp(s, Eigen::Quaterniond(goal.linear()));
            // The C-space metric on rotations is chordal (rotation-matrix columns), so its optimum follows the
            // geodesic rotation with a slightly different timing: within a few milliradians.
            EXPECT_LT(Eigen::AngleAxisd(expected.toRotationMatrix().transpose() * pose.linear()).angle(), 1e-2)
                << "state " << i;
        }
    }
}

TEST(InteriorPoint, SolvesThePaperNarrowPassagesFromTheStraightLine)
{
    for (const char *file : {"planar_narrow.cfg", "cartesian_narrow.cfg"})
    {
        const Problem problem = loadProblem(problems + file);
        Harness s = plannerFor(problem, problem.goal);
        expectValidExact(s, s.planner->solve(20.0));
    }
}

TEST(InteriorPoint, TwoPlannersSolveAtOnceInTwoThreads)
{
    // Two planners of one process solving at the same time (as SeededInteriorPoint's portfolio does): MUMPS keeps
    // process-wide state, and overlapping calls into it end the process with a Fortran runtime error. Each call
    // takes the library's lock, and the solves otherwise run at once: each gives what it gives alone.
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    Harness first = plannerFor(problem, problem.goal), second = plannerFor(problem, problem.goal);
    expectValidExact(first, first.planner->solve(ob::plannerNonTerminatingCondition()));
    const unsigned int alone = first.planner->lastResult().iterations;
    EXPECT_TRUE(TrajectoryOptimizer::solvesRunAtOnce()) << "Ipopt's calls into MUMPS do not reach the library's lock";
    ob::PlannerStatus firstStatus, secondStatus;
    for (int repeat = 0; repeat < 3; ++repeat)
    {
        first.planner->clear();
        second.planner->clear();
        std::thread other([&] { secondStatus = second.planner->solve(ob::plannerNonTerminatingCondition()); });
        firstStatus = first.planner->solve(ob::plannerNonTerminatingCondition());
        other.join();
        expectValidExact(first, firstStatus);
        expectValidExact(second, secondStatus);
        EXPECT_EQ(first.planner->lastResult().iterations, alone);
        EXPECT_EQ(second.planner->lastResult().iterations, alone);
    }
}

TEST(InteriorPoint, PlanarAnglesDoNotJumpAtPi)
{
    // From yaw 3.0 to yaw -3.0: 0.28 rad the short way, across +-pi.
    const ScenePtr scene = emptyScene(2);
    auto si = createSpaceInformation(scene);
    auto pdef = definition(si, rigid_body::planarPose(-1, 0, 3.0), rigid_body::planarPose(1, 0, -3.0), 2);
    InteriorPoint planner(si);
    planner.setProblemDefinition(pdef);
    ASSERT_EQ(planner.solve(kLimit), ob::PlannerStatus::EXACT_SOLUTION);
    const auto &path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const double a = rigid_body::yaw(rigid_body::stateToPose(path.getState(i), 2));
        const double b = rigid_body::yaw(rigid_body::stateToPose(path.getState(i + 1), 2));
        EXPECT_LT(std::abs(rotation::wrapAngle(b - a)), 0.05) << "step " << i;
    }
}

TEST(InteriorPoint, SpatialOrientationsHaveNoGimbalLock)
{
    // Start and goal pitched by 90 degrees, where Euler angles are singular.
    const ScenePtr scene = emptyScene(3);
    auto si = createSpaceInformation(scene);
    auto pdef = definition(si, rigid_body::axisAnglePose({-1, 0, 0}, {0, 1, 0}, M_PI / 2),
                           rigid_body::axisAnglePose({1, 0.5, 0}, {0.2, 1, 0.1}, M_PI / 2 + 0.3), 3);
    InteriorPoint planner(si);
    planner.setProblemDefinition(pdef);
    ASSERT_EQ(planner.solve(kLimit), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_LE(planner.lastResult().iterations, 20u);
}

TEST(InteriorPoint, ReachesAKeypointGoalWithAFreeOrientation)
{
    const Problem problem = loadProblem(problems + "planar_easy.cfg");
    auto si = createSpaceInformation(problem.scene);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si);
    rigid_body::poseToState(problem.start, start.get(), 2);
    pdef->addStartState(start);
    const Eigen::Vector3d target(1.2, 0.3, 0.0);
    pdef->setGoal(std::make_shared<KeypointGoal>(si, problem.scene, target, 1e-3));
    InteriorPoint planner(si);
    planner.setProblemDefinition(pdef);
    ASSERT_EQ(planner.solve(kLimit), ob::PlannerStatus::EXACT_SOLUTION);
    const auto &path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    const Eigen::Isometry3d last = rigid_body::stateToPose(path.getState(path.getStateCount() - 1), 2);
    const Keypoint &ee = problem.scene->robot().keypoints()[problem.scene->robot().endEffector()];
    EXPECT_LT((last * ee.position - target).norm(), 1e-3);
}

TEST(InteriorPoint, StopsAtItsFirstCheckOfATrueConditionAndSolvesRepeatedly)
{
    const Problem problem = loadProblem(problems + "cartesian_maze.cfg");
    Harness s = plannerFor(problem, problem.goal);
    // A condition that is already true stops the planner at its first check: no solution, no Ipopt iteration,
    // and the planner can solve again after clear() (how fast it stops is measured in benchmarks/, not here).
    for (int round = 0; round < 2; ++round)
    {
        const ob::PlannerStatus status = s.planner->solve(ob::plannerAlwaysTerminatingCondition());
        EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT) << status.asString();
        EXPECT_FALSE(s.pdef->hasSolution());
        EXPECT_EQ(s.planner->getPlannerProgressProperties().at("iterations INTEGER")(), "0");
        s.planner->clear();
    }
    // Solve, clear, solve again: the same answer.
    const Problem easy = loadProblem(problems + "planar_easy.cfg");
    Harness e = plannerFor(easy, easy.goal);
    expectValidExact(e, e.planner->solve(kLimit));
    const double length = e.pdef->getSolutionPath()->length();
    e.planner->clear();
    e.pdef->clearSolutionPaths();
    expectValidExact(e, e.planner->solve(kLimit));
    EXPECT_NEAR(e.pdef->getSolutionPath()->length(), length, 1e-9);
    // getPlannerData has the trajectory.
    ob::PlannerData data(e.si);
    e.planner->getPlannerData(data);
    EXPECT_EQ(data.numVertices(), e.planner->getTimeSteps() + 1);
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
}

TEST(InteriorPoint, ReportsInvalidStartGoalAndUnsupportedGoals)
{
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    auto si = createSpaceInformation(problem.scene);
    const Eigen::Isometry3d inWall = rigid_body::planarPose(0.0, 1.0, 0.0);
    {
        InteriorPoint planner(si);
        planner.setProblemDefinition(definition(si, inWall, problem.goal, 2));
        EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::INVALID_START);
    }
    {
        InteriorPoint planner(si);
        planner.setProblemDefinition(definition(si, problem.start, inWall, 2));
        EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::INVALID_GOAL);
    }
    {
        struct Anywhere : ob::GoalRegion
        {
            explicit Anywhere(const ob::SpaceInformationPtr &si) : ob::GoalRegion(si) {}
            double distanceGoal(const ob::State *) const override { return 0.0; }
        };
        auto pdef = definition(si, problem.start, problem.goal, 2);
        pdef->setGoal(std::make_shared<Anywhere>(si));
        InteriorPoint planner(si);
        planner.setProblemDefinition(pdef);
        EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
    }
}

TEST(InteriorPoint, UnreachableGoalEndsWithoutAnExactSolution)
{
    // A wall with no gap: Ipopt fails (infeasible), the planner restarts until the limit, nothing colliding is
    // reported.
    auto scene = std::make_shared<Scene>(2, Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 0),
                                         std::vector<OrientedBox>{OrientedBox::planar(0, 0, 0.2, 8.0)},
                                         KeypointRobot::bar(2, 0.5, 0.1, 5));
    auto si = createSpaceInformation(scene);
    auto pdef = definition(si, rigid_body::planarPose(-1, 0, 0), rigid_body::planarPose(1, 0, 0), 2);
    InteriorPoint planner(si);
    planner.setProblemDefinition(pdef);
    // A fixed budget, not the clock: the first solve and exactly two restarts, each one Ipopt solve (no trust-region
    // rounds) of at most 100 iterations.
    planner.setRestarts(2);
    planner.setTrustRegion(0.0);
    planner.setMaxIterations(100);
    const ob::PlannerStatus status = planner.solve(ob::plannerNonTerminatingCondition());
    EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(pdef->hasExactSolution());
    EXPECT_EQ(planner.solveCount(), 3u);
    // Whatever is reported (nothing, or an approximate solution) is collision-free.
    if (pdef->hasSolution())
        EXPECT_TRUE(PathVerifier(si, scene).verify(*pdef->getSolutionPath()->as<og::PathGeometric>()).valid);
    else  // it gave up on its own, the condition never fired
        EXPECT_EQ(status, ob::PlannerStatus::ABORT) << status.asString();
}

TEST(InteriorPoint, TheFieldSetUpIsKeptWhenItsParametersAreSetToTheSameValues)
{
    // SeededInteriorPoint sets every parameter of its direct planner again for each problem: the same values must
    // not throw away the field setup() computed (it was then computed again inside the time limit, 35-95 ms).
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    Harness s = plannerFor(problem, problem.goal);
    const GeodesicFieldPtr field = s.planner->problemField();
    ASSERT_TRUE(field);
    std::map<std::string, std::string> values;
    s.planner->params().getParams(values);
    for (const auto &[key, value] : values)
        ASSERT_TRUE(s.planner->params().setParam(key, value)) << key;
    EXPECT_EQ(s.planner->problemField(), field);
    // Another resolution or inflation makes another field.
    s.planner->setHeatInflation(0.25);
    EXPECT_FALSE(s.planner->problemField());
}

TEST(InteriorPoint, PresetsFollowTheStateSpaceUnlessOneIsNamed)
{
    // SE(2): the softmin's curvature in the Hessian, a first region half as large again, a shorter first round and
    // stall window (benchmarks/README.md); SE(3) keeps the others; `paper` is the paper's formulation.
    for (const unsigned int dimension : {2u, 3u})
    {
        SCOPED_TRACE(dimension);
        auto si = createSpaceInformation(emptyScene(dimension));
        auto planner = PlannerRegistry::instance().create(PlannerSpec::parse("InteriorPoint"), si);
        auto ip = std::dynamic_pointer_cast<InteriorPoint>(planner);
        const bool planar = dimension == 2;
        EXPECT_EQ(planner->params().getParam("preset")->getValue(), "auto");
        EXPECT_EQ(ip->getConstraintCurvature(), planar);
        EXPECT_DOUBLE_EQ(ip->getTrustRegion(), planar ? 0.3 : 0.2);
        EXPECT_EQ(ip->getTrustRegionSettings().coldRoundIterations, planar ? 8 : 10);
        EXPECT_EQ(ip->getStallIterations(), planar ? 3 : 5);
        EXPECT_TRUE(ip->getCollisionPerObstacle());
        EXPECT_EQ(ip->getCollisionSampling(), "swept");
        // The other space's preset, by name.
        ASSERT_TRUE(planner->params().setParam("preset", planar ? "space" : "plane"));
        EXPECT_EQ(ip->getConstraintCurvature(), !planar);
        EXPECT_DOUBLE_EQ(ip->getTrustRegion(), planar ? 0.2 : 0.3);
        EXPECT_EQ(ip->getStallIterations(), planar ? 5 : 3);
        // The paper's formulation: one row per step and midpoint over every pair, one Ipopt solve.
        ASSERT_TRUE(planner->params().setParam("preset", "paper"));
        EXPECT_FALSE(ip->getCollisionPerObstacle());
        EXPECT_EQ(ip->getCollisionSampling(), "midpoints");
        EXPECT_DOUBLE_EQ(ip->getTrustRegion(), 0.0);
        EXPECT_EQ(ip->getConstraintCurvature(), planar) << "the rest follows the state space";
        // A C++ setting after the preset stays; a preset named again resets it.
        ip->setTrustRegion(0.5);
        EXPECT_DOUBLE_EQ(ip->getTrustRegion(), 0.5);
        ip->setPreset("auto");
        EXPECT_DOUBLE_EQ(ip->getTrustRegion(), planar ? 0.3 : 0.2);
        EXPECT_THROW(ip->setPreset("fast"), ompl::Exception);
        EXPECT_EQ(ip->getPreset(), "auto");
    }
}

TEST(InteriorPoint, CopyConfigurationTakesTheCppSettingsAndTheParameters)
{
    auto si = createSpaceInformation(emptyScene(3));
    InteriorPoint source(si), copy(si);
    source.setName("source");
    source.setPreset("plane");    // a preset other than the space's own
    source.setTrustRegion(0.45);  // C++ settings after it
    source.setAccelerationWeight(3.5);
    source.setTimeSteps(37);
    source.setRestarts(2);
    source.setCollisionModel("mesh");
    source.setMeshPatches(5);
    source.setInitialization("straight");
    ASSERT_TRUE(source.params().setParam("margin", "0.07"));
    copy.copyConfiguration(source);
    EXPECT_EQ(copy.getName(), "InteriorPoint") << "the name is not configuration";
    EXPECT_EQ(copy.getPreset(), "plane");
    EXPECT_DOUBLE_EQ(copy.getTrustRegion(), 0.45);
    EXPECT_DOUBLE_EQ(copy.getAccelerationWeight(), 3.5);
    EXPECT_EQ(copy.getTimeSteps(), 37u);
    EXPECT_EQ(copy.getRestarts(), 2u);
    EXPECT_EQ(copy.getCollisionModel(), "mesh");
    EXPECT_EQ(copy.getMeshPatches(), 5u);
    EXPECT_EQ(copy.getInitialization(), "straight");
    EXPECT_DOUBLE_EQ(copy.getMargin(), 0.07);
    EXPECT_EQ(copy.getConstraintCurvature(), source.getConstraintCurvature());
    EXPECT_EQ(copy.getStallIterations(), source.getStallIterations());
    // Every declared parameter reads the same.
    std::map<std::string, std::string> a, b;
    source.params().getParams(a);
    copy.params().getParams(b);
    EXPECT_EQ(a, b);
}

TEST(InteriorPoint, TheDeclaredParametersAreWhatAUserTunes)
{
    auto si = createSpaceInformation(emptyScene(2));
    auto planner = PlannerRegistry::instance().create(PlannerSpec::parse("InteriorPoint"), si);
    const std::map<std::string, std::string> values = {
        {"preset", "space"},         {"time_steps", "30"},  {"max_time_steps", "120"},  {"margin", "0.02"},
        {"collision_model", "mesh"}, {"mesh_patches", "4"}, {"initialization", "flow"}, {"heat_resolution", "80"},
        {"restarts", "3"},           {"random_seed", "7"},  {"anytime", "1"},           {"tolerance", "0.001"},
        {"max_iterations", "50"},    {"print_level", "0"}};
    std::vector<std::string> declared;
    planner->params().getParamNames(declared);
    EXPECT_EQ(declared.size(), values.size());
    EXPECT_LE(declared.size(), 15u);
    for (const auto &[key, value] : values)
    {
        ASSERT_TRUE(planner->params().hasParam(key)) << key;
        EXPECT_TRUE(planner->params().setParam(key, value)) << key;
    }
    auto ip = std::dynamic_pointer_cast<InteriorPoint>(planner);
    EXPECT_EQ(ip->getTimeSteps(), 30u);
    EXPECT_DOUBLE_EQ(ip->getMargin(), 0.02);
    EXPECT_EQ(ip->getCollisionModel(), "mesh");
    EXPECT_EQ(ip->getMeshPatches(), 4u);
    EXPECT_EQ(ip->getHeatResolution(), 80u);
    EXPECT_EQ(ip->getMaxIterations(), 50u);
    EXPECT_DOUBLE_EQ(ip->getTrustRegion(), 0.2) << "the space's preset in the plane";
    // Bad values are refused with an error, the old value kept.
    EXPECT_THROW(PlannerRegistry::setParameters(*planner, {{"time_steps", "1"}}), InputError);
    EXPECT_EQ(ip->getTimeSteps(), 30u);
    EXPECT_THROW(PlannerRegistry::setParameters(*planner, {{"preset", "fast"}}), InputError);
    EXPECT_EQ(ip->getPreset(), "space");
    EXPECT_THROW(PlannerRegistry::setParameters(*planner, {{"no_such_knob", "1"}}), InputError);
    // The settings without a parameter are set in C++, checked the same way.
    ip->setHessianMode("limited_memory");
    EXPECT_EQ(ip->getHessianMode(), "limited_memory");
    TrustRegionSettings rounds = ip->getTrustRegionSettings();
    rounds.roundIterations = 15;
    rounds.warmPush = 1e-4;
    ip->setTrustRegionSettings(rounds);
    EXPECT_EQ(ip->getTrustRegionSettings().roundIterations, 15);
    EXPECT_THROW(ip->setHessianMode("newton"), ompl::Exception);
    for (const auto &change :
         std::vector<std::function<void(TrustRegionSettings &)>>{
             [](TrustRegionSettings &t) { t.interiorFraction = 1.5; }, [](TrustRegionSettings &t) { t.warmPush = 0.0; },
             [](TrustRegionSettings &t) { t.roundIterations = 0; },
             [](TrustRegionSettings &t) { t.edgeIterations = -1; },
             [](TrustRegionSettings &t) { t.innerTolerance = 0.0; }})
    {
        TrustRegionSettings bad = rounds;
        change(bad);
        EXPECT_THROW(ip->setTrustRegionSettings(bad), ompl::Exception);
    }
    EXPECT_DOUBLE_EQ(ip->getTrustRegionSettings().warmPush, 1e-4) << "refused settings change nothing";
    EXPECT_THROW(ip->setInitialCandidates(0), ompl::Exception);
    EXPECT_THROW(ip->setStallIterations(0), ompl::Exception);
}

TEST(InteriorPoint, ProgressPropertiesAreReadableWhileSolving)
{
    const Problem problem = loadProblem(problems + "cartesian_maze.cfg");
    Harness s = plannerFor(problem, problem.goal);
    const auto properties = s.planner->getPlannerProgressProperties();
    for (const char *name : {"iterations INTEGER", "best cost REAL", "constraint violation REAL"})
        ASSERT_TRUE(properties.count(name)) << name;
    std::atomic<bool> done{false};
    std::atomic<int> reads{0};
    std::thread reader(
        [&]
        {
            while (!done)
            {
                for (const auto &entry : properties)
                    EXPECT_FALSE(entry.second().empty());
                ++reads;
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
        });
    s.planner->solve(0.5);
    done = true;
    reader.join();
    EXPECT_GT(reads.load(), 10);
    EXPECT_GT(std::stol(properties.at("iterations INTEGER")()), 0);
}

TEST(InteriorPointParameters, TheDocumentedTableIsTheDeclaredParametersAndTheReadmes)
{
    // The table in the code names every declared parameter, in order, with the default a new planner has, and
    // the README shows that table.
    for (const unsigned int dimension : {2u, 3u})
    {
        SCOPED_TRACE(dimension);
        auto scene = std::make_shared<Scene>(dimension, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1),
                                             std::vector<OrientedBox>{}, KeypointRobot::bar(dimension, 0.5, 0.1, 3));
        InteriorPoint planner(createSpaceInformation(scene), scene);
        std::vector<std::string> declared;
        planner.params().getParamNames(declared);
        std::vector<std::string> documented;
        for (const InteriorPoint::ParameterDoc &doc : InteriorPoint::parameterDocs())
        {
            documented.push_back(doc.name);
            std::string value;
            ASSERT_TRUE(planner.params().getParam(doc.name, value)) << doc.name << " is documented, not declared";
            char *end = nullptr;
            const double number = std::strtod(value.c_str(), &end);
            if (end && *end == '\0' && !value.empty())
                EXPECT_DOUBLE_EQ(number, std::stod(doc.defaultValue)) << doc.name;
            else
                EXPECT_EQ(value, doc.defaultValue) << doc.name;
        }
        std::sort(documented.begin(), documented.end());
        std::sort(declared.begin(), declared.end());
        EXPECT_EQ(documented, declared);
        EXPECT_LE(declared.size(), 15u);
    }
    std::ifstream readme(std::string(OMPL_IP_SOURCE_DIR) + "/README.md");
    ASSERT_TRUE(readme.good());
    const std::string text((std::istreambuf_iterator<char>(readme)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find(InteriorPoint::parameterTable()), std::string::npos)
        << "README.md's InteriorPoint table is not the code's; it should read:\n"
        << InteriorPoint::parameterTable();
}
