// The ProblemDefinition of a problem file's start and goal states, as the tests and benchmarks plan it.
#ifndef OMPL_IP_BENCHMARKS_PROBLEM_DEFINITION_
#define OMPL_IP_BENCHMARKS_PROBLEM_DEFINITION_

#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/robot/RigidBodyState.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>

namespace ompl_ip
{
    /** \brief A problem definition in \e si from \e problem's start to its goal state, within \e threshold. */
    inline ompl::base::ProblemDefinitionPtr problemDefinition(const ompl::base::SpaceInformationPtr &si,
                                                              const Problem &problem, double threshold = 1e-6)
    {
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        const unsigned int d = problem.scene->dimension();
        ompl::base::ScopedState<> start(si), goal(si);
        rigid_body::poseToState(problem.start, start.get(), d);
        rigid_body::poseToState(problem.goal, goal.get(), d);
        pdef->setStartAndGoalStates(start, goal, threshold);
        return pdef;
    }
}  // namespace ompl_ip

#endif
