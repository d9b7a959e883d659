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

        /** \brief The smallest FCL clearance over the checked states (negative when colliding). */
        double minClearance{std::numeric_limits<double>::infinity()};

        /** \brief Why the path is invalid, empty when valid. */
        std::string reason;
    };

    /** \brief The independent check of a path, separate from whatever validated it while planning: every
        vertex and, between vertices, states along OMPL's interpolation spaced so that no keypoint moves by
        more than a step (by default a quarter of the planner's), each checked by its own FCL validity checker
        on the scene's real geometry. Only a path that passes is reported as an exact, valid solution. */
    class PathVerifier
    {
    public:
        /** \brief A verifier for paths in \e si of \e scene; \e keypointStep <= 0 means a quarter of
            defaultKeypointStep(). */
        PathVerifier(const ompl::base::SpaceInformationPtr &si, ScenePtr scene, double keypointStep = 0.0);

        /** \brief Check \e path; with \e computeClearance also measure the minimum clearance along it. */
        PathVerification verify(const ompl::geometric::PathGeometric &path, bool computeClearance = true) const;

        /** \brief The largest keypoint displacement between checked states. */
        double keypointStep() const { return keypointStep_; }

    private:
        /** \brief The space the paths live in. */
        ompl::base::SpaceInformationPtr si_;

        /** \brief A checker of its own, independent of the SpaceInformation's. */
        FclStateValidityChecker checker_;

        /** \brief Keypoint displacement between checked states. */
        double keypointStep_;

        /** \brief The state-space distance between checked states. */
        double segmentLength_;
    };
}  // namespace ompl_ip

#endif
