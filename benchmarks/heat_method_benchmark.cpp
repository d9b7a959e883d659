// Google Benchmark of the heat-method geodesic distance (Crane et al. 2013) on the paper scenes: end to end
// (grid, free mask, operators and factorizations, one distance() call) and distance() alone (factorizations
// reused): 2D 100 x 100 on planar_narrow; 3D on cartesian_maze (6 x 2 x 2) at resolution 64 (64 x 23 x 23 nodes)
// and at resolution 133 (133 x 45 x 45, about 64^3 nodes), and a free 64^3 cube. Targets (one core): 2D <= 50 ms
// and 3D 64^3 <= 2 s end to end. Before the timings it prints the accuracy on the 2D scene against Dijkstra on a 4x
// finer grid.
//
//   heat_method_benchmark [--benchmark_filter=...]

#include "ompl_ip/geodesic/GridShortestPaths.h"
#include "ompl_ip/geodesic/HeatMethodDistance.h"
#include "ompl_ip/io/ProblemFile.h"
#include "common/GoogleBenchmarkMain.h"

#include <ompl/util/Console.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
    ompl_ip::Problem load(const char *name)
    {
        return ompl_ip::loadProblem(std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/" + name + ".cfg");
    }

    /** Settings for a scene: the paper's robot radius closes planar_narrow's slot at 100 nodes (it is 0.04
        wide then, under one cell), so the 2D runs use no inflation. */
    ompl_ip::HeatMethodSettings settingsFor(const ompl_ip::Problem &problem, int resolution)
    {
        ompl_ip::HeatMethodSettings settings;
        settings.resolution = resolution;
        if (problem.scene->dimension() == 2)
            settings.inflation = 0.0;
        return settings;
    }

    void endToEnd(benchmark::State &state, const char *scene, int resolution)
    {
        const ompl_ip::Problem problem = load(scene);
        const ompl_ip::HeatMethodSettings settings = settingsFor(problem, resolution);
        for (auto _ : state)
        {
            const ompl_ip::HeatMethodDistance heat(*problem.scene, settings);
            benchmark::DoNotOptimize(heat.distance(problem.goal.translation()).data());
        }
        state.counters["nodes"] =
            static_cast<double>(ompl_ip::HeatMethodDistance(*problem.scene, settings).grid().size());
    }

    void distanceOnly(benchmark::State &state, const char *scene, int resolution)
    {
        const ompl_ip::Problem problem = load(scene);
        const ompl_ip::HeatMethodDistance heat(*problem.scene, settingsFor(problem, resolution));
        for (auto _ : state)
            benchmark::DoNotOptimize(heat.distance(problem.goal.translation()).data());
        state.counters["nodes"] = static_cast<double>(heat.grid().size());
    }

    void freeCube(benchmark::State &state, bool endToEndRun)
    {
        ompl_ip::RegularGrid grid;
        grid.dimension = 3;
        grid.spacing = 1.0 / 63.0;
        grid.counts = {{64, 64, 64}};
        const std::vector<std::uint8_t> free(grid.size(), 1);
        const Eigen::Vector3d source = grid.position(20, 30, 25);
        if (endToEndRun)
            for (auto _ : state)
            {
                const ompl_ip::HeatMethodDistance heat(grid, free);
                benchmark::DoNotOptimize(heat.distance(source).data());
            }
        else
        {
            const ompl_ip::HeatMethodDistance heat(grid, free);
            for (auto _ : state)
                benchmark::DoNotOptimize(heat.distance(source).data());
        }
        state.counters["nodes"] = static_cast<double>(grid.size());
    }

    /** Mean relative error on the free nodes (beyond 2 cells from the goal and 5 h) against Dijkstra (reach 4) on
        a 4x finer grid, for the 2D scene. */
    void printAccuracy(const char *scene)
    {
        const ompl_ip::Problem problem = load(scene);
        const ompl_ip::HeatMethodDistance heat(*problem.scene, settingsFor(problem, 100));
        const ompl_ip::RegularGrid &grid = heat.grid();
        const std::size_t goal = heat.sourceNode(problem.goal.translation());
        const int gi = static_cast<int>(goal % grid.counts[0]), gj = static_cast<int>(goal / grid.counts[0]);
        const Eigen::VectorXd phi = heat.distance(problem.goal.translation());
        ompl_ip::RegularGrid fine = grid;
        fine.spacing = grid.spacing / 4.0;
        fine.counts = {{4 * (grid.counts[0] - 1) + 1, 4 * (grid.counts[1] - 1) + 1, 1}};
        const ompl_ip::GridShortestPaths reference(fine,
                                                   ompl_ip::HeatMethodDistance::freeMask(fine, *problem.scene, 0.0), 4);
        const Eigen::VectorXd exact = reference.distance(fine.index(4 * gi, 4 * gj));
        double sum = 0.0;
        std::size_t count = 0;
        for (int j = 0; j < grid.counts[1]; ++j)
            for (int i = 0; i < grid.counts[0]; ++i)
            {
                const double d = exact[static_cast<Eigen::Index>(fine.index(4 * i, 4 * j))];
                if (!heat.freeNodes()[grid.index(i, j)] || std::hypot(i - gi, j - gj) <= 2.0 || !std::isfinite(d) ||
                    d < 5.0 * grid.spacing)
                    continue;
                sum += std::abs(phi[static_cast<Eigen::Index>(grid.index(i, j))] - d) / d;
                ++count;
            }
        std::printf(
            "%s, %d x %d nodes, no inflation: mean relative error %.2f %% over %zu nodes (vs Dijkstra, reach "
            "4, 4x finer grid)\n",
            scene, grid.counts[0], grid.counts[1], count ? 100.0 * sum / count : 0.0, count);
    }
}  // namespace

BENCHMARK_CAPTURE(endToEnd, planar_narrow_100, "planar_narrow", 100)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(distanceOnly, planar_narrow_100, "planar_narrow", 100)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(endToEnd, cartesian_maze_64, "cartesian_maze", 64)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(distanceOnly, cartesian_maze_64, "cartesian_maze", 64)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(endToEnd, cartesian_maze_133, "cartesian_maze", 133)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(distanceOnly, cartesian_maze_133, "cartesian_maze", 133)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(freeCube, end_to_end_64, true)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(freeCube, distance_only_64, false)->Unit(benchmark::kMillisecond)->Iterations(3);

int main(int argc, char **argv)
{
    return benchmark_common::runGoogleBenchmarks(argc, argv,
                                                 []
                                                 {
                                                     ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
                                                     printAccuracy("planar_narrow");
                                                 });
}
