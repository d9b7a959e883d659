// The registry of every differentiable map of the library: each one is checked against central differences
// at seeded random points with the one shared checker (tests/common/FiniteDifference.h).

#include "FiniteDifference.h"

#include "ompl_ip/geodesic/MeshDistanceGrid.h"
#include "ompl_ip/geometry/BoxSignedDistance.h"
#include "ompl_ip/geometry/SegmentSignedDistance.h"
#include "ompl_ip/util/Exception.h"
#include "ompl_ip/geometry/Softmin.h"
#include "ompl_ip/geometry/WorkspaceGeometryMap.h"
#include "ompl_ip/robot/KeypointKinematics.h"
#include "ompl_ip/robot/Rotation.h"

#include <functional>
#include <random>

using namespace ompl_ip;

namespace
{
    struct MapCase
    {
        std::string label;
        std::function<DifferentiableMapPtr()> make;
        double spread;  //!< random points are drawn from [-spread, spread]^n
    };

    KeypointRobot lShapedRobot(unsigned int dimension)
    {
        std::vector<Keypoint> keypoints;
        for (int i = 0; i < 5; ++i)
            keypoints.push_back({Eigen::Vector3d(0.1 * i, 0.0, 0.0), 0.05});
        for (int i = 1; i < 4; ++i)
            keypoints.push_back({Eigen::Vector3d(0.0, 0.1 * i, dimension == 3 ? 0.05 * i : 0.0), 0.04});
        return KeypointRobot(dimension, keypoints, 4);
    }

    std::vector<MapCase> registry()
    {
        return {
            {"BoxSignedDistance 2D",
             [] { return std::make_shared<BoxSignedDistance>(OrientedBox::planar(0.2, -0.1, 1.0, 0.4, 0.3)); }, 1.5},
            {"BoxSignedDistance 3D",
             []
             {
                 return std::make_shared<BoxSignedDistance>(OrientedBox::spatial(
                     Eigen::Vector3d(0.1, 0.2, -0.3), Eigen::Vector3d(0.8, 0.5, 0.3), 0.4, -0.2, 1.1));
             },
             1.5},
            {"WorkspaceGeometryMap 2D",
             []
             {
                 auto scene =
                     std::make_shared<Scene>(2, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2),
                                             std::vector<OrientedBox>{OrientedBox::planar(0.5, 0.2, 0.4, 0.6, 0.3),
                                                                      OrientedBox::planar(-0.7, -0.4, 0.3, 0.2)},
                                             KeypointRobot::bar(2, 0.5, 0.1, 3));
                 return std::make_shared<WorkspaceGeometryMap>(scene, 1.0, 0.3);
             },
             1.5},
            {"WorkspaceGeometryMap 3D",
             []
             {
                 auto scene = std::make_shared<Scene>(
                     3, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2),
                     std::vector<OrientedBox>{OrientedBox::spatial(Eigen::Vector3d(0.2, 0, 0.1),
                                                                   Eigen::Vector3d(0.4, 0.6, 0.5), 0.1, 0.2, 0.3)},
                     KeypointRobot::bar(3, 0.5, 0.1, 3));
                 return std::make_shared<WorkspaceGeometryMap>(scene, 2.0, 1.0);
             },
             1.5},
            {"MeshDistanceGrid 2D",
             []
             {
                 const TriangleMesh mesh = TriangleMesh::box(Eigen::Vector3d(0.8, 0.5, 1.0));
                 return std::make_shared<MeshDistanceGrid>(mesh, 2, Eigen::Vector3d(-2, -2, 0),
                                                           Eigen::Vector3d(2, 2, 0), 40);
             },
             2.2},
            {"MeshDistanceGrid 3D",
             []
             {
                 const TriangleMesh mesh = TriangleMesh::box(Eigen::Vector3d(0.8, 0.5, 0.6));
                 return std::make_shared<MeshDistanceGrid>(mesh, 3, Eigen::Vector3d::Constant(-1.5),
                                                           Eigen::Vector3d::Constant(1.5), 16);
             },
             1.7},
            {"SegmentSignedDistance box 2D",
             []
             {
                 return std::make_shared<SegmentSignedDistance>(
                     std::make_shared<BoxSignedDistance>(OrientedBox::planar(0.2, -0.1, 1.0, 0.4, 0.3)), 2);
             },
             1.5},
            {"SegmentSignedDistance box 3D",
             []
             {
                 return std::make_shared<SegmentSignedDistance>(
                     std::make_shared<BoxSignedDistance>(OrientedBox::spatial(
                         Eigen::Vector3d(0.1, 0.2, -0.3), Eigen::Vector3d(0.8, 0.5, 0.3), 0.4, -0.2, 1.1)),
                     3);
             },
             1.5},
            {"SegmentSignedDistance mesh grid 3D",
             []
             {
                 const TriangleMesh mesh = TriangleMesh::box(Eigen::Vector3d(0.8, 0.5, 0.6));
                 return std::make_shared<SegmentSignedDistance>(
                     std::make_shared<MeshDistanceGrid>(mesh, 3, Eigen::Vector3d::Constant(-1.5),
                                                        Eigen::Vector3d::Constant(1.5), 16),
                     3);
             },
             1.2},
            {"Softmin cold", [] { return std::make_shared<Softmin>(6, 2.0); }, 1.0},
            {"Softmin hot", [] { return std::make_shared<Softmin>(10, 50.0); }, 0.1},
            {"KeypointKinematics SE(2)", [] { return std::make_shared<KeypointKinematics>(lShapedRobot(2)); }, 4.0},
            {"KeypointKinematics SE(3)",
             [] {
                 return std::make_shared<KeypointKinematics>(lShapedRobot(3),
                                                             rotation::exp(Eigen::Vector3d(0.3, 1.2, -0.7)));
             },
             2.0},
        };
    }

    void PrintTo(const MapCase &c, std::ostream *out)
    {
        *out << c.label;
    }

    class DifferentiableMapTest : public ::testing::TestWithParam<MapCase>
    {
    };
}  // namespace

