#include "ompl_ip/geodesic/AlternativeRoutes.h"
#include "ompl_ip/geodesic/GridShortestPaths.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace
{
    /** \brief The middle of the passage at \e p, where the route runs along \e direction (unit): from the grid node
        nearest \e p, up the obstacles' distance over the allowed nodes of the slab through \e p across the route, one
        spacing thick, to where it stops rising; its clearance in \e clearance. A route that hugs an edge of a hole
        (shortest routes do) is thus measured at the hole's middle. */
    Eigen::Vector3d passageMiddle(const ompl_ip::Scene &scene, const ompl_ip::RegularGrid &grid,
                                  const std::vector<std::uint8_t> &allowed, const Eigen::Vector3d &p,
                                  const Eigen::Vector3d &direction, double &clearance)
    {
        const int nz = grid.counts[2];
        std::array<int, 3> at{{0, 0, 0}};
        for (unsigned int a = 0; a < grid.dimension; ++a)
            at[a] = std::clamp(static_cast<int>(std::lround((p[a] - grid.origin[a]) / grid.spacing)), 0,
                               grid.counts[a] - 1);
        Eigen::Vector3d middle = p;
        clearance = scene.signedDistance(p);
        while (true)
        {
            std::array<int, 3> next = at;
            for (int dk = (nz > 1 ? -1 : 0); dk <= (nz > 1 ? 1 : 0); ++dk)
                for (int dj = -1; dj <= 1; ++dj)
                    for (int di = -1; di <= 1; ++di)
                    {
                        const int a = at[0] + di, b = at[1] + dj, c = at[2] + dk;
                        if (a < 0 || b < 0 || c < 0 || a >= grid.counts[0] || b >= grid.counts[1] || c >= nz ||
                            !allowed[grid.index(a, b, c)])
                            continue;
                        const Eigen::Vector3d q = grid.position(a, b, c);
                        if (std::abs((q - p).dot(direction)) > grid.spacing)
                            continue;
                        const double d = scene.signedDistance(q);
                        if (d > clearance)
                        {
                            clearance = d;
                            middle = q;
                            next = {{a, b, c}};
                        }
                    }
            if (next == at)
                return middle;
            at = next;
        }
    }
}  // namespace

std::optional<ompl_ip::ClosedPassage> ompl_ip::narrowestPassage(const Scene &scene, const GeodesicField &field,
                                                                const std::vector<Eigen::Vector3d> &route)
{
    const RegularGrid &grid = field.interpolation().grid();
    const double spread = std::sqrt(static_cast<double>(grid.dimension));
    // At every point of the route, the middle of its cross-section; the passage is the narrowest of them. (The
    // route's own clearance would not do: a shortest route hugs a hole's edge, and is nearest the walls at the
    // corner where it leaves the hole, whose cross-section is open space.)
    std::optional<ClosedPassage> narrowest;
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i + 1 < route.size(); ++i)
    {
        const Eigen::Vector3d along = route[i + 1] - route[i - 1];
        if (!(along.norm() > 0.0))
            continue;
        double clearance = 0.0;
        const Eigen::Vector3d middle =
            passageMiddle(scene, grid, field.reachedNodes(), route[i], along.normalized(), clearance);
        if (!std::isfinite(clearance) || clearance >= least)
            continue;
        // Every point of a cross-section whose middle is \e clearance from the walls lies within sqrt(d) times that
        // of the middle (a square hole's corners); two spacings more for the grid's nodes.
        const ClosedPassage passage{middle, spread * std::max(clearance, 0.0) + 2.0 * grid.spacing};
        if ((route.front() - middle).norm() <= passage.radius || (route.back() - middle).norm() <= passage.radius)
            continue;
        least = clearance;
        narrowest = passage;
    }
    return narrowest;
}

std::vector<Eigen::Vector3d> ompl_ip::routeAvoiding(const GeodesicField &field,
                                                    const std::vector<ClosedPassage> &closed,
                                                    const Eigen::Vector3d &start)
{
    const RegularGrid &grid = field.interpolation().grid();
    std::vector<std::uint8_t> allowed = field.reachedNodes();
    for (int k = 0; k < grid.counts[2]; ++k)
        for (int j = 0; j < grid.counts[1]; ++j)
            for (int i = 0; i < grid.counts[0]; ++i)
            {
                const Eigen::Vector3d p = grid.position(i, j, k);
                for (const ClosedPassage &passage : closed)
                    if ((p - passage.centre).norm() <= passage.radius)
                        allowed[grid.index(i, j, k)] = 0;
            }
    // The search starts at the allowed node nearest the goal, within two spacings of it.
    const std::size_t source = GridShortestPaths::nearestAllowed(grid, allowed, field.goal());
    if (source == grid.size())
        return {};
    const auto [si, sj, sk] = grid.node(source);
    if ((grid.position(si, sj, sk) - field.goal()).norm() > 2.0 * grid.spacing)
        return {};
    const GridShortestPaths paths(grid, allowed, 1);
    const Eigen::VectorXd distances = paths.distance(source);
    return GridShortestPaths::descend(grid, distances, allowed, start, field.goal(),
                                      GeodesicField::kStreamlineFinish * grid.spacing);
}

std::vector<Eigen::Vector3d> ompl_ip::centredRoute(const Scene &scene, std::vector<Eigen::Vector3d> route,
                                                   double clearance, double step)
{
    OMPL_IP_REQUIRE(clearance > 0.0 && std::isfinite(clearance) && step > 0.0 && std::isfinite(step),
                    "centredRoute: the clearance and the step must be positive and finite");
    const unsigned int d = scene.dimension();
    // Each move but the last is a whole step: no more than this many reach the clearance from a wall.
    const double moves = std::ceil(clearance / step) + 1.0;
    for (std::size_t i = 1; i + 1 < route.size(); ++i)
    {
        Eigen::Vector3d p = route[i], gradient, next;
        double distance = scene.signedDistance(p, &gradient);
        for (int k = 0; k < moves && distance < clearance; ++k)
        {
            if (d == 2)
                gradient.z() = 0.0;
            if (gradient.norm() < 1e-9)
                break;
            const double move = std::min(clearance - distance, step);
            Eigen::Vector3d q =
                (p + move * gradient.normalized()).cwiseMax(scene.lowerBound()).cwiseMin(scene.upperBound());
            if (d == 2)
                q.z() = p.z();  // the plane's bounds say nothing of z
            const double further = scene.signedDistance(q, &next);
            if (further <= distance + 0.25 * move)
                break;  // the middle of the passage: the distance no longer grows this way
            p = q;
            distance = further;
            gradient = next;
        }
        route[i] = p;
    }
    return route;
}
