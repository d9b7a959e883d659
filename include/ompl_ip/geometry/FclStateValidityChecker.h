#ifndef OMPL_IP_GEOMETRY_FCL_STATE_VALIDITY_CHECKER_
#define OMPL_IP_GEOMETRY_FCL_STATE_VALIDITY_CHECKER_

#include "ompl_ip/geometry/Scene.h"

#include <ompl/base/StateValidityChecker.h>

#include <memory>

namespace ompl_ip
{
    /** \brief State validity for a rigid body in a Scene, decided by FCL on the real geometry: the state is in
        the space's bounds and no robot sphere intersects an obstacle box (fcl::collide through a dynamic AABB
        tree broad phase). Planar scenes are checked in 3D with boxes extruded far along z, which gives exactly
        the planar disc–rectangle answer.

        clearance() is implemented with fcl::distance: the smallest distance between a robot sphere and an
        obstacle, and for an invalid state the negated largest penetration depth (FCL's signed distance), so
        OMPL's Benchmark records a meaningful "solution clearance".

        Thread-safe: every query uses its own FCL objects. FCL types do not appear in this header. */
    class FclStateValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /** \brief A checker of states of \e si for the robot and obstacles of \e scene. */
        FclStateValidityChecker(const ompl::base::SpaceInformationPtr &si, ScenePtr scene);
        ~FclStateValidityChecker() override;

        /** \brief In bounds and collision-free. */
        bool isValid(const ompl::base::State *state) const override;

        /** \brief The FCL distance between the robot and the nearest obstacle (negative penetration depth when
            in collision; +infinity without obstacles). */
        double clearance(const ompl::base::State *state) const override;

        /** \brief Whether the robot at \e pose intersects an obstacle (bounds not considered). */
        bool inCollision(const Eigen::Isometry3d &pose) const;

        /** \brief The FCL clearance of the robot at \e pose, as clearance(). */
        double poseClearance(const Eigen::Isometry3d &pose) const;

        /** \brief The scene. */
        const ScenePtr &scene() const { return scene_; }

    private:
        /** \brief The scene whose geometry is checked. */
        ScenePtr scene_;

        /** \brief FCL geometry and broad phase. */
        struct Impl;

        /** \brief The FCL data, built once in the constructor. */
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_ip

#endif
