// The parameters of InteriorPoint: every setter checks its value (ParameterValue) and throws InputError naming the
// parameter, so that a bad value given by name (PlannerRegistry, the cfg's [planner] section) loses nothing.

#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/util/Exception.h"
#include "ompl_ip/util/ParameterValue.h"

#include <algorithm>
#include <cmath>

using ompl_ip::parameter_value::atLeastOne;
using ompl_ip::parameter_value::nonNegative;
using ompl_ip::parameter_value::positive;

void ompl_ip::InteriorPoint::setTimeSteps(unsigned int steps)
{
    OMPL_IP_REQUIRE(steps >= 2, "InteriorPoint needs at least 2 time steps");
    timeSteps_ = steps;
    maxTimeSteps_ = std::max(maxTimeSteps_, steps);
}

void ompl_ip::InteriorPoint::setMaxTimeSteps(unsigned int steps)
{
    OMPL_IP_REQUIRE(steps >= 2, "InteriorPoint needs at least 2 time steps");
    maxTimeSteps_ = steps;
}

void ompl_ip::InteriorPoint::setAccelerationWeight(double w)
{
    settings_.accelerationWeight = nonNegative("acceleration_weight", w);
}

void ompl_ip::InteriorPoint::setVelocityWeight(double w)
{
    settings_.velocityWeight = nonNegative("velocity_weight", w);
}

void ompl_ip::InteriorPoint::setPosturalWeight(double w)
{
    settings_.posturalWeight = nonNegative("postural_weight", w);
}

void ompl_ip::InteriorPoint::setMargin(double margin)
{
    settings_.margin = nonNegative("margin", margin);
}

void ompl_ip::InteriorPoint::setSoftminTemperature(double temperature)
{
    settings_.softminTemperature = positive("softmin_temperature", temperature);
}

void ompl_ip::InteriorPoint::setTolerance(double tolerance)
{
    ipopt_.tolerance = positive("tolerance", tolerance);
}

void ompl_ip::InteriorPoint::setStallIterations(int iterations)
{
    ipopt_.stallIterations = atLeastOne("stall_iterations", iterations);
}

void ompl_ip::InteriorPoint::setStallTolerance(double tolerance)
{
    ipopt_.stallTolerance = nonNegative("stall_tolerance", tolerance);
}

void ompl_ip::InteriorPoint::setTrustRegionSettings(const TrustRegionSettings &settings)
{
    atLeastOne("round_iterations", settings.roundIterations);
    atLeastOne("cold_round_iterations", settings.coldRoundIterations);
    positive("warm_mu", settings.warmMuInit);
    ompl_ip::parameter_value::inRange("warm_push", positive("warm_push", settings.warmPush), 0.0, 0.5, true);
    ompl_ip::parameter_value::inRange("interior_fraction", settings.interiorFraction, 0.0, 1.0);
    if (settings.edgeIterations < 0)
        throw InputError("InteriorPoint: edge_iterations must be at least 0, not " +
                         std::to_string(settings.edgeIterations));
    positive("inner_tolerance", settings.innerTolerance);
    nonNegative("trust_region", settings.radius);
    trustRegion_ = settings;
}

void ompl_ip::InteriorPoint::setMuStrategy(const std::string &strategy)
{
    OMPL_IP_REQUIRE(strategy == "adaptive" || strategy == "monotone",
                    "mu_strategy is adaptive or monotone, not " + strategy);
    ipopt_.muStrategy = strategy;
}

void ompl_ip::InteriorPoint::setMaxIterations(unsigned int iterations)
{
    OMPL_IP_REQUIRE(iterations >= 1, "max_iterations must be >= 1");
    ipopt_.maxIterations = static_cast<int>(iterations);
}

void ompl_ip::InteriorPoint::setHessianMode(const std::string &mode)
{
    OMPL_IP_REQUIRE(mode == "gauss_newton" || mode == "limited_memory",
                    "hessian_mode is gauss_newton or limited_memory, not " + mode);
    ipopt_.limitedMemory = mode == "limited_memory";
}

void ompl_ip::InteriorPoint::setInitialCandidates(unsigned int candidates)
{
    OMPL_IP_REQUIRE(candidates >= 1, "initial_candidates must be at least 1, not " + std::to_string(candidates));
    initialCandidates_ = candidates;
}

void ompl_ip::InteriorPoint::setPerturbation(double perturbation)
{
    perturbation_ = nonNegative("perturbation", perturbation);
}

void ompl_ip::InteriorPoint::setRandomSeed(unsigned long seed)
{
    randomSeed_ = seed;
    rng_.reset();
}

void ompl_ip::InteriorPoint::setAttractor(const std::string &attractor)
{
    settings_.attractor = attractorFromString(attractor);
}

