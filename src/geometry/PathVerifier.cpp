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
      dimension_(scene->dimension()),
      leverArm_(scene->checkedLeverArm()),
      stepsPerDistance_(scene->meshes().robot ? 16 : 1)
{
}

double ompl_ip::PathVerifier::displacement(const ompl::base::State *a, const ompl::base::State *b) const
{
    return rigid_body::displacementBound(rigid_body::stateToPose(a, dimension_), rigid_body::stateToPose(b, dimension_),
                                         leverArm_);
}

ompl_ip::PathVerification ompl_ip::PathVerifier::verify(const ompl::geometric::PathGeometric &path,
                                                        std::size_t firstSegment) const
{
    PathVerification result;
    const std::size_t n = path.getStateCount();
    if (n == 0)
    {
        result.reason = "the path has no states";
        return result;
    }
    result.certified = true;
    // Checks one state (with its clearance when \e measure); returns the clearance (+infinity when not measured),
    // or NaN when the state is invalid (result says why).
    auto check = [&](const ompl::base::State *s, std::size_t segment, bool measure)
    {
        ++result.statesChecked;
        const double clearance = measure ? checker_.clearance(s) : std::numeric_limits<double>::infinity();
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
    firstSegment = std::min(firstSegment, n - 1);
    double clearance = check(path.getState(firstSegment), firstSegment, true);
    if (std::isnan(clearance))
        return result;
    unsigned int unmeasured = 0;  // fine steps left before the next distance query
    for (std::size_t i = firstSegment; i + 1 < n; ++i)
    {
        const ompl::base::State *a = path.getState(i);
        const ompl::base::State *b = path.getState(i + 1);
        // Steps are measured in how far any point of the robot moves (displacement()).
        const double length = displacement(a, b);
        double travelled = 0.0;
        while (travelled < length)
        {
            double advance = keypointStep_;
            if (unmeasured == 0)
            {
                if (clearance < keypointStep_)
                    result.certified = false;
                if (clearance >= stepsPerDistance_ * keypointStep_ || stepsPerDistance_ == 1)
                    advance = std::max(clearance, keypointStep_);
                else
                {
                    result.certified = false;
                    unmeasured = stepsPerDistance_ - 1;
                }
            }
            else
                --unmeasured;
            result.lastValidFraction = length > 0.0 ? travelled / length : 0.0;
            travelled = std::min(length, travelled + advance);
            if (travelled < length)
                si_->getStateSpace()->interpolate(a, b, travelled / length, state.get());
            const bool vertex = travelled >= length;
            clearance = check(vertex ? b : state.get(), i, vertex || unmeasured == 0);
            if (std::isnan(clearance))
            {
                result.invalidFraction = length > 0.0 ? travelled / length : 1.0;
                return result;
            }
            if (vertex)
                unmeasured = 0;
        }
        result.lastValidFraction = 0.0;
    }
    result.valid = true;
    return result;
}
