#ifndef OMPL_IP_PLANNERS_SEEDED_INTERIOR_POINT_
#define OMPL_IP_PLANNERS_SEEDED_INTERIOR_POINT_

#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/planners/InteriorPointSimplifier.h"
#include "ompl_ip/planners/PathRepair.h"

#include <ompl/base/Planner.h>
#include <ompl/util/Time.h>

#include <atomic>
#include <limits>
#include <memory>
#include <mutex>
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

        Portfolio (parameter `portfolio`, on by default): beside the seed and its refinement, in a thread of its own
        and within the same termination condition, InteriorPoint alone solves the problem from the geodesic field's
        route (on a clone of the problem definition; the same parameters as the refinement, with InteriorPoint's own
        attractor and restarts); its path, and OMPL's shortcut of it, are offered. Whichever path passes the checks
        is a solution. Without `anytime`, a refined seed ends the direct solve, and a direct path leaves the seed
        planner min(`seed_patience` (1 s), `seed_patience_ratio` (0.5) times the direct solve's time) to find a
        shorter path (shortcut, not refined) before the seed side ends too; the path kept is the best in the problem's
       objective (path length by default) of those found, so that SeededInteriorPoint solves what either of its parts
       solves alone, and no longer than the shortcut seed when there is one in that time. The Ipopt solves of the two
       sides run at once, taking turns only in MUMPS (TrajectoryOptimizer::solvesRunAtOnce()).

        Threads: with the portfolio, the SpaceInformation's StateValidityChecker and MotionValidator are called from
        two threads at once (the seed side's and the direct solve's), as OMPL's own parallel planners (pRRT,
        AnytimePathShortening) call them. ompl_ip's FclStateValidityChecker is thread-safe; a user's checker that is
        not (one FCL collision manager shared by every query, say) must be run with `portfolio=0`, which keeps every
        check in the thread that called solve().

        Every path it adds passes PathAcceptance: the SpaceInformation's own checks, whatever checker the user
        installed (and with ompl_ip's checker the independent one).

        Progress properties: "iterations INTEGER", "best cost REAL", "constraint violation REAL" (the
        refinement's), "seed time REAL" (seconds the seed planner took, summed over seeds). */
    class SeededInteriorPoint : public ompl::base::Planner
    {
    public:
        /** \brief A planner for \e si (from ompl_ip::createSpaceInformation(), or with \e scene given: the
            optimizer's model of the SpaceInformation's checker). Throws ompl_ip::Exception when the state space does
            not fit the scene (requireSceneSpace()). */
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

        /** \brief Run InteriorPoint alone beside the seed and refinement (see the class description). */
        void setPortfolio(bool portfolio) { portfolio_ = portfolio; }
        /** \brief The first trajectory of the direct solve (`initialization`: InteriorPoint's values, `flow` by
            default; the refinement always starts from the seed's path). Throws ompl::Exception for another value. */
        void setInitialization(const std::string &initialization);
        /** \brief The direct solve's first trajectory. */
        std::string getInitialization() const { return directInitialization_; }
        /** \brief Whether InteriorPoint alone runs beside the seed and refinement. */
        bool getPortfolio() const { return portfolio_; }

        /** \brief Seconds the seed planner may still look for a shorter path after InteriorPoint alone found one
            (portfolio, without anytime; default 1). */
        void setSeedPatience(double seconds);
        /** \brief The seed patience, seconds. */
        double getSeedPatience() const { return seedPatience_; }

        /** \brief The seed patience as a multiple of the time InteriorPoint alone took to its path (the patience is
            the smaller of this and seed_patience; default 0.5: a solve ends within 1.5 times the direct one's time
            when the seed side has nothing shorter by then). */
        void setSeedPatienceRatio(double ratio);
        /** \brief The seed patience as a multiple of the direct solve's time. */
        double getSeedPatienceRatio() const { return seedPatienceRatio_; }

        /** \brief Which part found the path kept by the last solve(): "seed", "seed, shortcut" (the refiner's
            answer where the optimizer gave nothing better: OMPL's shortcut of the seed), "refinement" (the
            optimizer's path from the seed), "direct", "direct, shortcut" (OMPL's shortcut of the direct path) or
            "". */
        std::string lastSource() const;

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

        /** \brief Whether InteriorPoint alone runs beside the seed. */
        bool portfolio_{true};
        std::string directInitialization_{"flow"};

        /** \brief Seconds the seed side goes on after a direct path. */
        double seedPatience_{1.0};

        /** \brief The seed patience as a multiple of the direct solve's time. */
        double seedPatienceRatio_{0.5};

        /** \brief InteriorPoint alone, on directProblem_ (a clone of the problem definition it was set up for). */
        std::shared_ptr<InteriorPoint> direct_;
        ompl::base::ProblemDefinitionPtr directProblem_;
        const ompl::base::ProblemDefinition *directSource_{nullptr};

        /** \brief Guards bestPath_, bestCost_, source_ and additions to the problem definition during solve(). */
        mutable std::mutex bestMutex_;

        /** \brief Which part found bestPath_. */
        std::string source_;

        /** \brief Keep \e path (found by \e source) when it is the best so far in the objective, and add it as a
            solution: whether it was kept. Thread-safe. */
        bool offer(const std::shared_ptr<ompl::geometric::PathGeometric> &path, double cost, const std::string &source);

        /** \brief direct_ on a clone of the current problem definition, set up (the geodesic field to its goal). */
        void prepareDirect();

        /** \brief What the two sides of one solve() share. */
        struct Portfolio
        {
            std::atomic<bool> found{false};        //!< a path is there (ends the direct solve without anytime)
            std::atomic<bool> quit{false};         //!< the solve is over
            std::atomic<bool> directFound{false};  //!< the direct solve found a path
            std::atomic<double> seedDeadline{std::numeric_limits<double>::infinity()};  //!< the seed side's end, s
            ompl::time::point begin;                                                    //!< the solve's start
        };

        /** \brief The direct side: InteriorPoint alone (until \e stop), its path offered with its shortcut (until
            \e seedStop too); sets the seed side's deadline from the time it took. */
        void solveDirect(const ompl::base::PlannerTerminationCondition &stop,
                         const ompl::base::PlannerTerminationCondition &seedStop, Portfolio &portfolio);

        /** \brief One run of the seed planner on a clone of the problem (until \e seedStop; \e seedStatus its
            status): its exact path, or null. Without an exact seed yet (\e seeded false), \e status says what the
            solve has then: an approximate path, the closest so far (\e approximateDifference), is added to the
            problem definition. Throws ompl::Exception for a seed planner the registry refuses. */
        std::shared_ptr<ompl::geometric::PathGeometric> runSeedPlanner(
            const ompl::base::PlannerTerminationCondition &seedStop, bool seeded, double &approximateDifference,
            ompl::base::PlannerStatus &status, ompl::base::PlannerStatus &seedStatus);

        /** \brief Clears the last solve's path, cost, source and times, and sets the refiner's objective and goal. */
        void resetSolve();

        /** \brief Whether \e seed is one segment to a goal state under a length objective: nothing is shorter. */
        bool isStraightToGoal(const ompl::geometric::PathGeometric &seed) const;

        /** \brief The refinement of \e seed (until \e seedStop, or a direct path without anytime), offered: whether
            it improved the seed and was kept. */
        bool refineSeed(const ompl::geometric::PathGeometric &seed,
                        const ompl::base::PlannerTerminationCondition &seedStop, Portfolio &portfolio);

        /** \brief The seed simplified by OMPL's whole simplifier and repaired against its \e unsimplified self:
            whether it is accepted. */
        bool shortcutSeed(ompl::geometric::PathGeometric &seed, const ompl::geometric::PathGeometric &unsimplified,
                          const ompl::base::PlannerTerminationCondition &seedStop);
    };
}  // namespace ompl_ip

#endif
