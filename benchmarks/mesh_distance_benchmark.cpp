// The optimizer's view of a mesh world against FCL's, on the project's mesh problems
// (benchmarks/problems/meshes/): what the MeshDistanceGrid costs to build, how accurate it is against exact
// point-triangle distances, how many spheres cover each robot, and what one query costs: a grid lookup (value and
// gradient) against FCL's distance from a point to the world's BVH (OBBRSS), and, per robot pose, the sphere
// cover's clearance on the grid against FCL's distance between the robot mesh and the world.
//
//   mesh_distance_benchmark [--benchmark_filter=...]

#include "ompl_ip/geodesic/MeshDistanceGrid.h"
#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/util/AllocatorSettings.h"

#include <ompl/util/Console.h>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <random>
#include <string>

namespace
{
    const char *const kProblems[] = {"wall_hole_L", "rod_trap", "maze_planar", "bugtrap_planar"};

    ompl_ip::Problem load(const std::string &name)
    {
        return ompl_ip::loadProblem(std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/meshes/" + name + ".cfg");
    }

    const ompl_ip::MeshDistanceGrid &gridOf(const ompl_ip::Problem &problem)
    {
        return dynamic_cast<const ompl_ip::MeshDistanceGrid &>(*problem.scene->meshes().worldDistance);
    }

    /** Random points in the bounds (z = the grid's slice height in 2D). */
    std::vector<Eigen::Vector3d> points(const ompl_ip::Problem &problem, int count)
    {
        std::mt19937 random(7);
        const Eigen::Vector3d lo = problem.scene->lowerBound(), hi = problem.scene->upperBound();
        std::vector<Eigen::Vector3d> result;
        for (int i = 0; i < count; ++i)
        {
            Eigen::Vector3d p;
            for (int a = 0; a < 3; ++a)
                p[a] = std::uniform_real_distribution<double>(lo[a], std::max(hi[a], lo[a] + 1e-9))(random);
            if (problem.scene->dimension() == 2)
                p.z() = gridOf(problem).sliceHeight();
            result.push_back(p);
        }
        return result;
    }

    std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh(const ompl_ip::TriangleMesh &mesh)
    {
        auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
        std::vector<fcl::Triangle> triangles;
        for (const Eigen::Vector3i &t : mesh.triangles)
            triangles.emplace_back(t[0], t[1], t[2]);
        model->beginModel();
        model->addSubModel(vertices, triangles);
        model->endModel();
        return model;
    }

    void printSummary()
    {
        std::printf(
            "| problem | triangles (world) | grid nodes | spacing h | build (s) | point-triangle distances | "
            "spheres | max error outside (h) | mean error outside (h) |\n|---|---|---|---|---|---|---|---|---|\n");
        for (const char *name : kProblems)
        {
            const ompl_ip::Problem problem = load(name);
            const ompl_ip::MeshDistanceGrid &grid = gridOf(problem);
            const ompl_ip::TriangleMesh &world = *problem.scene->meshes().world;
            double worst = 0.0, sum = 0.0;
            int count = 0;
            for (const Eigen::Vector3d &p : points(problem, 3000))
            {
                const double exact = ompl_ip::MeshDistanceGrid::exactDistance(world, p);
                if (std::abs(ompl_ip::windingNumber(world, p)) > 0.5)
                    continue;  // inside: exactDistance is unsigned
                const double error = std::abs(grid.compute(p) - exact);
                worst = std::max(worst, error);
                sum += error;
                ++count;
            }
            const double h = grid.grid().spacing;
            std::printf("| %s | %zu | %zu | %.4f | %.3f | %zu | %u | %.3f | %.4f |\n", name, world.triangles.size(),
                        grid.grid().size(), h, grid.buildSeconds(), grid.triangleDistanceEvaluations(),
                        problem.scene->robot().keypointCount(), worst / h, sum / count / h);
        }
        std::fflush(stdout);
    }

    void gridBuild(benchmark::State &state, const std::string &name)
    {
        const ompl_ip::Problem problem = load(name);
        const ompl_ip::MeshDistanceGrid &grid = gridOf(problem);
        const ompl_ip::RegularGrid &g = grid.grid();
        const Eigen::Vector3d upper = g.upper();
        const int resolution = std::max({g.counts[0], g.counts[1], g.counts[2]});
        for (auto _ : state)
        {
            const ompl_ip::MeshDistanceGrid rebuilt(*problem.scene->meshes().world, problem.scene->dimension(),
                                                    g.origin, upper, resolution, grid.sliceHeight(), 3);
            benchmark::DoNotOptimize(rebuilt.nodeDistances().data());
        }
        state.counters["nodes"] = static_cast<double>(g.size());
    }

    void gridQuery(benchmark::State &state, const std::string &name)
    {
        const ompl_ip::Problem problem = load(name);
        const ompl_ip::MeshDistanceGrid &grid = gridOf(problem);
        const std::vector<Eigen::Vector3d> queries = points(problem, 1024);
        std::size_t i = 0;
        Eigen::Vector3d gradient;
        for (auto _ : state)
            benchmark::DoNotOptimize(grid.compute(queries[i++ & 1023], &gradient));
    }

    void fclPointDistance(benchmark::State &state, const std::string &name)
    {
        const ompl_ip::Problem problem = load(name);
        const auto world = bvh(*problem.scene->meshes().world);
        const auto point = std::make_shared<fcl::Sphered>(1e-9);
        const std::vector<Eigen::Vector3d> queries = points(problem, 1024);
        std::size_t i = 0;
        for (auto _ : state)
        {
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.translation() = queries[i++ & 1023];
            fcl::DistanceRequestd request;
            request.enable_nearest_points = true;  // for a gradient, as the grid gives
            fcl::DistanceResultd result;
            benchmark::DoNotOptimize(
                fcl::distance(point.get(), tf, world.get(), fcl::Transform3d::Identity(), request, result));
        }
    }

    std::vector<Eigen::Isometry3d> poses(const ompl_ip::Problem &problem, int count)
    {
        std::mt19937 random(11);
        std::vector<Eigen::Isometry3d> result;
        for (const Eigen::Vector3d &p : points(problem, count))
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translation() = p;
            if (problem.scene->dimension() == 2)
            {
                pose.translation().z() = 0.0;
                pose.linear() = Eigen::AngleAxisd(std::uniform_real_distribution<double>(-M_PI, M_PI)(random),
                                                  Eigen::Vector3d::UnitZ())
                                    .toRotationMatrix();
            }
            else
                pose.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
            result.push_back(pose);
        }
        return result;
    }

