#ifndef OMPL_IP_GEOMETRY_SCENE_SPACE_INFORMATION_
#define OMPL_IP_GEOMETRY_SCENE_SPACE_INFORMATION_

#include "ompl_ip/geometry/Scene.h"

#include <ompl/base/SpaceInformation.h>

namespace ompl_ip
{
    /** \brief How motions between states are checked, and what each guarantees. */
    enum class MotionChecking
    {
        /** \brief Certified for a robot of keypoint spheres, OmplDefault for a mesh robot (an OMPL.app problem). */
        Automatic,
        /** \brief OMPL.app's: OMPL's DiscreteMotionValidator at OMPL's default resolution (1 % of the space's
            maximum extent), no safety margin. As fast as OMPL.app; only the checked states are known to be free,
            so a motion may clip a corner between them (the independent PathVerifier check catches that). */
        OmplDefault,
        /** \brief OMPL's DiscreteMotionValidator at a resolution derived from the robot, with a safety margin of
            half the keypoint step: exact (no motion it accepts touches an obstacle between its checked states),
            at the price of finer checks and a margin no valid state may come closer than. */
        Certified,
        /** \brief ompl_ip::ContinuousMotionValidator: conservative advancement on FCL's distances, exact and
            without a margin; distance queries cost about ten times a collision query. */
        Continuous
    };

    /** \brief "auto", "ompl", "certified" or "continuous". */
    const char *motionCheckingName(MotionChecking checking);

    /** \brief The MotionChecking of \e name ("auto", "ompl", "certified" or its old name "discrete",
        "continuous"); throws InputError otherwise. */
    MotionChecking parseMotionChecking(const std::string &name);

    /** \brief \e checking with Automatic resolved for \e scene. */
    MotionChecking resolveMotionChecking(const Scene &scene, MotionChecking checking);

    /** \brief How createSpaceInformation() sets up validity and motion checking. */
    struct ValiditySettings
    {
        /** \brief The motion checking. */
        MotionChecking motionChecking{MotionChecking::Automatic};

        /** \brief Certified: the largest keypoint displacement between checked states (0: defaultKeypointStep()). */
        double keypointStep{0.0};

        /** \brief Whether robot parts wholly inside the world, and world parts wholly inside the robot, are
            collisions (FclStateValidityChecker; OMPL.app has no such test). */
        bool containment{false};
    };

    /** \brief Build the OMPL SpaceInformation of a scene: an SE2StateSpace or SE3StateSpace bounded by the
        scene's bounds, an FclStateValidityChecker, and the motion checking \e settings name (see MotionChecking):
        OMPL's default resolution, or a resolution derived from the robot (consecutive checked states move no
        keypoint by more than the keypoint step, default a quarter of the smallest keypoint radius; for a mesh
        robot the lever arm is its farthest vertex) with a safety margin of half that step, or continuous
        checking (the resolution still set from the robot: OMPL's planners use it to size their steps). The
        returned SpaceInformation is set up. */
    ompl::base::SpaceInformationPtr createSpaceInformation(const ScenePtr &scene, const ValiditySettings &settings);

    /** \brief createSpaceInformation() with \e checking and \e keypointStep, no containment. */
    ompl::base::SpaceInformationPtr createSpaceInformation(const ScenePtr &scene, double keypointStep = 0.0,
                                                           MotionChecking checking = MotionChecking::Automatic);

    /** \brief The state-space distance between motion checks such that no keypoint of the scene's robot moves
        by more than \e keypointStep, for the state space \e space of that scene. */
    double motionCheckSegmentLength(const Scene &scene, const ompl::base::StateSpace &space, double keypointStep);

    /** \brief The default keypoint step: a quarter of the smallest keypoint radius. */
    double defaultKeypointStep(const Scene &scene);
}  // namespace ompl_ip

#endif
