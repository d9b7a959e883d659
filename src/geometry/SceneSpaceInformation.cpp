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
    switch (checking)
    {
        case MotionChecking::Automatic:
            return "auto";
        case MotionChecking::OmplDefault:
            return "ompl";
        case MotionChecking::Certified:
            return "certified";
        case MotionChecking::Continuous:
            return "continuous";
    }
    return "?";
}

ompl_ip::MotionChecking ompl_ip::parseMotionChecking(const std::string &name)
{
    if (name == "auto")
        return MotionChecking::Automatic;
    if (name == "ompl")
        return MotionChecking::OmplDefault;
    if (name == "certified" || name == "discrete")
        return MotionChecking::Certified;
    if (name == "continuous")
        return MotionChecking::Continuous;
    throw InputError("unknown motion checking \"" + name + "\" (auto, ompl, certified or continuous)");
}

ompl_ip::MotionChecking ompl_ip::resolveMotionChecking(const Scene &scene, MotionChecking checking)
{
    if (checking != MotionChecking::Automatic)
        return checking;
    return scene.meshes().robot ? MotionChecking::OmplDefault : MotionChecking::Certified;
}

ompl::base::SpaceInformationPtr ompl_ip::createSpaceInformation(const ScenePtr &scene, double keypointStep,
                                                                MotionChecking checking)
{
    ValiditySettings settings;
    settings.keypointStep = keypointStep;
    settings.motionChecking = checking;
    return createSpaceInformation(scene, settings);
}

ompl::base::SpaceInformationPtr ompl_ip::createSpaceInformation(const ScenePtr &scene, const ValiditySettings &settings)
{
    OMPL_IP_REQUIRE(scene != nullptr, "createSpaceInformation needs a scene");
    const MotionChecking checking = resolveMotionChecking(*scene, settings.motionChecking);
    const double keypointStep = settings.keypointStep > 0.0 ? settings.keypointStep : defaultKeypointStep(*scene);
    auto space = rigid_body::createStateSpace(scene->dimension(), scene->lowerBound(), scene->upperBound());
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    const double margin = checking == MotionChecking::Certified ? 0.5 * keypointStep : 0.0;
    si->setStateValidityChecker(std::make_shared<FclStateValidityChecker>(si, scene, margin, settings.containment));
    if (checking != MotionChecking::OmplDefault)
    {
        const double segment = motionCheckSegmentLength(*scene, *space, keypointStep);
        si->setStateValidityCheckingResolution(std::min(1.0, segment / space->getMaximumExtent()));
    }
    if (checking == MotionChecking::Continuous)
        si->setMotionValidator(std::make_shared<ContinuousMotionValidator>(si.get()));
    si->setup();
    return si;
}
