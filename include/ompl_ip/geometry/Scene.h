#ifndef OMPL_IP_GEOMETRY_SCENE_
#define OMPL_IP_GEOMETRY_SCENE_

#include "ompl_ip/geometry/BoxSignedDistance.h"
#include "ompl_ip/geometry/OrientedBox.h"
#include "ompl_ip/geometry/TriangleMesh.h"
#include "ompl_ip/robot/KeypointRobot.h"

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace ompl_ip
{
    /** \brief The mesh part of a scene (an OMPL.app problem): the world and the robot as the validity check sees
        them, and the world as the optimizer sees it. */
    struct SceneMeshes
    {
        /** \brief The world mesh in world coordinates (null: boxes only). */
        TriangleMeshPtr world;

        /** \brief The signed distance to the world mesh, e.g. a MeshDistanceGrid; with a world mesh either this or
            worldDistanceFactory is required. */
        SignedDistanceFieldPtr worldDistance;

        /** \brief Builds worldDistance when it is first needed (Scene::obstacleDistances()), so that what only the
            optimizer needs costs nothing to planners that never ask for it. */
        std::function<SignedDistanceFieldPtr()> worldDistanceFactory;

        /** \brief The robot mesh in the body frame, centred as OMPL.app centres it (null: the robot is its
            keypoint spheres). The keypoints must contain it. */
        TriangleMeshPtr robot;
    };

    /** \brief A motion planning scene for a free-flying rigid body: workspace bounds, box obstacles and a
        keypoint robot, all of one dimension (2: SE(2) planning in the plane, 3: SE(3) planning in space).

        The bounds limit the robot's origin, as the `volume.*` bounds of an OMPL.app problem do. Obstacles are
        boxes and, optionally, a world mesh (SceneMeshes); the robot is a keypoint robot and, optionally, a mesh
        the keypoints cover. The optimizer sees the keypoints and obstacleDistances(); the FCL validity check sees
        the boxes, the world mesh and the robot mesh (or the keypoints when there is none). */
    class Scene
    {
    public:
        /** \brief A scene; throws ompl_ip::Exception on inconsistent dimensions, empty bounds or bad boxes. */
        Scene(unsigned int dimension, const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
              std::vector<OrientedBox> obstacles, KeypointRobot robot, SceneMeshes meshes = {});

        /** \brief 2 or 3. */
        unsigned int dimension() const { return dimension_; }

        /** \brief Lower corner of the bounds of the robot's origin (z unused in 2D). */
        const Eigen::Vector3d &lowerBound() const { return lower_; }

        /** \brief Upper corner of the bounds of the robot's origin (z unused in 2D). */
        const Eigen::Vector3d &upperBound() const { return upper_; }

        /** \brief The box obstacles. */
        const std::vector<OrientedBox> &obstacles() const { return obstacles_; }

        /** \brief The signed distance field of every obstacle: one per box, in the order of obstacles(), then the
            world mesh's when there is one (built by SceneMeshes::worldDistanceFactory on the first call; thread-safe).
         */
        const std::vector<SignedDistanceFieldPtr> &obstacleDistances() const;

        /** \brief The world mesh's signed distance field (built on the first call, as obstacleDistances()); null
            without a world mesh. */
        SignedDistanceFieldPtr worldDistance() const;

        /** \brief Whether the world mesh's field exists already (always true without a world mesh). */
        bool worldDistanceReady() const;

        /** \brief Wall-clock seconds the world mesh's field took to build (0 when it was given or not built yet). */
        double worldDistanceSeconds() const;

        /** \brief Whether there is anything to collide with (boxes or a world mesh). */
        bool hasObstacles() const { return !obstacles_.empty() || meshes_.world != nullptr; }

        /** \brief The meshes (members null when absent). */
        const SceneMeshes &meshes() const { return meshes_; }

        /** \brief The robot. */
        const KeypointRobot &robot() const { return robot_; }

        /** \brief How far the checked geometry reaches from the body origin: the robot mesh's farthest vertex
            (in the plane for 2D), else the keypoint centres' lever arm (a sphere's clearance changes no faster
            than its centre moves). Bounds how fast the validity check's geometry moves with the state. */
        double checkedLeverArm() const;

        /** \brief The signed distance from \e p to the nearest obstacle (+infinity without obstacles), and with
            \e gradient its gradient there (that obstacle's; zero without obstacles). */
        double signedDistance(const Eigen::Vector3d &p, Eigen::Vector3d *gradient = nullptr) const;

        /** \brief The smallest keypoint clearance of the robot at \e pose: the minimum over keypoints and
            obstacles of signed distance minus radius (negative when a sphere penetrates an obstacle). This is the
            analytic counterpart of the FCL check, used by the optimizer and by tests. */
        double keypointClearance(const Eigen::Isometry3d &pose) const;

    private:
        /** \brief 2 or 3. */
        unsigned int dimension_;

        /** \brief Bounds of the robot's origin. */
        Eigen::Vector3d lower_, upper_;

        /** \brief Obstacles. */
        std::vector<OrientedBox> obstacles_;

        /** \brief One signed distance per obstacle (the world mesh's appended once it is built). */
        mutable std::vector<SignedDistanceFieldPtr> distances_;

        /** \brief Guards the one build of the world mesh's field. */
        mutable std::once_flag worldDistanceOnce_;

        /** \brief Set once the world mesh's field is in distances_. */
        mutable std::atomic<bool> worldDistanceReady_{false};

        /** \brief Seconds the world mesh's field took to build. */
        mutable double worldDistanceSeconds_{0.0};

        /** \brief The moving body. */
        KeypointRobot robot_;

        /** \brief World and robot meshes. */
        SceneMeshes meshes_;
    };

    /** \brief Shared pointer to an immutable scene. */
    using ScenePtr = std::shared_ptr<const Scene>;
}  // namespace ompl_ip

#endif
