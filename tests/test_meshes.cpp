// Mesh files as OMPL.app reads them, the signed distance grid of a mesh world, and the sphere cover of a mesh
// robot.

#include "ompl_ip/geodesic/MeshDistanceGrid.h"
#include "ompl_ip/io/MeshFile.h"
#include "ompl_ip/robot/MeshSphereCover.h"
#include "ompl_ip/util/Exception.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace ompl_ip;

namespace
{
    const std::string data = std::string(OMPL_IP_SOURCE_DIR) + "/tests/data/";

    /** An L-shaped solid of two overlapping boxes (arms 1.0 and 0.6 long, 0.2 thick). */
    TriangleMesh lShape()
    {
        TriangleMesh mesh;
        mesh.append(TriangleMesh::box(Eigen::Vector3d(1.0, 0.2, 0.2)));
        mesh.append(TriangleMesh::box(Eigen::Vector3d(0.2, 0.6, 0.2)),
                    Eigen::Isometry3d(Eigen::Translation3d(0.4, 0.2, 0.0)));
        return mesh;
    }

    /** The exact signed distance to a union of axis-aligned boxes given as (centre, extents). */
    double boxUnionDistance(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> &boxes,
                            const Eigen::Vector3d &p)
    {
        double outside = std::numeric_limits<double>::infinity(), inside = -std::numeric_limits<double>::infinity();
        bool in = false;
        for (const auto &[c, e] : boxes)
        {
            const Eigen::Vector3d d = (p - c).cwiseAbs() - 0.5 * e;
            const double s = d.maxCoeff() > 0.0 ? d.cwiseMax(0.0).norm() : d.maxCoeff();
            outside = std::min(outside, s);
            if (s < 0.0)
            {
                in = true;
                inside = std::max(inside, s);
            }
        }
        // Inside a union the depth is at least the deepest box's; for these tests points are chosen where it is
        // exactly that (the boxes do not meet near them).
        return in ? inside : outside;
    }
}  // namespace

TEST(MeshFile, ColladaNodeTransformsAreApplied)
{
    const TriangleMesh mesh = mesh_file::load(data + "transformed_cube.dae");
    ASSERT_EQ(mesh.triangles.size(), 12u);
    const Eigen::AlignedBox3d box = mesh.bounds();
    // Corners (x, y, z) in [0, 1]^3 map to (1 - y, 2 + x, 3 + z).
    EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(0, 2, 3), 1e-6)) << box.min().transpose();
    EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(1, 3, 4), 1e-6)) << box.max().transpose();
    const Eigen::Vector3d corner(1, 0, 0);  // the cube's (1, 0, 0) -> (1, 3, 3)
    bool found = false;
    for (const Eigen::Vector3d &v : mesh.vertices)
        found = found || (v - Eigen::Vector3d(1, 3, 3)).norm() < 1e-6;
    EXPECT_TRUE(found) << "the image of " << corner.transpose();
}

TEST(MeshFile, RobotCentreIsTheVertexMeanWithZeroZInTwoDimensions)
{
    const TriangleMesh mesh = mesh_file::load(data + "transformed_cube.dae");
    // Joined identical vertices: the cube's 8 corners, whose mean is the centre (0.5, 2.5, 3.5).
    ASSERT_EQ(mesh.vertices.size(), 8u);
    EXPECT_TRUE(mesh_file::robotCentre(mesh, 3).isApprox(Eigen::Vector3d(0.5, 2.5, 3.5), 1e-6));
    EXPECT_TRUE(mesh_file::robotCentre(mesh, 2).isApprox(Eigen::Vector3d(0.5, 2.5, 0.0), 1e-6));
}

TEST(MeshFile, StlAndColladaRoundTrip)
{
    const TriangleMesh mesh = lShape();
    for (const std::string extension : {".stl", ".dae", ".obj", ".ply"})
    {
        const std::string file = ::testing::TempDir() + "ompl_ip_l_shape" + extension;
        mesh_file::save(mesh, file);
        const TriangleMesh loaded = mesh_file::load(file);
        EXPECT_EQ(loaded.triangles.size(), mesh.triangles.size()) << extension;
        EXPECT_TRUE(loaded.bounds().min().isApprox(mesh.bounds().min(), 1e-6)) << extension;
        EXPECT_TRUE(loaded.bounds().max().isApprox(mesh.bounds().max(), 1e-6)) << extension;
        // Same surface: every loaded vertex lies on the original mesh.
        for (const Eigen::Vector3d &v : loaded.vertices)
            EXPECT_LT(MeshDistanceGrid::exactDistance(mesh, v), 1e-6) << extension;
        std::filesystem::remove(file);
    }
}

