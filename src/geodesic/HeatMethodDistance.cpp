#include "ompl_ip/geodesic/HeatMethodDistance.h"
#include "SparseSolvers.h"
#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/util/Exception.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <limits>
#include <array>
#include <utility>
#include <vector>

namespace
{
    using ompl_ip::sparse_solvers::RowMatrix;
    using ompl_ip::sparse_solvers::SpdSolver;

    /** The componentwise tolerance of the 3D heat step. */
    constexpr double heatTolerance = 1e-6;

    /** The relative residual tolerance of the 3D Poisson solve. */
    constexpr double poissonTolerance = 1e-8;
}  // namespace

struct ompl_ip::HeatMethodDistance::Operators
{
    /** \brief Held by every solve: the solvers keep scratch, so solves from several threads run one at a time. */
    std::mutex solving;

    /** \brief Whether the solvers are iterative (3D) rather than Cholesky (2D). */
    bool iterative{false};

    /** \brief Node index to compact free index, -1 for blocked nodes. */
    std::vector<int> compact;

    /** \brief Compact free index to node index. */
    std::vector<std::size_t> node;

    /** \brief Per compact index and axis: the compact index of the lower and the upper neighbour (-1: blocked or
        outside the grid), at [(i dimension + axis) 2 + {0, 1}]. */
    std::vector<int> neighbours;

    /** \brief Per compact index: its connected component. */
    std::vector<int> component;

    /** \brief Per component: the compact index of its pinned node. */
    std::vector<int> pinned;

    /** \brief Their solvers. */
    SpdSolver heatSolver, poissonSolver;

    /** \brief Per compact index: its grid coordinates (i, j, k). */
    std::vector<std::array<int, 3>> coordinates;

    /** \brief \e identity I + \e c K, K = -h^2 L the graph Laplacian of the free nodes (zero flux across obstacle
        faces and the grid's border), plus the pin terms when \e pin. */
    RowMatrix assemble(unsigned int dimension, double c, double identity, bool pin) const
    {
        const int n = static_cast<int>(node.size());
        std::vector<std::uint8_t> isPinned(n, 0);
        if (pin)
            for (int p : pinned)
                isPinned[p] = 1;
        RowMatrix A(n, n);
        A.reserve(Eigen::VectorXi::Constant(n, static_cast<int>(2 * dimension + 1)));
        std::array<std::pair<int, double>, 7> row;
        for (int i = 0; i < n; ++i)
        {
            int count = 0;
            for (unsigned int k = 0; k < 2 * dimension; ++k)
            {
                const int j = neighbours[static_cast<std::size_t>(i) * 2 * dimension + k];
                if (j >= 0)
                    row[count++] = {j, -c};
            }
            row[count] = {i, identity + c * count + (isPinned[i] ? 1.0 : 0.0)};
            ++count;
            for (int q = 1; q < count; ++q)  // insertion sort of at most 7 entries
                for (int r = q; r > 0 && row[r - 1].first > row[r].first; --r)
                    std::swap(row[r - 1], row[r]);
            for (int q = 0; q < count; ++q)
                A.insert(i, row[q].first) = row[q].second;
        }
        A.makeCompressed();
        return A;
    }
};

ompl_ip::HeatMethodDistance::HeatMethodDistance(const Scene &scene, const HeatMethodSettings &settings)
    : timeFactor_(settings.timeFactor)
{
    OMPL_IP_REQUIRE(settings.resolution >= 2, "HeatMethodDistance: resolution must be at least 2");
    OMPL_IP_REQUIRE(settings.margin >= 0.0, "HeatMethodDistance: margin must be >= 0");
    const Eigen::Vector3d margin = Eigen::Vector3d::Constant(settings.margin);
    grid_ = RegularGrid::covering(scene.dimension(), scene.lowerBound() - margin, scene.upperBound() + margin,
                                  settings.resolution);
    const double inflation = settings.inflation < 0.0 ? scene.robot().minRadius() : settings.inflation;
    GridOccupancy occupancy = rasterizeScene(scene, grid_, scene.lowerBound() - margin, scene.upperBound() + margin,
                                             settings.resolution, inflation, settings.rasterization);
    free_ = std::move(occupancy.free);
    links_ = std::move(occupancy.links);
    setup();
}

