// GridInterpolation: the C2 not-a-knot cubic B-spline over a regular 2D/3D grid. Checks interpolation at the
// nodes, polynomial exactness, derivatives against the shared finite-difference checker, C2 continuity across
// cell faces, fourth-order convergence, the linear extension outside the grid (no wrap-around) and misuse.

#include "FiniteDifference.h"

#include "ompl_ip/geodesic/GridInterpolation.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>

using namespace ompl_ip;

namespace
{
    using Field = std::function<double(const Eigen::Vector3d &)>;

    RegularGrid makeGrid(unsigned int dimension, int nx, int ny, int nz, double spacing,
                         const Eigen::Vector3d &origin = Eigen::Vector3d(-0.3, 0.2, -0.1))
    {
        RegularGrid grid;
        grid.dimension = dimension;
        grid.origin = origin;
        if (dimension == 2)
            grid.origin.z() = 0.0;
        grid.spacing = spacing;
        grid.counts = {{nx, ny, dimension == 3 ? nz : 1}};
        return grid;
    }

    Eigen::VectorXd sample(const RegularGrid &grid, const Field &field)
    {
        Eigen::VectorXd values(grid.size());
        for (int k = 0; k < grid.counts[2]; ++k)
            for (int j = 0; j < grid.counts[1]; ++j)
                for (int i = 0; i < grid.counts[0]; ++i)
                    values[grid.index(i, j, k)] = field(grid.position(i, j, k));
        return values;
    }

    /** A smooth non-polynomial field. */
    double smoothField(const Eigen::Vector3d &p)
    {
        return std::sin(1.3 * p.x() + 0.4) * std::cos(0.9 * p.y() - 0.2) + std::exp(0.5 * p.z() - 0.3 * p.x()) +
               0.2 * p.y() * p.z();
    }

    /** A uniformly random point of the grid box grown by \e margin on every side (z = 0 in 2D). */
    Eigen::Vector3d randomPoint(const RegularGrid &grid, double margin, std::mt19937 &rng)
    {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        const Eigen::Vector3d upper = grid.upper();
        for (unsigned int a = 0; a < grid.dimension; ++a)
            p[a] = std::uniform_real_distribution<double>(grid.origin[a] - margin, upper[a] + margin)(rng);
        return p;
    }

    /** The distance from \e p to the nearest border plane of the grid box (inside or outside). */
    double distanceToBorderPlanes(const RegularGrid &grid, const Eigen::Vector3d &p)
    {
        double d = std::numeric_limits<double>::infinity();
        for (unsigned int a = 0; a < grid.dimension; ++a)
            d = std::min({d, std::abs(p[a] - grid.origin[a]), std::abs(p[a] - grid.upper()[a])});
        return d;
    }

    Eigen::VectorXd head(const RegularGrid &grid, const Eigen::Vector3d &p)
    {
        return p.head(grid.dimension);
    }

    std::vector<RegularGrid> testGrids()
    {
        return {makeGrid(2, 9, 7, 1, 0.35), makeGrid(3, 6, 5, 7, 0.4)};
    }
}  // namespace

TEST(GridInterpolation, ReportsSizesAndName)
{
    for (const RegularGrid &grid : testGrids())
    {
        const GridInterpolation spline(grid, sample(grid, smoothField));
        EXPECT_EQ(spline.inputDimension(), grid.dimension);
        EXPECT_EQ(spline.outputDimension(), 1u);
        EXPECT_TRUE(spline.hasHessian());
        EXPECT_EQ(spline.name(), "GridInterpolation " + std::to_string(grid.dimension) + "D");
        EXPECT_EQ(spline.values().size(), static_cast<Eigen::Index>(grid.size()));
        EXPECT_EQ(spline.grid().counts, grid.counts);
    }
}

TEST(GridInterpolation, ReproducesNodeValues)
{
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    // Random (rough) data, on ordinary axes and on the short axes with the reduced end conditions.
    for (const RegularGrid &grid :
         {makeGrid(2, 9, 7, 1, 0.35), makeGrid(3, 6, 5, 7, 0.4), makeGrid(2, 2, 3, 1, 0.5), makeGrid(3, 2, 3, 4, 0.5)})
    {
        Eigen::VectorXd values(grid.size());
        for (Eigen::Index i = 0; i < values.size(); ++i)
            values[i] = uniform(rng);
        const GridInterpolation spline(grid, values);
        for (int k = 0; k < grid.counts[2]; ++k)
            for (int j = 0; j < grid.counts[1]; ++j)
                for (int i = 0; i < grid.counts[0]; ++i)
                    ASSERT_NEAR(spline.compute(grid.position(i, j, k)), values[grid.index(i, j, k)], 1e-12)
                        << "node (" << i << ", " << j << ", " << k << ") of a " << grid.counts[0] << "x"
                        << grid.counts[1] << "x" << grid.counts[2] << " grid";
    }
}

