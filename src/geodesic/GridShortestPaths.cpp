#include "ompl_ip/geodesic/GridShortestPaths.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>

ompl_ip::GridShortestPaths::GridShortestPaths(const RegularGrid &grid, std::vector<std::uint8_t> free, int reach)
    : grid_(grid), free_(std::move(free))
{
    OMPL_IP_REQUIRE(grid_.dimension == 2 || grid_.dimension == 3, "GridShortestPaths: the grid must be 2D or 3D");
    OMPL_IP_REQUIRE(free_.size() == grid_.size(), "GridShortestPaths: the free mask must have one entry per node");
    OMPL_IP_REQUIRE(reach >= 1, "GridShortestPaths: the reach must be at least 1");
    const int rz = grid_.dimension == 3 ? reach : 0;
    for (int dz = -rz; dz <= rz; ++dz)
        for (int dy = -reach; dy <= reach; ++dy)
            for (int dx = -reach; dx <= reach; ++dx)
            {
                if (std::gcd(std::gcd(std::abs(dx), std::abs(dy)), std::abs(dz)) != 1)
                    continue;  // the zero move and non-primitive ones
                Move move;
                move.offset = {{dx, dy, dz}};
                move.length = grid_.spacing * std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz));
                for (int z = std::min(0, dz); z <= std::max(0, dz); ++z)
                    for (int y = std::min(0, dy); y <= std::max(0, dy); ++y)
                        for (int x = std::min(0, dx); x <= std::max(0, dx); ++x)
                            if (x != 0 || y != 0 || z != 0)
                                move.swept.push_back({{x, y, z}});
                moves_.push_back(std::move(move));
            }
}

Eigen::VectorXd ompl_ip::GridShortestPaths::distance(std::size_t source) const
{
    OMPL_IP_REQUIRE(source < grid_.size() && free_[source], "GridShortestPaths: the source must be a free node");
    const double infinity = std::numeric_limits<double>::infinity();
    Eigen::VectorXd d = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(grid_.size()), infinity);
    const std::array<int, 3> n = grid_.counts;
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    d[static_cast<Eigen::Index>(source)] = 0.0;
    open.emplace(0.0, source);
    while (!open.empty())
    {
        const auto [dv, v] = open.top();
        open.pop();
        if (dv > d[static_cast<Eigen::Index>(v)])
            continue;
        const std::array<int, 3> p{{static_cast<int>(v % n[0]), static_cast<int>((v / n[0]) % n[1]),
                                    static_cast<int>(v / (static_cast<std::size_t>(n[0]) * n[1]))}};
        for (const Move &move : moves_)
        {
            bool inside = true;
            for (int a = 0; a < 3; ++a)
                inside = inside && p[a] + move.offset[a] >= 0 && p[a] + move.offset[a] < n[a];
            if (!inside)
                continue;
            const std::size_t w = grid_.index(p[0] + move.offset[0], p[1] + move.offset[1], p[2] + move.offset[2]);
            const double dw = dv + move.length;
            if (!(dw < d[static_cast<Eigen::Index>(w)]))
                continue;
            bool clear = true;
            for (const auto &o : move.swept)
                if (!free_[grid_.index(p[0] + o[0], p[1] + o[1], p[2] + o[2])])
                {
                    clear = false;
                    break;
                }
            if (!clear)
                continue;
            d[static_cast<Eigen::Index>(w)] = dw;
            open.emplace(dw, w);
        }
    }
    return d;
}

Eigen::VectorXd ompl_ip::GridShortestPaths::distance(const Eigen::Vector3d &source) const
{
    std::array<int, 3> ijk{{0, 0, 0}};
    for (unsigned int a = 0; a < grid_.dimension; ++a)
    {
        const double q = std::round((source[a] - grid_.origin[a]) / grid_.spacing);
        OMPL_IP_REQUIRE(q >= 0.0 && q < grid_.counts[a], "GridShortestPaths: the source is outside the grid");
        ijk[a] = static_cast<int>(q);
    }
    return distance(grid_.index(ijk[0], ijk[1], ijk[2]));
}

std::size_t ompl_ip::GridShortestPaths::nearestAllowed(const RegularGrid &grid,
                                                       const std::vector<std::uint8_t> &allowed,
                                                       const Eigen::Vector3d &p)
{
    const int nz = grid.counts[2];
    const Eigen::Vector3d cell = (p - grid.origin) / grid.spacing;
    const int ci = static_cast<int>(std::lround(cell.x())), cj = static_cast<int>(std::lround(cell.y())),
              ck = nz > 1 ? static_cast<int>(std::lround(cell.z())) : 0;
    std::size_t nearest = grid.size();
    double best = std::numeric_limits<double>::infinity();
    for (int k = std::max(0, ck - 2); k <= std::min(nz - 1, ck + 2); ++k)
        for (int j = std::max(0, cj - 2); j <= std::min(grid.counts[1] - 1, cj + 2); ++j)
            for (int i = std::max(0, ci - 2); i <= std::min(grid.counts[0] - 1, ci + 2); ++i)
            {
                const std::size_t index = grid.index(i, j, k);
                const double d = (grid.position(i, j, k) - p).squaredNorm();
                if (allowed[index] && d < best)
                {
                    best = d;
                    nearest = index;
                }
            }
    return nearest;
}

std::vector<Eigen::Vector3d> ompl_ip::GridShortestPaths::descend(const RegularGrid &grid, const Eigen::VectorXd &values,
                                                                 const std::vector<std::uint8_t> &allowed,
                                                                 const Eigen::Vector3d &start,
                                                                 const Eigen::Vector3d &goal, double finish)
{
    OMPL_IP_REQUIRE(values.size() == static_cast<Eigen::Index>(grid.size()) && allowed.size() == grid.size(),
                    "GridShortestPaths::descend: one value and one flag per node");
    const int nz = grid.counts[2];
    std::size_t current = nearestAllowed(grid, allowed, start);
    if (current == grid.size())
        return {};
    std::vector<Eigen::Vector3d> points{start};
    while (true)
    {
        const auto [i, j, k] = grid.node(current);
        points.push_back(grid.position(i, j, k));
        if ((points.back() - goal).norm() <= finish)
        {
            points.push_back(goal);
            return points;
        }
        std::size_t next = current;
        for (int dk = (nz > 1 ? -1 : 0); dk <= (nz > 1 ? 1 : 0); ++dk)
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di)
                {
                    const int a = i + di, b = j + dj, c = k + dk;
                    if (a < 0 || b < 0 || c < 0 || a >= grid.counts[0] || b >= grid.counts[1] || c >= nz)
                        continue;
                    const std::size_t neighbour = grid.index(a, b, c);
                    if (allowed[neighbour] &&
                        values[static_cast<Eigen::Index>(neighbour)] < values[static_cast<Eigen::Index>(next)])
                        next = neighbour;
                }
        if (next == current)
            return {};  // a local minimum of the values short of the goal
        current = next;
    }
}
