// The trajectory NLP against finite differences: objective gradient, constraint Jacobian and the Gauss-Newton
// Hessian, on random trajectories in SE(2) and SE(3); and the pattern declares every nonzero.

#include "FiniteDifference.h"
#include "NlpMaps.h"

#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/optimization/MotionProblem.h"
#include "ompl_ip/optimization/constraints/CollisionConstraint.h"
#include "ompl_ip/optimization/costs/CliqueCost.h"
#include "ompl_ip/robot/Rotation.h"

#include <gtest/gtest.h>

#include <limits>

#include <filesystem>
#include <fstream>

#include <cmath>
#include <random>

using namespace ompl_ip;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    struct Case
    {
        std::string file;
        MotionGoal::Type goal;
        Attractor attractor{Attractor::EUCLIDEAN};
        bool riemannian{false};   //!< with the geodesic and flow terms
        bool perObstacle{false};  //!< collision rows per step and obstacle
        bool production{false};   //!< InteriorPoint's settings: softmin temperature, step bound, rows per obstacle
        CollisionSampling sampling{CollisionSampling::MIDPOINTS};  //!< where collisions are constrained
    };

    /** A random trajectory near the straight line of \e problem, T = 8, with random chart centres. */
    Trajectory randomTrajectory(const Problem &problem, std::mt19937 &rng, unsigned int steps = 8)
    {
        const unsigned int d = problem.scene->dimension();
        Trajectory trajectory = Trajectory::straightLine(problem.start, problem.goal, d, steps);
        std::normal_distribution<double> normal(0.0, 0.3);
        for (unsigned int t = 1; t < steps; ++t)  // the last chart stays on the goal
        {
            for (Eigen::Index i = 0; i < trajectory.configurations().rows(); ++i)
                trajectory.configurations()(i, t) += normal(rng);
            if (d == 3)
                trajectory.references()[t] =
                    rotation::exp(Eigen::Vector3d(normal(rng), normal(rng), normal(rng))) * trajectory.references()[t];
        }
        return trajectory;
    }

    MotionProblemSettings allTerms(const Problem &problem, const Case &c)
    {
        MotionProblemSettings settings;
        settings.velocityWeight = 0.5;
        settings.posturalWeight = 2.0;
        settings.posturalPose = problem.goal;
        settings.softminTemperature = 20.0;  // smooth enough for central differences
        settings.attractor = c.attractor;
        settings.collisionPerObstacle = c.perObstacle;
        settings.collisionSampling = c.sampling;
        if (c.production)
        {
            // What InteriorPoint solves with (its defaults in the problem's units): the temperature of a nearly
            // hard minimum, and the step bound.
            const double unit = 2.0 * problem.scene->robot().boundingRadius();
            settings.softminTemperature = 1000.0 / unit;
            settings.maxStep = 0.0;  // 4 r_min
            settings.collisionPerObstacle = true;
        }
        if (c.riemannian)
        {
            settings.geodesicWeight = 3.0;
            settings.flowWeight = 2.0;
            settings.geometryLengthScale = 0.5;
        }
        if (c.riemannian || c.attractor == Attractor::GEODESIC)
        {
            HeatMethodSettings heat;
            heat.resolution = problem.scene->dimension() == 2 ? 100 : 32;
            heat.inflation = 0.5 * problem.scene->robot().minRadius();
            const Eigen::Vector3d effector =
                problem.goal * problem.scene->robot().keypoints()[problem.scene->robot().endEffector()].position;
            settings.field = std::make_shared<GeodesicField>(*problem.scene, effector, heat);
        }
        return settings;
    }
}  // namespace

class TrajectoryNlpDerivatives : public ::testing::TestWithParam<Case>
{
};

