// TrajectoryOptimizer's statuses say what happened: only the options given are used (no ipopt.opt from the
// working directory), a rejected option fails the solve with its name and value, and a solve stopped because its
// objective stalled is reported as stalled, not as converged.

#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/optimization/MotionProblem.h"
#include "ompl_ip/optimization/TrajectoryOptimizer.h"

#include <ompl/base/PlannerTerminationCondition.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace ompl_ip;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    /** The NLP of planar_easy's straight line to its goal (free of obstacles: it converges in a few iterations). */
    std::shared_ptr<TrajectoryNlp> easyNlp()
    {
        const Problem problem = loadProblem(problems + "planar_easy.cfg");
        const Trajectory initial = Trajectory::straightLine(problem.start, problem.goal, 2, 20);
        MotionGoal goal;
        goal.type = MotionGoal::Type::POSE;
        goal.pose = problem.goal;
        return buildMotionProblem(problem.scene, initial, MotionProblemSettings(), goal);
    }

    /** Runs \e body with the working directory set to \e dir, then restores it. */
    template <typename Body>
    void inDirectory(const std::filesystem::path &dir, Body body)
    {
        const std::filesystem::path before = std::filesystem::current_path();
        std::filesystem::current_path(dir);
        try
        {
            body();
        }
        catch (...)
        {
            std::filesystem::current_path(before);
            throw;
        }
        std::filesystem::current_path(before);
    }
}  // namespace

TEST(TrajectoryOptimizer, ReadsNoIpoptOptFromTheWorkingDirectory)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ompl_ip_ipopt_opt_test";
    std::filesystem::create_directories(dir);
    {
        std::ofstream file(dir / "ipopt.opt");
        file << "max_iter 0\n";  // read, this would stop every solve before its first iteration
    }
    inDirectory(dir,
                []
                {
                    auto nlp = easyNlp();
                    const OptimizationResult result = TrajectoryOptimizer::optimize(
                        *nlp, ompl::base::plannerNonTerminatingCondition(), IpoptOptions());
                    EXPECT_EQ(result.status, OptimizationStatus::SOLVED) << toString(result.status);
                    EXPECT_GT(result.iterations, 0u);
                    EXPECT_TRUE(result.message.empty()) << result.message;
                });
    std::filesystem::remove_all(dir);
}

TEST(TrajectoryOptimizer, ARejectedOptionFailsTheSolveNamingIt)
{
    auto nlp = easyNlp();
    IpoptOptions options;
    options.stringOptions["nlp_scaling_method"] = "no-such-method";
    options.numericOptions["no_such_option"] = 1.0;
    const OptimizationResult result =
        TrajectoryOptimizer::optimize(*nlp, ompl::base::plannerNonTerminatingCondition(), options);
    EXPECT_EQ(result.status, OptimizationStatus::FAILED);
    EXPECT_EQ(result.iterations, 0u);
    EXPECT_NE(result.message.find("nlp_scaling_method=no-such-method"), std::string::npos) << result.message;
    EXPECT_NE(result.message.find("no_such_option"), std::string::npos) << result.message;
    EXPECT_FALSE(endsAtUsableIterate(result.status));
}

TEST(TrajectoryOptimizer, AStalledSolveIsReportedAsStalledNotConverged)
{
    auto nlp = easyNlp();
    IpoptOptions options;
    options.tolerance = 1e-12;  // not reached in a few iterations
    options.acceptableIterations = 0;
    options.stallIterations = 1;
    options.stallTolerance = 1e3;  // any change counts as no progress once feasible
    const OptimizationResult result =
        TrajectoryOptimizer::optimize(*nlp, ompl::base::plannerNonTerminatingCondition(), options);
    EXPECT_EQ(result.status, OptimizationStatus::STALLED) << toString(result.status);
    EXPECT_STREQ(toString(result.status), "stalled");
    EXPECT_TRUE(endsAtUsableIterate(result.status));
    EXPECT_LE(result.constraintViolation, options.constraintTolerance);
}

TEST(TrajectoryOptimizer, ABudgetThatSaysStopEndsTheSolveAtItsIterationLimit)
{
    auto nlp = easyNlp();
    IpoptOptions options;
    options.tolerance = 1e-12;  // not reached before the budget
    options.acceptableIterations = 0;
    options.stallTolerance = 0.0;
    std::vector<double> violations;
    const TrajectoryOptimizer::Budget budget = [&violations](unsigned int iteration, double violation)
    {
        violations.push_back(violation);
        return iteration < 3;
    };
    const OptimizationResult result =
        TrajectoryOptimizer::optimize(*nlp, ompl::base::plannerNonTerminatingCondition(), options, {}, nullptr, budget);
    EXPECT_EQ(result.status, OptimizationStatus::ITERATION_LIMIT) << toString(result.status);
    EXPECT_EQ(result.iterations, 3u);
    ASSERT_EQ(violations.size(), 4u);  // iterations 0 to 3
    for (const double violation : violations)
        EXPECT_TRUE(std::isfinite(violation) && violation >= 0.0) << violation;
}
