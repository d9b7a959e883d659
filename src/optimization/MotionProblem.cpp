#include "ompl_ip/optimization/MotionProblem.h"
#include "ompl_ip/optimization/constraints/CollisionConstraint.h"
#include "ompl_ip/optimization/constraints/MeshClearanceConstraint.h"
#include "ompl_ip/optimization/constraints/GeodesicGoalConstraint.h"
#include "ompl_ip/optimization/constraints/NaturalGoalConstraint.h"
#include "ompl_ip/optimization/constraints/GoalPoseConstraint.h"
#include "ompl_ip/optimization/constraints/KeypointPositionConstraint.h"
#include "ompl_ip/optimization/constraints/StepBoundConstraint.h"
#include "ompl_ip/optimization/costs/CliqueCost.h"
#include "ompl_ip/optimization/costs/FlowAgreementCost.h"
#include "ompl_ip/optimization/costs/GeodesicTermCost.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    /** The collision rows of \e settings (the sphere cover's, or the mesh's where settings.meshClearance is set),
        those of the obstacles within settings.collisionReach; null when there are none. */
    ompl_ip::ConstraintTermPtr collisionRows(const ompl_ip::ScenePtr &scene,
                                             const ompl_ip::MotionProblemSettings &settings,
                                             const ompl_ip::TrajectoryEvaluation &evaluation)
    {
        using namespace ompl_ip;
        if (!scene->hasObstacles())
            return nullptr;
        // Obstacles farther from every keypoint than its reach plus the margin cannot become active.
        const double margin = settings.stepMargins.empty()
                                  ? settings.margin
                                  : *std::max_element(settings.stepMargins.begin(), settings.stepMargins.end());
        const double reach = settings.collisionReach + margin;
        ConstraintTermPtr rows;
        if (settings.meshClearance)
        {
            // The robot's real geometry, at the steps and halfway between them (MeshClearanceConstraint).
            const bool halfway = settings.collisionSampling != CollisionSampling::STEPS;
            rows = std::make_shared<MeshClearanceConstraint>(
                settings.meshClearance, evaluation,
                settings.meshWitnesses
                    ? *settings.meshWitnesses
                    : MeshClearanceConstraint::witnesses(*settings.meshClearance, evaluation, halfway),
                settings.margin, reach, halfway, settings.stepMargins);
        }
        else
            rows = std::make_shared<CollisionConstraint>(scene, evaluation, settings.margin,
                                                         settings.softminTemperature, settings.collisionSampling,
                                                         settings.constraintCurvature, settings.collisionPerObstacle,
                                                         reach, std::vector<bool>{}, settings.stepMargins);
        return rows->rowCount() > 0 ? rows : nullptr;
    }

    /** The goal: the full pose (Euclidean), or the attractor on the end effector plus the goal orientation.
        \e geometry: the workspace geometry map (the natural attractor's). */
    void addGoal(ompl_ip::TrajectoryNlp &nlp, const ompl_ip::ScenePtr &scene,
                 const ompl_ip::MotionProblemSettings &settings, const ompl_ip::MotionGoal &goal,
                 const ompl_ip::TrajectoryEvaluation &evaluation,
                 const std::shared_ptr<const ompl_ip::WorkspaceGeometryMap> &geometry)
    {
        using namespace ompl_ip;
        const unsigned int endEffector = scene->robot().endEffector();
        const Eigen::Vector3d target =
            goal.type == MotionGoal::Type::POSE
                ? Eigen::Vector3d(goal.pose * scene->robot().keypoints()[endEffector].position)
                : goal.point;
        if (goal.type == MotionGoal::Type::POSE)
            nlp.addConstraint(std::make_shared<GoalPoseConstraint>(evaluation, goal.pose, goal.angle,
                                                                   settings.attractor != Attractor::EUCLIDEAN));
        switch (settings.attractor)
        {
            case Attractor::EUCLIDEAN:
                if (goal.type == MotionGoal::Type::KEYPOINT)
                    nlp.addConstraint(std::make_shared<KeypointPositionConstraint>(evaluation, endEffector, target));
                break;
            case Attractor::NATURAL:
                nlp.addConstraint(std::make_shared<NaturalGoalConstraint>(evaluation, geometry, endEffector, target));
                break;
            case Attractor::GEODESIC:
            {
                OMPL_IP_REQUIRE(settings.field != nullptr, "The geodesic attractor needs a geodesic field");
                OMPL_IP_REQUIRE((settings.field->goal() - target).norm() < 1e-9,
                                "The geodesic field must be computed for the end effector's goal");
                const double h = settings.field->spacing();
                nlp.addConstraint(std::make_shared<GeodesicGoalConstraint>(evaluation, settings.field, endEffector,
                                                                           GeodesicField::kStreamlineFinish * h,
                                                                           2.0 * GeodesicField::kStreamlineFinish * h));
                break;
            }
        }
    }
}  // namespace

