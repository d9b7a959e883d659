#ifndef OMPL_IP_PLANNERS_KEYPOINT_GOAL_
#define OMPL_IP_PLANNERS_KEYPOINT_GOAL_

#include "ompl_ip/geometry/Scene.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>

#include <memory>
#include <mutex>

namespace ompl_ip
{
    /** \brief The goal "the end-effector keypoint of the scene's robot at a workspace point, any orientation",
        as an OMPL goal region, so that OMPL's own planners (RRTConnect, PRM, ...) plan to the same goals as the
        optimizer's Euclidean goal constraint.

        The region is { q : |x_ee(q) - target| < threshold }, x_ee the world position of the robot's end-effector
        keypoint (OMPL's GoalRegion accepts distances strictly below the threshold). Goal states are sampled
        exactly on the target: a uniformly random orientation R, and the origin p = target - R b with b the end
        effector's body-frame position.

        Thread safety: concurrent calls of every const method are safe (OMPL's PRM samples goals from a thread of
        its own). The class owns one ompl::RNG, guarded by a mutex that is held only while the random orientation
        is drawn; the kinematics and the validity check run outside the lock, so concurrent samplers do not
        serialise on collision checking. The RNG is seeded from OMPL's global seed, so seeded runs repeat. */
    class KeypointGoal : public ompl::base::GoalSampleableRegion
    {
    public:
        /** \brief The goal of putting the end effector of \e scene's robot at \e target, in the space \e si (the
            SE(2) or SE(3) space of \e scene, e.g. from createSpaceInformation()).

            \e target: the end-effector position; all three components must be finite, and z is ignored for
            planar scenes (target() then reports z = 0). \e threshold: the accepted distance (> 0), also the
            region's setThreshold(). Throws ompl_ip::Exception (an ompl::Exception) on a null \e si or \e scene, a
            space that is not the scene's SE(2)/SE(3), a non-finite target or a threshold that is not positive. */
        KeypointGoal(const ompl::base::SpaceInformationPtr &si, ScenePtr scene, const Eigen::Vector3d &target,
                     double threshold = 1e-3);

        /** \brief The Euclidean distance between the end-effector keypoint at \e state and the target (in the
            plane for planar scenes). */
        double distanceGoal(const ompl::base::State *state) const override;

        /** \brief Write a valid goal state into \e state: a uniformly random orientation (SO(2) or SO(3)), the
            origin placed so that the end effector is exactly at the target. A sample out of bounds or invalid
            (si's satisfiesBounds and validity checker) is rejected and redrawn, up to maxSampleAttempts() times
            per call. If every attempt fails, the last sample is written anyway and an OMPL_WARN says so: in OMPL
            1.5.2 sampleGoal cannot report failure, and planners check the validity of goal samples themselves. */
        void sampleGoal(ompl::base::State *state) const override;

        /** \brief std::numeric_limits<unsigned int>::max(): infinitely many goal states exist (every orientation
            that fits), unless the target is unreachable. Returns 0 when no orientation puts the robot's origin
            within the space's bounds (decided exactly in the constructor), so that canSample() is false and
            planners report an invalid goal at once. A target reachable within the bounds but only in collision
            cannot be detected cheaply; it still returns the maximum, and sampleGoal() warns. */
        unsigned int maxSampleCount() const override;

        /** \brief The end-effector target (z = 0 for planar scenes). */
        const Eigen::Vector3d &target() const { return target_; }

        /** \brief The scene whose robot's end effector is meant. */
        const ScenePtr &scene() const { return scene_; }

        /** \brief Whether some orientation places the robot's origin within the bounds (see maxSampleCount()). */
        bool reachableWithinBounds() const { return reachable_; }

        /** \brief How many orientations sampleGoal() draws at most per call: 100. */
        static constexpr unsigned int maxSampleAttempts() { return 100; }

    private:
        /** \brief The pose whose end effector is at the target, with the orientation drawn from rng_. */
        Eigen::Isometry3d samplePose() const;

        /** \brief The scene of the robot. */
        ScenePtr scene_;

        /** \brief The end-effector target (z = 0 in 2D). */
        Eigen::Vector3d target_;

        /** \brief The end effector's body-frame position. */
        Eigen::Vector3d endEffector_;

        /** \brief Whether an orientation exists that places the origin in bounds. */
        bool reachable_{true};

        /** \brief The random numbers of sampleGoal(). */
        mutable ompl::RNG rng_;

        /** \brief Guards rng_ against concurrent sampleGoal() calls. */
        mutable std::mutex rngMutex_;
    };

    /** \brief Shared pointer to a KeypointGoal. */
    using KeypointGoalPtr = std::shared_ptr<KeypointGoal>;
}  // namespace ompl_ip

#endif
