#ifndef OMPL_IP_BENCHMARKS_COMMON_GOAL_SET_RUNS_
#define OMPL_IP_BENCHMARKS_COMMON_GOAL_SET_RUNS_
// What the goal-set benchmarks share: the median of their figures, the problem definition of one goal, the time
// limit argument.

#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/robot/RigidBodyState.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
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

        /** \brief The time limit given as the first argument (\e fallback without one), or nothing, after printing
            \e usage on stderr, when it is not a number > 0 (e.g. --help). */
        inline std::optional<double> timeLimitArgument(int argc, char **argv, double fallback, const char *usage)
        {
            if (argc < 2)
                return fallback;
            char *end = nullptr;
            const double limit = std::strtod(argv[1], &end);
            if (end != argv[1] && *end == '\0' && limit > 0.0 && std::isfinite(limit))
                return limit;
            std::fprintf(stderr, "usage: %s\n", usage);
            return std::nullopt;
        }
    }  // namespace benchmarks
}  // namespace ompl_ip

#endif
