#ifndef OMPL_IP_GEOMETRY_PATH_VERIFIER_
#define OMPL_IP_GEOMETRY_PATH_VERIFIER_

#include "ompl_ip/geometry/FclStateValidityChecker.h"

#include <ompl/geometric/PathGeometric.h>

#include <limits>
#include <string>

namespace ompl_ip
{
    /** \brief What PathVerifier found. */
    struct PathVerification
    {
        /** \brief Every checked state is in bounds and collision-free. */
        bool valid{false};

        /** \brief How many states were checked (vertices and interpolated states). */
        std::size_t statesChecked{0};

        /** \brief Index of the first segment with an invalid state (or of the invalid vertex). */
        std::size_t firstInvalidSegment{0};

        /** \brief Where along that segment (0 at its first state, 1 at its last) the last valid checked state
            before the invalid one is. */
        double lastValidFraction{0.0};

        /** \brief Where along that segment the invalid state is. */
        double invalidFraction{0.0};

        /** \brief Every step between checked states was no longer than the clearance at its start, so the
            path is proven collision-free between the checks too (conservative advancement), not only at them. */
        bool certified{false};

        /** \brief The smallest FCL clearance over the states whose clearance was computed (every vertex, and the
            states of the advancement; negative when colliding). */
        double minClearance{std::numeric_limits<double>::infinity()};

        /** \brief Why the path is invalid, empty when valid. */
        std::string reason;
    };

    /** \brief The independent check of a path, separate from whatever validated it while planning, with its
        own FCL checker on the scene's real geometry and no safety margin.

        Along OMPL's interpolation of every segment it checks states by conservative advancement: at a state
        of true clearance c, no keypoint can reach an obstacle before it has moved by c (distances are
        1-Lipschitz), so the next checked state is the one where the keypoints have moved by at most
        max(c, step). Where c >= step everywhere the path is thereby proven collision-free in continuous time
        (PathVerification::certified); elsewhere it is checked at the fine step (default: a quarter of the
        planner's). For a mesh robot, whose FCL distance costs 15 to 300 times a collision query, a clearance
        below 16 fine steps is followed by 16 fine steps of collision queries before the next distance. Only a
        path that passes is reported as an exact, valid solution. */
    class PathVerifier
    {
    public:
        /** \brief A verifier for paths in \e si of \e scene; \e keypointStep <= 0 means a quarter of
            defaultKeypointStep(). */
        PathVerifier(const ompl::base::SpaceInformationPtr &si, ScenePtr scene, double keypointStep = 0.0);

        /** \brief Check \e path from its segment \e firstSegment on (the states before it are taken as checked). */
        PathVerification verify(const ompl::geometric::PathGeometric &path, std::size_t firstSegment = 0) const;

        /** \brief A bound on how far any point of the checked geometry moves along OMPL's interpolation from \e a
            to \e b: the origin's displacement plus the lever arm times the rotation angle. */
        double displacement(const ompl::base::State *a, const ompl::base::State *b) const;

        /** \brief The largest keypoint displacement between checked states. */
        double keypointStep() const { return keypointStep_; }

        /** \brief Its own checker of the scene's real geometry (no margin, no containment). */
        const FclStateValidityChecker &checker() const { return checker_; }

    private:
        /** \brief The space the paths live in. */
        ompl::base::SpaceInformationPtr si_;

        /** \brief A checker of its own, independent of the SpaceInformation's. */
        FclStateValidityChecker checker_;

        /** \brief Keypoint displacement between checked states. */
        double keypointStep_;

        /** \brief 2 or 3. */
        unsigned int dimension_;

        /** \brief How far the checked geometry reaches from the body origin (Scene::checkedLeverArm()). */
        double leverArm_;

        /** \brief Fine steps checked by collision queries alone after a small clearance (1 for sphere robots). */
        unsigned int stepsPerDistance_;
    };
}  // namespace ompl_ip

#endif
