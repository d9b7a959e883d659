#ifndef OMPL_IP_GEOMETRY_MESH_CLEARANCE_
#define OMPL_IP_GEOMETRY_MESH_CLEARANCE_

#include "ompl_ip/geometry/Scene.h"

#include <memory>

namespace ompl_ip
{
    /** \brief Where the robot mesh is closest to (or deepest in) an obstacle at one pose. */
    struct ClearanceWitness
    {
        /** \brief The signed distance: the gap between the robot mesh and the nearest obstacle when they are apart,
            minus the penetration depth when they intersect. */
        double distance{0.0};

        /** \brief The robot's witness point, in the body frame: its point nearest the obstacle, or the deepest
            contact point. */
        Eigen::Vector3d bodyPoint{Eigen::Vector3d::Zero()};

        /** \brief The unit direction, in the world frame, in which moving the witness point increases the distance
            fastest (from the obstacle's nearest point towards the robot's; zero when FCL gives no direction). */
        Eigen::Vector3d normal{Eigen::Vector3d::Zero()};
    };

    /** \brief The signed distance between a scene's robot mesh and its obstacles (the world mesh and the boxes), for
        collision constraints on the real geometry where a sphere cover is too fat to pass (TrajOpt's way:
        J. Schulman et al., "Motion planning with sequential convex optimization and convex collision checking",
        IJRR 33(9), 2014).

        Apart, FCL's distance query gives the gap and both nearest points; the gradient of the distance with respect
        to the pose is that of the robot's nearest point moving along the normal, the witness held fixed in the body
        frame (exact wherever the nearest features do not switch). Intersecting, FCL's contacts of the colliding
        triangle pairs give a penetration depth and a normal: the deepest contact is the witness.

        One query costs an FCL distance query between the two BVHs (OBBRSS), 15 to 300 times a collision query on
        OMPL.app's meshes: the optimizer asks only at the time steps that are near an obstacle. Thread-safe (queries
        only read the shared geometry). FCL types do not appear in this header. */
    class MeshClearance
    {
    public:
        /** \brief The clearance of \e scene's robot mesh (required: throws ompl_ip::Exception without one). */
        explicit MeshClearance(ScenePtr scene);
        ~MeshClearance();

        /** \brief The witness at \e pose (+infinity distance, zero normal, without obstacles). */
        ClearanceWitness compute(const Eigen::Isometry3d &pose) const;

        /** \brief The scene. */
        const ScenePtr &scene() const { return scene_; }

    private:
        /** \brief The scene. */
        ScenePtr scene_;

        /** \brief FCL geometry. */
        struct Impl;

        /** \brief The FCL data, built once in the constructor. */
        std::unique_ptr<Impl> impl_;
    };

    /** \brief Shared pointer to an immutable mesh clearance. */
    using MeshClearancePtr = std::shared_ptr<const MeshClearance>;
}  // namespace ompl_ip

#endif