ompl_ip::HeatMethodDistance::HeatMethodDistance(const RegularGrid &grid, std::vector<std::uint8_t> free,
                                                double timeFactor)
    : grid_(grid), free_(std::move(free)), timeFactor_(timeFactor)
{
    setup();
}

ompl_ip::HeatMethodDistance::HeatMethodDistance(const RegularGrid &grid, GridOccupancy occupancy, double timeFactor)
    : grid_(grid), free_(std::move(occupancy.free)), links_(std::move(occupancy.links)), timeFactor_(timeFactor)
{
    setup();
}

ompl_ip::HeatMethodDistance::~HeatMethodDistance() = default;

int ompl_ip::HeatMethodDistance::passageResolution(const Scene &scene, double inflation, int minimum, int maximum)
{
    // Only a mesh robot's narrowest extent says how narrow its passages can be; the project's keypoint robots keep
    // the grid their scenes were tuned with (finer grids measured worse on planar_narrow, benchmarks/README.md).
    const TriangleMeshPtr &robot = scene.meshes().robot;
    if (!scene.hasObstacles() || !robot)
        return minimum;
    const unsigned int d = scene.dimension();
    const Eigen::AlignedBox3d box = robot->bounds();
    double width = std::numeric_limits<double>::infinity();
    for (unsigned int a = 0; a < d; ++a)
        width = std::min(width, box.max()[a] - box.min()[a]);
    double errorBound = 0.0;
    for (const SignedDistanceFieldPtr &field : scene.obstacleDistances())
        errorBound = std::max(errorBound, field->errorBound());
    const double spacing = 0.5 * width - inflation - errorBound;
    double longest = 0.0;
    for (unsigned int a = 0; a < d; ++a)
        longest = std::max(longest, scene.upperBound()[a] - scene.lowerBound()[a]);
    if (!(spacing > 0.0))
        return maximum;
    const double nodes = std::ceil(longest / spacing) + 1.0;
    return static_cast<int>(std::clamp(nodes, static_cast<double>(minimum), static_cast<double>(maximum)));
}

std::vector<std::uint8_t> ompl_ip::HeatMethodDistance::freeMask(const RegularGrid &grid, const Scene &scene,
                                                                double inflation)
{
    std::vector<std::uint8_t> free(grid.size());
    for (int k = 0; k < grid.counts[2]; ++k)
        for (int j = 0; j < grid.counts[1]; ++j)
            for (int i = 0; i < grid.counts[0]; ++i)
                free[grid.index(i, j, k)] = scene.signedDistance(grid.position(i, j, k)) > inflation ? 1 : 0;
    return free;
}