TEST(GridInterpolation, ExactForAffineFieldsEverywhereIncludingOutside)
{
    std::mt19937 rng(2);
    for (const RegularGrid &grid : testGrids())
    {
        const Eigen::Vector3d a(0.7, -1.3, grid.dimension == 3 ? 0.4 : 0.0);
        const Field affine = [&](const Eigen::Vector3d &p) { return 0.25 + a.dot(p); };
        const GridInterpolation spline(grid, sample(grid, affine));
        for (int trial = 0; trial < 500; ++trial)
        {
            // Inside, and up to 5 cells outside, where the linear extension must still be exact.
            const Eigen::Vector3d p = randomPoint(grid, 5.0 * grid.spacing, rng);
            Eigen::Vector3d gradient;
            Eigen::Matrix3d hessian;
            ASSERT_NEAR(spline.compute(p, &gradient, &hessian), affine(p), 1e-11) << p.transpose();
            ASSERT_LT((gradient - a).norm(), 1e-10) << p.transpose();
            ASSERT_LT(hessian.norm(), 1e-9) << p.transpose();
        }
    }
}

TEST(GridInterpolation, ExactForCubicsInsideBorderCellsIncluded)
{
    // Not-a-knot end conditions reproduce polynomials of degree <= 3 in each variable on the whole grid.
    std::mt19937 rng(3);
    for (const RegularGrid &grid : testGrids())
    {
        const Field cubic = [](const Eigen::Vector3d &p)
        {
            const double x = p.x(), y = p.y(), z = p.z();
            return x * x * x - 2.0 * x * x * y + 0.5 * y * y * y + x * y * z * z - z * z * z + 0.3 * x * y;
        };
        const GridInterpolation spline(grid, sample(grid, cubic));
        for (int trial = 0; trial < 500; ++trial)
        {
            const Eigen::Vector3d p = randomPoint(grid, 0.0, rng);
            const double x = p.x(), y = p.y(), z = p.z();
            const Eigen::Vector3d g(3.0 * x * x - 4.0 * x * y + y * z * z + 0.3 * y,
                                    -2.0 * x * x + 1.5 * y * y + x * z * z + 0.3 * x,
                                    grid.dimension == 3 ? 2.0 * x * y * z - 3.0 * z * z : 0.0);
            Eigen::Matrix3d H;
            H << 6.0 * x - 4.0 * y, -4.0 * x + z * z + 0.3, 2.0 * y * z,  //
                -4.0 * x + z * z + 0.3, 3.0 * y, 2.0 * x * z,             //
                2.0 * y * z, 2.0 * x * z, 2.0 * x * y - 6.0 * z;
            if (grid.dimension == 2)
                H.row(2).setZero(), H.col(2).setZero();
            Eigen::Vector3d gradient;
            Eigen::Matrix3d hessian;
            ASSERT_NEAR(spline.compute(p, &gradient, &hessian), cubic(p), 1e-11) << p.transpose();
            ASSERT_LT((gradient - g).norm(), 1e-10) << p.transpose();
            ASSERT_LT((hessian - H).norm(), 1e-9) << p.transpose();
        }
    }
}

TEST(GridInterpolation, ShortAxesAreExactForLowerDegrees)
{
    // 3 nodes: quadratics are reproduced; 2 nodes: linear functions (here x^2 along the 3-node axis, linear
    // along the 2-node one, and their products).
    std::mt19937 rng(4);
    const RegularGrid grid = makeGrid(3, 3, 2, 5, 0.5);
    const Field field = [](const Eigen::Vector3d &p)
    { return (p.x() * p.x() - p.x() + 2.0) * (1.0 + 0.5 * p.y()) * (p.z() * p.z() * p.z() + 1.0); };
    const GridInterpolation spline(grid, sample(grid, field));
    for (int trial = 0; trial < 300; ++trial)
    {
        const Eigen::Vector3d p = randomPoint(grid, 0.0, rng);
        ASSERT_NEAR(spline.compute(p), field(p), 1e-11) << p.transpose();
    }
}