TEST(MeshFile, FilesThatMakeAssimpLoopOrAbortAreInputErrorsWithinTheTimeLimit)
{
    // Three of the fuzzers' findings (fuzz/regression/mesh/, a leading byte chose the extension): a PLY header
    // without end_header (assimp 5.2 loops, allocating), a Collada number that makes its reader loop, and a PLY
    // face list that makes its triangulation abort (ai_assert: in this process it would end the program).
    const std::string regression = std::string(OMPL_IP_SOURCE_DIR) + "/fuzz/regression/mesh/";
    auto expectRefused =
        [&](const std::string &finding, const std::string &name, double timeLimit, const std::string &reason)
    {
        const std::string file = ::testing::TempDir() + name;
        {
            std::ifstream in(regression + finding, std::ios::binary);
            in.get();  // the selector byte
            std::ofstream out(file, std::ios::binary);
            out << in.rdbuf();
        }
        try
        {
            mesh_file::load(file, timeLimit);
            ADD_FAILURE() << finding << ": no error";
        }
        catch (const InputError &e)
        {
            EXPECT_NE(std::string(e.what()).find(file + ": " + reason), std::string::npos) << e.what();
        }
        std::filesystem::remove(file);
    };
    expectRefused("finding-ply-header-without-end_header", "ompl_ip_no_end_header.ply", mesh_file::kMeshReadTimeLimit,
                  "a PLY file whose header has no end_header");
    // Stopped after 1 s instead of the default 30.
    expectRefused("finding-collada-number-that-hangs-assimp", "ompl_ip_loops.dae", 1.0,
                  "assimp did not finish reading this mesh in 1 s");
    expectRefused("finding-assimp-aborts-in-triangulate", "ompl_ip_aborts.ply", mesh_file::kMeshReadTimeLimit,
                  "assimp crashed reading this mesh (killed by signal 6");
}

