// The sequential solver's parts do what they promise: a warm start resumes a converged solve where it ended
// (few iterations, where a cold start pays Ipopt's barrier homotopy again), multipliers follow their rows across
// NLPs built with different row sets, and the trust-region sequence ends at a valid path through a narrow
// passage, warm-started or cold.

#include "ompl_ip/geometry/PathVerifier.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/optimization/MotionProblem.h"
#include "ompl_ip/optimization/TrajectoryOptimizer.h"
#include "ompl_ip/optimization/TrustRegionSolver.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/robot/RigidBodyState.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

#include <functional>
#include <cmath>
#include <map>
#include <set>

using namespace ompl_ip;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    MotionGoal poseGoal(const Problem &problem, const Trajectory &initial)
    {
        MotionGoal goal;
        goal.type = MotionGoal::Type::POSE;
        goal.pose = problem.goal;
        goal.angle = initial.configurations()(2, initial.steps());
        return goal;
    }

    /** The planner on \e problem from its start to its goal state, set up. */
    std::shared_ptr<InteriorPoint> plannerOn(const Problem &problem)
    {
        const unsigned int d = problem.scene->dimension();
        auto si = createSpaceInformation(problem.scene);
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        ompl::base::ScopedState<> start(si), goalState(si);
        rigid_body::poseToState(problem.start, start.get(), d);
        rigid_body::poseToState(problem.goal, goalState.get(), d);
        pdef->setStartAndGoalStates(start, goalState);
        auto planner = std::make_shared<InteriorPoint>(si, problem.scene);
        planner->setProblemDefinition(pdef);
        planner->setRandomSeed(1);
        planner->setup();
        return planner;
    }

    /** A problem (planar_narrow unless named) from the planner's own first trajectory, with the planner's
        settings. */
    struct NarrowProblem
    {
        Problem problem;
        MotionProblemSettings settings;
        double radius{0.0};  //!< the planner's first region, in the scene's units
        Trajectory initial{2, 1};
        MotionGoal goal;

        /** The default rounds in the planner's first region. */
        TrustRegionSettings rounds() const
        {
            TrustRegionSettings trustRegion;
            trustRegion.radius = radius;
            return trustRegion;
        }

        /** \e configure changes the planner's parameters before its settings are taken. */
        explicit NarrowProblem(const std::string &file = "planar_narrow.cfg",
                               const std::function<void(InteriorPoint &)> &configure = {})
            : problem(loadProblem(problems + file))
        {
            const std::shared_ptr<InteriorPoint> planner = plannerOn(problem);
            if (configure)
                configure(*planner);
            initial = planner->firstTrajectory();
            settings = planner->scaledSettings();
            radius = planner->scaledTrustRegion().radius;
            settings.field = planner->problemField();
            goal = poseGoal(problem, initial);
        }
    };
}  // namespace

TEST(TrajectoryOptimizer, WarmStartResumesAConvergedSolveInAFewIterations)
{
    const NarrowProblem narrow;
    const Problem &problem = narrow.problem;
    MotionProblemSettings settings = narrow.settings;
    const MotionGoal &goal = narrow.goal;
    auto first = buildMotionProblem(problem.scene, narrow.initial, settings, goal);
    IpoptOptions options;
    options.stallTolerance = 0.0;  // run to Ipopt's own convergence
    options.maxIterations = 3000;
    const OptimizationResult cold =
        TrajectoryOptimizer::optimize(*first, ompl::base::plannerNonTerminatingCondition(), options);
    ASSERT_TRUE(cold.status == OptimizationStatus::SOLVED || cold.status == OptimizationStatus::ACCEPTABLE)
        << toString(cold.status);
    ASSERT_TRUE(cold.multipliers.fits(first->variableCount(), first->constraintCount()));
    EXPECT_GT(cold.barrier, 0.0);

    // The same problem from the converged point: cold, Ipopt pushes the point off its bounds and restarts mu at
    // 0.1; warm, with the multipliers and the last mu, it stays at the same optimum.
    auto again = [&](const Multipliers *warm)
    {
        auto nlp = buildMotionProblem(problem.scene, first->trajectory(), settings, goal);
        IpoptOptions resumed = options;
        if (warm)
        {
            resumed.numericOptions["mu_init"] = std::max(cold.barrier, 1e-9);
            resumed.numericOptions["warm_start_bound_push"] = 1e-9;
            resumed.numericOptions["warm_start_mult_bound_push"] = 1e-9;
            resumed.numericOptions["warm_start_slack_bound_push"] = 1e-9;
        }
        return TrajectoryOptimizer::optimize(*nlp, ompl::base::plannerNonTerminatingCondition(), resumed, {}, warm);
    };
    const OptimizationResult coldAgain = again(nullptr), warmAgain = again(&cold.multipliers);
    EXPECT_TRUE(endsAtUsableIterate(warmAgain.status)) << toString(warmAgain.status);
    // (It still takes some iterations: Ipopt rescales the problem at the new start, and the Gauss-Newton Hessian
    // converges linearly to its tolerance.)
    EXPECT_LT(2 * warmAgain.iterations, coldAgain.iterations);
    EXPECT_NEAR(warmAgain.objective, cold.objective, 1e-3 * std::abs(cold.objective));
}