TEST(GridInterpolation, DerivativesMatchFiniteDifferences)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> weight(-2.0, 2.0);
    test::Tolerance hessianTolerance;
    hessianTolerance.absolute = 1e-5;
    hessianTolerance.relative = 1e-5;
    hessianTolerance.step = 1e-5;
    for (const RegularGrid &grid : testGrids())
    {
        const GridInterpolation spline(grid, sample(grid, smoothField));
        int hessianChecks = 0;
        for (int trial = 0; trial < 400; ++trial)
        {
            // Inside and up to 1.5 cells outside.
            const Eigen::Vector3d p = randomPoint(grid, 1.5 * grid.spacing, rng);
            ASSERT_TRUE(test::jacobianMatches(spline, head(grid, p))) << "trial " << trial;
            // The spline is C2 inside, so no margin from the cell faces is needed; the Hessian jumps only at
            // the border of the grid, where the linear extension begins.
            if (distanceToBorderPlanes(grid, p) < 10.0 * hessianTolerance.step)
                continue;
            ++hessianChecks;
            ASSERT_TRUE(test::hessianMatches(spline, head(grid, p), Eigen::VectorXd::Constant(1, weight(rng)),
                                             hessianTolerance))
                << "trial " << trial;
        }
        EXPECT_GT(hessianChecks, 350);
    }
}

TEST(GridInterpolation, KernelOutputsAgreeWhicheverAreRequested)
{
    std::mt19937 rng(6);
    for (const RegularGrid &grid : testGrids())
    {
        const GridInterpolation spline(grid, sample(grid, smoothField));
        for (int trial = 0; trial < 200; ++trial)
        {
            Eigen::Vector3d p = randomPoint(grid, 1.0, rng);
            Eigen::Vector3d g1, g2;
            Eigen::Matrix3d H, H2;
            const double f0 = spline.compute(p);
            const double f1 = spline.compute(p, &g1);
            const double f2 = spline.compute(p, &g2, &H);
            const double f3 = spline.compute(p, nullptr, &H2);
            EXPECT_EQ(f0, f1);
            EXPECT_EQ(f0, f2);
            EXPECT_EQ(f0, f3);
            EXPECT_EQ(g1, g2);
            EXPECT_EQ(H, H2);
            EXPECT_LT((H - H.transpose()).norm(), 1e-12);
            if (grid.dimension == 2)
            {
                // z is ignored in 2D, and the z entries of the derivatives are 0.
                EXPECT_EQ(g2.z(), 0.0);
                EXPECT_EQ(H.row(2).norm() + H.col(2).norm(), 0.0);
                p.z() = 3.7;
                EXPECT_EQ(spline.compute(p), f0);
            }
        }
    }
}

TEST(GridInterpolation, ValueGradientAndHessianAreContinuousAcrossCellFaces)
{
    std::mt19937 rng(7);
    const double offset = 1e-9;
    for (const RegularGrid &grid : testGrids())
    {
        const GridInterpolation spline(grid, sample(grid, smoothField));
        for (int trial = 0; trial < 500; ++trial)
        {
            // A random point on a random interior face plane.
            const unsigned int axis = std::uniform_int_distribution<unsigned int>(0, grid.dimension - 1)(rng);
            const int node = std::uniform_int_distribution<int>(1, grid.counts[axis] - 2)(rng);
            Eigen::Vector3d p = randomPoint(grid, 0.0, rng);
            p[axis] = grid.origin[axis] + node * grid.spacing;
            Eigen::Vector3d minus = p, plus = p, gMinus, gPlus;
            minus[axis] -= offset;
            plus[axis] += offset;
            Eigen::Matrix3d hMinus, hPlus;
            const double fMinus = spline.compute(minus, &gMinus, &hMinus);
            const double fPlus = spline.compute(plus, &gPlus, &hPlus);
            // A jump would be of the order of h f', h^2 f'' or h f''' (~0.1); the smooth change over 2e-9 is ~1e-9.
            ASSERT_LT(std::abs(fPlus - fMinus), 1e-8) << "axis " << axis << " at " << p.transpose();
            ASSERT_LT((gPlus - gMinus).norm(), 1e-7) << "axis " << axis << " at " << p.transpose();
            ASSERT_LT((hPlus - hMinus).norm(), 1e-6) << "axis " << axis << " at " << p.transpose();
        }
    }
}

