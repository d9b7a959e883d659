#include "ompl_ip/geodesic/GridInterpolation.h"
#include "ompl_ip/util/Exception.h"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>

namespace
{
    /** \brief The (n + 2) x (n + 2) prefilter system of an axis with n nodes, unknowns c_{-1}, ..., c_n: rows
        1..n interpolate, c_{i-1} + 4 c_i + c_{i+1} = 6 f_i; rows 0 and n + 1 are the end conditions, the k-th
        difference of the first (last) k + 1 coefficients is 0 with k = min(n, 4) (not-a-knot for n >= 4). */
    Eigen::SparseMatrix<double> axisSystem(int n)
    {
        std::vector<Eigen::Triplet<double>> entries;
        const int k = std::min(n, 4);
        int binomial = 1;
        for (int m = 0; m <= k; ++m)
        {
            const double c = (m % 2 == 0 ? 1.0 : -1.0) * binomial;
            entries.emplace_back(0, m, c);
            entries.emplace_back(n + 1, n + 1 - k + m, c);
            binomial = binomial * (k - m) / (m + 1);
        }
        for (int i = 0; i < n; ++i)
        {
            entries.emplace_back(i + 1, i, 1.0);
            entries.emplace_back(i + 1, i + 1, 4.0);
            entries.emplace_back(i + 1, i + 2, 1.0);
        }
        Eigen::SparseMatrix<double> system(n + 2, n + 2);
        system.setFromTriplets(entries.begin(), entries.end());
        return system;
    }

    /** \brief Replace \e data (dimensions \e dims, x-fastest) by the coefficients along \e axis of every line
        of that axis: dims[axis] grows by 2. */
    void prefilterAxis(std::vector<double> &data, std::array<int, 3> &dims, int axis)
    {
        const int n = dims[axis];
        Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
        solver.compute(axisSystem(n));
        OMPL_IP_REQUIRE(solver.info() == Eigen::Success, "The spline prefilter system is singular");

        const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
        const std::array<std::size_t, 3> in{
            {1, static_cast<std::size_t>(dims[0]), static_cast<std::size_t>(dims[0]) * dims[1]}};
        std::array<int, 3> outDims = dims;
        outDims[axis] = n + 2;
        const std::array<std::size_t, 3> out{
            {1, static_cast<std::size_t>(outDims[0]), static_cast<std::size_t>(outDims[0]) * outDims[1]}};

        const Eigen::Index lines = static_cast<Eigen::Index>(dims[a1]) * dims[a2];
        Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 2, lines);
        for (int i2 = 0; i2 < dims[a2]; ++i2)
            for (int i1 = 0; i1 < dims[a1]; ++i1)
            {
                const std::size_t base = i1 * in[a1] + i2 * in[a2];
                const Eigen::Index line = i1 + static_cast<Eigen::Index>(dims[a1]) * i2;
                for (int m = 0; m < n; ++m)
                    rhs(m + 1, line) = 6.0 * data[base + m * in[axis]];
            }
        const Eigen::MatrixXd solution = solver.solve(rhs);

