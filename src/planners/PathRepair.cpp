#include "ompl_ip/planners/PathRepair.h"
#include "ompl_ip/geometry/ContinuousMotionValidator.h"
#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/robot/RigidBodyState.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <limits>
#include <optional>

namespace ob = ompl::base;
namespace og = ompl::geometric;

ompl_ip::PathRepair::PathRepair(const ob::SpaceInformationPtr &si, ScenePtr scene)
    : si_(si), scene_(scene), acceptance_(si, scene)
{
    if (!acceptance_.checkerIsOurs())
        return;
    // A state space of its own, like si's (sharing si's would set it up twice, which re-registers its projections
    // under the parameters si already holds).
    const auto *checker = dynamic_cast<const FclStateValidityChecker *>(si->getStateValidityChecker().get());
    exactSi_ = std::make_shared<ob::SpaceInformation>(
        rigid_body::createStateSpace(scene->dimension(), scene->lowerBound(), scene->upperBound()));
    exactSi_->setStateValidityChecker(
        std::make_shared<FclStateValidityChecker>(exactSi_, scene, 0.0, checker->containment()));
    exactSi_->setMotionValidator(std::make_shared<ContinuousMotionValidator>(exactSi_.get()));
    exactSi_->setStateValidityCheckingResolution(si->getStateValidityCheckingResolution());
    exactSi_->setup();
}

bool ompl_ip::PathRepair::validEverywhere(const ob::State *state) const
{
    return si_->isValid(state) && (!exactSi_ || exactSi_->isValid(state));
}

namespace
{
    /** \brief A detour's motion check: the SpaceInformation's own checkMotion() (the judge, whatever validator the
        user installed) and, where there is one, exact motion checking (ompl_ip's own checker: no clip between the
        judge's checked states either). */
    class AcceptedMotionValidator : public ob::MotionValidator
    {
    public:
        AcceptedMotionValidator(ob::SpaceInformation *local, ob::SpaceInformationPtr judge,
                                ob::SpaceInformationPtr exact)
            : ob::MotionValidator(local), judge_(std::move(judge)), exact_(std::move(exact))
        {
        }

        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            const bool valid = judge_->checkMotion(s1, s2) && (!exact_ || exact_->checkMotion(s1, s2));
            (valid ? valid_ : invalid_)++;
            return valid;
        }

        bool checkMotion(const ob::State *s1, const ob::State *s2,
                         std::pair<ob::State *, double> &lastValid) const override
        {
            bool valid = judge_->checkMotion(s1, s2, lastValid);
            if (valid && exact_ && !exact_->checkMotion(s1, s2, lastValid))
                valid = false;
            (valid ? valid_ : invalid_)++;
            return valid;
        }

    private:
        ob::SpaceInformationPtr judge_, exact_;
    };
}  // namespace

namespace
{
    /** \brief A path from \e from to \e to with exact motion checking, or nothing. */
    std::optional<og::PathGeometric> detour(const ob::SpaceInformationPtr &si, const ob::State *from,
                                            const ob::State *to, const ob::PlannerTerminationCondition &ptc)
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->setStartAndGoalStates(from, to, std::numeric_limits<double>::epsilon());
        og::RRTConnect planner(si);
        planner.setProblemDefinition(pdef);
        planner.setup();
        if (planner.solve(ptc) != ob::PlannerStatus::EXACT_SOLUTION)
            return std::nullopt;
        return *pdef->getSolutionPath()->as<og::PathGeometric>();
    }
}  // namespace