TEST_P(TrajectoryNlpDerivatives, MatchFiniteDifferences)
{
    const Problem problem = loadProblem(problems + GetParam().file);
    std::mt19937 rng(11);
    MotionGoal goal;
    goal.type = GetParam().goal;
    goal.pose = problem.goal;
    goal.angle = M_PI / 2;
    goal.point = problem.goal * problem.scene->robot().keypoints()[problem.scene->robot().endEffector()].position;
    test::Tolerance tolerance;
    tolerance.absolute = 1e-5;
    tolerance.relative = 1e-5;
    for (int trial = 0; trial < 5; ++trial)
    {
        const Trajectory initial = randomTrajectory(problem, rng);
        auto nlp = buildMotionProblem(problem.scene, initial, allTerms(problem, GetParam()), goal);
        Eigen::VectorXd x(nlp->variableCount());
        nlp->initialPoint(x.data());
        // Move off the chart centres too, so that the SE(3) right Jacobian is exercised.
        std::normal_distribution<double> small(0.0, 0.2);
        for (Eigen::Index i = 0; i < x.size(); ++i)
            x[i] += small(rng);

        if (GetParam().production)
        {
            bool stepBound = false;
            for (const auto &block : nlp->constraintBlocks())
                stepBound = stepBound || std::get<0>(block) == "step bound";
            EXPECT_TRUE(stepBound) << "the production settings include StepBoundConstraint";
        }
        test::NlpObjectiveMap objective(*nlp);
        test::NlpConstraintMap constraints(*nlp);
        test::NlpResidualMap residuals(*nlp);
        EXPECT_TRUE(test::jacobianMatches(objective, x, tolerance)) << "trial " << trial;
        EXPECT_TRUE(test::jacobianMatches(constraints, x, tolerance)) << "trial " << trial;
        EXPECT_TRUE(test::jacobianMatches(residuals, x, tolerance)) << "trial " << trial;

        // The Gauss-Newton Hessian is J^T J of the finite-difference residual Jacobian, lower triangle.
        const Eigen::MatrixXd J = test::numericJacobian(residuals, x, 1e-6);
        const Eigen::MatrixXd expected = J.transpose() * J;
        nlp->setVariables(x.data());
        std::vector<int> rows(nlp->hessianNonzeroCount()), columns(rows.size());
        std::vector<double> values(rows.size());
        nlp->hessianStructure(rows.data(), columns.data());
        nlp->hessianValues(1.0, nullptr, values.data());
        Eigen::MatrixXd H = Eigen::MatrixXd::Zero(x.size(), x.size());
        for (std::size_t e = 0; e < rows.size(); ++e)
        {
            ASSERT_GE(rows[e], columns[e]) << "Ipopt takes the lower triangle";
            H(rows[e], columns[e]) = values[e];
        }
        const Eigen::MatrixXd full = H + H.transpose() - Eigen::MatrixXd(H.diagonal().asDiagonal());
        EXPECT_LT((full - expected).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + expected.cwiseAbs().maxCoeff()));
        // Band structure: nothing couples steps more than two apart.
        const int n = static_cast<int>(initial.configurationSize());
        for (std::size_t e = 0; e < rows.size(); ++e)
            EXPECT_LE(rows[e] / n - columns[e] / n, 2);

        // No finite-difference nonzero outside the declared constraint pattern.
        const Eigen::MatrixXd numeric = test::numericJacobian(constraints, x, 1e-6);
        std::vector<int> jr(nlp->jacobianNonzeroCount()), jc(jr.size());
        nlp->jacobianStructure(jr.data(), jc.data());
        Eigen::MatrixXi declared = Eigen::MatrixXi::Zero(numeric.rows(), numeric.cols());
        for (std::size_t e = 0; e < jr.size(); ++e)
            declared(jr[e], jc[e]) = 1;
        for (Eigen::Index i = 0; i < numeric.rows(); ++i)
            for (Eigen::Index j = 0; j < numeric.cols(); ++j)
            {
                if (!declared(i, j))
                {
                    EXPECT_LT(std::abs(numeric(i, j)), 1e-9) << "undeclared nonzero at (" << i << ", " << j << ")";
                }
            }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, TrajectoryNlpDerivatives,
    ::testing::Values(Case{"planar_narrow.cfg", MotionGoal::Type::POSE},
                      Case{"planar_narrow.cfg", MotionGoal::Type::KEYPOINT},
                      Case{"cartesian_narrow.cfg", MotionGoal::Type::POSE},
                      Case{"cartesian_maze.cfg", MotionGoal::Type::KEYPOINT},
                      Case{"planar_narrow.cfg", MotionGoal::Type::KEYPOINT, Attractor::NATURAL, true},
                      Case{"planar_narrow.cfg", MotionGoal::Type::POSE, Attractor::GEODESIC, true},
                      Case{"cartesian_narrow.cfg", MotionGoal::Type::KEYPOINT, Attractor::GEODESIC, true},
                      Case{"cartesian_maze.cfg", MotionGoal::Type::POSE, Attractor::NATURAL, true},
                      Case{"planar_narrow.cfg", MotionGoal::Type::KEYPOINT, Attractor::EUCLIDEAN, false, true},
                      Case{"cartesian_narrow.cfg", MotionGoal::Type::POSE, Attractor::GEODESIC, true, true},
                      Case{"planar_narrow.cfg", MotionGoal::Type::POSE, Attractor::GEODESIC, true, true, true},
                      Case{"cartesian_narrow.cfg", MotionGoal::Type::POSE, Attractor::GEODESIC, true, true, true},
                      Case{"cartesian_maze.cfg", MotionGoal::Type::KEYPOINT, Attractor::EUCLIDEAN, false, true, true},
                      Case{"planar_narrow.cfg", MotionGoal::Type::POSE, Attractor::EUCLIDEAN, false, false, false,
                           CollisionSampling::SWEPT},
                      Case{"cartesian_maze.cfg", MotionGoal::Type::KEYPOINT, Attractor::EUCLIDEAN, false, true, false,
                           CollisionSampling::SWEPT},
                      Case{"planar_narrow.cfg", MotionGoal::Type::POSE, Attractor::GEODESIC, true, true, true,
                           CollisionSampling::SWEPT},
                      Case{"cartesian_narrow.cfg", MotionGoal::Type::POSE, Attractor::GEODESIC, true, true, true,
                           CollisionSampling::SWEPT}),
    [](const ::testing::TestParamInfo<Case> &info)
    {
        std::string name = info.param.file.substr(0, info.param.file.find('.'));
        name += info.param.goal == MotionGoal::Type::POSE ? "_pose" : "_keypoint";
        name += "_" + toString(info.param.attractor);
        return name + (info.param.riemannian ? "_riemannian" : "") + (info.param.perObstacle ? "_per_obstacle" : "") +
               (info.param.production ? "_production" : "") +
               (info.param.sampling == CollisionSampling::SWEPT ? "_swept" : "");
    });

