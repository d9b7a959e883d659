#include "ompl_ip/util/ParameterValue.h"

#include "ompl_ip/util/Exception.h"

#include <cmath>
#include <string>

double ompl_ip::parameter_value::nonNegative(const char *parameter, double value)
{
    OMPL_IP_REQUIRE(value >= 0.0 && std::isfinite(value), std::string(parameter) + " must be a number >= 0");
    return value;
}

double ompl_ip::parameter_value::positive(const char *parameter, double value)
{
    OMPL_IP_REQUIRE(value > 0.0 && std::isfinite(value), std::string(parameter) + " must be > 0");
    return value;
}

int ompl_ip::parameter_value::atLeastOne(const char *parameter, int value)
{
    OMPL_IP_REQUIRE(value >= 1, std::string(parameter) + " must be >= 1");
    return value;
}

double ompl_ip::parameter_value::inRange(const char *parameter, double value, double lower, double upper,
                                         bool upperOpen)
{
    OMPL_IP_REQUIRE(std::isfinite(value) && value >= lower && (upperOpen ? value < upper : value <= upper),
                    std::string(parameter) + " must be in [" + std::to_string(lower) + ", " + std::to_string(upper) +
                        (upperOpen ? ")" : "]") + ", not " + std::to_string(value));
    return value;
}
