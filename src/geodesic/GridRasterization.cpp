#include "ompl_ip/geodesic/GridRasterization.h"
#include "ompl_ip/geodesic/HeatMethodDistance.h"
#include "ompl_ip/geodesic/MeshDistanceGrid.h"
#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    /** Halvings of a link before it is cut: segments down to 1/64 of a spacing. */
    constexpr int kLinkBisections = 6;

    /** The nodes' distances to the obstacles: exact for the world mesh (a MeshDistanceGrid on the same grid, whose
        node values are the exact point–triangle distances within its band), each other field's value less its
        error bound. */
    std::vector<double> exactNodeDistances(const ompl_ip::Scene &scene, const ompl_ip::RegularGrid &grid,
                                           const Eigen::Vector3d &lower, const Eigen::Vector3d &upper, int resolution)
    {
        std::vector<double> distance(grid.size(), std::numeric_limits<double>::infinity());
        const ompl_ip::SignedDistanceFieldPtr world = scene.worldDistance();
        const auto *worldGrid = dynamic_cast<const ompl_ip::MeshDistanceGrid *>(world.get());
        for (const ompl_ip::SignedDistanceFieldPtr &field : scene.obstacleDistances())
        {
            if (field == world && worldGrid)
                continue;
            const double bound = field->errorBound();
            for (std::size_t v = 0; v < grid.size(); ++v)
            {
                const std::array<int, 3> n = grid.node(v);
                distance[v] = std::min(distance[v], field->compute(grid.position(n[0], n[1], n[2])) - bound);
            }
        }
        if (worldGrid)
        {
            const ompl_ip::MeshDistanceGrid exact(*scene.meshes().world, grid.dimension, lower, upper, resolution,
                                                  worldGrid->sliceHeight(), 2);
            const ompl_ip::RegularGrid &g = exact.grid();
            OMPL_IP_REQUIRE(g.counts == grid.counts && (g.origin - grid.origin).norm() <= 1e-9 * grid.spacing &&
                                std::abs(g.spacing - grid.spacing) <= 1e-12 * grid.spacing,
                            "rasterizeScene: the grid is not the covering grid of its bounds and resolution");
            const Eigen::VectorXd &values = exact.nodeDistances();
            for (std::size_t v = 0; v < grid.size(); ++v)
                distance[v] = std::min(distance[v], values[static_cast<Eigen::Index>(v)]);
        }
        return distance;
    }

    /** Whether the segment from \e a to \e b, whose ends keep \e da and \e db from the obstacles, keeps more than
        \e inflation everywhere, by bisection on the 1-Lipschitz distance (midpoints from the scene's field). */
    bool segmentClears(const ompl_ip::Scene &scene, const Eigen::Vector3d &a, const Eigen::Vector3d &b, double da,
                       double db, double inflation, int bisections)
    {
        if (0.5 * (da + db - (b - a).norm()) > inflation)
            return true;
        if (bisections == 0)
            return false;
        const Eigen::Vector3d m = 0.5 * (a + b);
        const double dm = scene.signedDistance(m);
        if (!(dm > inflation))
            return false;
        return segmentClears(scene, a, m, da, dm, inflation, bisections - 1) &&
               segmentClears(scene, m, b, dm, db, inflation, bisections - 1);
    }
}  // namespace

ompl_ip::GridOccupancy ompl_ip::rasterizeScene(const Scene &scene, const RegularGrid &grid,
                                               const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                                               int resolution, double inflation, GridRasterization rasterization)
{
    GridOccupancy occupancy;
    if (rasterization == GridRasterization::NODE_MARGIN)
    {
        double errorBound = 0.0;
        for (const SignedDistanceFieldPtr &field : scene.obstacleDistances())
            errorBound = std::max(errorBound, field->errorBound());
        occupancy.free = HeatMethodDistance::freeMask(grid, scene, inflation + 0.5 * grid.spacing + errorBound);
        return occupancy;
    }

    const std::vector<double> distance = exactNodeDistances(scene, grid, lower, upper, resolution);
    occupancy.free.resize(grid.size());
    for (std::size_t v = 0; v < grid.size(); ++v)
        occupancy.free[v] = distance[v] > inflation ? 1 : 0;
    const unsigned int dim = grid.dimension;
    const std::array<std::size_t, 3> stride{
        {1, static_cast<std::size_t>(grid.counts[0]), static_cast<std::size_t>(grid.counts[0]) * grid.counts[1]}};
    occupancy.links.assign(grid.size() * dim, 0);
    for (std::size_t v = 0; v < grid.size(); ++v)
    {
        if (!occupancy.free[v])
            continue;
        const std::array<int, 3> n = grid.node(v);
        const Eigen::Vector3d p = grid.position(n[0], n[1], n[2]);
        for (unsigned int a = 0; a < dim; ++a)
        {
            if (n[a] + 1 >= grid.counts[a] || !occupancy.free[v + stride[a]])
                continue;
            const Eigen::Vector3d q = p + grid.spacing * Eigen::Vector3d::Unit(a);
            occupancy.links[v * dim + a] =
                segmentClears(scene, p, q, distance[v], distance[v + stride[a]], inflation, kLinkBisections) ? 1 : 0;
        }
    }
    return occupancy;
}
