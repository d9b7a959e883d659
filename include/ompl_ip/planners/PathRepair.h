#ifndef OMPL_IP_PLANNERS_PATH_REPAIR_
#define OMPL_IP_PLANNERS_PATH_REPAIR_

#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/geometry/PathAcceptance.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <functional>

namespace ompl_ip
{
    /** \brief What PathRepair::repair() did. */
    struct RepairResult
    {
        bool valid{false};                 //!< the path is accepted now (PathAcceptance)
        unsigned int repairedSegments{0};  //!< segments replaced by a detour
        double time{0.0};                  //!< wall time of the call, seconds
        std::string reason;                //!< why the path is still not accepted (empty when it is)
        PathCheck check;                   //!< the acceptance check of the path as it is now
        PathVerification verification;     //!< the independent check of the path as it is now (when it ran)
        bool reverted{false};  //!< repairSimplified() kept the unsimplified path (its simplification was not repaired)
    };

    /** \brief Makes a path whose vertices are valid pass PathAcceptance: with ompl_ip's own checker, a path that
        OMPL's discrete motion checking accepted but that clips an obstacle between its checked states (the
        independent check, PathVerifier, finds it); with any checker, a segment the SpaceInformation's motion
        validator rejects. Each such stretch is replaced with a detour found by RRTConnect, sampling near it, whose
        motions pass the SpaceInformation's own checkMotion() and, with ompl_ip's checker, exact motion checking
        too (ContinuousMotionValidator, conservative advancement on FCL's distances, no margin): from the last state
        before the stretch to the first after it that are a fine step clear of every obstacle of the scene (across
        vertices if need be), widened twice when no detour is found. A path it cannot make acceptable is left as it
        was given.

        This is what lets OMPL's planners search at OMPL's default motion-check resolution, as fast as OMPL.app,
        while every path ompl_ip reports as valid is checked at the fine resolution: a clipped corner is a
        small, local defect, and a local search with exact checking fixes it in milliseconds. A path whose states
        themselves are invalid is not repaired. */
    class PathRepair
    {
    public:
        /** \brief A repairer of paths of \e si in \e scene (whose checker's containment setting the detours keep,
            when it is ompl_ip's own). */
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

        /** \brief The independent check this repair satisfies (with ompl_ip's own checker). */
        const PathVerifier &verifier() const { return acceptance_.verifier(); }

        /** \brief The acceptance this repair satisfies. */
        const PathAcceptance &acceptance() const { return acceptance_; }

    private:
        /** \brief The space the paths live in. */
        ompl::base::SpaceInformationPtr si_;

        /** \brief With ompl_ip's own checker, a state space like si_'s (the same type and bounds) with exact
            (continuous) motion checking, for the detours; null with a user's checker. */
        ompl::base::SpaceInformationPtr exactSi_;

        /** \brief The scene. */
        ScenePtr scene_;

        /** \brief The rule the repaired path satisfies. */
        PathAcceptance acceptance_;

        /** \brief Whether \e state is valid for the SpaceInformation and, with ompl_ip's own checker, for exact
            checking. */
        bool validEverywhere(const ompl::base::State *state) const;

        /** \brief A space for one detour from \e from to \e to: the SpaceInformation's own state and motion checks
            (and exact motion checking as exactSi_'s with ompl_ip's checker), samples within the box of both ends
            widened by \e scale times the robot's size. */
        ompl::base::SpaceInformationPtr localSpace(const ompl::base::State *from, const ompl::base::State *to,
                                                   double scale) const;
    };
}  // namespace ompl_ip

#endif
