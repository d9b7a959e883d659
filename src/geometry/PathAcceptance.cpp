#include "ompl_ip/geometry/PathAcceptance.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace ob = ompl::base;
namespace og = ompl::geometric;

ompl_ip::PathAcceptance::PathAcceptance(const ob::SpaceInformationPtr &si, ScenePtr scene)
    : si_(si),
      ours_(dynamic_cast<const FclStateValidityChecker *>(si->getStateValidityChecker().get())),
      verifier_(si, std::move(scene))
{
}

void ompl_ip::PathAcceptance::stateAlong(const og::PathGeometric &path, std::size_t index, double fraction,
                                         ob::State *out) const
{
    if (index + 1 >= path.getStateCount())
        si_->copyState(out, path.getState(std::min(index, path.getStateCount() - 1)));
    else
        si_->getStateSpace()->interpolate(path.getState(index), path.getState(index + 1), fraction, out);
}

bool ompl_ip::PathAcceptance::modelAccepts(const og::PathGeometric &path) const
{
    return verifier_.verify(path).valid;
}

double ompl_ip::PathAcceptance::modelClearance(const ob::State *state) const
{
    return verifier_.checker().clearance(state);
}

ompl_ip::PathCheck ompl_ip::PathAcceptance::check(const og::PathGeometric &path, std::size_t firstSegment) const
{
    PathCheck result;
    const std::size_t n = path.getStateCount();
    if (n == 0)
    {
        result.reason = "the path has no states";
        return result;
    }
    const std::size_t first = std::min(firstSegment, n - 1);
    // The SpaceInformation's checks, in path order; lastVertex is the last vertex up to which they passed.
    std::optional<std::size_t> lastVertex = n - 1;
    result.accepted = true;
    result.defect = PathCheck::Defect::NONE;
    auto reject = [&](PathCheck::Defect defect, std::size_t index, const std::string &reason)
    {
        result.accepted = false;
        result.defect = defect;
        result.index = index;
        result.reason = reason;
    };
    if (!si_->isValid(path.getState(first)))
    {
        reject(PathCheck::Defect::STATE, first,
               "the SpaceInformation's validity checker rejects state " + std::to_string(first));
        lastVertex.reset();
    }
    else
        for (std::size_t i = first; i + 1 < n; ++i)
        {
            const ob::State *a = path.getState(i), *b = path.getState(i + 1);
            if (si_->checkMotion(a, b))
                continue;
            if (!si_->isValid(b))
            {
                reject(PathCheck::Defect::STATE, i + 1,
                       "the SpaceInformation's validity checker rejects state " + std::to_string(i + 1));
                lastVertex = i;
                break;
            }
            ob::ScopedState<> last(si_);
            std::pair<ob::State *, double> lastValid(last.get(), 0.0);
            si_->checkMotion(a, b, lastValid);
            const unsigned int segments = std::max(1u, si_->getStateSpace()->validSegmentCount(a, b));
            reject(PathCheck::Defect::MOTION, i,
                   "the SpaceInformation's motion validator rejects segment " + std::to_string(i));
            result.lastValidFraction = std::clamp(lastValid.second, 0.0, 1.0);
            result.invalidFraction = std::min(1.0, result.lastValidFraction + 1.0 / segments);
            lastVertex = i;
            break;
        }

    // The independent check, where the SpaceInformation's checks passed: up to their first defect, so that a defect
    // it finds before that one comes first.
    if (ours_ && lastVertex && *lastVertex >= first)
    {
        og::PathGeometric prefix(si_);
        const og::PathGeometric *checked = &path;
        if (*lastVertex + 1 < n)
        {
            for (std::size_t i = 0; i <= *lastVertex; ++i)
                prefix.append(path.getState(i));
            checked = &prefix;
        }
        result.verification = verifier_.verify(*checked, first);
        const PathVerification &v = result.verification;
        if (!v.valid)
        {
            reject(PathCheck::Defect::INDEPENDENT, v.firstInvalidSegment, "the independent check: " + v.reason);
            result.lastValidFraction = v.lastValidFraction;
            result.invalidFraction = v.invalidFraction;
        }
    }
    return result;
}

void ompl_ip::requireSceneSpace(const ob::SpaceInformation &si, const Scene &scene, const std::string &who)
{
    const ob::StateSpacePtr &space = si.getStateSpace();
    const bool planar = scene.dimension() == 2;
    const int type = planar ? ob::STATE_SPACE_SE2 : ob::STATE_SPACE_SE3;
    if (!space || space->getType() != type)
        throw Exception(who + ": the scene is " + (planar ? "planar" : "spatial") + ", so the state space must be " +
                        (planar ? "an ompl::base::SE2StateSpace" : "an ompl::base::SE3StateSpace") + ", not " +
                        (space ? "the state space \"" + space->getName() + "\"" : std::string("none")));
    const ob::RealVectorBounds &bounds =
        planar ? space->as<ob::SE2StateSpace>()->getBounds() : space->as<ob::SE3StateSpace>()->getBounds();
    const double extent = (scene.upperBound() - scene.lowerBound()).head(scene.dimension()).maxCoeff();
    const double tolerance = 1e-9 * std::max(1.0, extent);
    const char *axes = "xyz";
    for (unsigned int i = 0; i < scene.dimension(); ++i)
        if (!(std::abs(bounds.low[i] - scene.lowerBound()[i]) <= tolerance &&
              std::abs(bounds.high[i] - scene.upperBound()[i]) <= tolerance))
        {
            std::ostringstream message;
            message << who << ": the state space's bounds along " << axes[i] << ", [" << bounds.low[i] << ", "
                    << bounds.high[i] << "], are not the scene's, [" << scene.lowerBound()[i] << ", "
                    << scene.upperBound()[i] << "]: give the scene the bounds of the space";
            throw Exception(message.str());
        }
}
