#include "ompl_ip/geodesic/MeshDistanceGrid.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace
{
    /** \brief The grid for the constructor's checks: they run before the spline is built. */
    ompl_ip::RegularGrid checkedGrid(const ompl_ip::TriangleMesh &mesh, unsigned int dimension,
                                     const Eigen::Vector3d &lower, const Eigen::Vector3d &upper, int resolution)
    {
        OMPL_IP_REQUIRE(!mesh.empty(), "A mesh distance grid needs a mesh with triangles");
        OMPL_IP_REQUIRE(dimension == 2 || dimension == 3, "A mesh distance grid is 2D or 3D");
        OMPL_IP_REQUIRE(resolution >= 4, "A mesh distance grid needs at least 4 nodes along its longest axis");
        return ompl_ip::RegularGrid::covering(dimension, lower, upper, resolution);
    }
}  // namespace

ompl_ip::MeshDistanceGrid::MeshDistanceGrid(const TriangleMesh &mesh, unsigned int dimension,
                                            const Eigen::Vector3d &lower, const Eigen::Vector3d &upper, int resolution,
                                            double sliceHeight, int band)
    : grid_(checkedGrid(mesh, dimension, lower, upper, resolution)),
      sliceHeight_(dimension == 2 ? sliceHeight : 0.0),
      interpolation_(grid_, nodeValues(mesh, band))
{
    buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

std::string ompl_ip::MeshDistanceGrid::name() const
{
    return grid_.dimension == 3 ? "MeshDistanceGrid 3D" : "MeshDistanceGrid 2D";
}

double ompl_ip::MeshDistanceGrid::compute(const Eigen::Vector3d &p, Eigen::Vector3d *gradient,
                                          Eigen::Matrix3d *hessian) const
{
    return interpolation_.compute(p, gradient, hessian);
}

double ompl_ip::MeshDistanceGrid::exactDistance(const TriangleMesh &mesh, const Eigen::Vector3d &p)
{
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        best = std::min(
            best,
            (closestPointOnTriangle(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)) - p).squaredNorm());
    return std::sqrt(best);
}

Eigen::VectorXd ompl_ip::MeshDistanceGrid::nodeValues(const TriangleMesh &mesh, int band)
{
    OMPL_IP_REQUIRE(band >= 1, "The exact band of a mesh distance grid is at least 1 cell");
    started_ = std::chrono::steady_clock::now();
    Closest closest{std::vector<double>(grid_.size(), std::numeric_limits<double>::infinity()),
                    std::vector<int>(grid_.size(), -1)};
    measureBand(mesh, band, closest);
    sweepClosest(mesh, closest);
    return signedByWinding(mesh, closest);
}

Eigen::Vector3d ompl_ip::MeshDistanceGrid::nodePosition(int i, int j, int k) const
{
    Eigen::Vector3d p = grid_.position(i, j, k);
    if (grid_.dimension == 2)
        p.z() = sliceHeight_;
    return p;
}

void ompl_ip::MeshDistanceGrid::tryTriangle(const TriangleMesh &mesh, std::size_t n, const Eigen::Vector3d &p, int t,
                                            Closest &closest)
{
    ++evaluations_;
    const double d = (closestPointOnTriangle(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)) - p).norm();
    if (d < closest.distance[n])
    {
        closest.distance[n] = d;
        closest.triangle[n] = t;
    }
}

void ompl_ip::MeshDistanceGrid::measureBand(const TriangleMesh &mesh, int band, Closest &closest)
{
    const RegularGrid &g = grid_;
    const bool planar = g.dimension == 2;
    const double h = g.spacing, reach = band * h;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    {
        Eigen::AlignedBox3d box;
        for (int c = 0; c < 3; ++c)
            box.extend(mesh.corner(t, c));
        if (planar && (box.min().z() > sliceHeight_ + reach || box.max().z() < sliceHeight_ - reach))
            continue;
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a)
        {
            if (a == 2 && planar)
            {
                lo[a] = hi[a] = 0;
                continue;
            }
            lo[a] = std::max(0, static_cast<int>(std::floor((box.min()[a] - reach - g.origin[a]) / h)));
            hi[a] = std::min(g.counts[a] - 1, static_cast<int>(std::ceil((box.max()[a] + reach - g.origin[a]) / h)));
        }
        for (int k = lo[2]; k <= hi[2]; ++k)
            for (int j = lo[1]; j <= hi[1]; ++j)
                for (int i = lo[0]; i <= hi[0]; ++i)
                    tryTriangle(mesh, g.index(i, j, k), nodePosition(i, j, k), static_cast<int>(t), closest);
    }
    // A world whose band misses the grid entirely still needs one seed.
    if (std::none_of(closest.triangle.begin(), closest.triangle.end(), [](int t) { return t >= 0; }))
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            tryTriangle(mesh, 0, nodePosition(0, 0, 0), static_cast<int>(t), closest);
}