TEST(TrajectoryOptimizer, MultipliersOfAnotherShapeAreNotUsed)
{
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    const Trajectory initial = Trajectory::straightLine(problem.start, problem.goal, 2, 20);
    auto nlp = buildMotionProblem(problem.scene, initial, MotionProblemSettings(), poseGoal(problem, initial));
    Multipliers wrong;
    wrong.lower.assign(nlp->variableCount(), 1.0);
    wrong.upper.assign(nlp->variableCount(), 1.0);
    wrong.constraints.assign(nlp->constraintCount() + 1, 1.0);  // one row too many
    ASSERT_FALSE(wrong.fits(nlp->variableCount(), nlp->constraintCount()));
    const OptimizationResult result =
        TrajectoryOptimizer::optimize(*nlp, ompl::base::plannerNonTerminatingCondition(), IpoptOptions(), {}, &wrong);
    EXPECT_NE(result.status, OptimizationStatus::FAILED) << result.message;
    EXPECT_GT(result.iterations, 0u);
}

TEST(TrajectoryNlp, RowKeysAreUniqueAndFollowTheirRowsAcrossRowSets)
{
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    const Trajectory initial = Trajectory::straightLine(problem.start, problem.goal, 2, 30);
    MotionProblemSettings settings;
    settings.collisionPerObstacle = true;
    const MotionGoal goal = poseGoal(problem, initial);
    auto all = buildMotionProblem(problem.scene, initial, settings, goal);
    settings.collisionReach = 2.0 * std::sqrt(3.0) * 0.05;  // leaves out the rows of the steps far from the wall
    auto near = buildMotionProblem(problem.scene, initial, settings, goal);
    ASSERT_LT(near->constraintCount(), all->constraintCount());

    const std::vector<std::uint64_t> allKeys = all->rowKeys(), nearKeys = near->rowKeys();
    ASSERT_EQ(allKeys.size(), all->constraintCount());
    ASSERT_EQ(nearKeys.size(), near->constraintCount());
    EXPECT_EQ(std::set<std::uint64_t>(allKeys.begin(), allKeys.end()).size(), allKeys.size());
    // Every row of the smaller set is a row of the larger one, with the same bounds.
    std::vector<double> allLower(allKeys.size()), allUpper(allKeys.size()), nearLower(nearKeys.size()),
        nearUpper(nearKeys.size());
    all->constraintBounds(allLower.data(), allUpper.data());
    near->constraintBounds(nearLower.data(), nearUpper.data());
    std::vector<double> allValues(allKeys.size()), nearValues(nearKeys.size());
    all->constraints(allValues.data());
    near->constraints(nearValues.data());
    for (std::size_t i = 0; i < nearKeys.size(); ++i)
    {
        const auto it = std::find(allKeys.begin(), allKeys.end(), nearKeys[i]);
        ASSERT_NE(it, allKeys.end()) << "row " << i;
        const std::size_t j = static_cast<std::size_t>(it - allKeys.begin());
        EXPECT_EQ(nearLower[i], allLower[j]);
        EXPECT_EQ(nearUpper[i], allUpper[j]);
        EXPECT_NEAR(nearValues[i], allValues[j], 1e-12) << "row " << i << " is not the same constraint";
    }
}