    void sphereClearanceOnGrid(benchmark::State &state, const std::string &name)
    {
        const ompl_ip::Problem problem = load(name);
        const std::vector<Eigen::Isometry3d> queries = poses(problem, 256);
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(problem.scene->keypointClearance(queries[i++ & 255]));
        state.counters["spheres"] = problem.scene->robot().keypointCount();
    }

    /** FCL on the real meshes per pose: the robot–world distance (\e validity false) or the validity check with
        its margin (true). */
    void fclMesh(benchmark::State &state, const std::string &name, bool validity)
    {
        const ompl_ip::Problem problem = load(name);
        auto si = ompl_ip::createSpaceInformation(problem.scene);
        const auto &checker = dynamic_cast<const ompl_ip::FclStateValidityChecker &>(*si->getStateValidityChecker());
        const std::vector<Eigen::Isometry3d> queries = poses(problem, 256);
        std::size_t i = 0;
        for (auto _ : state)
        {
            const Eigen::Isometry3d &pose = queries[i++ & 255];
            if (validity)
                benchmark::DoNotOptimize(checker.inCollision(pose));
            else
                benchmark::DoNotOptimize(checker.poseClearance(pose));
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl_ip::keepAllocatorWorkspace();  // opt-in, before any factorization (ompl_ip/util/AllocatorSettings.h)
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    printSummary();
    for (const char *name : kProblems)
    {
        benchmark::RegisterBenchmark((std::string("GridBuild/") + name).c_str(), gridBuild, std::string(name))
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark((std::string("GridQuery/") + name).c_str(), gridQuery, std::string(name));
        benchmark::RegisterBenchmark((std::string("FclPointDistance/") + name).c_str(), fclPointDistance,
                                     std::string(name));
        benchmark::RegisterBenchmark((std::string("SphereClearanceOnGrid/") + name).c_str(), sphereClearanceOnGrid,
                                     std::string(name));
        benchmark::RegisterBenchmark((std::string("FclMeshClearance/") + name).c_str(), fclMesh, std::string(name),
                                     false);
        benchmark::RegisterBenchmark((std::string("FclMeshValidity/") + name).c_str(), fclMesh, std::string(name),
                                     true);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
