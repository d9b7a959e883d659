#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/geometry/ContinuousMotionValidator.h"
#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>

double ompl_ip::defaultKeypointStep(const Scene &scene)
{
    return 0.25 * scene.robot().minRadius();
}

double ompl_ip::motionCheckSegmentLength(const Scene &scene, const ompl::base::StateSpace &space, double keypointStep)
{
    OMPL_IP_REQUIRE(keypointStep > 0.0, "The keypoint step between motion checks must be positive");
    return keypointStep / rigid_body::displacementPerUnitDistance(space, scene.dimension(), scene.checkedLeverArm());
}

const char *ompl_ip::motionCheckingName(MotionChecking checking)
{
    return checking == MotionChecking::Continuous ? "continuous" : "discrete";
}

ompl_ip::MotionChecking ompl_ip::parseMotionChecking(const std::string &name)
{
    if (name == "discrete")
        return MotionChecking::Discrete;
    if (name == "continuous")
        return MotionChecking::Continuous;
    throw InputError("unknown motion checking \"" + name + "\" (discrete or continuous)");
}

ompl::base::SpaceInformationPtr ompl_ip::createSpaceInformation(const ScenePtr &scene, double keypointStep,
                                                                MotionChecking checking)
{
    OMPL_IP_REQUIRE(scene != nullptr, "createSpaceInformation needs a scene");
    if (keypointStep <= 0.0)
        keypointStep = defaultKeypointStep(*scene);
    auto space = rigid_body::createStateSpace(scene->dimension(), scene->lowerBound(), scene->upperBound());
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<FclStateValidityChecker>(si, scene, 0.5 * keypointStep));
    const double segment = motionCheckSegmentLength(*scene, *space, keypointStep);
    si->setStateValidityCheckingResolution(std::min(1.0, segment / space->getMaximumExtent()));
    if (checking == MotionChecking::Continuous)
        si->setMotionValidator(std::make_shared<ContinuousMotionValidator>(si.get()));
    si->setup();
    return si;
}