TEST(TrustRegionSolver, WarmAndColdSequencesBothEndAtAValidPathThroughTheSlot)
{
    const NarrowProblem narrow;
    auto si = createSpaceInformation(narrow.problem.scene);
    for (const bool warm : {true, false})
    {
        TrustRegionSettings trustRegion = narrow.rounds();
        trustRegion.warmStart = warm;
        if (!warm)
            trustRegion.coldRoundIterations = 50;  // every round a whole homotopy: the sequence before warm starts
        const TrustRegionSolver solver(narrow.problem.scene, narrow.settings, narrow.goal, IpoptOptions(), trustRegion);
        Trajectory trajectory = narrow.initial;
        const OptimizationResult result =
            solver.solve(trajectory, ompl::base::plannerNonTerminatingCondition(), {}, {});
        SCOPED_TRACE(warm ? "warm" : "cold");
        // A cold sequence may end on a round's iteration limit once rounds stop getting anywhere; a warm one
        // converges.
        if (warm)
        {
            EXPECT_TRUE(endsAtUsableIterate(result.status)) << toString(result.status);
        }
        EXPECT_NE(result.status, OptimizationStatus::FAILED);
        EXPECT_GT(result.rounds, 1u);
        EXPECT_LT(result.constraintViolation, 1e-3);
        EXPECT_GE(result.time, result.evaluationTime + result.linearSolverTime);
        ompl::geometric::PathGeometric path = trajectory.toPath(si);
        EXPECT_TRUE(PathVerifier(si, narrow.problem.scene).verify(path).valid);
        EXPECT_LT(
            (trajectory.configurations().col(trajectory.steps()).head(2) - narrow.problem.goal.translation().head(2))
                .norm(),
            1e-3);
    }
}

namespace
{
    /** What a trust-region sequence with \e trustRegion did on \e narrow, after checking that it ended at a
        feasible, valid path. */
    struct SequenceEnd
    {
        unsigned int rounds, iterations;
        double objective;
    };

    SequenceEnd solvedSequence(const NarrowProblem &narrow, const TrustRegionSettings &trustRegion)
    {
        auto si = createSpaceInformation(narrow.problem.scene);
        const TrustRegionSolver solver(narrow.problem.scene, narrow.settings, narrow.goal, IpoptOptions(), trustRegion);
        Trajectory trajectory = narrow.initial;
        const OptimizationResult result = solver.solve(trajectory, ompl::base::plannerNonTerminatingCondition());
        EXPECT_TRUE(endsAtUsableIterate(result.status)) << toString(result.status);
        EXPECT_LT(result.constraintViolation, 1e-4);
        EXPECT_TRUE(PathVerifier(si, narrow.problem.scene).verify(trajectory.toPath(si)).valid);
        return {result.rounds, result.iterations, result.objective};
    }
}  // namespace

TEST(TrustRegionSolver, ARoundConvergingInsideItsRegionGoesOnAndIsTheLast)
{
    // planar_narrow: rounds that stop at their budget need a fourth round and a polish after the third, which ends
    // well inside its region; going on there ends the sequence in that round, converged to the full tolerance, at a
    // path as good.
    const NarrowProblem narrow;
    std::map<double, SequenceEnd> ends;
    for (const double fraction : {0.0, 0.5})
    {
        SCOPED_TRACE(fraction);
        TrustRegionSettings trustRegion = narrow.rounds();
        trustRegion.interiorFraction = fraction;
        ends[fraction] = solvedSequence(narrow, trustRegion);
    }
    EXPECT_LT(ends[0.5].rounds, ends[0.0].rounds);
    EXPECT_LE(ends[0.5].rounds, 3u);
    EXPECT_NEAR(ends[0.5].objective, ends[0.0].objective, 1e-2 * ends[0.0].objective);
}

