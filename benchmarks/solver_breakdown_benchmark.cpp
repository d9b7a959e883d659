// Where InteriorPoint's time goes, per solve, beside Ipopt's own floor measured in the same run: for every goal of
// the goal sets of planar_narrow and cartesian_narrow (and the cfg goal), the Ipopt iterations and rounds, the
// solve's wall time split into Ipopt's own work (MUMPS apart), our callbacks, building the NLPs and the rest of the
// planner (path checks, conversions), the setup (heat method and geodesic field); and the floor: an NLP of the
// same size and sparsity (T, variables, constraint rows and their Jacobian pattern, the goal equalities, the
// acceleration objective) whose constraint rows are trivial (linear, inactive), solved cold by the same
// TrajectoryOptimizer. Prints a Markdown table of medians (benchmarks/README.md).
//
//   solver_breakdown_benchmark [TIME_LIMIT=5] [--scene NAME]... [--per-goal] [--debug] [PLANNER_SPEC]
//   (default: planar_narrow and cartesian_narrow; InteriorPoint with its defaults; --per-goal: one line per goal on
//   stderr; --debug: OMPL's debug messages, the rounds of every solve among them)

#include "common/GoalSetRuns.h"
#include "ompl_ip/geometry/PathVerifier.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/optimization/MotionProblem.h"
#include "ompl_ip/optimization/TrajectoryOptimizer.h"
#include "ompl_ip/optimization/TrustRegionSolver.h"
#include "ompl_ip/optimization/constraints/GoalPoseConstraint.h"
#include "ompl_ip/optimization/costs/CliqueCost.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/planners/PlannerRegistry.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/AllocatorSettings.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace
{

    /** Rows with another block's Jacobian pattern whose values are linear in x and never active: what Ipopt
        pays for rows of that shape, without any work of ours. */
    class TrivialRows : public ompl_ip::ConstraintTerm
    {
    public:
        TrivialRows(unsigned int rows, std::vector<int> patternRows, std::vector<int> patternColumns)
            : ConstraintTerm("trivial rows"),
              rows_(rows),
              patternRows_(std::move(patternRows)),
              patternColumns_(std::move(patternColumns))
        {
        }
        unsigned int rowCount() const override { return rows_; }
        void bounds(double *lower, double *upper) const override
        {
            std::fill(lower, lower + rows_, -1e3);
            std::fill(upper, upper + rows_, std::numeric_limits<double>::infinity());
        }
        void pattern(std::vector<int> &rows, std::vector<int> &columns) const override
        {
            rows.insert(rows.end(), patternRows_.begin(), patternRows_.end());
            columns.insert(columns.end(), patternColumns_.begin(), patternColumns_.end());
        }
        void evaluate(const ompl_ip::TrajectoryEvaluation &evaluation, ompl_ip::TermData & /*data*/, double *values,
                      double *jacobian) const override
        {
            std::fill(values, values + rows_, 0.0);
            for (std::size_t e = 0; e < patternRows_.size(); ++e)
            {
                const unsigned int n = evaluation.configurationSize();
                const int column = patternColumns_[e];
                values[patternRows_[e]] += 1e-3 * evaluation.q(static_cast<unsigned int>(column) / n + 1)[column % n];
                if (jacobian)
                    jacobian[e] = 1e-3;
            }
        }

    private:
        unsigned int rows_;
        std::vector<int> patternRows_, patternColumns_;
    };

    /** Ipopt's floor for the first round's NLP of \e planner's problem from \e initial: (seconds, iterations). */
    std::pair<double, unsigned int> floorSolve(const ompl_ip::InteriorPoint &planner, const ompl_ip::Problem &problem,
                                               const ompl_ip::Trajectory &initial, const ompl_ip::MotionGoal &goal)
    {
        ompl_ip::MotionProblemSettings settings = planner.scaledSettings();
        settings.field = planner.problemField();
        // The rows of the first round: those within its region's reach.
        const ompl_ip::TrustRegionSolver solver(problem.scene, settings, goal, ompl_ip::IpoptOptions(),
                                                planner.scaledTrustRegion());
        settings.collisionReach = ompl_ip::TrustRegionSolver::reach(solver.firstRadius(initial));
        auto real = ompl_ip::buildMotionProblem(problem.scene, initial, settings, goal);
        unsigned int collisionRows = 0;
        // The collision and step rows come first in buildMotionProblem(), the goal's last.
        for (const auto &[name, first, count] : real->constraintBlocks())
            if (name == "collision" || name == "mesh clearance" || name == "step bound")
                collisionRows = first + count;
        std::vector<int> rows(real->jacobianNonzeroCount()), columns(rows.size());
        real->jacobianStructure(rows.data(), columns.data());
        std::vector<int> keptRows, keptColumns;
        for (std::size_t e = 0; e < rows.size(); ++e)
            if (static_cast<unsigned int>(rows[e]) < collisionRows)
            {
                keptRows.push_back(rows[e]);
                keptColumns.push_back(columns[e]);
            }
        const unsigned int n = initial.configurationSize(), d = problem.scene->dimension();
        Eigen::VectorXd lower = Eigen::VectorXd::Constant(n, -1e3), upper = Eigen::VectorXd::Constant(n, 1e3);
        lower.head(d) = problem.scene->lowerBound().head(d);
        upper.head(d) = problem.scene->upperBound().head(d);
        ompl_ip::TrajectoryNlp trivial(problem.scene->robot(), initial, lower, upper);
        const double scale = std::max(problem.scene->robot().leverArm(), 1e-3);
        trivial.addCost(ompl_ip::CliqueCost::acceleration(settings.accelerationWeight, trivial.evaluation(), scale));
        trivial.addConstraint(std::make_shared<TrivialRows>(collisionRows, keptRows, keptColumns));
        trivial.addConstraint(
            std::make_shared<ompl_ip::GoalPoseConstraint>(trivial.evaluation(), goal.pose, goal.angle, false));
        trivial.setup();
        const ompl_ip::OptimizationResult result =
            ompl_ip::TrajectoryOptimizer::optimize(trivial, ompl::base::plannerNonTerminatingCondition());
        return {result.time, result.iterations};
    }
}  // namespace