void ompl_ip::MeshDistanceGrid::sweepClosest(const TriangleMesh &mesh, Closest &closest)
{
    const RegularGrid &g = grid_;
    const int nx = g.counts[0], ny = g.counts[1], nz = g.counts[2];
    const int directions = g.dimension == 2 ? 4 : 8;
    for (int round = 0; round < 2; ++round)
        for (int dir = 0; dir < directions; ++dir)
        {
            const int di = (dir & 1) ? -1 : 1, dj = (dir & 2) ? -1 : 1, dk = (dir & 4) ? -1 : 1;
            for (int kk = 0; kk < nz; ++kk)
                for (int jj = 0; jj < ny; ++jj)
                    for (int ii = 0; ii < nx; ++ii)
                    {
                        const int i = di > 0 ? ii : nx - 1 - ii, j = dj > 0 ? jj : ny - 1 - jj,
                                  k = dk > 0 ? kk : nz - 1 - kk;
                        const std::size_t n = g.index(i, j, k);
                        const Eigen::Vector3d p = nodePosition(i, j, k);
                        const int neighbours[3][3] = {{i - di, j, k}, {i, j - dj, k}, {i, j, k - dk}};
                        for (const auto &q : neighbours)
                        {
                            if (q[0] < 0 || q[0] >= nx || q[1] < 0 || q[1] >= ny || q[2] < 0 || q[2] >= nz)
                                continue;
                            const int t = closest.triangle[g.index(q[0], q[1], q[2])];
                            if (t >= 0 && t != closest.triangle[n])
                                tryTriangle(mesh, n, p, t, closest);
                        }
                    }
        }
}

Eigen::VectorXd ompl_ip::MeshDistanceGrid::signedByWinding(const TriangleMesh &mesh, const Closest &closest) const
{
    const RegularGrid &g = grid_;
    const bool planar = g.dimension == 2;
    const int nx = g.counts[0], ny = g.counts[1], nz = g.counts[2];
    const double h = g.spacing;
    const double offsetY = h * 1.234567e-4 * std::sqrt(2.0), offsetZ = h * 2.345678e-4 * std::sqrt(3.0);
    std::vector<std::vector<std::pair<double, int>>> crossings(static_cast<std::size_t>(ny) * nz);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    {
        const Eigen::Vector3d &a = mesh.corner(t, 0), &b = mesh.corner(t, 1), &c = mesh.corner(t, 2);
        const double normalX = (b - a).cross(c - a).x();
        if (normalX == 0.0)
            continue;  // parallel to the rays
        const double ymin = std::min({a.y(), b.y(), c.y()}), ymax = std::max({a.y(), b.y(), c.y()});
        const double zmin = std::min({a.z(), b.z(), c.z()}), zmax = std::max({a.z(), b.z(), c.z()});
        const int j0 = std::max(0, static_cast<int>(std::floor((ymin - g.origin.y()) / h)));
        const int j1 = std::min(ny - 1, static_cast<int>(std::ceil((ymax - g.origin.y()) / h)));
        int k0 = 0, k1 = 0;
        if (!planar)
        {
            k0 = std::max(0, static_cast<int>(std::floor((zmin - g.origin.z()) / h)));
            k1 = std::min(nz - 1, static_cast<int>(std::ceil((zmax - g.origin.z()) / h)));
        }
        for (int k = k0; k <= k1; ++k)
            for (int j = j0; j <= j1; ++j)
            {
                const double y = g.origin.y() + j * h + offsetY;
                const double z = (planar ? sliceHeight_ : g.origin.z() + k * h) + offsetZ;
                // Barycentric coordinates of (y, z) in the triangle projected along x.
                const double d = (b.y() - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (b.z() - a.z());
                if (d == 0.0)
                    continue;
                const double u = ((y - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (z - a.z())) / d;
                const double v = ((b.y() - a.y()) * (z - a.z()) - (y - a.y()) * (b.z() - a.z())) / d;
                if (u < 0.0 || v < 0.0 || u + v > 1.0)
                    continue;
                const double x = a.x() + u * (b.x() - a.x()) + v * (c.x() - a.x());
                crossings[static_cast<std::size_t>(j) + static_cast<std::size_t>(ny) * k].emplace_back(
                    x, normalX < 0.0 ? 1 : -1);
            }
    }
    Eigen::VectorXd values(static_cast<Eigen::Index>(g.size()));
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
        {
            auto &row = crossings[static_cast<std::size_t>(j) + static_cast<std::size_t>(ny) * k];
            std::sort(row.begin(), row.end());
            std::size_t next = 0;
            int winding = 0;
            for (int i = 0; i < nx; ++i)
            {
                const double x = g.origin.x() + i * h;
                while (next < row.size() && row[next].first < x)
                    winding += row[next++].second;
                const std::size_t n = g.index(i, j, k);
                values[static_cast<Eigen::Index>(n)] = winding != 0 ? -closest.distance[n] : closest.distance[n];
            }
        }
    return values;
}