void ompl_ip::HeatMethodDistance::setup()
{
    OMPL_IP_REQUIRE(grid_.dimension == 2 || grid_.dimension == 3, "HeatMethodDistance: the grid must be 2D or 3D");
    OMPL_IP_REQUIRE(grid_.spacing > 0.0, "HeatMethodDistance: the grid spacing must be positive");
    OMPL_IP_REQUIRE(free_.size() == grid_.size(), "HeatMethodDistance: the free mask must have one entry per node");
    OMPL_IP_REQUIRE(links_.empty() || links_.size() == grid_.size() * grid_.dimension,
                    "HeatMethodDistance: the links must have one entry per node and axis");
    OMPL_IP_REQUIRE(timeFactor_ > 0.0 && std::isfinite(timeFactor_),
                    "HeatMethodDistance: the time factor must be positive");
    ops_ = std::make_unique<Operators>();
    Operators &ops = *ops_;
    ops.iterative = grid_.dimension == 3;
    const unsigned int dim = grid_.dimension;

    // Compact numbering of the free nodes.
    ops.compact.assign(grid_.size(), -1);
    for (std::size_t v = 0; v < grid_.size(); ++v)
        if (free_[v])
        {
            ops.compact[v] = static_cast<int>(ops.node.size());
            ops.node.push_back(v);
        }
    const int n = static_cast<int>(ops.node.size());
    OMPL_IP_REQUIRE(n > 0, "HeatMethodDistance: every node is blocked");

    // Neighbours along each axis.
    ops.neighbours.assign(static_cast<std::size_t>(n) * 2 * dim, -1);
    ops.coordinates.resize(n);
    const std::array<std::size_t, 3> stride{
        {1, static_cast<std::size_t>(grid_.counts[0]), static_cast<std::size_t>(grid_.counts[0]) * grid_.counts[1]}};
    for (int k = 0; k < grid_.counts[2]; ++k)
        for (int j = 0; j < grid_.counts[1]; ++j)
            for (int i = 0; i < grid_.counts[0]; ++i)
            {
                const std::size_t v = grid_.index(i, j, k);
                const int c = ops.compact[v];
                if (c < 0)
                    continue;
                const std::array<int, 3> ijk{{i, j, k}};
                ops.coordinates[c] = ijk;
                for (unsigned int a = 0; a < dim; ++a)
                {
                    int *slot = &ops.neighbours[(static_cast<std::size_t>(c) * dim + a) * 2];
                    if (ijk[a] > 0 && (links_.empty() || links_[(v - stride[a]) * dim + a]))
                        slot[0] = ops.compact[v - stride[a]];
                    if (ijk[a] + 1 < grid_.counts[a] && (links_.empty() || links_[v * dim + a]))
                        slot[1] = ops.compact[v + stride[a]];
                }
            }

    // Connected components (breadth first), each pinned at its first node.
    ops.component.assign(n, -1);
    std::vector<int> queue;
    queue.reserve(n);
    for (int seed = 0; seed < n; ++seed)
    {
        if (ops.component[seed] >= 0)
            continue;
        const int id = static_cast<int>(ops.pinned.size());
        ops.pinned.push_back(seed);
        queue.clear();
        queue.push_back(seed);
        ops.component[seed] = id;
        for (std::size_t q = 0; q < queue.size(); ++q)
            for (unsigned int s = 0; s < 2 * dim; ++s)
            {
                const int w = ops.neighbours[static_cast<std::size_t>(queue[q]) * 2 * dim + s];
                if (w >= 0 && ops.component[w] < 0)
                {
                    ops.component[w] = id;
                    queue.push_back(w);
                }
            }
    }

    // Operators and factorizations. In 3D the heat step runs a fixed number of CG iterations (its tolerance, 0, is
    // never met): the heat falls by tens of orders of magnitude across the grid and the distance needs its
    // direction everywhere, but a relative-residual test would stop as soon as the peak converged.
    ops.heatSolver.compute(ops.assemble(dim, timeFactor_, 1.0, false), dim, ops.coordinates, heatTolerance, 4000,
                           false);
    ops.poissonSolver.compute(ops.assemble(dim, 1.0, 0.0, true), dim, ops.coordinates, poissonTolerance, 500, true);
}

std::size_t ompl_ip::HeatMethodDistance::sourceNode(const Eigen::Vector3d &source) const
{
    const unsigned int dim = grid_.dimension;
    const Eigen::Vector3d q = (source - grid_.origin) / grid_.spacing;
    constexpr int radius = 2;
    std::array<int, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}};
    for (unsigned int a = 0; a < dim; ++a)
    {
        OMPL_IP_REQUIRE(std::isfinite(q[a]), "HeatMethodDistance: the source is not finite");
        const double r = std::round(q[a]);
        lo[a] = static_cast<int>(std::clamp(r - radius, 0.0, grid_.counts[a] - 1.0));
        hi[a] = static_cast<int>(std::clamp(r + radius, 0.0, grid_.counts[a] - 1.0));
    }
    double best = radius * radius + 1e-9;
    std::size_t bestNode = grid_.size();
    for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
            for (int i = lo[0]; i <= hi[0]; ++i)
            {
                const std::size_t v = grid_.index(i, j, k);
                if (!free_[v])
                    continue;
                double d2 = 0.0;
                const std::array<int, 3> ijk{{i, j, k}};
                for (unsigned int a = 0; a < dim; ++a)
                    d2 += (ijk[a] - q[a]) * (ijk[a] - q[a]);
                if (d2 < best)
                {
                    best = d2;
                    bestNode = v;
                }
            }
    OMPL_IP_REQUIRE(bestNode < grid_.size(),
                    "HeatMethodDistance: no free grid node within 2 cells of the source (inside an obstacle or "
                    "outside the grid)");
    return bestNode;
}