std::unique_ptr<ompl_ip::TrajectoryNlp> ompl_ip::buildMotionProblem(const ScenePtr &scene, const Trajectory &initial,
                                                                    const MotionProblemSettings &settings,
                                                                    const MotionGoal &goal)
{
    const unsigned int n = initial.configurationSize(), d = scene->dimension();
    const double inf = std::numeric_limits<double>::infinity();
    Eigen::VectorXd lower = Eigen::VectorXd::Constant(n, -inf), upper = Eigen::VectorXd::Constant(n, inf);
    lower.head(d) = scene->lowerBound().head(d);
    upper.head(d) = scene->upperBound().head(d);
    auto nlp = std::make_unique<TrajectoryNlp>(scene->robot(), initial, lower, upper);
    const TrajectoryEvaluation &evaluation = nlp->evaluation();

    const double scale =
        settings.rotationScale > 0.0 ? settings.rotationScale : std::max(scene->robot().leverArm(), 1e-3);
    if (settings.accelerationWeight > 0.0)
        nlp->addCost(CliqueCost::acceleration(settings.accelerationWeight, evaluation, scale));
    if (settings.velocityWeight > 0.0)
        nlp->addCost(CliqueCost::velocity(settings.velocityWeight, evaluation, scale));
    if (settings.posturalWeight > 0.0)
        nlp->addCost(CliqueCost::postural(settings.posturalWeight, evaluation, scale, settings.posturalPose));

    if (ConstraintTermPtr rows = collisionRows(scene, settings, evaluation))
        nlp->addConstraint(std::move(rows));
    if (settings.maxStep >= 0.0 && !!scene->hasObstacles())
    {
        const double step = settings.maxStep > 0.0 ? settings.maxStep : 4.0 * scene->robot().minRadius();
        nlp->addConstraint(std::make_shared<StepBoundConstraint>(evaluation, step, scale));
    }
    const unsigned int endEffector = scene->robot().endEffector();
    std::shared_ptr<const WorkspaceGeometryMap> geometry;
    if (settings.geodesicWeight > 0.0 || settings.attractor == Attractor::NATURAL)
        geometry = std::make_shared<WorkspaceGeometryMap>(scene, 1.0, settings.geometryLengthScale);
    if (settings.geodesicWeight > 0.0)
        nlp->addCost(std::make_shared<GeodesicTermCost>(settings.geodesicWeight, geometry, evaluation));
    if (settings.flowWeight > 0.0)
    {
        OMPL_IP_REQUIRE(settings.field != nullptr, "The flow term needs a geodesic field");
        nlp->addCost(std::make_shared<FlowAgreementCost>(settings.flowWeight, settings.field, evaluation, endEffector));
    }

    addGoal(*nlp, scene, settings, goal, evaluation, geometry);
    nlp->setup();
    return nlp;
}

std::vector<std::uint64_t> ompl_ip::collisionRowKeys(const ScenePtr &scene, const Trajectory &initial,
                                                     const MotionProblemSettings &settings)
{
    std::vector<std::uint64_t> keys;
    const TrajectoryEvaluation evaluation(scene->robot(), initial);
    if (const ConstraintTermPtr rows = collisionRows(scene, settings, evaluation))
        for (unsigned int row = 0; row < rows->rowCount(); ++row)
            keys.push_back(rows->rowKey(row));
    return keys;
}

ompl_ip::Attractor ompl_ip::attractorFromString(const std::string &name)
{
    if (name == "euclidean")
        return Attractor::EUCLIDEAN;
    if (name == "natural")
        return Attractor::NATURAL;
    if (name == "geodesic")
        return Attractor::GEODESIC;
    OMPL_IP_THROW("attractor is euclidean, natural or geodesic, not " + name);
}

std::string ompl_ip::toString(Attractor attractor)
{
    switch (attractor)
    {
        case Attractor::NATURAL:
            return "natural";
        case Attractor::GEODESIC:
            return "geodesic";
        case Attractor::EUCLIDEAN:
        default:
            return "euclidean";
    }
}
