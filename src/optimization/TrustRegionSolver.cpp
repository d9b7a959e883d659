#include "ompl_ip/optimization/TrustRegionSolver.h"
#include "TrustRegionSequence.h"

#include <algorithm>
#include <cmath>
#include <limits>

ompl_ip::TrustRegionSolver::TrustRegionSolver(ScenePtr scene, MotionProblemSettings settings, MotionGoal goal,
                                              IpoptOptions options, TrustRegionSettings trustRegion)
    : scene_(std::move(scene)),
      settings_(std::move(settings)),
      goal_(std::move(goal)),
      options_(std::move(options)),
      trustRegion_(trustRegion)
{
}

double ompl_ip::TrustRegionSolver::firstRadius(const Trajectory &initial) const
{
    // The trust region protects the linearized collision constraints; without obstacles there are none.
    if (!scene_->hasObstacles() || trustRegion_.radius <= 0.0)
        return 0.0;
    // A region smaller than the spacing of the steps would let a round move each step by less than its own length:
    // on a long route (OMPL.app's cubicles, 20 robot lengths in 50 steps) the trajectory could barely change shape.
    const unsigned int d = scene_->dimension();
    double travel = 0.0;
    for (unsigned int t = 1; t <= initial.steps(); ++t)
        travel += (initial.configurations().col(t) - initial.configurations().col(t - 1)).head(d).norm();
    return std::max(trustRegion_.radius, 1.25 * travel / initial.steps());
}

double ompl_ip::TrustRegionSolver::reach(double radius)
{
    // sqrt(3) r by translation plus sqrt(3) r by rotation (r / L per rotation coordinate, L the lever arm).
    return radius > 0.0 ? 2.0 * std::sqrt(3.0) * radius : std::numeric_limits<double>::infinity();
}

ompl_ip::OptimizationResult ompl_ip::TrustRegionSolver::solve(Trajectory &trajectory,
                                                              const ompl::base::PlannerTerminationCondition &ptc,
                                                              const TrajectoryOptimizer::Progress &progress,
                                                              const Anchor &anchor, const Accept &accept) const
{
    Sequence sequence(*this, trajectory, ptc, progress, anchor, accept);
    return sequence.run();
}