TEST(GridInterpolation, ErrorDecreasesAtFourthOrder)
{
    // Halving h divides the maximum error by ~16 (O(h^4)) and the gradient error by ~8 (O(h^3)); require 12 and
    // 6. A C1 Catmull-Rom scheme (O(h^3), O(h^2)) fails this.
    for (unsigned int dimension : {2u, 3u})
    {
        double previousValueError = 0.0, previousGradientError = 0.0;
        const Field field = [](const Eigen::Vector3d &p)
        { return std::sin(2.0 * p.x() + 0.3) * std::cos(1.5 * p.y()) * std::exp(0.7 * p.z()); };
        const int resolutions[] = {6, 11, 21};
        for (int n : resolutions)
        {
            const RegularGrid grid = makeGrid(dimension, n, n, n, 1.0 / (n - 1), Eigen::Vector3d::Zero());
            const GridInterpolation spline(grid, sample(grid, field));
            double valueError = 0.0, gradientError = 0.0;
            // The same points for every resolution: a lattice offset from every grid's nodes, border cells included.
            const int K = dimension == 2 ? 60 : 25;
            for (int m = 0; m < K * K * (dimension == 3 ? K : 1); ++m)
            {
                const Eigen::Vector3d p((m % K + 0.37) / K, ((m / K) % K + 0.37) / K,
                                        dimension == 3 ? (m / (K * K) + 0.37) / K : 0.0);
                Eigen::Vector3d gradient;
                valueError = std::max(valueError, std::abs(spline.compute(p, &gradient) - field(p)));
                const double s = std::sin(2.0 * p.x() + 0.3), c = std::cos(2.0 * p.x() + 0.3);
                const double e = std::exp(0.7 * p.z()), cy = std::cos(1.5 * p.y()), sy = std::sin(1.5 * p.y());
                const Eigen::Vector3d exact(2.0 * c * cy * e, -1.5 * s * sy * e,
                                            dimension == 3 ? 0.7 * s * cy * e : 0.0);
                gradientError = std::max(gradientError, (gradient - exact).norm());
            }
            if (previousValueError > 0.0)
            {
                EXPECT_GT(previousValueError / valueError, 12.0) << dimension << "D, n = " << n;
                EXPECT_GT(previousGradientError / gradientError, 6.0) << dimension << "D, n = " << n;
            }
            std::printf("%uD n = %2d: max value error %.3e, max gradient error %.3e\n", dimension, n, valueError,
                        gradientError);
            previousValueError = valueError;
            previousGradientError = gradientError;
        }
    }
}

TEST(GridInterpolation, NoWrapAroundAtTheBorder)
{
    // 0 on every node but the right border column, which is 1: near the left border (inside, in the border
    // cell, and outside) the value stays 0 up to the spline's geometric decay, not mixed with the right border
    // as a periodic scheme would.
    std::mt19937 rng(9);
    for (unsigned int dimension : {2u, 3u})
    {
        const RegularGrid grid = makeGrid(dimension, 16, 6, 5, 0.25);
        const double right = grid.upper().x();
        const GridInterpolation spline(
            grid, sample(grid, [&](const Eigen::Vector3d &p) { return p.x() > right - 1e-9 ? 1.0 : 0.0; }));
        for (int trial = 0; trial < 300; ++trial)
        {
            Eigen::Vector3d p = randomPoint(grid, 0.0, rng);
            p.x() = grid.origin.x() + std::uniform_real_distribution<double>(-2.0, 1.5)(rng) * grid.spacing;
            Eigen::Vector3d gradient;
            ASSERT_LT(std::abs(spline.compute(p, &gradient)), 1e-6) << p.transpose();
            ASSERT_LT(gradient.norm(), 1e-5) << p.transpose();
            p.x() = right;
            ASSERT_NEAR(spline.compute(p), 1.0, 1e-12) << p.transpose();
        }
    }

    // A ramp from 0 (left) to 1 (right) continues linearly past the left border: negative, not wrapped to ~1.
    const RegularGrid grid = makeGrid(2, 11, 4, 1, 0.1, Eigen::Vector3d::Zero());
    const GridInterpolation ramp(grid, sample(grid, [](const Eigen::Vector3d &p) { return p.x(); }));
    EXPECT_NEAR(ramp.compute(Eigen::Vector3d(-0.05, 0.15, 0.0)), -0.05, 1e-12);
    EXPECT_NEAR(ramp.compute(Eigen::Vector3d(1.05, 0.15, 0.0)), 1.05, 1e-12);
}

