// Google Benchmark of one Ipopt iteration's worth of evaluations of the trajectory NLP (new point,
// objective, gradient, constraints, constraint Jacobian, Hessian), for T = 25..200 in SE(2) and SE(3).
// The cost must grow linearly in T.
//
//   nlp_evaluation_benchmark [--benchmark_filter=...]

#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/optimization/MotionProblem.h"
#include "common/GoogleBenchmarkMain.h"

#include <benchmark/benchmark.h>

#include <random>

namespace
{
    void evaluateIteration(benchmark::State &state, const char *file)
    {
        const ompl_ip::Problem problem =
            ompl_ip::loadProblem(std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/" + file);
        const unsigned int T = static_cast<unsigned int>(state.range(0));
        const ompl_ip::Trajectory initial =
            ompl_ip::Trajectory::straightLine(problem.start, problem.goal, problem.scene->dimension(), T);
        ompl_ip::MotionGoal goal;
        goal.pose = problem.goal;
        goal.angle = initial.configurations()(2, T);
        auto nlp = ompl_ip::buildMotionProblem(problem.scene, initial, ompl_ip::MotionProblemSettings(), goal);

        std::vector<double> x(nlp->variableCount()), gradient(x.size()), g(nlp->constraintCount()),
            jacobian(nlp->jacobianNonzeroCount()), hessian(nlp->hessianNonzeroCount()), lambda(g.size(), -1.0);
        nlp->initialPoint(x.data());
        std::mt19937 rng(1);
        std::normal_distribution<double> noise(0.0, 1e-3);
        for (double &v : x)
            v += noise(rng);
        for (auto _ : state)
        {
            x[0] += 1e-9;  // a new point every time, as Ipopt's new_x
            nlp->setVariables(x.data());
            benchmark::DoNotOptimize(nlp->objective());
            nlp->gradient(gradient.data());
            nlp->constraints(g.data());
            nlp->jacobianValues(jacobian.data());
            nlp->hessianValues(1.0, lambda.data(), hessian.data());
            benchmark::ClobberMemory();
        }
        state.SetComplexityN(T);
        state.counters["variables"] = static_cast<double>(x.size());
        state.counters["constraints"] = static_cast<double>(g.size());
        state.counters["jacobian_nnz"] = static_cast<double>(jacobian.size());
        state.counters["hessian_nnz"] = static_cast<double>(hessian.size());
    }

    void PlanarNarrowSE2(benchmark::State &state)
    {
        evaluateIteration(state, "planar_narrow.cfg");
    }

    void CartesianNarrowSE3(benchmark::State &state)
    {
        evaluateIteration(state, "cartesian_narrow.cfg");
    }

    void CartesianMazeSE3(benchmark::State &state)
    {
        evaluateIteration(state, "cartesian_maze.cfg");
    }
}  // namespace

BENCHMARK(PlanarNarrowSE2)
    ->Arg(25)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(CartesianNarrowSE3)
    ->Arg(25)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(CartesianMazeSE3)
    ->Arg(25)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMicrosecond);

int main(int argc, char **argv)
{
    return benchmark_common::runGoogleBenchmarks(argc, argv, [] {});
}