        std::vector<double> result(static_cast<std::size_t>(outDims[0]) * outDims[1] * outDims[2]);
        for (int i2 = 0; i2 < dims[a2]; ++i2)
            for (int i1 = 0; i1 < dims[a1]; ++i1)
            {
                const std::size_t base = i1 * out[a1] + i2 * out[a2];
                const Eigen::Index line = i1 + static_cast<Eigen::Index>(dims[a1]) * i2;
                for (int m = 0; m < n + 2; ++m)
                    result[base + m * out[axis]] = solution(m, line);
            }
        data.swap(result);
        dims = outDims;
    }

    /** \brief The weights along one axis of the four coefficients c_{cell-1}, ..., c_{cell+2} at grid
        coordinate \e u on an axis of \e n nodes, and (Order >= 1, 2) their first and second derivatives in u.
        Inside [0, n - 1] they are the cubic B-spline weights; outside they continue linearly from the border.
        Returns the index of the first of the four coefficients in the padded array (= cell). */
    template <int Order>
    inline int axisWeights(double u, int n, double *w, double *dw, double *ddw)
    {
        constexpr double sixth = 1.0 / 6.0;
        if (!(u >= 0.0))  // also NaN: no integer conversion of it
        {
            w[0] = sixth - 0.5 * u;
            w[1] = 4.0 * sixth;
            w[2] = sixth + 0.5 * u;
            w[3] = 0.0;
            if constexpr (Order >= 1)
            {
                dw[0] = -0.5;
                dw[1] = 0.0;
                dw[2] = 0.5;
                dw[3] = 0.0;
            }
            if constexpr (Order >= 2)
                ddw[0] = ddw[1] = ddw[2] = ddw[3] = 0.0;
            return 0;
        }
        if (u > n - 1)
        {
            const double s = u - (n - 1);
            w[0] = 0.0;
            w[1] = sixth - 0.5 * s;
            w[2] = 4.0 * sixth;
            w[3] = sixth + 0.5 * s;
            if constexpr (Order >= 1)
            {
                dw[0] = 0.0;
                dw[1] = -0.5;
                dw[2] = 0.0;
                dw[3] = 0.5;
            }
            if constexpr (Order >= 2)
                ddw[0] = ddw[1] = ddw[2] = ddw[3] = 0.0;
            return n - 2;
        }
        const int cell = std::min(static_cast<int>(u), n - 2);
        const double t = u - cell, r = 1.0 - t, t2 = t * t;
        w[0] = sixth * r * r * r;
        w[1] = sixth * (3.0 * t2 * t - 6.0 * t2 + 4.0);
        w[2] = sixth * (-3.0 * t2 * t + 3.0 * t2 + 3.0 * t + 1.0);
        w[3] = sixth * t2 * t;
        if constexpr (Order >= 1)
        {
            dw[0] = -0.5 * r * r;
            dw[1] = 1.5 * t2 - 2.0 * t;
            dw[2] = -1.5 * t2 + t + 0.5;
            dw[3] = 0.5 * t2;
        }
        if constexpr (Order >= 2)
        {
            ddw[0] = r;
            ddw[1] = 3.0 * t - 2.0;
            ddw[2] = 1.0 - 3.0 * t;
            ddw[3] = t;
        }
        return cell;
    }
}  // namespace

ompl_ip::GridInterpolation::GridInterpolation(const RegularGrid &grid, Eigen::VectorXd values)
    : grid_(grid), values_(std::move(values))
{
    OMPL_IP_REQUIRE(grid_.dimension == 2 || grid_.dimension == 3, "A grid interpolation is 2D or 3D");
    OMPL_IP_REQUIRE(grid_.spacing > 0.0 && std::isfinite(grid_.spacing), "The grid spacing must be positive");
    for (unsigned int a = 0; a < grid_.dimension; ++a)
        OMPL_IP_REQUIRE(grid_.counts[a] >= 2, "A grid interpolation needs at least 2 nodes along every axis, axis " +
                                                  std::to_string(a) + " has " + std::to_string(grid_.counts[a]));
    OMPL_IP_REQUIRE(grid_.dimension == 3 || grid_.counts[2] == 1, "A 2D grid has one layer of nodes (nz = 1)");
    OMPL_IP_REQUIRE(static_cast<std::size_t>(values_.size()) == grid_.size(),
                    "The grid has " + std::to_string(grid_.size()) + " nodes, " + std::to_string(values_.size()) +
                        " values were given");
    OMPL_IP_REQUIRE(values_.allFinite(), "The values to interpolate must be finite");

    std::vector<double> data(values_.data(), values_.data() + values_.size());
    std::array<int, 3> dims = grid_.counts;
    for (unsigned int a = 0; a < grid_.dimension; ++a)
        prefilterAxis(data, dims, static_cast<int>(a));
    coefficients_.swap(data);
    strideY_ = static_cast<std::size_t>(dims[0]);
    strideZ_ = static_cast<std::size_t>(dims[0]) * dims[1];
    inverseSpacing_ = 1.0 / grid_.spacing;
}

std::string ompl_ip::GridInterpolation::name() const
{
    return "GridInterpolation " + std::to_string(grid_.dimension) + "D";
}

