#ifndef OMPL_IP_PLANNERS_PATH_REPAIR_
#define OMPL_IP_PLANNERS_PATH_REPAIR_

#include "ompl_ip/geometry/PathVerifier.h"
#include "ompl_ip/geometry/Scene.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <functional>

namespace ompl_ip
{
    /** \brief What PathRepair::repair() did. */
    struct RepairResult
    {
        bool valid{false};                 //!< the path passes the independent check now
        unsigned int repairedSegments{0};  //!< segments replaced by a detour
        double time{0.0};                  //!< wall time of the call, seconds
        std::string reason;                //!< why the path is still invalid (empty when valid)
        PathVerification verification;     //!< the independent check of the path as it is now
        bool reverted{false};  //!< repairSimplified() kept the unsimplified path (its simplification was not repaired)
    };

    /** \brief Makes a path that OMPL's discrete motion checking accepted pass the independent check
        (PathVerifier), by replacing the stretch of each segment that clips an obstacle between its checked states
        with a detour found by RRTConnect under exact motion checking (ContinuousMotionValidator, conservative
        advancement on FCL's distances, no margin), sampling near the clip: from the last state before the clip to
        the first after it that are a fine step clear of every obstacle (across vertices if need be), widened twice
        when no detour is found.

        This is what lets OMPL's planners search at OMPL's default motion-check resolution, as fast as OMPL.app,
        while every path ompl_ip reports as valid is checked at the fine resolution: a clipped corner is a
        small, local defect, and a local search with exact checking fixes it in milliseconds. A path whose states
        themselves are invalid is not repaired. */
    class PathRepair
    {
    public:
        /** \brief A repairer of paths of \e si in \e scene (whose checker's containment setting the detours keep). */
        PathRepair(const ompl::base::SpaceInformationPtr &si, ScenePtr scene);

        /** \brief Repairs \e path in place while \e ptc allows, each detour search limited to \e segmentTime
            seconds; returns what it did. */
        RepairResult repair(ompl::geometric::PathGeometric &path, const ompl::base::PlannerTerminationCondition &ptc,
                            double segmentTime = 1.0) const;

        /** \brief Each repair's termination condition: a fresh timer for a repair budget, or a planner's own
            condition shared by both. */
        using TerminationBudget = std::function<ompl::base::PlannerTerminationCondition()>;

        /** \brief Repairs \e simplified, a simplification of \e original (OMPL's PathSimplifier: its long shortcuts
            may clip where no local detour is found), under budget(); when that fails and \e original is not
            empty, \e original is repaired instead under a new budget() (unless that has ended already) and, if
            that works, replaces \e simplified. The result says which was kept in its \c reverted flag. */
        RepairResult repairSimplified(ompl::geometric::PathGeometric &simplified,
                                      const ompl::geometric::PathGeometric &original,
                                      const TerminationBudget &budget) const;

        /** \brief The independent check this repair satisfies. */
        const PathVerifier &verifier() const { return verifier_; }

    private:
        /** \brief The space the paths live in. */
        ompl::base::SpaceInformationPtr si_;

        /** \brief A state space like si_'s (the same type and bounds) with exact (continuous) motion checking, for
            the detours. */
        ompl::base::SpaceInformationPtr exactSi_;

        /** \brief The scene. */
        ScenePtr scene_;

        /** \brief The independent check. */
        PathVerifier verifier_;

        /** \brief A space for one detour from \e from to \e to: exact motion checking as exactSi_, samples within the
            box of both ends widened by \e scale times the robot's size. */
        ompl::base::SpaceInformationPtr localSpace(const ompl::base::State *from, const ompl::base::State *to,
                                                   double scale) const;
    };
}  // namespace ompl_ip

#endif
