#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/geodesic/GeodesicFieldCache.h"
#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geodesic/HeatMethodDistance.h"
#include "ompl_ip/planners/KeypointGoal.h"
#include "ompl_ip/planners/PathPlannerData.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <optional>

namespace ob = ompl::base;
namespace og = ompl::geometric;

ompl_ip::InteriorPoint::InteriorPoint(const ob::SpaceInformationPtr &si, ScenePtr scene)
    : ob::Planner(si, "InteriorPoint"), scene_(std::move(scene))
{
    if (scene_)
        requireSceneSpace(*si, *scene_, getName());
    specs_.approximateSolutions = true;
    specs_.optimizingPaths = false;
    specs_.directed = true;
    // The best condition of the ablation study (benchmarks/README.md, Table III): the geodesic attractor, and
    // with the structure below the geodesic term no longer helps (it only slows).
    settings_.attractor = Attractor::GEODESIC;
    settings_.geodesicWeight = 0.0;
    // The best condition of the ablation study (benchmarks/README.md, Table III): the geodesic attractor, and with
    // the collision rows of the presets the geodesic term no longer helps (it only slows).
    settings_.attractor = Attractor::GEODESIC;
    settings_.geodesicWeight = 0.0;
    setPreset("auto");

    // What a user tunes; every other setting has a C++ setter and comes from the preset (setPreset()).
    using P = InteriorPoint;
    declareParam<std::string>("preset", this, &P::setPreset, &P::getPreset, "auto,plane,space,paper");
    declareParam<unsigned int>("time_steps", this, &P::setTimeSteps, &P::getTimeSteps, "4:1:400");
    declareParam<unsigned int>("max_time_steps", this, &P::setMaxTimeSteps, &P::getMaxTimeSteps, "4:1:1000");
    declareParam<double>("margin", this, &P::setMargin, &P::getMargin, "0.:0.005:0.1");
    declareParam<std::string>("collision_model", this, &P::setCollisionModel, &P::getCollisionModel,
                              "auto,spheres,mesh");
    declareParam<unsigned int>("mesh_patches", this, &P::setMeshPatches, &P::getMeshPatches, "1:1:64");
    declareParam<std::string>("initialization", this, &P::setInitialization, &P::getInitialization,
                              "straight,stationary,flow");
    declareParam<unsigned int>("heat_resolution", this, &P::setHeatResolution, &P::getHeatResolution, "0:10:200");
    declareParam<unsigned int>("restarts", this, &P::setRestarts, &P::getRestarts, "0:1:10000");
    declareParam<unsigned long>("random_seed", this, &P::setRandomSeed, &P::getRandomSeed, "0:1:1000000");
    declareParam<bool>("anytime", this, &P::setAnytime, &P::getAnytime, "0,1");
    declareParam<double>("tolerance", this, &P::setTolerance, &P::getTolerance, "1e-8:1e-5:1e-2");
    declareParam<unsigned int>("max_iterations", this, &P::setMaxIterations, &P::getMaxIterations, "1:10:3000");
    declareParam<int>("print_level", this, &P::setPrintLevel, &P::getPrintLevel, "0:1:12");

    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
    addPlannerProgressProperty("rounds INTEGER", [this] { return std::to_string(rounds_.load()); });
    addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(bestCost_.load()); });
    addPlannerProgressProperty("constraint violation REAL",
                               [this] { return std::to_string(constraintViolation_.load()); });
}

ompl_ip::InteriorPoint::~InteriorPoint() = default;

double ompl_ip::InteriorPoint::lengthUnit() const
{
    return scene_ ? std::max(2.0 * scene_->robot().boundingRadius(), 1e-9) : 1.0;
}

ompl_ip::MotionProblemSettings ompl_ip::InteriorPoint::scaledSettings() const
{
    MotionProblemSettings settings = settings_;
    const double unit = lengthUnit();
    settings.margin *= unit;
    if (settings.maxStep > 0.0)
        settings.maxStep *= unit;
    settings.geometryLengthScale *= unit;
    settings.softminTemperature /= unit;
    // The residuals of every cost are lengths (rotations through the lever arm): weights per squared robot size
    // keep the objective, and Ipopt's tolerances on it, independent of the problem's unit.
    const double perArea = 1.0 / (unit * unit);
    settings.accelerationWeight *= perArea;
    settings.velocityWeight *= perArea;
    settings.posturalWeight *= perArea;
    settings.geodesicWeight *= perArea;
    settings.flowWeight *= perArea;
    return settings;
}

ompl_ip::TrustRegionSettings ompl_ip::InteriorPoint::scaledTrustRegion() const
{
    TrustRegionSettings scaled = trustRegion_;
    scaled.radius *= lengthUnit();
    return scaled;
}

