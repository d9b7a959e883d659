#ifndef OMPL_IP_GEOMETRY_SCENE_SPACE_INFORMATION_
#define OMPL_IP_GEOMETRY_SCENE_SPACE_INFORMATION_

#include "ompl_ip/geometry/Scene.h"

#include <ompl/base/SpaceInformation.h>

namespace ompl_ip
{
    /** \brief Build the OMPL SpaceInformation of a scene: an SE2StateSpace or SE3StateSpace bounded by the
        scene's bounds, an FclStateValidityChecker, and OMPL's discrete motion validator at a resolution
        derived from the robot instead of OMPL's default 1 % of the space extent (too coarse for passages a
        few centimetres wider than the robot).

        The resolution: consecutive checked states move no keypoint by more than \e keypointStep (default:
        half the smallest keypoint radius, so a sphere passing a corner between two valid checks penetrates it
        by at most step^2 / (8 r), about 3 % of its radius). The returned SpaceInformation is set up. */
    ompl::base::SpaceInformationPtr createSpaceInformation(const ScenePtr &scene, double keypointStep = 0.0);

    /** \brief The state-space distance between motion checks such that no keypoint of the scene's robot moves
        by more than \e keypointStep, for the state space \e space of that scene. */
    double motionCheckSegmentLength(const Scene &scene, const ompl::base::StateSpace &space, double keypointStep);

    /** \brief The default keypoint step: half the smallest keypoint radius. */
    double defaultKeypointStep(const Scene &scene);
}  // namespace ompl_ip

#endif