void ompl_ip::InteriorPoint::setInitialization(const std::string &initialization)
{
    if (initialization == "straight")
        initialization_ = Initialization::STRAIGHT;
    else if (initialization == "stationary")
        initialization_ = Initialization::STATIONARY;
    else if (initialization == "flow")
        initialization_ = Initialization::FLOW;
    else
        throw InputError("InteriorPoint: unknown initialization '" + initialization +
                         "' (straight, stationary or flow)");
}

std::string ompl_ip::InteriorPoint::getInitialization() const
{
    switch (initialization_)
    {
        case Initialization::STATIONARY:
            return "stationary";
        case Initialization::FLOW:
            return "flow";
        case Initialization::STRAIGHT:
            break;
    }
    return "straight";
}

void ompl_ip::InteriorPoint::setTrustRegion(double radius)
{
    trustRegion_.radius = nonNegative("trust_region", radius);
}

void ompl_ip::InteriorPoint::setGeodesicWeight(double w)
{
    settings_.geodesicWeight = nonNegative("geodesic_weight", w);
}

void ompl_ip::InteriorPoint::setFlowWeight(double w)
{
    settings_.flowWeight = nonNegative("flow_weight", w);
}

void ompl_ip::InteriorPoint::setHeatResolution(unsigned int resolution)
{
    OMPL_IP_REQUIRE(resolution == 0 || resolution >= 4, "heat_resolution must be 0 (automatic) or >= 4");
    if (resolution == heatResolution_)
        return;  // the heat method and the field set up for it stay (SeededInteriorPoint sets every parameter again)
    heatResolution_ = resolution;
    heat_.reset();
    field_.reset();
}

void ompl_ip::InteriorPoint::setHeatInflation(double fraction)
{
    const double inflation = nonNegative("heat_inflation", fraction);
    if (inflation == heatInflation_)
        return;  // as setHeatResolution()
    heatInflation_ = inflation;
    heat_.reset();
    field_.reset();
}

void ompl_ip::InteriorPoint::setCollisionModel(const std::string &model)
{
    if (model != "spheres" && model != "mesh" && model != "auto")
        throw InputError("InteriorPoint: unknown collision_model '" + model + "' (spheres, mesh or auto)");
    collisionModel_ = model;  // the mesh's clearance, when built, serves every model
}

void ompl_ip::InteriorPoint::setGeometryLengthScale(double rho)
{
    settings_.geometryLengthScale = positive("geometry_length_scale", rho);
}

void ompl_ip::InteriorPoint::setMeshPatches(unsigned int patches)
{
    if (patches < 1)
        throw InputError("InteriorPoint: mesh_patches must be at least 1, not " + std::to_string(patches));
    meshPatches_ = patches;
    meshClearance_.reset();
}

void ompl_ip::InteriorPoint::setPreset(const std::string &preset)
{
    OMPL_IP_REQUIRE(preset == "auto" || preset == "plane" || preset == "space" || preset == "paper",
                    "preset is auto, plane, space or paper, not '" + preset + "'");
    preset_ = preset;
    const bool plane =
        preset == "plane" || (preset != "space" && si_->getStateSpace()->getType() == ompl::base::STATE_SPACE_SE2);
    // A row per obstacle holds bodies between opposite walls; trust-region rounds keep Newton steps where the
    // linearized constraints hold; swept rows keep the margin over the keypoints' whole motion between steps, so
    // no converged path passes through a wall thinner than a step and no solve is repeated with twice the steps.
    settings_.collisionPerObstacle = true;
    settings_.collisionSampling = CollisionSampling::SWEPT;
    // In the plane the softmin's curvature in the Hessian keeps a turning body's rows accurate over a larger
    // region, so the first region is half as large again and the rounds end sooner; in SE(3) the same settings
    // send wall_hole_L's rounds wandering, so they stay off there.
    settings_.constraintCurvature = plane;
    trustRegion_.radius = plane ? 0.3 : 0.2;
    trustRegion_.coldRoundIterations = plane ? 8 : TrustRegionSettings().coldRoundIterations;
    ipopt_.stallIterations = plane ? 3 : IpoptOptions().stallIterations;
    if (preset == "paper")
    {
        // The paper's formulation: one softmin row per step and midpoint over every pair, one Ipopt solve.
        settings_.collisionPerObstacle = false;
        settings_.collisionSampling = CollisionSampling::MIDPOINTS;
        trustRegion_.radius = 0.0;
    }
}

