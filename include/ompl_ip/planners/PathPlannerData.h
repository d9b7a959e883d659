#ifndef OMPL_IP_PLANNERS_PATH_PLANNER_DATA_
#define OMPL_IP_PLANNERS_PATH_PLANNER_DATA_

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_ip
{
    /** \brief Adds \e path to \e data as a chain: its first state a start vertex, its last a goal vertex, an
        edge between consecutive states (the getPlannerData() of planners whose result is one path). */
    void addPathToPlannerData(const ompl::geometric::PathGeometric &path, ompl::base::PlannerData &data);
}  // namespace ompl_ip

#endif
