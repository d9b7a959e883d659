#include "ompl_ip/io/MeshScene.h"
#include "ompl_ip/geodesic/MeshDistanceGrid.h"
#include "ompl_ip/io/MeshFile.h"
#include "ompl_ip/robot/MeshSphereCover.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <sstream>

ompl_ip::ScenePtr ompl_ip::meshScene(unsigned int dimension, const TriangleMeshPtr &robot, const TriangleMeshPtr &world,
                                     const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                                     const MeshSceneOptions &options)
{
    const std::string &name = options.name;
    if (dimension != 2 && dimension != 3)
        throw InputError(name + ": the dimension is 2 (SE(2)) or 3 (SE(3)), not " + std::to_string(dimension));
    for (unsigned int i = 0; i < dimension; ++i)
        if (!(lower[i] < upper[i]))
        {
            std::ostringstream message;
            message << name << ": the bounds along "
                    << "xyz"[i] << " must satisfy lower < upper, not [" << lower[i] << ", " << upper[i] << "]";
            throw InputError(message.str());
        }
    if (robot && robot->empty())
        throw InputError(name + ": the robot mesh has no triangles");
    if (world && world->empty())
        throw InputError(name + ": the world mesh has no triangles");
    if (!robot && !options.keypointRobot)
        throw InputError(name + ": no robot (a robot mesh, or MeshSceneOptions::keypointRobot)");
    if (robot && options.sphereCount == 0)
        throw InputError(name + ": the robot mesh needs at least one covering sphere (sphereCount)");
    if (options.sdfResolution > 0 && options.sdfResolution < 4)
        throw InputError(name + ": the world's distance grid needs at least 4 nodes (sdfResolution), not " +
                         std::to_string(options.sdfResolution));

    TriangleMeshPtr robotMesh = robot;
    if (robot && options.omplAppCentring)
    {
        auto centred = std::make_shared<TriangleMesh>(*robot);
        centred->translate(-mesh_file::robotCentre(*centred, dimension));
        robotMesh = centred;
    }
    const KeypointRobot keypoints =
        robotMesh ? coverMeshWithSpheres(*robotMesh, dimension, options.sphereCount) : *options.keypointRobot;
    SceneMeshes meshes;
    meshes.robot = robotMesh;
    if (world)
    {
        // The optimizer's view: a distance grid over everything a keypoint can reach.
        const double reach = keypoints.boundingRadius() + 0.1 * (upper - lower).head(dimension).maxCoeff();
        const Eigen::Vector3d gridLower = lower - Eigen::Vector3d::Constant(reach),
                              gridUpper = upper + Eigen::Vector3d::Constant(reach);
        const double longest = (gridUpper - gridLower).head(dimension).maxCoeff();
        int resolution = static_cast<int>(std::ceil(longest / (0.5 * keypoints.minRadius()))) + 1;
        resolution = std::clamp(resolution, 32, dimension == 2 ? 400 : 128);
        if (options.sdfResolution > 0)
            resolution = static_cast<int>(options.sdfResolution);
        const double slice = robotMesh ? robotMesh->bounds().center().z() : 0.0;
        meshes.world = world;
        // Built when the optimizer first needs it, not for planners that never ask.
        meshes.worldDistanceFactory = [world, dimension, gridLower, gridUpper, resolution, slice, name]
        {
            auto grid =
                std::make_shared<MeshDistanceGrid>(*world, dimension, gridLower, gridUpper, resolution, slice, 3);
            OMPL_INFORM("%s: the world mesh's distance grid (%zu nodes, spacing %g, %.1f MB) took %.3f s", name.c_str(),
                        grid->grid().size(), grid->grid().spacing, grid->memoryBytes() / 1e6, grid->buildSeconds());
            return grid;
        };
    }
    return std::make_shared<Scene>(dimension, lower, upper, options.boxes, keypoints, meshes);
}

ompl_ip::ScenePtr ompl_ip::loadMeshScene(unsigned int dimension, const std::string &robotFile,
                                         const std::string &worldFile, const Eigen::Vector3d &lower,
                                         const Eigen::Vector3d &upper, MeshSceneOptions options)
{
    auto robot = std::make_shared<TriangleMesh>(mesh_file::load(robotFile));
    auto world = std::make_shared<TriangleMesh>(mesh_file::load(worldFile));
    if (options.name == MeshSceneOptions().name)
        options.name = robotFile + " in " + worldFile;
    return meshScene(dimension, robot, world, lower, upper, options);
}