TEST(MeshFile, BadFilesAreInputErrorsNamingTheFile)
{
    auto message = [](const std::string &file)
    {
        try
        {
            mesh_file::load(file);
        }
        catch (const InputError &e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(data + "missing.dae").find("missing.dae: no such mesh file"), std::string::npos);
    EXPECT_NE(message(data + "not_a_mesh.dae").find("not_a_mesh.dae: assimp cannot read"), std::string::npos)
        << message(data + "not_a_mesh.dae");
    EXPECT_NE(message(data + "broken.stl").find("broken.stl: "), std::string::npos) << message(data + "broken.stl");
    EXPECT_NE(message(data + "no_triangles.obj").find("no_triangles.obj: the mesh has no triangles"), std::string::npos)
        << message(data + "no_triangles.obj");
    EXPECT_THROW(mesh_file::save(lShape(), ::testing::TempDir() + "mesh.xyz"), InputError);
}

TEST(ClosestPointOnTriangle, AgreesWithFclAndWithTheFaceAndEdgeRegions)
{
    const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_TRUE(closestPointOnTriangle(Eigen::Vector3d(0.2, 0.2, 3), a, b, c).isApprox(Eigen::Vector3d(0.2, 0.2, 0)));
    EXPECT_TRUE(closestPointOnTriangle(Eigen::Vector3d(0.5, -1, 0), a, b, c).isApprox(Eigen::Vector3d(0.5, 0, 0)));
    EXPECT_TRUE(closestPointOnTriangle(Eigen::Vector3d(2, 2, 0), a, b, c).isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
    EXPECT_TRUE(closestPointOnTriangle(Eigen::Vector3d(-1, -1, 1), a, b, c).isApprox(a));
    // Degenerate (collinear) corners: the nearest point of the segment.
    EXPECT_TRUE(closestPointOnTriangle(Eigen::Vector3d(0.5, 1, 0), a, b, Eigen::Vector3d(2, 0, 0))
                    .isApprox(Eigen::Vector3d(0.5, 0, 0)));

    // Random points against FCL's distance from a point-sized sphere to the mesh (an independent computation).
    const TriangleMesh mesh = lShape();
    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
    std::vector<fcl::Triangle> triangles;
    for (const Eigen::Vector3i &t : mesh.triangles)
        triangles.emplace_back(t[0], t[1], t[2]);
    model->beginModel();
    model->addSubModel(vertices, triangles);
    model->endModel();
    auto point = std::make_shared<fcl::Sphered>(1e-9);
    std::mt19937 random(5);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::Vector3d p(u(random), u(random), u(random));
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.translation() = p;
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        fcl::distance(point.get(), tf, model.get(), fcl::Transform3d::Identity(), request, result);
        if (result.min_distance <= 0.0)
            continue;  // inside (FCL reports collision, not the depth)
        EXPECT_NEAR(MeshDistanceGrid::exactDistance(mesh, p), result.min_distance + 1e-9, 1e-6) << p.transpose();
    }
}

TEST(MeshDistanceGrid, SignAndAccuracyAgainstExactDistances3D)
{
    // Two overlapping boxes (a wall with a post through it): the winding number keeps the overlap inside.
    const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> boxes{
        {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.2, 1.6, 1.6)},
        {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.0, 0.3, 0.3)}};
    TriangleMesh mesh;
    for (const auto &[c, e] : boxes)
        mesh.append(TriangleMesh::box(e, Eigen::Isometry3d(Eigen::Translation3d(c))));
    const MeshDistanceGrid grid(mesh, 3, Eigen::Vector3d::Constant(-1.5), Eigen::Vector3d::Constant(1.5), 61);
    EXPECT_TRUE(grid.coversManyObstacles());

    // Signs at the nodes: inside the union negative, outside positive, exact values in the band.
    std::size_t wrongSign = 0, nodes = 0;
    double nodeError = 0.0;
    const RegularGrid &g = grid.grid();
    for (int k = 0; k < g.counts[2]; ++k)
        for (int j = 0; j < g.counts[1]; ++j)
            for (int i = 0; i < g.counts[0]; ++i)
            {
                const Eigen::Vector3d p = g.position(i, j, k);
                const double exact = boxUnionDistance(boxes, p);
                const double value = grid.nodeDistances()[static_cast<Eigen::Index>(g.index(i, j, k))];
                if (std::abs(exact) > 1e-9 && (exact < 0) != (value < 0))
                    ++wrongSign;
                // Outside, the exact distance to the union is the minimum over the boxes.
                if (exact > 0.0)
                    nodeError = std::max(nodeError, std::abs(value - exact));
                ++nodes;
            }
    EXPECT_EQ(wrongSign, 0u) << "of " << nodes << " nodes";
    EXPECT_LT(nodeError, 1e-9) << "outside node distances are exact (band + sweeping)";

    // Between the nodes: the spline's error, reported, at random points outside.
    std::mt19937 random(3);
    std::uniform_real_distribution<double> u(-1.4, 1.4);
    double worst = 0.0, sum = 0.0;
    int count = 0;
    for (int i = 0; i < 2000; ++i)
    {
        const Eigen::Vector3d p(u(random), u(random), u(random));
        const double exact = MeshDistanceGrid::exactDistance(mesh, p);
        if (boxUnionDistance(boxes, p) <= 0.0)
            continue;
        const double error = std::abs(grid.compute(p) - exact);
        worst = std::max(worst, error);
        sum += error;
        ++count;
    }
    const double h = g.spacing;
    RecordProperty("spacing", std::to_string(h));
    RecordProperty("max_error", std::to_string(worst));
    RecordProperty("mean_error", std::to_string(sum / count));
    std::printf(
        "MeshDistanceGrid 3D: h = %.4f, interpolation error outside: max %.2e (%.3f h), mean %.2e, "
        "%zu point-triangle distances, %.3f s\n",
        h, worst, worst / h, sum / count, grid.triangleDistanceEvaluations(), grid.buildSeconds());
    EXPECT_LT(worst, 0.25 * h);
    EXPECT_LT(sum / count, 0.01 * h);
}

TEST(MeshDistanceGrid, PlanarSliceOfAnExtrudedWorld)
{
    // A planar ring (a square with a square hole), extruded over z in [-0.5, 0.5]; the slice at z = 0.
    const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> walls{
        {Eigen::Vector3d(0, 0.9, 0), Eigen::Vector3d(2.0, 0.2, 1.0)},
        {Eigen::Vector3d(0, -0.9, 0), Eigen::Vector3d(2.0, 0.2, 1.0)},
        {Eigen::Vector3d(0.9, 0, 0), Eigen::Vector3d(0.2, 2.0, 1.0)},
        {Eigen::Vector3d(-0.9, 0, 0), Eigen::Vector3d(0.2, 2.0, 1.0)}};
    TriangleMesh mesh;
    for (const auto &[c, e] : walls)
        mesh.append(TriangleMesh::box(e, Eigen::Isometry3d(Eigen::Translation3d(c))));
    const MeshDistanceGrid grid(mesh, 2, Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 0), 81, 0.0);
    EXPECT_EQ(grid.inputDimension(), 2u);
    EXPECT_NEAR(grid.compute(Eigen::Vector3d(0, 0, 0)), 0.8, 1e-3);          // centre of the hole
    EXPECT_NEAR(grid.compute(Eigen::Vector3d(0, 0.9, 0)), -0.1, 1e-3);       // inside a wall
    EXPECT_NEAR(grid.compute(Eigen::Vector3d(0.95, 0.95, 0)), -0.05, 1e-3);  // in the overlap of two walls
    EXPECT_NEAR(grid.compute(Eigen::Vector3d(1.5, 0, 0)), 0.5, 1e-3);        // outside
    Eigen::Vector3d gradient;
    grid.compute(Eigen::Vector3d(0.5, 0.1, 0), &gradient);
    EXPECT_TRUE(gradient.isApprox(Eigen::Vector3d(-1, 0, 0), 1e-3)) << gradient.transpose();
}