using ompl_ip::benchmarks::median;

int main(int argc, char **argv)
{
    ompl_ip::keepAllocatorWorkspace();  // opt-in, before any factorization (ompl_ip/util/AllocatorSettings.h)
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(1);
    const std::optional<double> limitArgument = ompl_ip::benchmarks::timeLimitArgument(
        argc, argv, 5.0,
        "solver_breakdown_benchmark [TIME_LIMIT=5] [--scene NAME]... [--per-goal] [--debug] [PLANNER_SPEC]");
    if (!limitArgument)
        return 2;
    const double limit = *limitArgument;
    std::vector<std::string> scenes;
    std::string spec = "InteriorPoint";
    bool perGoal = false;  // one line per goal on stderr
    for (int i = 2; i < argc; ++i)
    {
        if (std::string(argv[i]) == "--scene" && i + 1 < argc)
            scenes.push_back(argv[++i]);
        else if (std::string(argv[i]) == "--per-goal")
            perGoal = true;
        else if (std::string(argv[i]) == "--debug")
            ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
        else
            spec = argv[i];
    }
    if (scenes.empty())
        scenes = {"planar_narrow", "cartesian_narrow"};

    std::printf("Planner: %s; medians over the goal set and the cfg goal (times in ms)\n\n", spec.c_str());
    std::printf(
        "| scene | goals | success | iterations | rounds | solve | Ipopt (MUMPS) | Ipopt (rest) | callbacks | "
        "NLPs built (median, most) | NLP build and regions | planner rest | setup | floor | floor iterations | "
        "solve / floor |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string &scene : scenes)
    {
        const ompl_ip::Problem problem =
            ompl_ip::loadProblem(std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/" + scene + ".cfg");
        const unsigned int d = problem.scene->dimension();
        std::vector<Eigen::Isometry3d> goals = problem.goalSet;
        goals.push_back(problem.goal);
        std::vector<double> iterations, rounds, solve, mumps, ipoptRest, callbacks, nlps, builds, rest, setup,
            floorTime, floorIterations, ratio;
        unsigned int successes = 0;
        for (const Eigen::Isometry3d &goalPose : goals)
        {
            auto si = ompl_ip::createSpaceInformation(problem.scene);
            auto pdef = ompl_ip::benchmarks::goalProblem(si, problem, goalPose);
            auto planner = std::dynamic_pointer_cast<ompl_ip::InteriorPoint>(
                ompl_ip::PlannerRegistry::instance().create(ompl_ip::PlannerSpec::parse(spec), si));
            if (!planner)
            {
                std::fprintf(stderr, "%s is not an InteriorPoint\n", spec.c_str());
                return 2;
            }
            planner->setProblemDefinition(pdef);
            const ompl::time::point setupBegin = ompl::time::now();
            planner->setup();
            setup.push_back(1e3 * ompl::time::seconds(ompl::time::now() - setupBegin));
            const ompl_ip::Trajectory initial = planner->firstTrajectory();

            const ompl::time::point begin = ompl::time::now();
            const ompl::base::PlannerStatus status = planner->solve(limit);
            const double elapsed = 1e3 * ompl::time::seconds(ompl::time::now() - begin);
            bool ok = false;
            if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
                ok = ompl_ip::PathVerifier(si, problem.scene)
                         .verify(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>())
                         .valid;
            successes += ok;
            const auto &b = planner->timeBreakdown();
            iterations.push_back(std::stod(planner->getPlannerProgressProperties().at("iterations INTEGER")()));
            rounds.push_back(planner->roundCount());
            solve.push_back(elapsed);
            mumps.push_back(1e3 * b.linearSolver);
            ipoptRest.push_back(1e3 * (b.optimization - b.linearSolver - b.evaluation));
            callbacks.push_back(1e3 * b.evaluation);
            nlps.push_back(b.nlpBuilds);
            builds.push_back(1e3 * b.build);
            rest.push_back(elapsed - 1e3 * (b.optimization + b.build));

            ompl_ip::MotionGoal motionGoal;
            motionGoal.pose = goalPose;
            motionGoal.angle = d == 2 ? initial.configurations()(2, initial.steps()) : 0.0;
            const auto [seconds, count] = floorSolve(*planner, problem, initial, motionGoal);
            floorTime.push_back(1e3 * seconds);
            floorIterations.push_back(count);
            ratio.push_back(elapsed / (1e3 * seconds));
            if (perGoal)
                std::fprintf(stderr, "%s goal %zu: %s, %.0f iterations, %u rounds, %.1f ms, floor %.1f ms (%u)\n",
                             scene.c_str(), iterations.size() - 1, ok ? "valid" : "FAILED", iterations.back(),
                             planner->roundCount(), elapsed, 1e3 * seconds, count);
        }
        std::printf(
            "| %s | %zu | %.2f | %.0f | %.0f | %.1f | %.1f | %.1f | %.1f | %.0f, %.0f | %.1f | %.1f | %.1f | %.1f | "
            "%.0f | %.1f |\n",
            scene.c_str(), goals.size(), static_cast<double>(successes) / goals.size(), median(iterations),
            median(rounds), median(solve), median(mumps), median(ipoptRest), median(callbacks), median(nlps),
            *std::max_element(nlps.begin(), nlps.end()), median(builds), median(rest), median(setup), median(floorTime),
            median(floorIterations), median(ratio));
        std::fflush(stdout);
    }
    return 0;
}
