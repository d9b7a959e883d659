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
    // A state space of its own, like si's (sharing si's would set it up twice, which re-registers its projections
    // under the parameters si already holds).
    : si_(si),
      exactSi_(std::make_shared<ob::SpaceInformation>(
          rigid_body::createStateSpace(scene->dimension(), scene->lowerBound(), scene->upperBound()))),
      verifier_(si, scene)
{
    const auto *checker = dynamic_cast<const FclStateValidityChecker *>(si->getStateValidityChecker().get());
    exactSi_->setStateValidityChecker(
        std::make_shared<FclStateValidityChecker>(exactSi_, scene, 0.0, checker && checker->containment()));
    exactSi_->setMotionValidator(std::make_shared<ContinuousMotionValidator>(exactSi_.get()));
    exactSi_->setStateValidityCheckingResolution(si->getStateValidityCheckingResolution());
    exactSi_->setup();
}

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

ompl_ip::RepairResult ompl_ip::PathRepair::repair(og::PathGeometric &path, const ob::PlannerTerminationCondition &ptc,
                                                  double segmentTime) const
{
    const ompl::time::point begin = ompl::time::now();
    RepairResult result;
    // Each detour removes one clipped stretch; the cap only guards against a checker disagreement.
    const std::size_t maxRepairs = 4 * path.getStateCount() + 16;
    ob::ScopedState<> before(si_), after(si_);
    std::size_t checkedUpTo = 0;  // the segments before this one passed the check
    for (;;)
    {
        result.verification = verifier_.verify(path, checkedUpTo);
        const PathVerification &v = result.verification;
        if (v.valid || ptc() || result.repairedSegments >= maxRepairs)
            break;
        const std::size_t segment = v.firstInvalidSegment;
        const ob::State *a = path.getState(segment);
        if (segment + 1 >= path.getStateCount() || !exactSi_->isValid(a) ||
            !exactSi_->isValid(path.getState(segment + 1)))
            break;  // a state itself is invalid: nothing to detour around
        const ob::State *b = path.getState(segment + 1);

        // The clipped stretch [lastValid, firstValidAfter] of the segment, widened by a few fine steps.
        const double length = verifier_.displacement(a, b);
        const double fine = length > 0.0 ? verifier_.keypointStep() / length : 1.0;
        double from = std::max(0.0, v.lastValidFraction - 4.0 * fine), to = v.invalidFraction;
        while (to < 1.0)
        {
            si_->getStateSpace()->interpolate(a, b, to, after.get());
            if (exactSi_->isValid(after.get()))
                break;
            to = std::min(1.0, to + fine);
        }
        to = std::min(1.0, to + 4.0 * fine);
        si_->getStateSpace()->interpolate(a, b, from, before.get());
        si_->getStateSpace()->interpolate(a, b, to, after.get());
        const ob::PlannerTerminationCondition limit =
            ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(segmentTime));
        std::optional<og::PathGeometric> local;
        if (exactSi_->isValid(before.get()) && exactSi_->isValid(after.get()))
            local = detour(exactSi_, before.get(), after.get(), limit);
        OMPL_DEBUG("PathRepair: segment %zu, stretch [%.4f, %.4f]: %s after %.3f s", segment, from, to,
                   local ? "detour" : "none", ompl::time::seconds(ompl::time::now() - begin));
        const bool wholeSegment = !local;
        if (wholeSegment)
            local = detour(exactSi_, a, b, limit);
        if (!local)
        {
            OMPL_DEBUG("PathRepair: no detour for segment %zu", segment);
            break;
        }
        og::PathGeometric repaired(si_);
        for (std::size_t i = 0; i <= segment; ++i)
            repaired.append(path.getState(i));
        if (!wholeSegment && from > 0.0)
            repaired.append(before.get());
        for (std::size_t i = 1; i + 1 < local->getStateCount(); ++i)
            repaired.append(local->getState(i));
        if (!wholeSegment && to < 1.0)
            repaired.append(after.get());
        for (std::size_t i = segment + 1; i < path.getStateCount(); ++i)
            repaired.append(path.getState(i));
        path = repaired;
        checkedUpTo = segment;
        ++result.repairedSegments;
    }
    result.valid = result.verification.valid;
    result.reason = result.verification.reason;
    result.time = ompl::time::seconds(ompl::time::now() - begin);
    return result;
}
