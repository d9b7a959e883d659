#ifndef OMPL_IP_BENCHMARKS_COMMON_GOAL_SET_RUNS_
#define OMPL_IP_BENCHMARKS_COMMON_GOAL_SET_RUNS_
// What the goal-set benchmarks share: the median of their figures and the problem definition of one goal.

#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/robot/RigidBodyState.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ompl_ip
{
    namespace benchmarks
    {
        /** \brief The median of \e v (NaN when empty). */
        inline double median(std::vector<double> v)
        {
            if (v.empty())
                return NAN;
            std::sort(v.begin(), v.end());
            const std::size_t n = v.size();
            return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
        }

        /** \brief The problem definition from \e problem's start to \e goalPose (a GoalState, threshold 1e-6). */
        inline ompl::base::ProblemDefinitionPtr goalProblem(const ompl::base::SpaceInformationPtr &si,
                                                            const Problem &problem, const Eigen::Isometry3d &goalPose)
        {
            const unsigned int d = problem.scene->dimension();
            auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
            ompl::base::ScopedState<> start(si), goal(si);
            rigid_body::poseToState(problem.start, start.get(), d);
            rigid_body::poseToState(goalPose, goal.get(), d);
            pdef->setStartAndGoalStates(start, goal, 1e-6);
            return pdef;
        }
    }  // namespace benchmarks
}  // namespace ompl_ip

#endif