const std::map<std::string, std::string> &ompl_ip::InteriorPoint::retiredParameters()
{
    static const std::map<std::string, std::string> retired = []
    {
        std::map<std::string, std::string> ways = {
            {"acceleration_weight", "setAccelerationWeight()"},
            {"velocity_weight", "setVelocityWeight()"},
            {"postural_weight", "setPosturalWeight()"},
            {"softmin_temperature", "setSoftminTemperature()"},
            {"collision_midpoints", "setCollisionSampling(\"midpoints\") (the paper's preset samples midpoints)"},
            {"collision_sampling", "setCollisionSampling() (the preset sets it)"},
            {"constraint_curvature", "setConstraintCurvature() (the preset sets it)"},
            {"max_step", "setMaxStep()"},
            {"collision_per_obstacle", "setCollisionPerObstacle() (the preset sets it)"},
            {"trust_region", "setTrustRegion(), or preset=paper for one solve without regions"},
            {"mu_strategy", "setMuStrategy()"},
            {"stall_iterations", "setStallIterations() (the preset sets it)"},
            {"stall_tolerance", "setStallTolerance()"},
            {"hessian_mode", "setHessianMode()"},
            {"orientation_search", "setOrientationSearch()"},
            {"perturbation", "setPerturbation()"},
            {"attractor", "setAttractor(), or preset=paper for the paper's formulation"},
            {"geodesic_weight", "setGeodesicWeight()"},
            {"flow_weight", "setFlowWeight()"},
            {"heat_inflation", "setHeatInflation()"},
            {"geometry_length_scale", "setGeometryLengthScale()"}};
        for (const char *field : {"round_iterations", "cold_round_iterations", "warm_mu", "warm_push",
                                  "interior_fraction", "edge_iterations", "warm_start", "inner_tolerance"})
            ways.emplace(field, "setTrustRegionSettings() (a TrustRegionSettings field)");
        return ways;
    }();
    return retired;
}

const std::vector<ompl_ip::InteriorPoint::ParameterDoc> &ompl_ip::InteriorPoint::parameterDocs()
{
    static const std::vector<ParameterDoc> docs = {
        {"preset", "auto", "",
         "the settings groups not tuned per problem: `auto` (the state space's), `plane`, `space`, `paper` (the "
         "paper's formulation, for the ablation)"},
        {"time_steps", "50", "steps", "T, the steps of the trajectory"},
        {"max_time_steps", "200", "steps", "the largest T a refinement may double to"},
        {"margin", "0.01", "robot sizes", "the clearance every step and midpoint keeps"},
        {"collision_model", "auto", "",
         "`spheres` (the sphere cover on the world's distance grid), `mesh` (the robot mesh's patches, FCL's signed "
         "distance linearized at its witnesses), `auto` (`mesh` to refine a spatial path the cover penetrates)"},
        {"mesh_patches", "8", "patches", "the mesh model's patches of nearby triangles, one contact each per step"},
        {"initialization", "flow", "",
         "the first trajectory: `flow` (along the geodesic field), `straight`, `stationary`"},
        {"heat_resolution", "0", "nodes", "the heat method's grid along the longest side (0: automatic)"},
        {"restarts", "1000", "solves", "solves after the first, from other routes or perturbed starts"},
        {"random_seed", "0", "", "the restarts' seed (0: OMPL's)"},
        {"anytime", "0", "", "1: keep restarting after a solution, keeping the cheapest"},
        {"tolerance", "0.001", "", "Ipopt's convergence tolerance (the constraints are held to 1e-4)"},
        {"max_iterations", "300", "iterations", "Ipopt's iterations per solve"},
        {"print_level", "0", "", "Ipopt's print level (0: silent)"}};
    return docs;
}

std::string ompl_ip::InteriorPoint::parameterTable()
{
    std::string table = "| parameter | default | unit | meaning |\n|---|---|---|---|\n";
    for (const ParameterDoc &doc : parameterDocs())
        table +=
            std::string("| `") + doc.name + "` | " + doc.defaultValue + " | " + doc.unit + " | " + doc.meaning + " |\n";
    return table;
}

void ompl_ip::InteriorPoint::copyConfiguration(const InteriorPoint &other)
{
    if (&other == this)
        return;
    settings_ = other.settings_;
    ipopt_ = other.ipopt_;
    trustRegion_ = other.trustRegion_;
    timeSteps_ = other.timeSteps_;
    maxTimeSteps_ = other.maxTimeSteps_;
    restarts_ = other.restarts_;
    orientationSearch_ = other.orientationSearch_;
    initialCandidates_ = other.initialCandidates_;
    routeAlternatives_ = other.routeAlternatives_;
    perturbation_ = other.perturbation_;
    randomSeed_ = other.randomSeed_;
    anytime_ = other.anytime_;
    initialization_ = other.initialization_;
    preset_ = other.preset_;
    setHeatResolution(other.heatResolution_);  // the setters keep the heat method and its field where unchanged
    setHeatInflation(other.heatInflation_);
    collisionModel_ = other.collisionModel_;
    meshPatches_ = other.meshPatches_;
    meshClearance_ = other.scene_ == scene_ ? other.meshClearance_ : nullptr;
}
