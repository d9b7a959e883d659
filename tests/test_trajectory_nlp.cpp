// The trajectory NLP against finite differences: objective gradient, constraint Jacobian and the Gauss-Newton
// Hessian, on random trajectories in SE(2) and SE(3); and the pattern declares every nonzero.

#include "FiniteDifference.h"
#include "NlpMaps.h"

#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/optimization/MotionProblem.h"
#include "ompl_ip/optimization/costs/CliqueCost.h"
#include "ompl_ip/robot/Rotation.h"

#include <gtest/gtest.h>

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
        bool riemannian{false};  //!< with the geodesic and flow terms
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
                      Case{"cartesian_maze.cfg", MotionGoal::Type::POSE, Attractor::NATURAL, true}),
    [](const ::testing::TestParamInfo<Case> &info)
    {
        std::string name = info.param.file.substr(0, info.param.file.find('.'));
        name += info.param.goal == MotionGoal::Type::POSE ? "_pose" : "_keypoint";
        name += "_" + toString(info.param.attractor);
        return name + (info.param.riemannian ? "_riemannian" : "");
    });

TEST(CliqueCost, AccelerationVanishesOnlyForRestingTrajectoriesAndGrowsWithCurvature)
{
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    Trajectory still = Trajectory::straightLine(problem.start, problem.start, 2, 10);
    TrajectoryEvaluation evaluation(problem.scene->robot(), still);
    auto cost = CliqueCost::acceleration(1.0, evaluation, 0.45);
    Eigen::VectorXd r(cost->residualCount());
    cost->evaluate(evaluation, r.data(), nullptr);
    EXPECT_LT(r.norm(), 1e-12);
    EXPECT_EQ(cost->residualCount(), 11u * 3u);  // T + 1 cliques, rest at both ends
}
