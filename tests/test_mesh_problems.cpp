// OMPL.app problems with meshes: the cfg's robot and world meshes (relative to the cfg), the robot's centring,
// bounds from the world mesh, the project's generated mesh problems, bad mesh input at the command line, and
// `ompl_ip plan` / `ompl_ip benchmark` on every mesh problem with RRTConnect, InteriorPoint and
// SeededInteriorPoint.

#include "CliRunner.h"

#include "ompl_ip/geodesic/MeshDistanceGrid.h"
#include "ompl_ip/io/MeshFile.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/util/Exception.h"

#include <gtest/gtest.h>

#include <boost/algorithm/string.hpp>

#include <filesystem>

using namespace ompl_ip;
using namespace ompl_ip::test;

namespace
{
    const std::string meshProblems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/meshes/";
    const std::string data = std::string(OMPL_IP_SOURCE_DIR) + "/tests/data/";

    /** A folder with an off-centre L robot (its vertex mean at (1, 2, 3)) and a wall world, as STL and Collada. */
    std::string meshFolder()
    {
        const std::string dir = temporaryDirectory();
        TriangleMesh robot;
        robot.append(TriangleMesh::box(Eigen::Vector3d(0.6, 0.1, 0.1)));
        robot.append(TriangleMesh::box(Eigen::Vector3d(0.1, 0.3, 0.1)),
                     Eigen::Isometry3d(Eigen::Translation3d(0.25, 0.1, 0.0)));
        robot.translate(Eigen::Vector3d(1, 2, 3) - mesh_file::robotCentre(robot, 3));
        std::filesystem::create_directories(dir + "/meshes");
        mesh_file::save(robot, dir + "/meshes/robot.stl");
        TriangleMesh world = TriangleMesh::box(Eigen::Vector3d(0.2, 2.0, 2.0));
        world.append(TriangleMesh::box(Eigen::Vector3d(0.2, 0.2, 0.2)),
                     Eigen::Isometry3d(Eigen::Translation3d(2.5, -1.0, 0.5)));
        mesh_file::save(world, dir + "/meshes/world.dae");
        return dir;
    }

    const char *meshCfg3D = R"([problem]
name = mesh test
robot = meshes/robot.stl
world = meshes/world.dae
start.x = -1.0
start.y = 0.5
start.z = 0.0
start.axis.x = 0
start.axis.y = 0
start.axis.z = 1
start.theta = 1.5707963267948966
goal.x = 1.0
goal.y = 0.0
goal.z = 0.25
goal.axis.x = 1
goal.axis.y = 0
goal.axis.z = 0
goal.theta = 0
threshold = 0.02
unsupported.key = 3

[meshes]
sphere_count = 9
sdf_resolution = 24

[benchmark]
time_limit = 2
mem_limit = 1000
run_count = 3
output = out.log
simplify = 1

[planner]
rrtconnect =
rrtconnect.range = 0.4
rrtconnect.name = short range
interiorpoint =
)";
}  // namespace