Eigen::VectorXd ompl_ip::HeatMethodDistance::solveHeat(int s, double t, bool fresh,
                                                       const std::function<bool()> &interrupted) const
{
    const Operators &ops = *ops_;
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(ops.node.size()));
    delta[s] = 1.0;
    std::vector<std::uint8_t> reachable(ops.node.size());
    for (std::size_t i = 0; i < ops.node.size(); ++i)
        reachable[i] = ops.component[i] == ops.component[s] ? 1 : 0;
    if (!fresh)
        return ops.heatSolver.solve(delta, nullptr, &reachable, interrupted);
    const RowMatrix A = ops.assemble(grid_.dimension, t / (grid_.spacing * grid_.spacing), 1.0, false);
    SpdSolver solver;
    solver.compute(A, grid_.dimension, ops.coordinates, heatTolerance, 4000, false);
    return solver.solve(delta, nullptr, &reachable);
}

Eigen::VectorXd ompl_ip::HeatMethodDistance::distance(const Eigen::Vector3d &source) const
{
    return distance(source, {});
}

Eigen::VectorXd ompl_ip::HeatMethodDistance::distance(const Eigen::Vector3d &source,
                                                      const std::function<bool()> &interrupted) const
{
    const std::lock_guard<std::mutex> lock(ops_->solving);
    const Operators &ops = *ops_;
    const unsigned int dim = grid_.dimension;
    const int s = ops.compact[sourceNode(source)];
    const int n = static_cast<int>(ops.node.size());

    // 1. Heat.
    const Eigen::VectorXd u = solveHeat(s, time(), false, interrupted);

    // 2. The normalized flow X = -grad u / |grad u| and 3. the right-hand side (h G)^T X of K psi = (h G)^T X,
    // with G the gradient (central differences, one-sided next to blocked nodes) and K = -h^2 L.
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i)
    {
        const int *nb = &ops.neighbours[static_cast<std::size_t>(i) * 2 * dim];
        double g[3] = {0.0, 0.0, 0.0};
        double norm2 = 0.0;
        for (unsigned int a = 0; a < dim; ++a)
        {
            const int m = nb[2 * a], p = nb[2 * a + 1];
            g[a] = m >= 0 && p >= 0 ? 0.5 * (u[p] - u[m]) : p >= 0 ? u[p] - u[i] : m >= 0 ? u[i] - u[m] : 0.0;
            norm2 += g[a] * g[a];
        }
        if (!(norm2 > 0.0) || !std::isfinite(norm2))
            continue;
        const double scale = -1.0 / std::sqrt(norm2);
        for (unsigned int a = 0; a < dim; ++a)
        {
            const double x = scale * g[a];
            const int m = nb[2 * a], p = nb[2 * a + 1];
            if (m >= 0 && p >= 0)
            {
                rhs[p] += 0.5 * x;
                rhs[m] -= 0.5 * x;
            }
            else if (p >= 0)
            {
                rhs[p] += x;
                rhs[i] -= x;
            }
            else if (m >= 0)
            {
                rhs[i] += x;
                rhs[m] -= x;
            }
        }
    }

    // 4. The Poisson problem, in cells (phi = h psi); the iterative solver starts from the straight distance.
    const int sourceComponent = ops.component[s];
    Eigen::VectorXd psi;
    if (ops.iterative)
    {
        auto position = [&](int c)
        { return Eigen::Vector3d(ops.coordinates[c][0], ops.coordinates[c][1], ops.coordinates[c][2]); };
        const Eigen::Vector3d cs = position(s);
        const double offset = (position(ops.pinned[sourceComponent]) - cs).norm();
        Eigen::VectorXd guess = Eigen::VectorXd::Zero(n);
        for (int i = 0; i < n; ++i)
            if (ops.component[i] == sourceComponent)
                guess[i] = (position(i) - cs).norm() - offset;
        psi = ops.poissonSolver.solve(rhs, &guess, nullptr, interrupted);
    }
    else
        psi = ops.poissonSolver.solve(rhs);

    // 5. Shift, and the blocked value.
    const double shift = calibrationShift(psi, s);
    Eigen::VectorXd phi(static_cast<Eigen::Index>(grid_.size()));
    double largest = 0.0;
    for (int i = 0; i < n; ++i)
        if (ops.component[i] == sourceComponent)
        {
            const double d = i == s ? 0.0 : std::max(0.0, grid_.spacing * (psi[i] - shift));
            phi[static_cast<Eigen::Index>(ops.node[i])] = d;
            largest = std::max(largest, d);
        }
    const double blocked = largest + blockedOffset();
    for (std::size_t v = 0; v < grid_.size(); ++v)
    {
        const int c = ops.compact[v];
        if (c < 0 || ops.component[c] != sourceComponent)
            phi[static_cast<Eigen::Index>(v)] = blocked;
    }
    return phi;
}