TEST(CollisionConstraint, SoftminCurvatureMatchesFiniteDifferencesAtTheProductionTemperature)
{
    // A point robot (one sphere at its origin) between two walls it sees in their face regions: every pair
    // distance is affine in the configuration, so the Hessian of sum_i lambda_i g_i is exactly the softmin's own
    // curvature, which CollisionConstraint adds weighted by min(lambda, 0). The points sit where the two walls are
    // within 1 / beta of equally close, where that curvature is largest (beta: InteriorPoint's 1000 per unit).
    const std::filesystem::path file = std::filesystem::temp_directory_path() / "ompl_ip_softmin_curvature.cfg";
    {
        std::ofstream out(file);
        out << "[problem]\nstart.x = -1\nstart.y = -1\nstart.theta = 0\ngoal.x = -0.5\ngoal.y = -0.5\n"
               "goal.theta = 0\nvolume.min.x = -4\nvolume.min.y = -4\nvolume.max.x = 4\nvolume.max.y = 4\n"
               "[robot]\nsphere.1 = 0 0 0.05\n[obstacles]\nbox.1 = 0.75 0 0.5 20\nbox.2 = 0 0.75 20 0.5\n";
    }
    const Problem problem = loadProblem(file.string());
    std::filesystem::remove(file);
    std::mt19937 rng(5);
    std::normal_distribution<double> near(0.0, 5e-4), along(0.0, 0.1);
    std::uniform_real_distribution<double> multiplier(-3.0, 1.0);
    const unsigned int T = 6;
    Trajectory initial = Trajectory::straightLine(problem.start, problem.goal, 2, T);
    for (unsigned int t = 1; t <= T; ++t)
    {
        const double diagonal = -0.2 + along(rng);
        initial.configurations()(0, t) = diagonal + near(rng);
        initial.configurations()(1, t) = diagonal + near(rng);
    }
    // Swept rows: the point's segment between two steps stays in both walls' face regions, so its distances are
    // affine too; their curvature comes from the distances the Jacobian's evaluation kept (the Hessian is asked at
    // the point of the last Jacobian), and must equal the curvature computed afresh.
    for (const CollisionSampling sampling :
         {CollisionSampling::STEPS, CollisionSampling::MIDPOINTS, CollisionSampling::SWEPT})
    {
        SCOPED_TRACE(toString(sampling));
        const double beta = 1000.0 / (2.0 * problem.scene->robot().boundingRadius());
        TrajectoryNlp nlp(problem.scene->robot(), initial, Eigen::VectorXd::Constant(3, -10.0),
                          Eigen::VectorXd::Constant(3, 10.0));
        auto constraint =
            std::make_shared<CollisionConstraint>(problem.scene, nlp.evaluation(), 0.01, beta, sampling, true, false);
        nlp.addConstraint(constraint);
        nlp.setup();
        std::vector<double> lambda(nlp.constraintCount());
        for (double &l : lambda)
            l = multiplier(rng);  // both signs: positive multipliers must add nothing
        Eigen::VectorXd x(nlp.variableCount());
        nlp.initialPoint(x.data());
        std::vector<double> negative = lambda;
        for (double &l : negative)
            l = std::min(l, 0.0);
        test::NlpCurvatureMap curvature(nlp, lambda), expected(nlp, negative);
        // The curvature with all the multipliers is that of their negative part (the part Ipopt's lower-bounded
        // rows give), and it is the finite-difference Hessian of that part's Lagrangian.
        Eigen::MatrixXd withAll(x.size(), x.size()), withNegative(x.size(), x.size());
        curvature.jacobian(x, withAll);
        expected.jacobian(x, withNegative);
        EXPECT_LT((withAll - withNegative).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_GT(withNegative.cwiseAbs().maxCoeff(), 1.0) << "the points should be where the softmin bends";
        test::Tolerance tolerance;
        tolerance.absolute = 1e-4;
        tolerance.relative = 1e-4;
        EXPECT_TRUE(test::jacobianMatches(expected, x, tolerance));

        // The same curvature from the term directly: after an evaluation of its Jacobian at x with the same data
        // (re-using its distances) and with fresh data at the same x (computed afresh).
        std::vector<int> patternRows, patternColumns;
        constraint->curvaturePattern(patternRows, patternColumns);
        std::vector<double> kept(patternRows.size()), fresh(patternRows.size());
        nlp.setVariables(x.data());
        const std::unique_ptr<TermData> data = constraint->createData(), freshData = constraint->createData();
        std::vector<double> values(constraint->rowCount());
        std::vector<int> rows, columns;
        constraint->pattern(rows, columns);
        std::vector<double> jacobianValues(rows.size());
        constraint->evaluate(nlp.evaluation(), *data, values.data(), jacobianValues.data());
        constraint->curvature(nlp.evaluation(), *data, lambda.data(), kept.data());
        TrajectoryEvaluation other(problem.scene->robot(), initial);
        other.update(x.data());
        constraint->curvature(other, *freshData, lambda.data(), fresh.data());
        for (std::size_t e = 0; e < kept.size(); ++e)
            EXPECT_NEAR(kept[e], fresh[e], 1e-12 * (1.0 + std::abs(fresh[e]))) << "entry " << e;
    }
}

TEST(CliqueCost, AccelerationVanishesOnlyForRestingTrajectoriesAndGrowsWithCurvature)
{
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    Trajectory still = Trajectory::straightLine(problem.start, problem.start, 2, 10);
    TrajectoryEvaluation evaluation(problem.scene->robot(), still);
    auto cost = CliqueCost::acceleration(1.0, evaluation, 0.45);
    Eigen::VectorXd r(cost->residualCount());
    cost->evaluateOnce(evaluation, r.data(), nullptr);
    EXPECT_LT(r.norm(), 1e-12);
    EXPECT_EQ(cost->residualCount(), 11u * 3u);  // T + 1 cliques, rest at both ends

    // Moving from start to goal in a straight line costs the starting and stopping only; the same motion bent
    // sideways by a bump of height a costs more, and more for a higher bump.
    const Trajectory line = Trajectory::straightLine(problem.start, problem.goal, 2, 10);
    TrajectoryEvaluation moving(problem.scene->robot(), line);
    auto movingCost = CliqueCost::acceleration(1.0, moving, 0.45);
    auto costOf = [&](double a)
    {
        Trajectory bent = line;
        for (unsigned int t = 1; t < 10; ++t)
            bent.configurations()(1, t) += a * std::sin(M_PI * t / 10.0);
        const Eigen::MatrixXd x = bent.configurations().rightCols(10);
        moving.update(x.data());
        movingCost->evaluateOnce(moving, r.data(), nullptr);
        return r.squaredNorm();
    };
    const double straight = costOf(0.0), low = costOf(0.2), high = costOf(0.5);
    EXPECT_GT(straight, 1e-6);
    EXPECT_GT(low, 1.05 * straight);
    EXPECT_GT(high, 1.05 * low);
}

TEST(CollisionConstraint, PerObstacleRowsHoldABodyBetweenOppositeWalls)
{
    // The bar lies along the hole's axis, centred: every wall of the hole is equally close.
    const Problem problem = loadProblem(problems + "cartesian_narrow.cfg");
    const Trajectory centred =
        Trajectory::straightLine(Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), 3, 4);
    TrajectoryEvaluation evaluation(problem.scene->robot(), centred);
    const unsigned int n = centred.configurationSize(), T = centred.steps();
    const std::size_t M = problem.scene->obstacles().size();
    ASSERT_EQ(M, 4u);

    // One row per step: the four walls' pulls cancel, the linearization sees no wall at all.
    const CollisionConstraint single(problem.scene, evaluation, 0.0, 1000.0, CollisionSampling::STEPS, false, false);
    ASSERT_EQ(single.rowCount(), T);
    Eigen::VectorXd values(single.rowCount()), jacobian(single.rowCount() * n);
    single.evaluateOnce(evaluation, values.data(), jacobian.data());
    // The softmin lies below the minimum by at most log(pairs) / beta: 16 equally close pairs here.
    EXPECT_LE(values[0], 0.175 - 0.05);
    EXPECT_GE(values[0], 0.175 - 0.05 - std::log(16.0) / 1000.0 - 1e-9);
    EXPECT_LT(jacobian.head(3).norm(), 0.05);

    // One row per step and obstacle: each wall keeps its own half-space.
    const CollisionConstraint perObstacle(problem.scene, evaluation, 0.0, 1000.0, CollisionSampling::STEPS, false,
                                          true);
    ASSERT_EQ(perObstacle.rowCount(), T * M);
    values.resize(perObstacle.rowCount());
    jacobian.resize(perObstacle.rowCount() * n);
    perObstacle.evaluateOnce(evaluation, values.data(), jacobian.data());
    const Eigen::Vector3d away[4] = {{0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};  // box.1 .. box.4 of the cfg
    for (unsigned int t = 0; t < T; ++t)
        for (std::size_t j = 0; j < M; ++j)
        {
            const std::size_t row = t * M + j;
            EXPECT_LE(values[static_cast<Eigen::Index>(row)], 0.175 - 0.05) << "row " << row;
            EXPECT_GE(values[static_cast<Eigen::Index>(row)], 0.175 - 0.05 - std::log(4.0) / 1000.0 - 1e-9);
            const Eigen::Vector3d gradient = jacobian.segment<3>(static_cast<Eigen::Index>(row * n));
            EXPECT_LT((gradient - away[j]).norm(), 1e-6) << "row " << row;
        }
}

TEST(TrajectoryNlp, RecentredItIsTheProblemBuiltAtTheNewCentreInItsRegion)
{
    const Problem problem = loadProblem(problems + "cartesian_narrow.cfg");
    const Trajectory initial = Trajectory::straightLine(problem.start, problem.goal, 3, 6);
    MotionProblemSettings settings;
    settings.rotationScale = 0.5;
    MotionGoal goal;
    goal.type = MotionGoal::Type::POSE;
    goal.pose = problem.goal;
    const auto nlp = buildMotionProblem(problem.scene, initial, settings, goal);
    const unsigned int n = initial.configurationSize(), N = nlp->variableCount();
    // A new centre: the steps moved and turned, then re-based (new chart centres), the goal's chart kept.
    Trajectory centre = initial;
    for (unsigned int t = 1; t < centre.steps(); ++t)
        centre.configurations().col(t) += (Eigen::VectorXd(6) << 0.05, -0.03, 0.02, 0.1, -0.2, 0.05).finished();
    centre.rebase();
    Eigen::VectorXd radius(n);
    radius << 0.1, 0.1, 0.1, 0.2, 0.2, 0.2;
    const Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(centre.configurations().data() + n, N);
    const Eigen::VectorXd r = radius.replicate(centre.steps(), 1);
    nlp->recentre(centre, x0 - r, x0 + r);

    Eigen::VectorXd lower(N), upper(N), x(N);
    nlp->variableBounds(lower.data(), upper.data());
    nlp->initialPoint(x.data());
    for (unsigned int i = 0; i < N; ++i)
    {
        const bool position = i % n < 3;
        const double low = position ? std::max(x0[i] - r[i], problem.scene->lowerBound()[i % n]) : x0[i] - r[i];
        const double high = position ? std::min(x0[i] + r[i], problem.scene->upperBound()[i % n]) : x0[i] + r[i];
        EXPECT_NEAR(lower[i], low, 1e-12) << i;
        EXPECT_NEAR(upper[i], high, 1e-12) << i;
        EXPECT_NEAR(x[i], std::min(std::max(x0[i], low), high), 1e-12) << i;
    }
    // Its rows and objective are those of the problem built at the new centre, here and at a point nearby.
    const auto built = buildMotionProblem(problem.scene, centre, settings, goal);
    ASSERT_EQ(built->constraintCount(), nlp->constraintCount());
    ASSERT_EQ(built->jacobianNonzeroCount(), nlp->jacobianNonzeroCount());
    Eigen::VectorXd point = x;
    for (int pass = 0; pass < 2; ++pass)
    {
        nlp->setVariables(point.data());
        built->setVariables(point.data());
        Eigen::VectorXd g(nlp->constraintCount()), h(nlp->constraintCount());
        nlp->constraints(g.data());
        built->constraints(h.data());
        EXPECT_LT((g - h).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_NEAR(nlp->objective(), built->objective(), 1e-12 * std::max(1.0, std::abs(built->objective())));
        std::vector<double> a(nlp->jacobianNonzeroCount()), b(a.size());
        nlp->jacobianValues(a.data());
        built->jacobianValues(b.data());
        for (std::size_t e = 0; e < a.size(); ++e)
            EXPECT_NEAR(a[e], b[e], 1e-12) << e;
        point += Eigen::VectorXd::Constant(N, 0.01);
    }
    // A centre of another shape, or a region with lower above upper, is refused.
    EXPECT_THROW(nlp->recentre(Trajectory::straightLine(problem.start, problem.goal, 3, 7), x0 - r, x0 + r),
                 ompl::Exception);
    EXPECT_THROW(nlp->recentre(centre, x0 + r, x0 - r), ompl::Exception);
    // Narrowing to an empty box is refused.
    TrajectoryNlp bare(problem.scene->robot(), initial, Eigen::VectorXd::Constant(n, -1.0),
                       Eigen::VectorXd::Constant(n, 1.0));
    EXPECT_THROW(bare.limitVariables(Eigen::VectorXd::Constant(N, 2.0), Eigen::VectorXd::Constant(N, 3.0)),
                 ompl::Exception);
}

TEST(TrajectoryNlp, ARowLeftOutIsFreeAndFrozenUntilItTakesPartAgain)
{
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    const Trajectory initial = Trajectory::straightLine(problem.start, problem.goal, 2, 20);
    MotionProblemSettings settings;
    settings.collisionPerObstacle = true;
    settings.constraintCurvature = true;
    MotionGoal goal;
    goal.pose = problem.goal;
    const auto nlp = buildMotionProblem(problem.scene, initial, settings, goal);
    const unsigned int m = nlp->constraintCount(), N = nlp->variableCount();
    std::vector<double> lower(m), upper(m), g(m), before(m), jacobian(nlp->jacobianNonzeroCount());
    std::vector<int> rows(jacobian.size()), columns(jacobian.size());
    nlp->jacobianStructure(rows.data(), columns.data());
    nlp->constraints(before.data());
    std::vector<bool> active(m, true);
    for (unsigned int row = 0; row < m; row += 3)
        active[row] = false;
    nlp->setActiveRows(active);
    // At another point: the rows left out keep their values, have no bounds and no Jacobian; the others are
    // evaluated there.
    Eigen::VectorXd x(N);
    nlp->initialPoint(x.data());
    x.array() += 0.05;
    nlp->setVariables(x.data());
    nlp->constraints(g.data());
    nlp->constraintBounds(lower.data(), upper.data());
    nlp->jacobianValues(jacobian.data());
    const auto fresh = buildMotionProblem(problem.scene, initial, settings, goal);
    fresh->setVariables(x.data());
    std::vector<double> now(m);
    fresh->constraints(now.data());
    for (unsigned int row = 0; row < m; ++row)
    {
        SCOPED_TRACE(row);
        if (active[row])
        {
            EXPECT_EQ(g[row], now[row]);
            EXPECT_TRUE(std::isfinite(lower[row]) || std::isfinite(upper[row]));
        }
        else
        {
            EXPECT_EQ(g[row], before[row]);
            EXPECT_EQ(lower[row], -std::numeric_limits<double>::infinity());
            EXPECT_EQ(upper[row], std::numeric_limits<double>::infinity());
        }
    }
    for (std::size_t e = 0; e < jacobian.size(); ++e)
    {
        if (!active[static_cast<std::size_t>(rows[e])])
        {
            EXPECT_EQ(jacobian[e], 0.0) << e;
        }
    }
    // The curvature of the rows left out is not in the Hessian: their multipliers count as zero.
    std::vector<double> multipliers(m, 0.5), withLeftOut(m, 0.5);
    for (unsigned int row = 0; row < m; ++row)
    {
        multipliers[row] = active[row] ? 0.5 : 0.0;
        withLeftOut[row] = active[row] ? 0.5 : 2.0;
    }
    std::vector<double> h(nlp->hessianNonzeroCount()), hLeftOut(h.size());
    nlp->hessianValues(1.0, multipliers.data(), h.data());
    nlp->hessianValues(1.0, withLeftOut.data(), hLeftOut.data());
    EXPECT_EQ(h, hLeftOut);
    // Taking part again, every row is the problem's.
    nlp->setActiveRows({});
    nlp->constraints(g.data());
    nlp->constraintBounds(lower.data(), upper.data());
    for (unsigned int row = 0; row < m; ++row)
    {
        EXPECT_EQ(g[row], now[row]) << row;
        EXPECT_TRUE(std::isfinite(lower[row]) || std::isfinite(upper[row])) << row;
    }
    EXPECT_THROW(nlp->setActiveRows(std::vector<bool>(m + 1, true)), ompl::Exception);
}

TEST(CollisionConstraint, RowsBeyondReachAreLeftOut)
{
    const Problem problem = loadProblem(problems + "cartesian_narrow.cfg");
    // Resting at the start, about a metre from the wall.
    const Trajectory resting = Trajectory::straightLine(problem.start, problem.start, 3, 5);
    TrajectoryEvaluation evaluation(problem.scene->robot(), resting);
    const double clearance = problem.scene->keypointClearance(problem.start);
    ASSERT_GT(clearance, 0.5);
    const CollisionConstraint all(problem.scene, evaluation, 0.0, 1000.0, CollisionSampling::MIDPOINTS, false, true);
    EXPECT_EQ(all.rowCount(), 2u * 5u * 4u);
    const CollisionConstraint near(problem.scene, evaluation, 0.0, 1000.0, CollisionSampling::MIDPOINTS, false, true,
                                   clearance - 0.01);
    EXPECT_EQ(near.rowCount(), 0u);
    // Just past the nearest clearance: the rows of the nearest slab only, every step and midpoint.
    const CollisionConstraint reached(problem.scene, evaluation, 0.0, 1000.0, CollisionSampling::MIDPOINTS, false, true,
                                      clearance + 1e-6);
    EXPECT_GE(reached.rowCount(), 10u);
    EXPECT_LT(reached.rowCount(), all.rowCount());
}

TEST(CollisionConstraint, StepMarginsBoundTheRowsOfTheirSteps)
{
    const Problem problem = loadProblem(problems + "cartesian_narrow.cfg");
    const unsigned int T = 5;
    const Trajectory resting = Trajectory::straightLine(problem.start, problem.start, 3, T);
    TrajectoryEvaluation evaluation(problem.scene->robot(), resting);
    const std::vector<double> margins{0.0, 0.1, 0.2, 0.3, 0.4, 0.5};
    const CollisionConstraint constraint(problem.scene, evaluation, 0.01, 1000.0, CollisionSampling::MIDPOINTS, false,
                                         true, std::numeric_limits<double>::infinity(), {}, margins);
    const unsigned int groups = 4;
    ASSERT_EQ(constraint.rowCount(), 2u * T * groups);
    std::vector<double> lower(constraint.rowCount()), upper(constraint.rowCount());
    constraint.bounds(lower.data(), upper.data());
    for (unsigned int base = 0; base < 2 * T; ++base)
        for (unsigned int g = 0; g < groups; ++g)
        {
            // A step row keeps its step's margin; a midpoint row between steps t - 1 and t the larger of both.
            const double expected = base < T ? margins[base + 1] : std::max(margins[base - T], margins[base - T + 1]);
            EXPECT_DOUBLE_EQ(lower[base * groups + g], expected) << "base " << base << ", group " << g;
            EXPECT_EQ(upper[base * groups + g], std::numeric_limits<double>::infinity());
        }
    // Without step margins, the one margin everywhere; with the wrong count, refused.
    const CollisionConstraint uniform(problem.scene, evaluation, 0.01, 1000.0, CollisionSampling::MIDPOINTS, false,
                                      true);
    uniform.bounds(lower.data(), upper.data());
    for (double value : lower)
        EXPECT_DOUBLE_EQ(value, 0.01);
    EXPECT_THROW(CollisionConstraint(problem.scene, evaluation, 0.01, 1000.0, CollisionSampling::MIDPOINTS, false, true,
                                     std::numeric_limits<double>::infinity(), {}, std::vector<double>(T, 0.1)),
                 ompl::Exception);
}
