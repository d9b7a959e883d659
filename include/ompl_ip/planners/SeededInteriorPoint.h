#ifndef OMPL_IP_PLANNERS_SEEDED_INTERIOR_POINT_
#define OMPL_IP_PLANNERS_SEEDED_INTERIOR_POINT_

#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/planners/InteriorPointSimplifier.h"
#include "ompl_ip/planners/PathRepair.h"

#include <ompl/base/Planner.h>

#include <atomic>
#include <limits>
#include <memory>
#include <string>

namespace ompl_ip
{
    /** \brief A sampling-based seed refined by the interior-point optimizer, inside one solve(), as OMPL's
        AnytimePathShortening combines planners and shortcutting.

        solve() runs the seed planner (parameter `seed_planner`: any geometric planner of the registry by name,
        with its own parameters as `NAME[key=value,...]`; RRTConnect by default) on a clone of the problem
        definition, shortens its path with OMPL's vertex reduction and shortcutting, repairs any stretch that clips an
        obstacle between the seed planner's motion checks (PathRepair) and adds it as a solution at once (so a
        solution exists early, and it stays if the optimizer fails), then refines it with
       InteriorPointSimplifier (OMPL's shortcutting, then the optimizer with every InteriorPoint term) and adds the
       refined path when it passes the independent check and is no worse in the problem's objective. With `anytime` it
       spends the remaining time on further seeds and refinements, keeping the best. Every InteriorPoint parameter is a
       parameter of this planner too, by the same name (they configure the refinement); unknown names are rejected by
       OMPL's ParamSet.

        Progress properties: "iterations INTEGER", "best cost REAL", "constraint violation REAL" (the
        refinement's), "seed time REAL" (seconds the seed planner took, summed over seeds). */
    class SeededInteriorPoint : public ompl::base::Planner
    {
    public:
        /** \brief A planner for \e si (from ompl_ip::createSpaceInformation(), or with \e scene given). */
        explicit SeededInteriorPoint(const ompl::base::SpaceInformationPtr &si, ScenePtr scene = nullptr);
        ~SeededInteriorPoint() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        using ompl::base::Planner::solve;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief The seed planner, `NAME` or `NAME[key=value,...]` (checked when set). */
        void setSeedPlanner(const std::string &spec);
        /** \brief The seed planner's specification. */
        std::string getSeedPlanner() const { return seedPlanner_; }

        /** \brief Keep seeding and refining after the first refinement, until the termination condition. */
        void setAnytime(bool anytime) { anytime_ = anytime; }
        /** \brief Whether solve() continues after the first refinement. */
        bool getAnytime() const { return anytime_; }

        /** \brief The refiner (its optimizer's parameters are this planner's too). */
        InteriorPointSimplifier &refiner() { return *refiner_; }

        /** \brief What the last refinement did. */
        const RefinementResult &lastRefinement() const { return refiner_->lastResult(); }

        /** \brief Seconds spent in the seed planner and in refinements during the last solve(). */
        std::pair<double, double> phaseTimes() const { return {seedTime_.load(), refineTime_.load()}; }

    private:
        ScenePtr scene_;
        std::unique_ptr<InteriorPointSimplifier> refiner_;
        std::unique_ptr<PathRepair> repair_;
        std::string seedPlanner_{"RRTConnect"};
        bool anytime_{false};
        std::atomic<double> seedTime_{0.0}, refineTime_{0.0};
        std::atomic<double> bestCost_{std::numeric_limits<double>::infinity()};
        std::shared_ptr<ompl::geometric::PathGeometric> bestPath_;
    };
}  // namespace ompl_ip

#endif
