#include "ompl_ip/optimization/CostTerm.h"
#include "ompl_ip/util/Exception.h"

#include <cmath>

ompl_ip::CostTerm::CostTerm(std::string name, double weight) : TrajectoryTerm(std::move(name)), weight_(weight)
{
    OMPL_IP_REQUIRE(weight >= 0.0 && std::isfinite(weight),
                    "The weight of cost term " + TrajectoryTerm::name() + " must be >= 0");
}
