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

        /** \brief Every step between checked states was no longer than the clearance at its start, so the
            path is proven collision-free between the checks too (conservative advancement), not only at them. */
        bool certified{false};

        /** \brief The smallest FCL clearance over the checked states (negative when colliding). */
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
        planner's). Only a path that passes is reported as an exact, valid solution. */
    class PathVerifier
    {
    public:
        /** \brief A verifier for paths in \e si of \e scene; \e keypointStep <= 0 means a quarter of
            defaultKeypointStep(). */
        PathVerifier(const ompl::base::SpaceInformationPtr &si, ScenePtr scene, double keypointStep = 0.0);

        /** \brief Check \e path. */
        PathVerification verify(const ompl::geometric::PathGeometric &path) const;

        /** \brief The largest keypoint displacement between checked states. */
        double keypointStep() const { return keypointStep_; }

    private:
        /** \brief The space the paths live in. */
        ompl::base::SpaceInformationPtr si_;

        /** \brief A checker of its own, independent of the SpaceInformation's. */
        FclStateValidityChecker checker_;

        /** \brief Keypoint displacement between checked states. */
        double keypointStep_;

        /** \brief Keypoint displacement per unit of state-space distance. */
        double displacementPerDistance_;
    };
}  // namespace ompl_ip

#endif
