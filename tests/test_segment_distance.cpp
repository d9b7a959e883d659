// The swept clearance of a point along a segment (SegmentSignedDistance): against FCL's capsule-box distance
// outside, the known values of a segment through a thin wall (both ends clear, the sweep not), and the same wall
// as a mesh distance grid.

#include "FclReference.h"

#include "ompl_ip/geodesic/MeshDistanceGrid.h"
#include "ompl_ip/geometry/BoxSignedDistance.h"
#include "ompl_ip/geometry/SegmentSignedDistance.h"

#include <fcl/geometry/shape/capsule.h>

#include <gtest/gtest.h>

#include <limits>
#include <random>

using namespace ompl_ip;

namespace
{
    /** FCL's distance from a thin capsule around the segment a-b to the box, plus the capsule's radius. */
    double fclSegmentDistance(const OrientedBox &box, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
    {
        const double radius = 1e-4;
        fcl::Transform3d pose = fcl::Transform3d::Identity();  // FCL's capsule lies along its z axis
        pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
        pose.translation() = 0.5 * (a + b);
        return test::fclDistanceToBox(box, fcl::Capsuled(radius, (b - a).norm()), pose, 1e-9) + radius;
    }
}  // namespace

TEST(SegmentSignedDistance, AgreesWithFclCapsulesOutsideABox)
{
    const OrientedBox box =
        OrientedBox::spatial(Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(1.0, 0.4, 0.7), 0.3, -0.6, 1.2);
    const BoxSignedDistance sdf(box);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> uniform(-2.0, 2.0);
    int compared = 0, interior = 0;
    for (int i = 0; i < 2000; ++i)
    {
        const Eigen::Vector3d a(uniform(rng), uniform(rng), uniform(rng)), b(uniform(rng), uniform(rng), uniform(rng));
        const SegmentSignedDistance::Minimum minimum = SegmentSignedDistance::compute(sdf, a, b);
        EXPECT_LE(minimum.value, std::min(sdf.compute(a), sdf.compute(b)) + 1e-12);
        if (minimum.value < 0.01)
            continue;
        ++compared;
        interior += minimum.parameter > 0.0 && minimum.parameter < 1.0;
        // FCL's GJK stops within about 1e-5 above the distance; ours is the minimum itself.
        const double fcl = fclSegmentDistance(box, a, b);
        EXPECT_NEAR(minimum.value, fcl, 1e-4) << a.transpose() << " to " << b.transpose();
        EXPECT_LE(minimum.value, fcl + 1e-9);
        // Dense samples: none below the minimum, the nearest within one sample's reach of it.
        double sampled = std::numeric_limits<double>::infinity();
        const int samples = 20000;
        for (int k = 0; k <= samples; ++k)
            sampled = std::min(sampled, sdf.compute(a + (b - a) * k / samples));
        EXPECT_GE(sampled, minimum.value - 1e-12);
        EXPECT_LE(sampled, minimum.value + (b - a).norm() / samples);
    }
    EXPECT_GT(compared, 1000);
    EXPECT_GT(interior, 200);  // the closest point is often between the ends, where the ends alone see nothing
}

TEST(SegmentSignedDistance, SeesAThinWallBetweenTwoClearEnds)
{
    // A wall 0.1 thick across the x axis: both ends of the segment are 0.95 away from it, the sweep goes through
    // it (the deepest point is the wall's middle, half its thickness inside).
    const BoxSignedDistance wall(OrientedBox::spatial(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 2.0, 2.0)));
    const Eigen::Vector3d a(-1.0, 0.2, 0.1), b(1.0, 0.2, 0.1);
    EXPECT_NEAR(wall.compute(a), 0.95, 1e-12);
    EXPECT_NEAR(wall.compute(b), 0.95, 1e-12);
    const SegmentSignedDistance::Minimum minimum = SegmentSignedDistance::compute(wall, a, b);
    EXPECT_NEAR(minimum.value, -0.05, 1e-9);
    EXPECT_NEAR(minimum.parameter, 0.5, 1e-6);
    // Inside, between the faces' kinks, the derivative along the segment is zero: moving both ends along x does
    // not change the depth, and the gradient (1 - s) g, s g is the combination that says so.
    EXPECT_NEAR(minimum.gradient.x(), 0.0, 1e-9);

    // Parallel to the wall at 0.3 from its face: the distance everywhere along it.
    const Eigen::Vector3d c(0.35, -0.5, 0.0), e(0.35, 0.5, 0.3);
    EXPECT_NEAR(SegmentSignedDistance::compute(wall, c, e).value, 0.3, 1e-12);
}

TEST(SegmentSignedDistance, SeesAThinMeshWallBetweenSamples)
{
    // The same thin wall as a mesh, in a grid whose spacing (0.1) is the wall's thickness: the sweep through the
    // wall is negative although both ends, and any sampling at the ends' spacing, are clear.
    const TriangleMesh mesh = TriangleMesh::box(Eigen::Vector3d(0.1, 2.0, 2.0));
    const MeshDistanceGrid grid(mesh, 3, Eigen::Vector3d::Constant(-1.5), Eigen::Vector3d::Constant(1.5), 31);
    const Eigen::Vector3d a(-0.7, 0.2, 0.1), b(0.8, 0.2, 0.1);
    EXPECT_GT(grid.compute(a), 0.6);
    EXPECT_GT(grid.compute(b), 0.6);
    const SegmentSignedDistance::Minimum minimum = SegmentSignedDistance::compute(grid, a, b);
    EXPECT_LT(minimum.value, -0.05 + grid.errorBound());
    EXPECT_LT(minimum.value, 0.0);
    EXPECT_NEAR((a + minimum.parameter * (b - a)).x(), 0.0, 0.05);
}
