#include "FclReference.h"

#include "ompl_ip/geometry/BoxSignedDistance.h"
#include "ompl_ip/util/Exception.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <gtest/gtest.h>

#include <random>

using namespace ompl_ip;

namespace
{
    /** FCL's distance from a tiny sphere at p to the box, plus the sphere's radius: the point distance. */
    double fclPointDistance(const OrientedBox &box, const Eigen::Vector3d &p)
    {
        const double radius = 1e-3;
        fcl::Transform3d pose = fcl::Transform3d::Identity();
        pose.translation() = p;
        return test::fclDistanceToBox(box, fcl::Sphered(radius), pose) + radius;
    }
}  // namespace

TEST(BoxSignedDistance, AgreesWithFclOutside3D)
{
    const OrientedBox box =
        OrientedBox::spatial(Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(1.0, 0.4, 0.7), 0.3, -0.6, 1.2);
    const BoxSignedDistance sdf(box);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> uniform(-2.0, 2.0);
    int outside = 0;
    for (int i = 0; i < 2000; ++i)
    {
        const Eigen::Vector3d p(uniform(rng), uniform(rng), uniform(rng));
        const double d = sdf.compute(p);
        if (d < 0.01)
            continue;
        ++outside;
        EXPECT_NEAR(d, fclPointDistance(box, p), 1e-9) << "at " << p.transpose();
    }
    EXPECT_GT(outside, 1000);
}

TEST(BoxSignedDistance, AgreesWithFclOutside2D)
{
    const OrientedBox box = OrientedBox::planar(-0.4, 0.1, 0.3, 1.2, -0.8);
    const BoxSignedDistance sdf(box);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> uniform(-2.0, 2.0);
    for (int i = 0; i < 1000; ++i)
    {
        const Eigen::Vector3d p(uniform(rng), uniform(rng), 0.0);
        const double d = sdf.compute(p);
        if (d < 0.01)
            continue;
        EXPECT_NEAR(d, fclPointDistance(box, p), 1e-9) << "at " << p.transpose();
        // A planar box ignores z.
        EXPECT_DOUBLE_EQ(d, sdf.compute(p + Eigen::Vector3d(0.0, 0.0, 5.0)));
    }
}

TEST(BoxSignedDistance, NegativeInsideWithTheDepthOfTheNearestFace)
{
    const OrientedBox box = OrientedBox::spatial(Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d(2.0, 1.0, 0.5));
    const BoxSignedDistance sdf(box);
    EXPECT_DOUBLE_EQ(sdf.compute(box.center), -0.25);  // half the smallest extent
    Eigen::Vector3d gradient;
    EXPECT_NEAR(sdf.compute(box.center + Eigen::Vector3d(0.9, 0.0, 0.0), &gradient), -0.1, 1e-12);
    EXPECT_TRUE(gradient.isApprox(Eigen::Vector3d::UnitX()));
    EXPECT_NEAR(sdf.compute(box.center + Eigen::Vector3d(0.0, -0.45, 0.0), &gradient), -0.05, 1e-12);
    EXPECT_TRUE(gradient.isApprox(-Eigen::Vector3d::UnitY()));
    // On the surface.
    EXPECT_NEAR(sdf.compute(box.center + Eigen::Vector3d(1.0, 0.2, 0.1)), 0.0, 1e-12);
}

TEST(BoxSignedDistance, RotatedBoxDistanceIsFrameInvariant)
{
    const OrientedBox box = OrientedBox::planar(0.0, 0.0, 2.0, 1.0, M_PI / 2);  // now 1 wide in x, 2 tall in y
    const BoxSignedDistance sdf(box);
    EXPECT_NEAR(sdf.compute(Eigen::Vector3d(1.5, 0.0, 0.0)), 1.0, 1e-12);
    EXPECT_NEAR(sdf.compute(Eigen::Vector3d(0.0, 1.5, 0.0)), 0.5, 1e-12);
    EXPECT_NEAR(sdf.compute(Eigen::Vector3d(3.5, 5.0, 0.0)), 5.0, 1e-12);  // corner (0.5, 1): (3, 4) away
}

TEST(BoxSignedDistance, HessianIsBoundedNearEdgesAndCorners)
{
    const OrientedBox box = OrientedBox::spatial(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
    const BoxSignedDistance sdf(box, 50.0);
    Eigen::Vector3d g;
    Eigen::Matrix3d H;
    for (double eps : {1e-1, 1e-3, 1e-6, 1e-9, 0.0})
    {
        sdf.compute(Eigen::Vector3d(0.5 + eps, 0.5 + eps, 0.5 + eps), &g, &H);
        EXPECT_TRUE(H.allFinite());
        EXPECT_LE(H.norm(), 50.0 * std::sqrt(3.0) + 1e-9) << "eps " << eps;
        sdf.compute(Eigen::Vector3d(0.5 + eps, 0.5 + eps, 0.0), &g, &H);
        EXPECT_LE(H.norm(), 50.0 * std::sqrt(2.0) + 1e-9) << "eps " << eps;
    }
    // Away from edges it is the exact curvature 1/d of the distance to an edge.
    sdf.compute(Eigen::Vector3d(1.5, 1.5, 0.0), &g, &H);
    EXPECT_NEAR(H.eigenvalues().real().maxCoeff(), 1.0 / std::sqrt(2.0), 1e-9);  // d = sqrt(2)
}

TEST(BoxSignedDistance, RejectsNonPositiveExtents)
{
    EXPECT_THROW(BoxSignedDistance(OrientedBox::planar(0, 0, 0.0, 1.0)), ompl::Exception);
    EXPECT_THROW(BoxSignedDistance(OrientedBox::spatial(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, -1, 1))),
                 ompl::Exception);
}
