#ifndef OMPL_IP_GEOMETRY_SCENE_SPACE_INFORMATION_
#define OMPL_IP_GEOMETRY_SCENE_SPACE_INFORMATION_

#include "ompl_ip/geometry/Scene.h"

#include <ompl/base/SpaceInformation.h>

namespace ompl_ip
{
    /** \brief How motions between states are checked. */
    enum class MotionChecking
    {
        Discrete,   //!< OMPL's DiscreteMotionValidator at the robot-derived resolution (exact with the margin)
        Continuous  //!< ompl_ip::ContinuousMotionValidator: FCL's continuous collision
    };

    /** \brief "discrete" or "continuous". */
    const char *motionCheckingName(MotionChecking checking);

    /** \brief The MotionChecking of \e name ("discrete", "continuous"); throws InputError otherwise. */
    MotionChecking parseMotionChecking(const std::string &name);

    /** \brief Build the OMPL SpaceInformation of a scene: an SE2StateSpace or SE3StateSpace bounded by the
        scene's bounds, an FclStateValidityChecker, and OMPL's discrete motion validator at a resolution
        derived from the robot instead of OMPL's default 1 % of the space extent (too coarse for passages a
        few centimetres wider than the robot).

        The resolution: consecutive checked states move no keypoint by more than \e keypointStep (default: a
        quarter of the smallest keypoint radius), and the validity checker keeps a safety margin of half that
        step, which makes discrete motion checking exact (see FclStateValidityChecker): a motion OMPL's motion
        validator accepts never touches an obstacle between its checked states. With MotionChecking::Continuous
        the motion validator is a ContinuousMotionValidator instead (the resolution is still set: OMPL's planners
        use it to size their steps). For a mesh robot the lever arm is its farthest vertex. The returned
        SpaceInformation is set up. */
    ompl::base::SpaceInformationPtr createSpaceInformation(const ScenePtr &scene, double keypointStep = 0.0,
                                                           MotionChecking checking = MotionChecking::Discrete);

    /** \brief The state-space distance between motion checks such that no keypoint of the scene's robot moves
        by more than \e keypointStep, for the state space \e space of that scene. */
    double motionCheckSegmentLength(const Scene &scene, const ompl::base::StateSpace &space, double keypointStep);

    /** \brief The default keypoint step: a quarter of the smallest keypoint radius. */
    double defaultKeypointStep(const Scene &scene);
}  // namespace ompl_ip

#endif
