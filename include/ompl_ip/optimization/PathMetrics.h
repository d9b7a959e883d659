#ifndef OMPL_IP_OPTIMIZATION_PATH_METRICS_
#define OMPL_IP_OPTIMIZATION_PATH_METRICS_

#include "ompl_ip/geometry/Scene.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <string>

namespace ompl_ip
{
    /** \brief What a path is like, measured the same way for every planner (the figures of `plan --json`,
        `refine` and the benchmark's run properties). */
    struct PathMetrics
    {
        double length{0.0};            //!< state-space length (OMPL's PathGeometric::length)
        double smoothness{0.0};        //!< OMPL's PathGeometric::smoothness (depends on the vertex density)
        double minClearance{0.0};      //!< smallest clearance along the whole path (PathVerifier)
        double accelerationCost{0.0};  //!< see accelerationCost()
        bool valid{false};             //!< the path passes PathAcceptance (with ompl_ip's checker: and PathVerifier)
        std::string reason;            //!< why not, when not valid
    };

    /** \brief The C-space acceleration cost of \e path: the path resampled by arc length to 100 steps of a unit
        duration at uniform speed, and the sum of squared accelerations at its interior steps in the optimizer's
        own metric (positions, and rotations through the rotation-matrix columns times the lever arm), the
        residuals of CliqueCost::acceleration without the rest at both ends. Independent of how many vertices the
        path has, so that a polyline's kinks count as the accelerations they are; 0 for a straight line. */
    double accelerationCost(const ompl::geometric::PathGeometric &path, const Scene &scene);

    /** \brief Every metric of \e path in \e scene (whose space information is \e si). */
    PathMetrics measurePath(const ompl::base::SpaceInformationPtr &si, const ScenePtr &scene,
                            const ompl::geometric::PathGeometric &path);
}  // namespace ompl_ip

#endif
