#ifndef OMPL_IP_IO_MESH_SCENE_
#define OMPL_IP_IO_MESH_SCENE_

#include "ompl_ip/geometry/Scene.h"

#include <optional>
#include <string>
#include <vector>

namespace ompl_ip
{
    /** \brief The number of keypoint spheres covering a robot mesh unless MeshSceneOptions::sphereCount (or a
        problem file's `[meshes] sphere_count`) says otherwise. */
    constexpr unsigned int kDefaultSphereCount = 12;

    /** \brief How meshScene() makes a Scene of meshes. */
    struct MeshSceneOptions
    {
        /** \brief Move the robot mesh by minus the mean of its vertices (z kept in the plane), as OMPL.app does, so
            that a pose is the pose of the centred robot (the problem-file reader turns this on). Off by default:
            the mesh as given, in the body frame in which the user's own validity checker places it. */
        bool omplAppCentring{false};

        /** \brief Spheres of the optimizer's cover of the robot mesh (coverMeshWithSpheres()). */
        unsigned int sphereCount{kDefaultSphereCount};

        /** \brief Nodes along the longest side of the world mesh's distance grid (MeshDistanceGrid, at least 4);
            0: a spacing of half the smallest sphere radius, 32 to 400 nodes in the plane, to 128 in space. */
        unsigned int sdfResolution{0};

        /** \brief Box obstacles beside the world mesh. */
        std::vector<OrientedBox> boxes;

        /** \brief The robot as keypoint spheres instead of a robot mesh (the robot mesh is then null). */
        std::optional<KeypointRobot> keypointRobot;

        /** \brief What messages name the scene by (e.g. its problem file). */
        std::string name{"mesh scene"};
    };

    /** \brief The Scene of a rigid body \e robot among \e world, its origin bounded by [\e lower, \e upper]
        (\e dimension 2: SE(2) planning in the plane, the meshes' z kept and the pose turning about z; 3: SE(3)):
        what the problem-file reader builds, in one call. The validity check (FclStateValidityChecker) sees the
        meshes as given; the optimizer sees the robot as options.sphereCount spheres that contain its mesh and the
        world through a signed distance grid over the bounds widened by the robot's reach (built when the optimizer
        first asks for it, planar worlds sliced at the robot mesh's mid height). Either mesh may be null: no world
        (boxes only), or a robot of options.keypointRobot. Throws InputError, naming options.name, for a dimension
        other than 2 or 3, bounds that are not lower < upper, an empty mesh, no robot, a sphere count of 0 or a
        grid resolution below 4. */
    ScenePtr meshScene(unsigned int dimension, const TriangleMeshPtr &robot, const TriangleMeshPtr &world,
                       const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                       const MeshSceneOptions &options = MeshSceneOptions());

    /** \brief meshScene() of the robot and world mesh files \e robotFile and \e worldFile, read as OMPL.app reads
        them (mesh_file::load()); throws InputError naming the file that cannot be read. */
    ScenePtr loadMeshScene(unsigned int dimension, const std::string &robotFile, const std::string &worldFile,
                           const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                           MeshSceneOptions options = MeshSceneOptions());
}  // namespace ompl_ip

#endif