TEST(TrustRegionSolver, ARoundFeasibleAtItsRegionsEdgeEndsThere)
{
    // cartesian_narrow: the first two rounds reach their region's edge within 2-4 iterations and, with their whole
    // budget, spend the rest against the box. Ended after two feasible iterations at the edge, the next round starts
    // there: fewer iterations in all, to a path as good.
    const NarrowProblem narrow("cartesian_narrow.cfg");
    std::map<int, SequenceEnd> ends;
    for (const int edge : {0, 2})
    {
        SCOPED_TRACE(edge);
        TrustRegionSettings trustRegion = narrow.rounds();
        trustRegion.edgeIterations = edge;
        ends[edge] = solvedSequence(narrow, trustRegion);
    }
    // Measured: 39 iterations without the rule, 19 with it, the objective the same to 1e-4.
    EXPECT_LT(ends[2].iterations, 0.75 * ends[0].iterations);
    EXPECT_LT(ends[2].objective, 1.01 * ends[0].objective);
}

TEST(TrustRegionSolver, StoppedAfterAFeasibleRoundEndReturnsThatRoundEnd)
{
    // planar_narrow's sequence: round 3 ends feasible on its iteration limit (its 33rd progress call: Ipopt reports
    // iteration 0 too), round 4 converges. A termination condition that fires in round 4 leaves the sequence STOPPED;
    // the kept feasible round end is offered to accept and is the result when accepted, and the stopped iterate when
    // not. (Rounds that stop at their budget: with interiorFraction, round 3 would go on inside its region and be
    // the last one.) The sequence is the one of SE(3)'s defaults, without the softmin's curvature and with the
    // smaller first region (the plane's defaults converge in fewer rounds).
    const NarrowProblem narrow("planar_narrow.cfg",
                               [](InteriorPoint &planner)
                               {
                                   planner.setConstraintCurvature(false);
                                   planner.setTrustRegion(0.2);
                               });
    const IpoptOptions options;
    TrustRegionSettings rounds = narrow.rounds();
    rounds.interiorFraction = 0.0;
    for (const bool accepting : {true, false})
    {
        SCOPED_TRACE(accepting ? "accepting" : "refusing");
        const TrustRegionSolver solver(narrow.problem.scene, narrow.settings, narrow.goal, options, rounds);
        unsigned int iterations = 0;
        const ompl::base::PlannerTerminationCondition ptc([&iterations] { return iterations >= 36; });
        std::vector<Trajectory> offered;
        const auto accept = [&](const Trajectory &candidate)
        {
            offered.push_back(candidate);
            return accepting;
        };
        Trajectory trajectory = narrow.initial;
        const OptimizationResult result = solver.solve(
            trajectory, ptc, [&iterations](unsigned int, double, double) { ++iterations; }, {}, accept);
        ASSERT_GE(result.rounds, 4u);
        ASSERT_FALSE(offered.empty());
        EXPECT_LE(offered.size(), accepting ? 1u : TrustRegionSolver::kFallbackChecks);
        if (accepting)
        {
            EXPECT_EQ(result.status, OptimizationStatus::FEASIBLE);
            EXPECT_TRUE(result.fellBack);
            EXPECT_LE(result.constraintViolation, options.constraintTolerance);
            EXPECT_TRUE(trajectory.configurations().isApprox(offered.front().configurations()));
        }
        else
        {
            EXPECT_EQ(result.status, OptimizationStatus::STOPPED);
            EXPECT_FALSE(result.fellBack);
        }
    }
}

TEST(InteriorPoint, FlowInitializationTurnsTheBarOneWay)
{
    // The bar starts and ends upright and the flow is across it: turning "the nearer end" at every step alone would
    // flip it by half a turn wherever the flow's direction wobbles. Consecutive orientations stay close.
    const NarrowProblem narrow;
    const Eigen::MatrixXd &q = narrow.initial.configurations();
    for (unsigned int t = 1; t <= narrow.initial.steps(); ++t)
        EXPECT_LT(std::abs(q(2, t) - q(2, t - 1)), 0.5) << "step " << t;
}