double ompl_ip::HeatMethodDistance::calibrationShift(const Eigen::VectorXd &psi, int s) const
{
    const Operators &ops = *ops_;
    const unsigned int dim = grid_.dimension;
    const std::size_t nx = grid_.counts[0], ny = grid_.counts[1];
    const std::size_t v = ops.node[s];
    const std::array<int, 3> c{
        {static_cast<int>(v % nx), static_cast<int>((v / nx) % ny), static_cast<int>(v / (nx * ny))}};
    constexpr double inner = 2.5, outer = 4.5;
    constexpr int reach = 4;
    std::vector<double> offsets;
    offsets.reserve(dim == 3 ? 400 : 64);
    std::array<int, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}};
    for (unsigned int a = 0; a < dim; ++a)
    {
        lo[a] = std::max(0, c[a] - reach);
        hi[a] = std::min(grid_.counts[a] - 1, c[a] + reach);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
            for (int i = lo[0]; i <= hi[0]; ++i)
            {
                const int w = ops.compact[grid_.index(i, j, k)];
                if (w < 0 || ops.component[w] != ops.component[s])
                    continue;
                const Eigen::Vector3d d(i - c[0], j - c[1], k - c[2]);
                const double r = d.norm();
                if (r <= inner || r > outer)
                    continue;
                // Only nodes that see the source along a straight line (their exact distance is r).
                bool visible = true;
                const int samples = static_cast<int>(std::ceil(4.0 * r));
                for (int q = 1; q < samples && visible; ++q)
                {
                    const Eigen::Vector3d p =
                        Eigen::Vector3d(c[0], c[1], c[2]) + (static_cast<double>(q) / samples) * d;
                    visible =
                        free_[grid_.index(static_cast<int>(std::lround(p[0])), static_cast<int>(std::lround(p[1])),
                                          static_cast<int>(std::lround(p[2])))] != 0;
                }
                if (visible)
                    offsets.push_back(psi[w] - r);
            }
    if (offsets.empty())
        return psi[s];
    std::nth_element(offsets.begin(), offsets.begin() + offsets.size() / 2, offsets.end());
    return offsets[offsets.size() / 2];
}

Eigen::VectorXd ompl_ip::HeatMethodDistance::heat(const Eigen::Vector3d &source, double t) const
{
    OMPL_IP_REQUIRE(t > 0.0 && std::isfinite(t), "HeatMethodDistance: the heat time must be positive");
    const std::lock_guard<std::mutex> lock(ops_->solving);
    const Operators &ops = *ops_;
    const Eigen::VectorXd u = solveHeat(ops.compact[sourceNode(source)], t, true);
    Eigen::VectorXd full = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(grid_.size()));
    for (std::size_t c = 0; c < ops.node.size(); ++c)
        full[static_cast<Eigen::Index>(ops.node[c])] = u[static_cast<Eigen::Index>(c)];
    return full;
}
