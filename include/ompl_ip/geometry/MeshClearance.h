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

        <b>Patches.</b> The robot mesh is split into \e patches pieces of nearby triangles (k-means on the triangle
        centroids), each its own BVH, and each patch has its own distance: one contact per patch rather than one
        for the whole body, as Tesseract keeps several contacts per link, so that a body between two walls sees
        both, and a row does not jump from one end of the body to the other when the nearest pair switches.
        compute(pose) is the smallest over the patches, the whole robot's signed distance.

        <b>Apart</b>, FCL's distance query gives the gap and both nearest points; the gradient of the distance with
        respect to the pose is that of the robot's nearest point moving along the normal, the witness held fixed in
        the body frame (exact wherever the nearest features do not switch).

        <b>Intersecting</b>, FCL's contacts of the colliding triangle pairs give a penetration depth and a normal:
        the deepest contact is the witness. OMPL.app's worlds are open triangle soups, so there is no "inside" of an
        obstacle: a state collides when a robot triangle meets a world triangle (what OMPL.app's check and FCL
        find), and the penetration is how far the triangles overlap, not how deep the robot sits in a solid. A
        robot entirely inside a closed part of the world without touching a triangle is free by this measure, as
        it is for OMPL.app's check; the optimizer only reaches such a place through a wall, which the rows between
        steps and the path's check forbid.

        One query costs an FCL distance query between two BVHs (OBBRSS); obstacles whose box is farther than the
        best gap found so far plus the patch's bounding radius are skipped. Thread-safe (queries only read the
        shared geometry). FCL types do not appear in this header. */
    class MeshClearance
    {
    public:
        /** \brief The clearance of \e scene's robot mesh (required: throws ompl_ip::Exception without one) in
            \e patches patches (at least 1; at most one per triangle). */
        explicit MeshClearance(ScenePtr scene, unsigned int patches = 1);
        ~MeshClearance();

        /** \brief The robot's witness at \e pose: the smallest over the patches (+infinity distance, zero normal,
            without obstacles). */
        ClearanceWitness compute(const Eigen::Isometry3d &pose) const;

        /** \brief Patch \e patch's witness at \e pose. */
        ClearanceWitness compute(const Eigen::Isometry3d &pose, unsigned int patch) const;

        /** \brief How many patches the robot is split into. */
        unsigned int patchCount() const;

        /** \brief The centre (body frame) and radius of a ball that contains patch \e patch. */
        std::pair<Eigen::Vector3d, double> patchBall(unsigned int patch) const;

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
