#ifndef OMPL_IP_GEOMETRY_FCL_STATE_VALIDITY_CHECKER_
#define OMPL_IP_GEOMETRY_FCL_STATE_VALIDITY_CHECKER_

#include "ompl_ip/geometry/Scene.h"

#include <ompl/base/StateValidityChecker.h>

#include <memory>

namespace ompl_ip
{
    /** \brief State validity for a rigid body in a Scene, decided by FCL on the real geometry, as OMPL.app decides
        it: a state is valid when it is in the space's bounds (which bound the robot's origin) and fcl::collide finds
        no contact between the robot (its mesh as a BVH of OBBRSS volumes when it has one, else its keypoint spheres)
        and any obstacle (the boxes, and the world mesh as a BVH of OBBRSS volumes). Each check is one narrow-phase
        fcl::collide per obstacle whose box the robot's bounding sphere reaches, on the shared geometries directly
        (no collision objects, no broad-phase manager, no lock): for an OMPL.app problem, exactly OMPL.app's one
        BVH–BVH query. Planar scenes are checked in 3D: boxes are extruded far along z, which gives exactly the
        planar disc–rectangle answer; a planar robot mesh is placed at z = 0 and meets the world mesh in 3D.

        Two optional guarantees beyond OMPL.app's, both off by default:
        - a safety margin m: a valid state keeps clearance >= m. With a motion-check resolution such that no point
          of the robot moves more than 2 m between checked states (createSpaceInformation() with
          MotionChecking::Certified sets both), OMPL's discrete motion checking becomes exact: distances are
          1-Lipschitz, so the clearance stays >= 0 between the checks too. A mesh robot keeps m by FCL's distance
          query, skipped where its sphere cover (which contains it) is clear of m by more than the world field's
          error bound (when that field exists already).
        - containment: FCL sees meshes as surfaces, so a robot part wholly inside a closed wall, or a small closed
          world part wholly inside the robot, touches no triangle. With containment on, one corner of each
          connected robot part (triangles welded by vertex position) is tested against the world (the world field's
          sign where it is certain, else the winding number), and one corner of each world part small enough to fit
          inside the robot and within its reach (found by a nearest-neighbour range query) against the robot's
          winding number. OMPL.app has no such test; on open meshes (most of OMPL.app's) "inside" means little.

        clearance() is fcl::distance: the smallest distance between the robot and an obstacle; for an invalid state
        of a sphere robot the negated largest penetration depth (FCL's signed distance), for a mesh robot 0 (FCL
        computes no depth between meshes), so OMPL's Benchmark records a meaningful "solution clearance".

        Thread-safe: queries only read the shared FCL geometries. FCL types do not appear in this header. */
    class FclStateValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /** \brief A checker of states of \e si for the robot and obstacles of \e scene, valid states keeping
            \e safetyMargin (>= 0) of clearance, and with \e containment the containment test above. */
        FclStateValidityChecker(const ompl::base::SpaceInformationPtr &si, ScenePtr scene, double safetyMargin = 0.0,
                                bool containment = false);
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

        /** \brief Whether containment without contact counts as a collision. */
        bool containment() const { return containment_; }

        /** \brief The scene. */
        const ScenePtr &scene() const { return scene_; }

    private:
        /** \brief The scene whose geometry is checked. */
        ScenePtr scene_;

        /** \brief Clearance required of valid states. */
        double safetyMargin_;

        /** \brief Whether the containment test runs. */
        bool containment_;

        /** \brief FCL geometry and the containment data. */
        struct Impl;

        /** \brief The FCL data, built once in the constructor. */
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_ip

#endif
