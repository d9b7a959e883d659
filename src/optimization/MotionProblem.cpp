#include "ompl_ip/optimization/MotionProblem.h"
#include "ompl_ip/optimization/constraints/CollisionConstraint.h"
#include "ompl_ip/optimization/constraints/GoalPoseConstraint.h"
#include "ompl_ip/optimization/constraints/KeypointPositionConstraint.h"
#include "ompl_ip/optimization/constraints/StepBoundConstraint.h"
#include "ompl_ip/optimization/costs/CliqueCost.h"

#include <limits>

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

    if (!scene->obstacles().empty())
        nlp->addConstraint(
            std::make_shared<CollisionConstraint>(scene, evaluation, settings.margin, settings.softminTemperature,
                                                  settings.collisionMidpoints, settings.constraintCurvature));
    if (settings.maxStep >= 0.0 && !scene->obstacles().empty())
    {
        const double step = settings.maxStep > 0.0 ? settings.maxStep : 4.0 * scene->robot().minRadius();
        nlp->addConstraint(std::make_shared<StepBoundConstraint>(evaluation, step, scale));
    }
    if (goal.type == MotionGoal::Type::POSE)
        nlp->addConstraint(std::make_shared<GoalPoseConstraint>(evaluation, goal.pose, goal.angle));
    else
        nlp->addConstraint(
            std::make_shared<KeypointPositionConstraint>(evaluation, scene->robot().endEffector(), goal.point));
    nlp->setup();
    return nlp;
}