template <int D, int Order>
double ompl_ip::GridInterpolation::computeKernel(const Eigen::Vector3d &p, Eigen::Vector3d *gradient,
                                                 Eigen::Matrix3d *hessian) const
{
    double wx[4], dwx[4], ddwx[4], wy[4], dwy[4], ddwy[4], wz[4] = {1.0, 0.0, 0.0, 0.0}, dwz[4], ddwz[4];
    const int ix = axisWeights<Order>((p.x() - grid_.origin.x()) * inverseSpacing_, grid_.counts[0], wx, dwx, ddwx);
    const int iy = axisWeights<Order>((p.y() - grid_.origin.y()) * inverseSpacing_, grid_.counts[1], wy, dwy, ddwy);
    int iz = 0;
    if constexpr (D == 3)
        iz = axisWeights<Order>((p.z() - grid_.origin.z()) * inverseSpacing_, grid_.counts[2], wz, dwz, ddwz);
    const double *c = coefficients_.data() + ix + iy * strideY_ + iz * strideZ_;

    // f, f_x, f_y, f_z, f_xx, f_xy, f_yy, f_xz, f_yz, f_zz in grid coordinates.
    double f = 0.0, fx = 0.0, fy = 0.0, fz = 0.0, fxx = 0.0, fxy = 0.0, fyy = 0.0, fxz = 0.0, fyz = 0.0, fzz = 0.0;
    for (int k = 0; k < (D == 3 ? 4 : 1); ++k)
    {
        // The 2D partials of layer k: t00 = sum wy wx c, t10 = sum wy dwx c, t01 = sum dwy wx c, ...
        double t00 = 0.0, t10 = 0.0, t01 = 0.0, t20 = 0.0, t11 = 0.0, t02 = 0.0;
        for (int j = 0; j < 4; ++j)
        {
            const double *row = c + j * strideY_ + k * strideZ_;
            const double s0 = wx[0] * row[0] + wx[1] * row[1] + wx[2] * row[2] + wx[3] * row[3];
            t00 += wy[j] * s0;
            if constexpr (Order >= 1)
            {
                const double s1 = dwx[0] * row[0] + dwx[1] * row[1] + dwx[2] * row[2] + dwx[3] * row[3];
                t10 += wy[j] * s1;
                t01 += dwy[j] * s0;
                if constexpr (Order >= 2)
                {
                    const double s2 = ddwx[0] * row[0] + ddwx[1] * row[1] + ddwx[2] * row[2] + ddwx[3] * row[3];
                    t20 += wy[j] * s2;
                    t11 += dwy[j] * s1;
                    t02 += ddwy[j] * s0;
                }
            }
        }
        f += wz[k] * t00;
        if constexpr (Order >= 1)
        {
            fx += wz[k] * t10;
            fy += wz[k] * t01;
            if constexpr (D == 3)
                fz += dwz[k] * t00;
            if constexpr (Order >= 2)
            {
                fxx += wz[k] * t20;
                fxy += wz[k] * t11;
                fyy += wz[k] * t02;
                if constexpr (D == 3)
                {
                    fxz += dwz[k] * t10;
                    fyz += dwz[k] * t01;
                    fzz += ddwz[k] * t00;
                }
            }
        }
    }
    if constexpr (Order >= 1)
        *gradient = inverseSpacing_ * Eigen::Vector3d(fx, fy, fz);
    if constexpr (Order >= 2)
    {
        const double s = inverseSpacing_ * inverseSpacing_;
        *hessian << fxx, fxy, fxz, fxy, fyy, fyz, fxz, fyz, fzz;
        *hessian *= s;
    }
    return f;
}

double ompl_ip::GridInterpolation::compute(const Eigen::Vector3d &p, Eigen::Vector3d *gradient,
                                           Eigen::Matrix3d *hessian) const
{
    if (hessian)
    {
        Eigen::Vector3d g;
        const double f =
            grid_.dimension == 3 ? computeKernel<3, 2>(p, &g, hessian) : computeKernel<2, 2>(p, &g, hessian);
        if (gradient)
            *gradient = g;
        return f;
    }
    if (gradient)
        return grid_.dimension == 3 ? computeKernel<3, 1>(p, gradient, nullptr)
                                    : computeKernel<2, 1>(p, gradient, nullptr);
    return grid_.dimension == 3 ? computeKernel<3, 0>(p, nullptr, nullptr) : computeKernel<2, 0>(p, nullptr, nullptr);
}

void ompl_ip::GridInterpolation::evaluate(const Eigen::Ref<const Eigen::VectorXd> &x,
                                          Eigen::Ref<Eigen::VectorXd> value) const
{
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    p.head(grid_.dimension) = x;
    value[0] = compute(p);
}

void ompl_ip::GridInterpolation::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                          Eigen::Ref<Eigen::MatrixXd> jacobian) const
{
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), gradient;
    p.head(grid_.dimension) = x;
    compute(p, &gradient);
    jacobian = gradient.head(grid_.dimension).transpose();
}

void ompl_ip::GridInterpolation::hessian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                         const Eigen::Ref<const Eigen::VectorXd> &weights,
                                         Eigen::Ref<Eigen::MatrixXd> hessian) const
{
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Matrix3d H;
    p.head(grid_.dimension) = x;
    compute(p, nullptr, &H);
    hessian = weights[0] * H.topLeftCorner(grid_.dimension, grid_.dimension);
}