TEST(MeshProblem, ReadsTheMeshesRelativeToTheCfgAndCentresTheRobot)
{
    const std::string dir = meshFolder();
    writeText(dir + "/p.cfg", meshCfg3D);
    const Problem p = loadProblem(dir + "/p.cfg");
    ASSERT_EQ(p.scene->dimension(), 3u);
    const SceneMeshes &meshes = p.scene->meshes();
    ASSERT_TRUE(meshes.robot && meshes.world);
    // The world's distance grid is built when first needed, not while loading.
    EXPECT_FALSE(p.scene->worldDistanceReady());
    ASSERT_NE(p.scene->worldDistance(), nullptr);
    EXPECT_TRUE(p.scene->worldDistanceReady());
    // OMPL.app's centring: the robot moved by minus its vertex mean.
    EXPECT_LT(mesh_file::robotCentre(*meshes.robot, 3).norm(), 1e-6);
    // The world keeps assimp's coordinates.
    EXPECT_TRUE(meshes.world->bounds().max().isApprox(Eigen::Vector3d(2.6, 1.0, 1.0), 1e-6));
    // The sphere cover: at most sphere_count spheres containing every robot vertex.
    EXPECT_LE(p.scene->robot().keypointCount(), 9u);
    for (const Eigen::Vector3d &v : meshes.robot->vertices)
    {
        bool inside = false;
        for (const Keypoint &k : p.scene->robot().keypoints())
            inside = inside || (v - k.position).norm() <= k.radius;
        EXPECT_TRUE(inside) << v.transpose();
    }
    const auto *grid = dynamic_cast<const MeshDistanceGrid *>(p.scene->worldDistance().get());
    ASSERT_NE(grid, nullptr);
    EXPECT_GE(std::max({grid->grid().counts[0], grid->grid().counts[1], grid->grid().counts[2]}), 24);
    EXPECT_LE(std::max({grid->grid().counts[0], grid->grid().counts[1], grid->grid().counts[2]}), 25);
    // No volume.* keys: the world's box widened to the start and the goal.
    EXPECT_TRUE(p.scene->lowerBound().isApprox(Eigen::Vector3d(-1.0, -1.1, -1.0), 1e-6))
        << p.scene->lowerBound().transpose();
    EXPECT_TRUE(p.scene->upperBound().isApprox(Eigen::Vector3d(2.6, 1.0, 1.0), 1e-6));
    // Axis-angle orientations, threshold, benchmark and planner sections.
    EXPECT_TRUE(p.start.linear().isApprox(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
    EXPECT_TRUE(p.goal.translation().isApprox(Eigen::Vector3d(1.0, 0.0, 0.25)));
    EXPECT_DOUBLE_EQ(*p.threshold, 0.02);
    EXPECT_EQ(*p.benchmark.runCount, 3u);
    EXPECT_EQ(*p.benchmark.output, "out.log");
    ASSERT_EQ(p.planners.size(), 2u);
    EXPECT_EQ(p.planners[0].label, "short range");
    EXPECT_EQ(p.planners[0].parameters.at("range"), "0.4");
    EXPECT_NO_THROW(validateProblem(p));
}

TEST(MeshProblem, PlanarMeshProblemWithVolumeBounds)
{
    const Problem p = loadProblem(meshProblems + "maze_planar.cfg");
    ASSERT_EQ(p.scene->dimension(), 2u);
    EXPECT_TRUE(p.scene->lowerBound().isApprox(Eigen::Vector3d(0, 0, 0)));
    EXPECT_TRUE(p.scene->upperBound().isApprox(Eigen::Vector3d(4, 4, 0)));
    // 2D centring keeps z (the robot mesh is extruded about z = 0 already), the cover lies in the plane.
    for (const Keypoint &k : p.scene->robot().keypoints())
        EXPECT_EQ(k.position.z(), 0.0);
    EXPECT_EQ(p.scene->robot().keypointCount(), kDefaultSphereCount);
    // Inside a wall the optimizer's field is negative; in a corridor positive.
    EXPECT_LT(p.scene->signedDistance(Eigen::Vector3d(1.5, 1.0, 0)), 0.0);
    EXPECT_NEAR(p.scene->signedDistance(Eigen::Vector3d(1.5, 0.5, 0)), 0.45, 0.01);
}

TEST(MeshProblem, EveryGeneratedProblemLoadsWithValidStartAndGoal)
{
    for (const char *name : {"wall_hole_L", "rod_trap", "maze_planar", "bugtrap_planar"})
    {
        const Problem p = loadProblem(meshProblems + name + ".cfg");
        EXPECT_EQ(p.name, name);
        EXPECT_NO_THROW(validateProblem(p)) << name;
        EXPECT_EQ(p.planners.size(), 3u) << name;
        // The Collada and the STL copies hold the same meshes.
        for (const char *part : {"_robot", "_env"})
        {
            const TriangleMesh dae = mesh_file::load(meshProblems + name + part + ".dae");
            const TriangleMesh stl = mesh_file::load(meshProblems + name + part + ".stl");
            EXPECT_EQ(dae.triangles.size(), stl.triangles.size()) << name << part;
            EXPECT_TRUE(dae.bounds().min().isApprox(stl.bounds().min(), 1e-5)) << name << part;
            EXPECT_TRUE(dae.bounds().max().isApprox(stl.bounds().max(), 1e-5)) << name << part;
        }
    }
}

namespace
{
    /** Plan on \e cfg (text, written next to the mesh folder), expect exit 2 and one line naming \e mentions. */
    void expectBadMeshInput(const std::string &cfg, std::initializer_list<std::string> mentions)
    {
        const std::string dir = meshFolder();
        writeText(dir + "/p.cfg", cfg);
        const CliResult r = runCli("plan '" + dir + "/p.cfg' --path-out '" + dir + "/out.path' --time 1");
        EXPECT_EQ(r.exitCode, 2) << r.err;
        std::vector<std::string> lines;
        const std::string trimmed = boost::algorithm::trim_copy(r.err);
        boost::algorithm::split(lines, trimmed, boost::algorithm::is_any_of("\n"));
        ASSERT_FALSE(lines.empty());
        for (const std::string &m : mentions)
            EXPECT_NE(lines.back().find(m), std::string::npos) << "\"" << m << "\" not in: " << lines.back();
        EXPECT_FALSE(fileExists(dir + "/out.path"));
    }

    std::string withWorld(const std::string &world)
    {
        std::string text = meshCfg3D;
        boost::algorithm::replace_first(text, "world = meshes/world.dae", "world = " + world);
        return text;
    }
}  // namespace

TEST(MeshProblemBadInput, AMeshAssimpCannotRead)
{
    expectBadMeshInput(withWorld(data + "not_a_mesh.dae"),
                       {"p.cfg:4", "[problem] world", "not_a_mesh.dae", "assimp cannot read"});
}

TEST(MeshProblemBadInput, AnEmptyMesh)
{
    expectBadMeshInput(withWorld(data + "no_triangles.obj"), {"p.cfg:4", "no_triangles.obj", "no triangles"});
}

TEST(MeshProblemBadInput, AMissingMesh)
{
    expectBadMeshInput(withWorld("meshes/nowhere.dae"),
                       {"p.cfg:4", "[problem] world", "nowhere.dae", "no such mesh file"});
}

TEST(MeshProblem, ARobotLargerThanTheBoundsIsAccepted)
{
    // As in OMPL.app (escape.cfg), the volume bounds limit the robot's origin, not its whole body.
    std::string text = meshCfg3D;
    boost::algorithm::replace_first(text, "threshold = 0.02",
                                    "threshold = 0.02\nvolume.min.x = -2\n"
                                    "volume.min.y = -2\nvolume.min.z = -0.01\n"
                                    "volume.max.x = 2\nvolume.max.y = 2\n"
                                    "volume.max.z = 0.26");
    const std::string dir = meshFolder();
    writeText(dir + "/p.cfg", text);
    const Problem p = loadProblem(dir + "/p.cfg");
    EXPECT_GT(p.scene->meshes().robot->bounds().sizes().y(), 0.27);  // the L's 0.3 arm, turned along z at the goal
    EXPECT_DOUBLE_EQ(p.scene->upperBound().z(), 0.26);
    EXPECT_NO_THROW(validateProblem(p));
}

TEST(MeshProblemBadInput, AStartInsideTheWorldMesh)
{
    std::string text = meshCfg3D;
    boost::algorithm::replace_first(text, "start.x = -1.0\nstart.y = 0.5", "start.x = 0.0\nstart.y = 0.5");
    expectBadMeshInput(text, {"start", "in collision", "world mesh"});
}

TEST(MeshProblemCli, PlanSolvesEveryMeshProblemWithOurPlannersAndItsExitCodeTellsTheOutcome)
{
    for (const char *name : {"wall_hole_L", "rod_trap", "maze_planar", "bugtrap_planar"})
        for (const char *planner : {"InteriorPoint", "SeededInteriorPoint", "RRTConnect"})
        {
            // Ours solved each of these problems in every benchmark run (benchmarks/README.md): they must solve it
            // here, with a limit far above their times (a solve ends when it has its path). RRTConnect solves two of
            // them in some runs only: one second, and the exit code must say what happened.
            const bool ours = std::string(planner) != "RRTConnect";
            const CliResult r = runCli(std::string("plan '") + meshProblems + name + ".cfg' --planner " + planner +
                                       " --time " + (ours ? "60" : "1") + " --seed 3 --json");
            EXPECT_NE(r.out.find("\"problem\": \"" + std::string(name) + "\""), std::string::npos) << r.out;
            const bool exact = r.out.find("\"exact\": true") != std::string::npos;
            const bool valid = r.out.find("\"valid\": true") != std::string::npos;
            if (ours)
            {
                EXPECT_EQ(r.exitCode, 0) << name << " " << planner << ": " << r.out << r.err;
                EXPECT_TRUE(exact && valid) << name << " " << planner << ": " << r.out;
            }
            else
            {
                ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1) << name << " " << planner << ": " << r.err;
                EXPECT_EQ(r.exitCode == 0, exact && valid) << name << " " << planner << ": " << r.out;
                EXPECT_TRUE(!exact || valid) << "an exact path failed the independent check: " << r.out;
            }
        }
}

TEST(MeshProblemCli, BenchmarkRunsOnAMeshProblemAndContinuousMotionChecking)
{
    const std::string dir = temporaryDirectory();
    const CliResult r = runCli("benchmark '" + meshProblems + "bugtrap_planar.cfg' --runs 1 --time 1 --log '" + dir +
                               "/bug.log' --motion-checking continuous");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string log = readText(dir + "/bug.log");
    // The cfg's [planner] keys (rrtconnect, ...), under the planners' own names as OMPL.app names them.
    for (const char *planner : {"RRTConnect", "InteriorPoint", "SeededInteriorPoint"})
        EXPECT_NE(log.find(std::string("geometric_") + planner), std::string::npos) << planner;
    const CliResult bad = runCli("plan '" + meshProblems + "bugtrap_planar.cfg' --motion-checking sometimes");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--motion-checking"), std::string::npos) << bad.err;
}

TEST(MeshProblemCli, PathFileOfAMeshProblemRoundTripsThroughRefine)
{
    const std::string dir = temporaryDirectory();
    const std::string cfg = meshProblems + "bugtrap_planar.cfg";
    const CliResult plan =
        runCli("plan '" + cfg + "' --planner RRTConnect --time 60 --seed 2 --path-out '" + dir + "/seed.path'");
    ASSERT_EQ(plan.exitCode, 0) << plan.err;
    // OMPL.app's 2D format: x y theta, one state a line.
    const std::string text = readText(dir + "/seed.path");
    std::vector<std::string> lines, numbers;
    boost::algorithm::split(lines, boost::algorithm::trim_copy(text), boost::algorithm::is_any_of("\n"));
    ASSERT_GE(lines.size(), 2u);
    boost::algorithm::split(numbers, lines.front(), boost::algorithm::is_space(), boost::algorithm::token_compress_on);
    EXPECT_EQ(numbers.size(), 3u) << lines.front();
    const CliResult refine = runCli("refine '" + cfg + "' --path-in '" + dir + "/seed.path' --time 60 --path-out '" +
                                    dir + "/refined.path' --json");
    ASSERT_EQ(refine.exitCode, 0) << refine.err;
    EXPECT_NE(refine.out.find("\"after_valid\": true"), std::string::npos) << refine.out;
    EXPECT_TRUE(fileExists(dir + "/refined.path"));
}
