#ifndef OMPL_IP_PLANNERS_INTERIOR_POINT_SIMPLIFIER_
#define OMPL_IP_PLANNERS_INTERIOR_POINT_SIMPLIFIER_

#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/planners/PathRepair.h"

#include <ompl/base/Goal.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Time.h>

#include <limits>
#include <memory>
#include <string>

namespace ompl_ip
{
    /** \brief What InteriorPointSimplifier::refine() did. */
    struct RefinementResult
    {
        bool refined{false};         //!< whether the path was replaced
        bool optimized{false};       //!< whether the replacement is the optimizer's (else OMPL's shortcut of the input)
        bool shortcutAfter{false};   //!< whether the optimizer's path was then shortened by OMPL's shortcuts
        std::string reason;          //!< why it was not (empty when it was)
        double costBefore{0.0};      //!< the input path's cost in the chosen objective
        double costAfter{0.0};       //!< the optimized path's cost (the input's when there was none)
        unsigned int iterations{0};  //!< Ipopt iterations
        unsigned int steps{0};       //!< time steps of the optimized trajectory
        double time{0.0};            //!< wall time of the call, seconds
    };

    /** \brief Refines a path found by any planner with the interior-point trajectory optimizer, as OMPL's
        ompl::geometric::PathSimplifier post-processes paths (OMPL has no hook to replace SimpleSetup's
        simplifier, so this is a class of its own that users call on a PathGeometric).

        refine() first shortens a copy of the path with OMPL's own PathSimplifier (vertex reduction and
        shortcutting, unless setShortcut(false)), so that loops of a sampling planner's path are gone, then
        resamples it by arc length to the optimizer's time steps (more for long paths, so that no keypoint moves
        more than twice its diameter between steps), optimizes it with every term of InteriorPoint from there,
        keeping its first and last states, and writes the result back only if it passes PathAcceptance (the
        SpaceInformation's own isValid() and checkMotion(), and with ompl_ip's checker the independent check) and is
        no worse in the chosen objective (path length when none is given); when the optimizer's path is not that,
        the shortcut copy takes its place if it passes PathAcceptance (repaired by PathRepair where OMPL's
        shortcutting clipped a corner) and is better, so the result is never worse than OMPL's own simplifier;
        otherwise the path is left as it was and lastResult() says why. As for PathSimplifier, the input must be
        valid by the space's own checks (its states, and its motions by the space's motion validator), else it is
        refused; a clip between those checks is no obstacle to refining it, since the result passes PathAcceptance
        or is not used. The optimizer is an InteriorPoint whose parameters are all settable (optimizer(), params());
        it starts with the Euclidean attractor (the path already found its way, and the goal is an exact state) and
        no restarts. It starts from the repaired shortcut when there is one (else from the input), keeping its
        vertices as steps on the mesh model.

        Collision model (InteriorPoint's `collision_model`): with `auto` (the default) a spatial mesh robot is
        optimized on its sphere cover and on the robot mesh (MeshClearanceConstraint) at once, in two threads (a
        second InteriorPoint with optimizer()'s configuration, copyConfiguration()); the first valid path ends the
        other solve, and both end kCheckReserve of the time before the limit. Planar robots, and
        `spheres` or `mesh` named, are solved once on that model.

        The space information must come from ompl_ip::createSpaceInformation(), or the scene be given: then the
        scene is the optimizer's model of the SpaceInformation's checker, which stays the judge of every path. */
    class InteriorPointSimplifier
    {
    public:
        /** \brief A refiner for paths of \e si, optionally towards \e goal (a refined path must still satisfy it)
            and comparing paths in \e objective (path length when null). Throws ompl_ip::Exception when there is
            no scene. */
        InteriorPointSimplifier(const ompl::base::SpaceInformationPtr &si,
                                const ompl::base::GoalPtr &goal = ompl::base::GoalPtr(),
                                const ompl::base::OptimizationObjectivePtr &objective = nullptr,
                                ScenePtr scene = nullptr);
        ~InteriorPointSimplifier();