TEST(MeshDistanceGrid, RejectsAnEmptyMeshAndACoarseGrid)
{
    EXPECT_THROW(MeshDistanceGrid(TriangleMesh(), 3, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 10),
                 ompl::Exception);
    EXPECT_THROW(MeshDistanceGrid(lShape(), 3, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 3), ompl::Exception);
}

TEST(MeshSphereCover, EveryTriangleLiesInsideTheUnionOfSpheres)
{
    for (unsigned int dimension : {2u, 3u})
        for (unsigned int count : {1u, 5u, 12u})
        {
            const TriangleMesh mesh = lShape();
            const KeypointRobot robot = coverMeshWithSpheres(mesh, dimension, count);
            EXPECT_LE(robot.keypointCount(), count);
            EXPECT_EQ(robot.dimension(), dimension);
            // Dense barycentric samples of every triangle (projected in 2D) are inside some sphere.
            std::size_t outside = 0;
            for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
                for (int a = 0; a <= 20; ++a)
                    for (int b = 0; a + b <= 20; ++b)
                    {
                        Eigen::Vector3d p = mesh.corner(t, 0) + (a / 20.0) * (mesh.corner(t, 1) - mesh.corner(t, 0)) +
                                            (b / 20.0) * (mesh.corner(t, 2) - mesh.corner(t, 0));
                        if (dimension == 2)
                            p.z() = 0.0;
                        bool covered = false;
                        for (const Keypoint &k : robot.keypoints())
                            covered = covered || (p - k.position).norm() <= k.radius;
                        outside += covered ? 0 : 1;
                    }
            EXPECT_EQ(outside, 0u) << dimension << "D, " << count << " spheres";
            // The end effector is the sphere nearest the origin.
            for (const Keypoint &k : robot.keypoints())
                EXPECT_GE(k.position.norm() + 1e-12, robot.keypoints()[robot.endEffector()].position.norm());
        }
}

TEST(MeshSphereCover, MoreSpheresFitTighter)
{
    const TriangleMesh mesh = lShape();
    double previous = std::numeric_limits<double>::infinity();
    for (unsigned int count : {1u, 4u, 16u})
    {
        double largest = 0.0;
        const KeypointRobot robot = coverMeshWithSpheres(mesh, 3, count);
        for (const Keypoint &k : robot.keypoints())
            largest = std::max(largest, k.radius);
        EXPECT_LT(largest, previous) << count;
        previous = largest;
    }
    // 16 spheres on arms 0.2 thick: within 1.6 times the arm's half diagonal.
    EXPECT_LT(previous, 1.6 * std::sqrt(2.0) * 0.1);
    EXPECT_THROW(coverMeshWithSpheres(TriangleMesh(), 3, 4), ompl::Exception);
    EXPECT_THROW(coverMeshWithSpheres(mesh, 3, 0), ompl::Exception);
}

TEST(ClosestPointOnTriangle, DegenerateTrianglesAreTheirEdges)
{
    std::mt19937 random(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto segment = [](const Eigen::Vector3d &p, const Eigen::Vector3d &s, const Eigen::Vector3d &e)
    {
        const Eigen::Vector3d d = e - s;
        const double l2 = d.squaredNorm();
        return (s + (l2 > 0 ? std::clamp((p - s).dot(d) / l2, 0.0, 1.0) : 0.0) * d - p).norm();
    };
    for (int i = 0; i < 2000; ++i)
    {
        const Eigen::Vector3d a(u(random), u(random), u(random)), c(u(random), u(random), u(random));
        const Eigen::Vector3d p(u(random), u(random), u(random));
        // Coincident corners, collinear corners, and a sliver 1e-9 thick.
        const Eigen::Vector3d sliver = 0.5 * (a + c) + 1e-9 * (c - a).unitOrthogonal();
        for (const Eigen::Vector3d &b : {a, Eigen::Vector3d(0.3 * a + 0.7 * c), sliver})
        {
            const Eigen::Vector3d q = closestPointOnTriangle(p, a, b, c);
            ASSERT_TRUE(q.allFinite());
            const double edges = std::min({segment(p, a, b), segment(p, b, c), segment(p, c, a)});
            EXPECT_NEAR((q - p).norm(), edges, 1e-6);
        }
    }
}
