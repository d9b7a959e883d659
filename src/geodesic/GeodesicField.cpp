#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/geodesic/GridShortestPaths.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>

ompl_ip::GeodesicField::GeodesicField(const Scene &scene, const Eigen::Vector3d &goal,
                                      const HeatMethodSettings &settings)
    : GeodesicField(std::make_shared<HeatMethodDistance>(scene, settings), goal)
{
}

namespace
{
    /** The heat method's distances with blocked and unreachable nodes continued smoothly: each gets the value of
        its nearest reached node plus the grid distance to it (a Dijkstra from the reached nodes over the 26- or
        8-neighbourhood), so the field keeps rising at slope one into obstacles instead of jumping by a constant,
        which would make the cubic spline overshoot and turn the flow around next to walls. */
    Eigen::VectorXd continued(const ompl_ip::HeatMethodDistance &heat, Eigen::VectorXd values,
                              std::vector<std::uint8_t> &reached)
    {
        const ompl_ip::RegularGrid &grid = heat.grid();
        const double plateau = values.maxCoeff() - 0.5 * heat.blockedOffset();
        reached.assign(values.size(), 0);
        using Item = std::pair<double, std::size_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
        for (Eigen::Index i = 0; i < values.size(); ++i)
        {
            reached[i] = heat.freeNodes()[i] && values[i] < plateau;
            if (reached[i])
                queue.emplace(values[i], static_cast<std::size_t>(i));
            else
                values[i] = std::numeric_limits<double>::infinity();
        }
        const int nz = grid.counts[2];
        while (!queue.empty())
        {
            const auto [value, index] = queue.top();
            queue.pop();
            if (value > values[static_cast<Eigen::Index>(index)])
                continue;
            const auto [i, j, k] = grid.node(index);
            for (int dk = (nz > 1 ? -1 : 0); dk <= (nz > 1 ? 1 : 0); ++dk)
                for (int dj = -1; dj <= 1; ++dj)
                    for (int di = -1; di <= 1; ++di)
                    {
                        const int a = i + di, b = j + dj, c = k + dk;
                        if ((di == 0 && dj == 0 && dk == 0) || a < 0 || b < 0 || c < 0 || a >= grid.counts[0] ||
                            b >= grid.counts[1] || c >= nz)
                            continue;
                        const std::size_t neighbour = grid.index(a, b, c);
                        if (reached[neighbour])
                            continue;
                        const double candidate = value + grid.spacing * std::sqrt(double(di * di + dj * dj + dk * dk));
                        if (candidate < values[static_cast<Eigen::Index>(neighbour)])
                        {
                            values[static_cast<Eigen::Index>(neighbour)] = candidate;
                            queue.emplace(candidate, neighbour);
                        }
                    }
        }
        for (Eigen::Index i = 0; i < values.size(); ++i)
            if (!std::isfinite(values[i]))
                values[i] = plateau + heat.blockedOffset();
        return values;
    }
}  // namespace

ompl_ip::GeodesicField::GeodesicField(std::shared_ptr<const HeatMethodDistance> heat, const Eigen::Vector3d &goal,
                                      const std::function<bool()> &interrupted)
    : goal_(goal),
      heat_(std::move(heat)),
      spline_(std::make_shared<GridInterpolation>(heat_->grid(),
                                                  continued(*heat_, heat_->distance(goal, interrupted), reached_)))
{
    if (heat_->grid().dimension == 2)
        goal_.z() = 0.0;
}

Eigen::Vector3d ompl_ip::GeodesicField::flow(const Eigen::Vector3d &p) const
{
    Eigen::Vector3d gradient;
    spline_->compute(p, &gradient);
    const double norm = gradient.norm();
    return norm > 1e-12 ? Eigen::Vector3d(-gradient / norm) : Eigen::Vector3d::Zero();
}

std::vector<Eigen::Vector3d> ompl_ip::GeodesicField::streamline(const Eigen::Vector3d &start, double step,
                                                                std::size_t maxPoints) const
{
    std::vector<Eigen::Vector3d> points{start};
    Eigen::Vector3d p = start;
    // Near the goal the interpolated field's sink is off by up to a cell or two, and the flow circles it: finish
    // straight from where the geodesic goal constraint blends into the Euclidean one.
    const double finish = std::max(step, kStreamlineFinish * spacing());
    double value = distance(p);
    while (points.size() < maxPoints)
    {
        if ((p - goal_).norm() <= finish)
        {
            points.push_back(goal_);
            break;
        }
        // Midpoint rule (RK2) along the unit flow.
        const Eigen::Vector3d half = p + 0.5 * step * flow(p);
        const Eigen::Vector3d direction = flow(half);
        if (direction.squaredNorm() == 0.0)
            break;
        const Eigen::Vector3d next = p + step * direction;
        const double nextValue = distance(next);
        if (!(nextValue < value))  // a spurious sink or a saddle: the goal is not reached
            break;
        p = next;
        value = nextValue;
        points.push_back(p);
    }
    return points;
}

std::vector<Eigen::Vector3d> ompl_ip::GeodesicField::descent(const Eigen::Vector3d &start) const
{
    return GridShortestPaths::descend(spline_->grid(), nodeDistances(), reached_, start, goal_,
                                      kStreamlineFinish * spacing());
}
