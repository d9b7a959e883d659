#include "ompl_ip/geometry/PathVerifier.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"

#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <cmath>

ompl_ip::PathVerifier::PathVerifier(const ompl::base::SpaceInformationPtr &si, ScenePtr scene, double keypointStep)
    : si_(si),
      checker_(si, scene),
      keypointStep_(keypointStep > 0.0 ? keypointStep : 0.25 * defaultKeypointStep(*scene)),
      segmentLength_(motionCheckSegmentLength(*scene, *si->getStateSpace(), keypointStep_))
{
}

ompl_ip::PathVerification ompl_ip::PathVerifier::verify(const ompl::geometric::PathGeometric &path,
                                                        bool computeClearance) const
{
    PathVerification result;
    const std::size_t n = path.getStateCount();
    if (n == 0)
    {
        result.reason = "the path has no states";
        return result;
    }
    ompl::base::ScopedState<> state(si_);
    auto check = [&](const ompl::base::State *s, std::size_t segment)
    {
        ++result.statesChecked;
        if (computeClearance)
            result.minClearance = std::min(result.minClearance, checker_.clearance(s));
        if (!si_->satisfiesBounds(s))
        {
            result.reason = "a state of segment " + std::to_string(segment) + " is out of bounds";
            return false;
        }
        if (!checker_.isValid(s))
        {
            result.reason = "a state of segment " + std::to_string(segment) + " is in collision";
            return false;
        }
        return true;
    };

    if (!check(path.getState(0), 0))
        return result;
    for (std::size_t i = 0; i + 1 < n; ++i)
    {
        const ompl::base::State *a = path.getState(i);
        const ompl::base::State *b = path.getState(i + 1);
        const auto steps = static_cast<std::size_t>(std::ceil(si_->distance(a, b) / segmentLength_));
        for (std::size_t j = 1; j < steps; ++j)
        {
            si_->getStateSpace()->interpolate(a, b, static_cast<double>(j) / steps, state.get());
            if (!check(state.get(), i))
            {
                result.firstInvalidSegment = i;
                return result;
            }
        }
        if (!check(b, i))
        {
            result.firstInvalidSegment = i;
            return result;
        }
    }
    result.valid = true;
    return result;
}