namespace
{
    // A slot the bar must pass lengthwise, entered from below-left and left towards below-right (the generator's
    // random_slot_4, benchmarks/make_random_problems.py --seed 2026): with the nearer end of the bar ahead at the
    // start, the bar leaves the slot pointing the wrong way and turns nearly a whole turn to its goal.
    const char *slotProblem = R"([problem]
name = slot
start.x = -1.4
start.y = 0.1435
start.theta = 2.104094
goal.x = 1.4
goal.y = -0.4617
goal.theta = 2.512652
volume.min.x = -2.0
volume.min.y = -2.0
volume.max.x = 2.0
volume.max.y = 2.0
[robot]
bar = 1.0 0.1 10
[obstacles]
box.1 = -0.0184 -1.0548 0.6718 3.8904
box.2 = -0.0184 2.0293 0.6718 1.9415
)";

    /** The planner on \e problem, ranking the flow's orientations or not. */
    std::shared_ptr<InteriorPoint> plannerOn(const Problem &problem, bool orientationSearch)
    {
        std::shared_ptr<InteriorPoint> planner = plannerOn(problem);
        planner->setOrientationSearch(orientationSearch);
        return planner;
    }

    /** The total turn of a planar trajectory, radians. */
    double totalTurn(const Trajectory &trajectory)
    {
        double turn = 0.0;
        for (unsigned int t = 1; t <= trajectory.steps(); ++t)
            turn += std::abs(trajectory.configurations()(2, t) - trajectory.configurations()(2, t - 1));
        return turn;
    }
}  // namespace

TEST(InteriorPoint, FlowInitializationRanksTheBarsEndsAndStartsFromTheShorterTurn)
{
    const Problem problem = parseProblem(slotProblem, "slot.cfg");
    // Start 2.10 rad, lengthwise in the slot (0 or pi), goal 2.51: through pi the bar turns about 1.7 rad plus its
    // turns along the curved route (3.8 in all); through 0, with the nearer end ahead, about 6.1.
    const double searched = totalTurn(plannerOn(problem, true)->firstTrajectory());
    const double nearerEnd = totalTurn(plannerOn(problem, false)->firstTrajectory());
    EXPECT_LT(searched, 1.5 * M_PI);
    EXPECT_GT(nearerEnd, 1.5 * M_PI);

    // And the solve from it ends at the shorter path: the start's turn decides the homotopy the optimum is in.
    auto planner = plannerOn(problem, true);
    ASSERT_EQ(planner->solve(30.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    auto path = planner->getProblemDefinition()->getSolutionPath();
    ASSERT_TRUE(path);
    EXPECT_LT(path->length(), 5.5);  // through 0: 6.9
}

TEST(TrustRegionSolver, AProblemIsBuiltAgainOnlyWhenARoundsReachHasRowsItLacks)
{
    // planar_narrow: every round's reach has the rows of the first, so one NLP serves the sequence; on
    // cartesian_narrow a round's reach gains rows, and the NLP is built again, never more than once a round.
    for (const char *file : {"planar_narrow.cfg", "cartesian_narrow.cfg"})
    {
        SCOPED_TRACE(file);
        const NarrowProblem narrow(file);
        const TrustRegionSolver solver(narrow.problem.scene, narrow.settings, narrow.goal, IpoptOptions(),
                                       narrow.rounds());
        Trajectory trajectory = narrow.initial;
        const OptimizationResult result = solver.solve(trajectory, ompl::base::plannerNonTerminatingCondition());
        EXPECT_TRUE(endsAtUsableIterate(result.status)) << toString(result.status);
        ASSERT_GT(result.rounds, 1u);
        EXPECT_GE(result.nlpBuilds, 1u);
        EXPECT_LE(result.nlpBuilds, result.rounds);
        if (std::string(file) == "planar_narrow.cfg")
        {
            EXPECT_EQ(result.nlpBuilds, 1u);
        }
    }
}
