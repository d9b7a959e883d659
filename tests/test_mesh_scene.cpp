// A scene of a robot mesh and a world mesh in one call (meshScene, loadMeshScene): what the problem-file reader
// builds, with the meshes as given unless OMPL.app's centring is asked for; bad input refused naming what is wrong.

#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/MeshFile.h"
#include "ompl_ip/io/MeshScene.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

using namespace ompl_ip;

namespace
{
    const std::string meshes = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/meshes/";

    std::string errorOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(MeshScene, IsWhatTheProblemFileReaderBuilds)
{
    const Problem problem = loadProblem(meshes + "wall_hole_L.cfg");
    MeshSceneOptions options;
    options.omplAppCentring = true;
    options.sphereCount = 24;  // the cfg's [meshes] sphere_count
    const ScenePtr scene = loadMeshScene(3, meshes + "wall_hole_L_robot.dae", meshes + "wall_hole_L_env.dae",
                                         problem.scene->lowerBound(), problem.scene->upperBound(), options);
    ASSERT_TRUE(scene->meshes().robot && scene->meshes().world);
    EXPECT_EQ(scene->robot().keypointCount(), problem.scene->robot().keypointCount());
    for (unsigned int k = 0; k < scene->robot().keypointCount(); ++k)
    {
        EXPECT_LT((scene->robot().keypoints()[k].position - problem.scene->robot().keypoints()[k].position).norm(),
                  1e-12);
        EXPECT_DOUBLE_EQ(scene->robot().keypoints()[k].radius, problem.scene->robot().keypoints()[k].radius);
    }
    EXPECT_EQ(scene->meshes().robot->vertices, problem.scene->meshes().robot->vertices);
    EXPECT_FALSE(scene->worldDistanceReady()) << "the distance grid waits for the optimizer";
    ASSERT_NE(scene->worldDistance(), nullptr);
    EXPECT_TRUE(scene->worldDistanceReady());
    // The same validity as the cfg's scene at the cfg's start and goal.
    auto si = createSpaceInformation(scene), cfgSi = createSpaceInformation(problem.scene);
    ompl::base::ScopedState<> state(si);
    for (const Eigen::Isometry3d &pose : {problem.start, problem.goal})
    {
        rigid_body::poseToState(pose, state.get(), 3);
        EXPECT_TRUE(si->isValid(state.get()));
        EXPECT_TRUE(cfgSi->isValid(state.get()));
    }
}

TEST(MeshScene, KeepsTheRobotMeshAsGivenUnlessCentringIsAsked)
{
    auto robot = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(1.0, 0.2, 0.2)));
    robot->translate(Eigen::Vector3d(0.3, 0.0, 0.0));  // the body origin is not the vertex mean
    auto world = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(0.2, 4.0, 4.0)));
    const Eigen::Vector3d lower(-2, -2, -2), upper(2, 2, 2);
    const ScenePtr given = meshScene(3, robot, world, lower, upper);
    EXPECT_EQ(given->meshes().robot->vertices, robot->vertices);
    MeshSceneOptions centring;
    centring.omplAppCentring = true;
    const ScenePtr centred = meshScene(3, robot, world, lower, upper, centring);
    const Eigen::Vector3d mean = mesh_file::robotCentre(*robot, 3);
    ASSERT_EQ(centred->meshes().robot->vertices.size(), robot->vertices.size());
    for (std::size_t i = 0; i < robot->vertices.size(); ++i)
        EXPECT_LT((centred->meshes().robot->vertices[i] - (robot->vertices[i] - mean)).norm(), 1e-12);
    // The wall spans x in [-0.1, 0.1]. As given, the robot at x spans [x - 0.2, x + 0.8]; centred, [x - 0.5, x + 0.5].
    auto si = createSpaceInformation(given);
    ompl::base::ScopedState<> state(si);
    rigid_body::poseToState(Eigen::Isometry3d(Eigen::Translation3d(-1.0, 0.0, 0.0)), state.get(), 3);
    EXPECT_TRUE(si->isValid(state.get()));
    rigid_body::poseToState(Eigen::Isometry3d(Eigen::Translation3d(-0.75, 0.0, 0.0)), state.get(), 3);
    EXPECT_FALSE(si->isValid(state.get())) << "the mesh as given reaches to x = 0.05, into the wall";
    auto centredSi = createSpaceInformation(centred);
    EXPECT_TRUE(centredSi->isValid(state.get())) << "centred, it reaches to x = -0.25";
}

TEST(MeshScene, BadInputIsRefusedNamingWhatIsWrong)
{
    auto robot = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(1.0, 0.2, 0.2)));
    auto world = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(0.2, 4.0, 4.0)));
    const Eigen::Vector3d lower(-2, -2, -2), upper(2, 2, 2);
    EXPECT_NE(errorOf([&] { meshScene(4, robot, world, lower, upper); }).find("not 4"), std::string::npos);
    EXPECT_NE(errorOf([&] { meshScene(3, robot, world, upper, lower); }).find("bounds along x"), std::string::npos);
    EXPECT_NE(errorOf([&] { meshScene(3, std::make_shared<TriangleMesh>(), world, lower, upper); })
                  .find("the robot mesh has no triangles"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { meshScene(3, nullptr, world, lower, upper); }).find("no robot"), std::string::npos);
    MeshSceneOptions options;
    options.sphereCount = 0;
    EXPECT_NE(errorOf([&] { meshScene(3, robot, world, lower, upper, options); }).find("sphereCount"),
              std::string::npos);
    options = MeshSceneOptions();
    options.sdfResolution = 3;
    options.name = "my scene";
    const std::string coarse = errorOf([&] { meshScene(3, robot, world, lower, upper, options); });
    EXPECT_NE(coarse.find("my scene"), std::string::npos) << coarse;
    EXPECT_NE(coarse.find("sdfResolution"), std::string::npos) << coarse;
    const std::string missing =
        errorOf([&] { loadMeshScene(3, meshes + "no_such_robot.dae", meshes + "wall_hole_L_env.dae", lower, upper); });
    EXPECT_NE(missing.find("no_such_robot.dae"), std::string::npos) << missing;
}