TEST(GridInterpolation, LinearExtensionOutsideIsFiniteAndContinuousAtTheBorder)
{
    std::mt19937 rng(10);
    for (const RegularGrid &grid : testGrids())
    {
        const GridInterpolation spline(grid, sample(grid, smoothField));
        const Eigen::Vector3d size = grid.upper() - grid.origin;
        for (int trial = 0; trial < 300; ++trial)
        {
            // A random point on a random border face, approached from inside and from outside.
            const unsigned int axis = std::uniform_int_distribution<unsigned int>(0, grid.dimension - 1)(rng);
            const bool upperFace = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
            Eigen::Vector3d q = randomPoint(grid, 0.0, rng);
            q[axis] = upperFace ? grid.upper()[axis] : grid.origin[axis];
            const double normal = upperFace ? 1.0 : -1.0;
            Eigen::Vector3d inside = q, outside = q, gIn, gOut, gq;
            inside[axis] -= normal * 1e-9;
            outside[axis] += normal * 1e-9;
            Eigen::Matrix3d hIn, hOut, hq;
            const double fIn = spline.compute(inside, &gIn, &hIn), fOut = spline.compute(outside, &gOut, &hOut);
            ASSERT_LT(std::abs(fIn - fOut), 1e-8) << q.transpose();
            ASSERT_LT((gIn - gOut).norm(), 1e-7) << q.transpose();

            // Further out across this face only: the value at the clamped point plus the normal derivative
            // times the offset; the gradient is the border gradient plus the cross terms; no normal curvature.
            const double d = normal * std::uniform_real_distribution<double>(0.0, 3.0)(rng) * grid.spacing;
            Eigen::Vector3d p = q, gradient;
            p[axis] += d;
            Eigen::Matrix3d hessian;
            const double fq = spline.compute(q, &gq, &hq);
            ASSERT_NEAR(spline.compute(p, &gradient, &hessian), fq + gq[axis] * d, 1e-12) << p.transpose();
            Eigen::Vector3d expected = gq + hq.col(axis) * d;
            expected[axis] = gq[axis];
            ASSERT_LT((gradient - expected).norm(), 1e-10) << p.transpose();
            ASSERT_NEAR(hessian(axis, axis), 0.0, 1e-12);

            // Far away (edges and corners included): finite.
            const Eigen::Vector3d far = randomPoint(grid, 1e3 * size.maxCoeff(), rng);
            ASSERT_TRUE(std::isfinite(spline.compute(far, &gradient, &hessian))) << far.transpose();
            ASSERT_TRUE(gradient.allFinite() && hessian.allFinite()) << far.transpose();
        }
    }
}

TEST(GridInterpolation, RejectsMisuse)
{
    const RegularGrid grid2 = makeGrid(2, 5, 4, 1, 0.1), grid3 = makeGrid(3, 4, 3, 5, 0.1);
    const Eigen::VectorXd values2 = Eigen::VectorXd::Zero(grid2.size()), values3 = Eigen::VectorXd::Zero(grid3.size());
    EXPECT_NO_THROW(GridInterpolation(grid2, values2));
    EXPECT_NO_THROW(GridInterpolation(grid3, values3));

    // Values of the wrong size.
    EXPECT_THROW(GridInterpolation(grid2, Eigen::VectorXd::Zero(grid2.size() - 1)), ompl::Exception);
    EXPECT_THROW(GridInterpolation(grid3, Eigen::VectorXd::Zero(grid3.size() + 1)), ompl::Exception);
    EXPECT_THROW(GridInterpolation(grid3, values2), ompl::Exception);

    // A 1-node axis.
    EXPECT_THROW(GridInterpolation(makeGrid(2, 1, 4, 1, 0.1), Eigen::VectorXd::Zero(4)), ompl::Exception);
    EXPECT_THROW(GridInterpolation(makeGrid(2, 4, 1, 1, 0.1), Eigen::VectorXd::Zero(4)), ompl::Exception);
    EXPECT_THROW(GridInterpolation(makeGrid(3, 4, 3, 1, 0.1), Eigen::VectorXd::Zero(12)), ompl::Exception);

    // A 2D grid with several layers, a dimension other than 2 or 3, a non-positive spacing, non-finite values.
    RegularGrid layered = grid2;
    layered.counts[2] = 2;
    EXPECT_THROW(GridInterpolation(layered, Eigen::VectorXd::Zero(layered.size())), ompl::Exception);
    RegularGrid wrongDimension = grid3;
    wrongDimension.dimension = 4;
    EXPECT_THROW(GridInterpolation(wrongDimension, values3), ompl::Exception);
    RegularGrid flat = grid2;
    flat.spacing = 0.0;
    EXPECT_THROW(GridInterpolation(flat, values2), ompl::Exception);
    Eigen::VectorXd infinite = values2;
    infinite[3] = std::numeric_limits<double>::infinity();
    EXPECT_THROW(GridInterpolation(grid2, infinite), ompl::Exception);
}
