#include "ompl_ip/geometry/PathVerifier.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/robot/RigidBodyState.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>

ompl_ip::PathVerifier::PathVerifier(const ompl::base::SpaceInformationPtr &si, ScenePtr scene, double keypointStep)
    : si_(si),
      checker_(si, scene),
      keypointStep_(keypointStep > 0.0 ? keypointStep : 0.25 * defaultKeypointStep(*scene)),
      displacementPerDistance_(
          rigid_body::displacementPerUnitDistance(*si->getStateSpace(), scene->dimension(), scene->checkedLeverArm()))
{
}

ompl_ip::PathVerification ompl_ip::PathVerifier::verify(const ompl::geometric::PathGeometric &path) const
{
    PathVerification result;
    const std::size_t n = path.getStateCount();
    if (n == 0)
    {
        result.reason = "the path has no states";
        return result;
    }
    result.certified = true;
    // Checks one state; returns its clearance, or NaN when it is invalid (result says why).
    auto check = [&](const ompl::base::State *s, std::size_t segment)
    {
        ++result.statesChecked;
        const double clearance = checker_.clearance(s);
        result.minClearance = std::min(result.minClearance, clearance);
        if (!si_->satisfiesBounds(s))
            result.reason = "a state of segment " + std::to_string(segment) + " is out of bounds";
        else if (!(clearance > 0.0) || !checker_.isValid(s))
            result.reason = "a state of segment " + std::to_string(segment) + " is in collision";
        else
            return clearance;
        result.firstInvalidSegment = segment;
        result.certified = false;
        return std::nan("");
    };

    ompl::base::ScopedState<> state(si_);
    double clearance = check(path.getState(0), 0);
    if (std::isnan(clearance))
        return result;
    for (std::size_t i = 0; i + 1 < n; ++i)
    {
        const ompl::base::State *a = path.getState(i);
        const ompl::base::State *b = path.getState(i + 1);
        const double length = si_->distance(a, b);
        double travelled = 0.0;
        while (travelled < length)
        {
            if (clearance < keypointStep_)
                result.certified = false;
            travelled = std::min(length, travelled + std::max(clearance, keypointStep_) / displacementPerDistance_);
            if (travelled < length)
                si_->getStateSpace()->interpolate(a, b, travelled / length, state.get());
            clearance = check(travelled < length ? state.get() : b, i);
            if (std::isnan(clearance))
                return result;
        }
    }
    result.valid = true;
    return result;
}