bool ompl_ip::InteriorPoint::needsGeodesicField() const
{
    return settings_.attractor == Attractor::GEODESIC || settings_.flowWeight > 0.0 ||
           initialization_ == Initialization::FLOW;
}

void ompl_ip::InteriorPoint::buildHeatMethod()
{
    if (!heat_)
    {
        HeatMethodSettings settings = heatSettings_;
        settings.inflation = heatInflation_ * scene_->robot().minRadius();
        settings.resolution = heatResolution_ > 0
                                  ? static_cast<int>(heatResolution_)
                                  : HeatMethodDistance::passageResolution(*scene_, settings.inflation,
                                                                          scene_->dimension() == 2 ? 100 : 64,
                                                                          scene_->dimension() == 2 ? 400 : 64);
        heat_ = GeodesicFieldCache::heatMethod(scene_, settings);
    }
}

ompl_ip::GeodesicFieldPtr ompl_ip::InteriorPoint::geodesicField(const Eigen::Vector3d &target,
                                                                const std::function<bool()> &interrupted)
{
    if (field_ && (field_->goal() - target).norm() < 1e-12)
        return field_;
    buildHeatMethod();
    field_ = GeodesicFieldCache::field(heat_, target, interrupted);
    return field_;
}

void ompl_ip::InteriorPoint::setInitialPath(const og::PathGeometric &path)
{
    OMPL_IP_REQUIRE(path.getStateCount() >= 2, "An initial path needs at least two states");
    initialPath_ = path;
}

void ompl_ip::InteriorPoint::setup()
{
    ob::Planner::setup();
    if (!scene_)
    {
        auto checker = std::dynamic_pointer_cast<FclStateValidityChecker>(si_->getStateValidityChecker());
        if (!checker)
            throw Exception(getName() +
                            ": the SpaceInformation must come from ompl_ip::createSpaceInformation(), or "
                            "the scene be given to the constructor");
        scene_ = checker->scene();
    }
    requireSceneSpace(*si_, *scene_, getName());
    if (!acceptance_ || acceptance_->spaceInformation() != si_)
        acceptance_ = std::make_unique<PathAcceptance>(si_, scene_);
    if (collisionModel_ != "spheres" && scene_->meshes().robot && !meshClearance_)
        meshClearance_ = std::make_shared<MeshClearance>(scene_, meshPatches_);
    // The goal-independent part of the geodesic field (grid, operators, factorizations) belongs to setup, as
    // OMPL's planners do their precomputation there; solve() only solves for the goal, within its time.
    if (needsGeodesicField())
    {
        try
        {
            buildHeatMethod();
            // The field to the problem's goal too, when the goal is known already (a GoalState or KeypointGoal):
            // solve() then only checks that the goal is the same.
            if (const std::optional<Eigen::Vector3d> target = knownGoalTarget())
                geodesicField(*target);
        }
        catch (const ompl::Exception &e)  // solve() tries again and reports it as an invalid goal
        {
            OMPL_ERROR("%s: no geodesic field in setup (solve() tries again): %s", getName().c_str(), e.what());
        }
    }
}

std::optional<Eigen::Vector3d> ompl_ip::InteriorPoint::knownGoalTarget() const
{
    if (!pdef_ || !pdef_->getGoal())
        return std::nullopt;
    const ob::Goal *g = pdef_->getGoal().get();
    if (const auto *keypoint = dynamic_cast<const KeypointGoal *>(g))
        return keypoint->target();
    const auto *state = dynamic_cast<const ob::GoalState *>(g);
    if (!state || !state->getState() || !si_->satisfiesBounds(state->getState()))
        return std::nullopt;
    const Eigen::Vector3d &effector = scene_->robot().keypoints()[scene_->robot().endEffector()].position;
    return Eigen::Vector3d(rigid_body::stateToPose(state->getState(), scene_->dimension()) * effector);
}

void ompl_ip::InteriorPoint::clear()
{
    ob::Planner::clear();
    bestPath_.reset();
    lastPath_.reset();
    lastPathValid_ = lastPathReached_ = false;
    lastResult_ = OptimizationResult();
    solves_ = 0;
    rounds_ = 0;
    iterations_ = 0;
    bestCost_ = std::numeric_limits<double>::infinity();
    constraintViolation_ = std::numeric_limits<double>::infinity();
}

void ompl_ip::InteriorPoint::getPlannerData(ob::PlannerData &data) const
{
    ob::Planner::getPlannerData(data);
    if (bestPath_)
        addPathToPlannerData(*bestPath_, data);
}