TEST_P(DifferentiableMapTest, JacobianMatchesFiniteDifferences)
{
    const DifferentiableMapPtr map = GetParam().make();
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> uniform(-GetParam().spread, GetParam().spread);
    for (int trial = 0; trial < 200; ++trial)
    {
        Eigen::VectorXd x(map->inputDimension());
        for (Eigen::Index i = 0; i < x.size(); ++i)
            x[i] = uniform(rng);
        ASSERT_TRUE(test::jacobianMatches(*map, x)) << "trial " << trial;
    }
}

TEST_P(DifferentiableMapTest, HessianMatchesFiniteDifferences)
{
    const DifferentiableMapPtr map = GetParam().make();
    if (!map->hasHessian())
        GTEST_SKIP() << map->name() << " has no Hessian (the optimizer uses Gauss-Newton for it)";
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(-GetParam().spread, GetParam().spread);
    test::Tolerance tolerance;
    tolerance.absolute = 1e-5;
    tolerance.relative = 1e-5;
    tolerance.step = 1e-5;
    for (int trial = 0; trial < 200; ++trial)
    {
        Eigen::VectorXd x(map->inputDimension()), w(map->outputDimension());
        for (Eigen::Index i = 0; i < x.size(); ++i)
            x[i] = uniform(rng);
        for (Eigen::Index i = 0; i < w.size(); ++i)
            w[i] = uniform(rng);
        // The box Hessian is deliberately bounded within 1 / maxCurvature of an edge; test it elsewhere.
        if (auto box = std::dynamic_pointer_cast<BoxSignedDistance>(map))
        {
            Eigen::Vector3d p = Eigen::Vector3d::Zero();
            p.head(x.size()) = x;
            if (std::abs(box->compute(p)) < 2.0 / box->maxCurvature())
                continue;
        }
        ASSERT_TRUE(test::hessianMatches(*map, x, w, tolerance)) << "trial " << trial;
    }
}

TEST_P(DifferentiableMapTest, RejectsNothingAndReportsSizes)
{
    const DifferentiableMapPtr map = GetParam().make();
    EXPECT_GT(map->inputDimension(), 0u);
    EXPECT_GT(map->outputDimension(), 0u);
    EXPECT_FALSE(map->name().empty());
}

INSTANTIATE_TEST_SUITE_P(AllMaps, DifferentiableMapTest, ::testing::ValuesIn(registry()),
                         [](const ::testing::TestParamInfo<MapCase> &info)
                         {
                             std::string name;
                             for (char c : info.param.label)
                                 if (std::isalnum(static_cast<unsigned char>(c)))
                                     name += c;
                             return name;
                         });

TEST(FiniteDifferenceChecker, CatchesAWrongJacobian)
{
    // A map whose Jacobian is off by a factor: the checker must fail, or it proves nothing.
    struct WrongSquare : DifferentiableMap
    {
        unsigned int inputDimension() const override { return 1; }
        unsigned int outputDimension() const override { return 1; }
        std::string name() const override { return "WrongSquare"; }
        void evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> v) const override
        {
            v[0] = x[0] * x[0];
        }
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> J) const override
        {
            J(0, 0) = 2.1 * x[0];
        }
    } wrong;
    EXPECT_FALSE(test::jacobianMatches(wrong, Eigen::VectorXd::Constant(1, 0.7)));
    Eigen::MatrixXd hessian(1, 1);
    EXPECT_THROW(wrong.hessian(Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1), hessian), ompl::Exception);
}