ob::SpaceInformationPtr ompl_ip::PathRepair::localSpace(const ob::State *from, const ob::State *to, double scale) const
{
    // The box of both ends' origins, widened by the robot's reach times the scale, within the scene's bounds: the
    // detour's samples stay near the clip, where RRTConnect's steps are as short as the place is narrow.
    const unsigned int d = scene_->dimension();
    Eigen::AlignedBox3d box;
    box.extend(rigid_body::stateToPose(from, d).translation());
    box.extend(rigid_body::stateToPose(to, d).translation());
    const Eigen::Vector3d room = Eigen::Vector3d::Constant(2.0 * scale * scene_->checkedLeverArm());
    Eigen::Vector3d lower = (box.min() - room).cwiseMax(scene_->lowerBound()),
                    upper = (box.max() + room).cwiseMin(scene_->upperBound());
    auto si = std::make_shared<ob::SpaceInformation>(rigid_body::createStateSpace(d, lower, upper));
    // The whole scene's bounds and the judge's own validity (whatever checker the user installed).
    const ob::SpaceInformationPtr judge = si_;
    const ob::SpaceInformationPtr exact = exactSi_;
    si->setStateValidityChecker([judge, exact](const ob::State *state)
                                { return judge->isValid(state) && (!exact || exact->isValid(state)); });
    si->setMotionValidator(std::make_shared<AcceptedMotionValidator>(si.get(), si_, exactSi_));
    si->setup();
    return si;
}

namespace
{
    /** \brief A place on a path: the state a fraction of the way along one of its segments. */
    struct Position
    {
        std::size_t segment;
        double fraction;
    };

    /** Moves \e p along \e path by \e distance of robot displacement (\e verifier's; negative: backwards), across
        vertices; false at either end of the path. */
    bool movePosition(const ompl_ip::PathVerifier &verifier, const og::PathGeometric &path, Position &p,
                      double distance)
    {
        while (distance != 0.0)
        {
            const double length =
                std::max(verifier.displacement(path.getState(p.segment), path.getState(p.segment + 1)), 1e-12);
            const double target = p.fraction + distance / length;
            if (target >= 0.0 && target <= 1.0)
            {
                p.fraction = target;
                return true;
            }
            if (target < 0.0)
            {
                if (p.segment == 0)
                {
                    p.fraction = 0.0;
                    return false;
                }
                distance += p.fraction * length;
                --p.segment;
                p.fraction = 1.0;
            }
            else
            {
                if (p.segment + 2 >= path.getStateCount())
                {
                    p.fraction = 1.0;
                    return false;
                }
                distance -= (1.0 - p.fraction) * length;
                ++p.segment;
                p.fraction = 0.0;
            }
        }
        return true;
    }

    /** \e path with the stretch from \e from to \e to replaced by \e before, the inner states of \e detour, and
        \e after, without the duplicates an end at a vertex leaves. */
    og::PathGeometric splice(const ompl::base::SpaceInformationPtr &si, const og::PathGeometric &path,
                             const Position &from, const Position &to, const ompl::base::State *before,
                             const ompl::base::State *after, const og::PathGeometric &detour)
    {
        og::PathGeometric repaired(si);
        for (std::size_t i = 0; i <= from.segment; ++i)
            repaired.append(path.getState(i));
        repaired.append(before);
        for (std::size_t i = 1; i + 1 < detour.getStateCount(); ++i)
            repaired.append(detour.getState(i));
        repaired.append(after);
        for (std::size_t i = to.segment + 1; i < path.getStateCount(); ++i)
            repaired.append(path.getState(i));
        og::PathGeometric cleaned(si);
        for (std::size_t i = 0; i < repaired.getStateCount(); ++i)
            if (i == 0 || si->distance(repaired.getState(i), cleaned.getState(cleaned.getStateCount() - 1)) > 0.0)
                cleaned.append(repaired.getState(i));
        return cleaned;
    }
}  // namespace

