#ifndef OMPL_IP_GEOMETRY_FCL_STATE_VALIDITY_CHECKER_
#define OMPL_IP_GEOMETRY_FCL_STATE_VALIDITY_CHECKER_

#include "ompl_ip/geometry/Scene.h"

#include <ompl/base/StateValidityChecker.h>

#include <memory>

namespace ompl_ip
{
    /** \brief State validity for a rigid body in a Scene, decided by FCL on the real geometry: the state is in
        the space's bounds and the robot (its mesh as a BVH of OBBRSS volumes when it has one, else its spheres)
        intersects no obstacle (the boxes, and the world mesh as a BVH of OBBRSS volumes; fcl::collide through a
        dynamic AABB tree broad phase). Planar scenes are checked in 3D with boxes extruded far along z, which
        gives exactly the planar disc–rectangle answer; a planar robot mesh is placed at z = 0 and meets the world
        mesh in 3D, as OMPL.app checks it. FCL sees meshes as surfaces, so containment without contact (a robot
        part wholly inside a wall, a small obstacle wholly inside the robot) is tested too: one corner of every
        connected robot part against the world (distance grid sign where certain, else the winding number) and
        one corner of every world part within reach against the robot's winding number.

        clearance() is implemented with fcl::distance: the smallest distance between the robot and an obstacle;
        for an invalid state of a sphere robot the negated largest penetration depth (FCL's signed distance), for
        a mesh robot 0 (FCL computes no depth between meshes), so OMPL's Benchmark records a meaningful "solution
        clearance".

        A safety margin m inflates every sphere for isValid(): a state is valid when its clearance is at least m.
        A mesh robot keeps m by FCL's distance query, skipped where the sphere cover (which contains the mesh) is
        clear of the margin by more than the distance fields' error bound (SignedDistanceField::errorBound()).
        Together with a motion-check resolution such that no keypoint moves more than 2 m between checked states
        (createSpaceInformation() sets both), this makes OMPL's discrete motion checking exact: a point of a
        keypoint's path is never more than m (by arc length) from a checked state, and distances are 1-Lipschitz,
        so the true clearance stays >= 0 along the whole motion. clearance() always reports the true clearance.

        Thread-safe: every query uses its own FCL objects, built under a mutex (FCL's CollisionObject constructor
        rewrites the shared geometry's local AABB). FCL types do not appear in this header. */
    class FclStateValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /** \brief A checker of states of \e si for the robot and obstacles of \e scene, valid states keeping
            \e safetyMargin (>= 0) of clearance. */
        FclStateValidityChecker(const ompl::base::SpaceInformationPtr &si, ScenePtr scene, double safetyMargin = 0.0);
        ~FclStateValidityChecker() override;

        /** \brief In bounds and at least safetyMargin() away from every obstacle. */
        bool isValid(const ompl::base::State *state) const override;

        /** \brief The FCL distance between the robot and the nearest obstacle (negative penetration depth when
            in collision; +infinity without obstacles). */
        double clearance(const ompl::base::State *state) const override;

        /** \brief Whether the robot at \e pose, its spheres inflated by the margin, intersects an obstacle
            (bounds not considered). */
        bool inCollision(const Eigen::Isometry3d &pose) const;

        /** \brief The FCL clearance of the robot at \e pose, as clearance(). */
        double poseClearance(const Eigen::Isometry3d &pose) const;

        /** \brief Continuous collision of the robot moving from \e from to \e to as OMPL's SE(2)/SE(3)
            interpolation moves it (origin on a straight line, rotation by slerp): conservative advancement on
            FCL's exact distances (the robot is advanced by its clearance over a bound on the speed of its
            farthest point), true geometry without the safety margin. Returns the first time of contact in [0, 1]
            (within 1e-4 of the robot's size), or -1 when the motion is free; with \e clearance > 0, the first time
            the clearance drops to that instead. FCL 0.7's own continuousCollide() is
            not used: its conservative advancement reports a bar tunnelling through a mesh plate as free and
            crashes on sphere–mesh pairs. */
        double firstContact(const Eigen::Isometry3d &from, const Eigen::Isometry3d &to, double clearance = 0.0) const;

        /** \brief The clearance every valid state keeps. */
        double safetyMargin() const { return safetyMargin_; }

        /** \brief The scene. */
        const ScenePtr &scene() const { return scene_; }

    private:
        /** \brief The scene whose geometry is checked. */
        ScenePtr scene_;

        /** \brief Clearance required of valid states. */
        double safetyMargin_;

        /** \brief FCL geometry and broad phase. */
        struct Impl;

        /** \brief The FCL data, built once in the constructor. */
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_ip

#endif