        /** \brief Refines \e path in place while \e ptc allows; true when it was replaced. */
        bool refine(ompl::geometric::PathGeometric &path, const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief refine() with a time limit of \e maxTime seconds. */
        bool refine(ompl::geometric::PathGeometric &path, double maxTime);

        /** \brief What the last refine() did. */
        const RefinementResult &lastResult() const { return result_; }

        /** \brief The optimizer, to set its parameters. */
        InteriorPoint &optimizer() { return *optimizer_; }

        /** \brief The optimizer's parameters by name (the same names as InteriorPoint's). */
        ompl::base::ParamSet &params() { return optimizer_->params(); }

        /** \brief Compare paths in \e objective (path length when null). */
        void setObjective(const ompl::base::OptimizationObjectivePtr &objective) { objective_ = objective; }

        /** \brief Require refined paths to end in \e goal (none when null). */
        void setGoal(const ompl::base::GoalPtr &goal) { goal_ = goal; }

        /** \brief Whether refine() shortcuts the path with OMPL's PathSimplifier before optimizing (default). */
        void setShortcut(bool shortcut) { shortcut_ = shortcut; }
        /** \brief Whether refine() shortcuts first. */
        bool getShortcut() const { return shortcut_; }

        /** \brief The cost of \e path in the chosen objective (its length without one). */
        double cost(const ompl::geometric::PathGeometric &path) const;

        /** \brief Whether a cost \e after is better than \e before (beyond rounding) in the chosen objective. */
        bool better(double after, double before) const;

        /** \brief The share of refine(path, maxTime)'s time left, after a spatial mesh robot's solves (collision_model
            auto), for the checks they cannot interrupt. */
        static constexpr double kCheckReserve = 0.1;

    private:
        /** \brief The optimizer's solve() on the initial path set (\e initial): with collision_model auto and a
            spatial mesh robot, on the sphere cover and the mesh at once, both ending kCheckReserve before the
            limit of refine(path, maxTime). The call began at \e begin. Sets solvedBy_. */
        ompl::base::PlannerStatus solveByModel(const ompl::base::PlannerTerminationCondition &ptc,
                                               const ompl::time::point &begin,
                                               const ompl::geometric::PathGeometric &initial);

        /** \brief The optimizer on the robot mesh (collision_model `mesh`), with optimizer()'s configuration,
            a copy of its problem and \e initial as the path to refine; created and set up on first use. */
        InteriorPoint &meshOptimizer(const ompl::geometric::PathGeometric &initial);

        /** \brief The time limit of the running refine(path, maxTime) (infinite for refine(path, ptc)). */
        double timeLimit_{std::numeric_limits<double>::infinity()};

        /** \brief Refuses \e reason: fills result_ and returns false. */
        bool refuse(const std::string &reason);

        /** \brief Makes \e shortcut (OMPL's shortcut of the input) the fallback answer: B-spline smoothed where that
            stays valid, repaired by PathRepair; true when it is independently valid, ends in the goal and is better
            than the input. */
        bool prepareFallback(ompl::geometric::PathGeometric &shortcut,
                             const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief The optimizer's path was not used for \e reason: \e shortcut (prepareFallback()'s, or null when
            there is none) replaces \e path, else refuse(). */
        bool fallBack(ompl::geometric::PathGeometric &path, const ompl::geometric::PathGeometric *shortcut,
                      const std::string &reason);

        ompl::base::SpaceInformationPtr si_;
        ompl::base::GoalPtr goal_;
        ompl::base::OptimizationObjectivePtr objective_;
        ScenePtr scene_;
        std::shared_ptr<InteriorPoint> optimizer_;
        /** \brief The mesh model's optimizer of solveByModel() (null until a spatial mesh robot is refined). */
        std::shared_ptr<InteriorPoint> meshOptimizer_;
        /** \brief Which optimizer's solve the last refine() used: optimizer_ or meshOptimizer_. */
        const InteriorPoint *solvedBy_{nullptr};
        std::unique_ptr<PathRepair> repair_;
        RefinementResult result_;
        bool shortcut_{true};
    };
}  // namespace ompl_ip

#endif