ompl_ip::RepairResult ompl_ip::PathRepair::repair(og::PathGeometric &path, const ob::PlannerTerminationCondition &ptc,
                                                  double segmentTime) const
{
    const ompl::time::point begin = ompl::time::now();
    RepairResult result;
    // Each detour removes one clipped stretch; the cap only guards against a checker disagreement.
    const std::size_t maxRepairs = 4 * path.getStateCount() + 16;
    const double fine = acceptance_.verifier().keypointStep();
    const og::PathGeometric given = path;  // what is left when the path cannot be made acceptable
    ob::ScopedState<> before(si_), after(si_);
    auto stateAt = [&](const Position &p, ob::State *out)
    { si_->getStateSpace()->interpolate(path.getState(p.segment), path.getState(p.segment + 1), p.fraction, out); };
    auto move = [&](Position &p, double distance) { return movePosition(acceptance_.verifier(), path, p, distance); };
    // A state to detour from or to: valid and, for room to move, at least a fine step clear of every obstacle of
    // the scene.
    auto roomy = [&](const ob::State *s) { return validEverywhere(s) && acceptance_.modelClearance(s) >= fine; };

    std::size_t checkedUpTo = 0;  // the segments before this one passed the check
    for (;;)
    {
        result.check = acceptance_.check(path, checkedUpTo);
        const PathCheck &c = result.check;
        if (c.accepted || ptc() || result.repairedSegments >= maxRepairs)
            break;
        const std::size_t segment = c.index;
        if (c.defect == PathCheck::Defect::STATE || c.defect == PathCheck::Defect::EMPTY ||
            segment + 1 >= path.getStateCount() || !validEverywhere(path.getState(segment)) ||
            !validEverywhere(path.getState(segment + 1)))
            break;  // a state itself is invalid: nothing to detour around

        // The rejected stretch, widened until both its ends have room (across vertices, up to the path's ends).
        std::optional<og::PathGeometric> local;
        Position from{segment, c.lastValidFraction}, to{segment, c.invalidFraction};
        for (int widening = 0; widening < 3 && !local && !ptc(); ++widening)
        {
            bool more = true;
            for (int k = 0; k < 8 << (2 * widening) && more; ++k)
            {
                stateAt(from, before.get());
                if (k > 0 && roomy(before.get()))
                    break;
                more = move(from, -fine);
            }
            more = true;
            for (int k = 0; k < 64 << (2 * widening) && more; ++k)
            {
                more = move(to, fine);
                stateAt(to, after.get());
                if (roomy(after.get()))
                    break;
            }
            stateAt(from, before.get());
            stateAt(to, after.get());
            if (validEverywhere(before.get()) && validEverywhere(after.get()))
                local =
                    detour(localSpace(before.get(), after.get(), std::ldexp(1.0, widening)), before.get(), after.get(),
                           ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(segmentTime)));
            OMPL_DEBUG("PathRepair: segment %zu, from %zu:%.4f to %zu:%.4f: %s after %.3f s", segment, from.segment,
                       from.fraction, to.segment, to.fraction, local ? "detour" : "none",
                       ompl::time::seconds(ompl::time::now() - begin));
        }
        if (!local)
            break;
        path = splice(si_, path, from, to, before.get(), after.get(), *local);
        checkedUpTo = from.segment;
        ++result.repairedSegments;
    }
    if (!result.check.accepted && result.repairedSegments > 0)
    {
        path = given;
        result.repairedSegments = 0;
        result.check = acceptance_.check(path);
    }
    result.valid = result.check.accepted;
    result.reason = result.check.reason;
    result.verification = result.check.verification;
    result.time = ompl::time::seconds(ompl::time::now() - begin);
    return result;
}

ompl_ip::RepairResult ompl_ip::PathRepair::repairSimplified(og::PathGeometric &simplified,
                                                            const og::PathGeometric &original,
                                                            const TerminationBudget &budget) const
{
    RepairResult result = repair(simplified, budget());
    if (result.valid || original.getStateCount() == 0)
        return result;
    // The simplifier's long shortcuts can clip where no local detour exists (alpha-1.5, Apartment); the planner's
    // own path, of shorter motions, usually passes or is repairable.
    const ob::PlannerTerminationCondition ptc = budget();
    if (ptc())
        return result;  // no time left for it (a planner's condition that has ended)
    og::PathGeometric fallback = original;
    RepairResult second = repair(fallback, ptc);
    second.time += result.time;
    if (!second.valid)
    {
        result.time = second.time;
        return result;
    }
    OMPL_INFORM("PathRepair: the simplified path could not be repaired (%s); the unsimplified path is used",
                result.reason.c_str());
    simplified = fallback;
    second.reverted = true;
    return second;
}
