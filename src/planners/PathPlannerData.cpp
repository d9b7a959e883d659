#include "ompl_ip/planners/PathPlannerData.h"

void ompl_ip::addPathToPlannerData(const ompl::geometric::PathGeometric &path, ompl::base::PlannerData &data)
{
    const std::size_t n = path.getStateCount();
    for (std::size_t i = 0; i < n; ++i)
    {
        const ompl::base::PlannerDataVertex vertex(path.getState(i));
        if (i == 0)
            data.addStartVertex(vertex);
        else if (i + 1 == n)
            data.addGoalVertex(vertex);
        else
            data.addVertex(vertex);
        if (i > 0)
            data.addEdge(ompl::base::PlannerDataVertex(path.getState(i - 1)), vertex);
    }
}
