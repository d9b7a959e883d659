#include "ompl_ip/optimization/PathMetrics.h"
#include "ompl_ip/geometry/PathAcceptance.h"
#include "ompl_ip/optimization/Trajectory.h"
#include "ompl_ip/optimization/TrajectoryEvaluation.h"
#include "ompl_ip/optimization/costs/CliqueCost.h"

#include <Eigen/Core>

#include <algorithm>

double ompl_ip::accelerationCost(const ompl::geometric::PathGeometric &path, const Scene &scene)
{
    if (path.getStateCount() < 2)
        return 0.0;
    const Trajectory trajectory = Trajectory::fromPath(path, scene.dimension(), 100);
    TrajectoryEvaluation evaluation(scene.robot(), trajectory);
    const unsigned int n = trajectory.configurationSize();
    const Eigen::VectorXd x =
        Eigen::Map<const Eigen::VectorXd>(trajectory.configurations().data() + n, trajectory.steps() * n);
    evaluation.update(x.data());
    const auto cost = CliqueCost::acceleration(1.0, evaluation, std::max(scene.robot().leverArm(), 1e-3));
    Eigen::VectorXd residuals(cost->residualCount());
    cost->evaluateOnce(evaluation, residuals.data(), nullptr);
    // Leave out the cliques of the rest at both ends (clique 0 and T): a path has no timing of its own, and
    // starting from rest at the uniform arc-length speed would dominate the figure.
    const Eigen::Index width = residuals.size() / (trajectory.steps() + 1);
    return residuals.segment(width, residuals.size() - 2 * width).squaredNorm();
}

ompl_ip::PathMetrics ompl_ip::measurePath(const ompl::base::SpaceInformationPtr &si, const ScenePtr &scene,
                                          const ompl::geometric::PathGeometric &path)
{
    PathMetrics metrics;
    if (path.getStateCount() == 0)
    {
        metrics.reason = "empty path";
        return metrics;
    }
    metrics.length = path.length();
    metrics.smoothness = path.getStateCount() > 2 ? path.smoothness() : 0.0;
    // Valid by the one rule every path that leaves a planner passes; the clearance of the independent check (run
    // again where the acceptance stopped before it).
    const PathAcceptance acceptance(si, scene);
    const PathCheck check = acceptance.check(path);
    metrics.valid = check.accepted;
    metrics.reason = check.reason;
    metrics.minClearance =
        check.verification.valid ? check.verification.minClearance : acceptance.verifier().verify(path).minClearance;
    metrics.accelerationCost = accelerationCost(path, *scene);
    return metrics;
}
