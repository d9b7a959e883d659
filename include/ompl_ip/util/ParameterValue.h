#ifndef OMPL_IP_UTIL_PARAMETER_VALUE_
#define OMPL_IP_UTIL_PARAMETER_VALUE_

namespace ompl_ip
{
    /** \brief Checks of a planner parameter's value: each returns \e value, or throws ompl_ip::Exception naming the
        parameter and what it must be. */
    namespace parameter_value
    {
        /** \brief A finite number >= 0. */
        double nonNegative(const char *parameter, double value);

        /** \brief A finite number > 0. */
        double positive(const char *parameter, double value);

        /** \brief An integer >= 1. */
        int atLeastOne(const char *parameter, int value);

        /** \brief A finite number in [lower, upper] (the upper end excluded when \e upperOpen). */
        double inRange(const char *parameter, double value, double lower, double upper, bool upperOpen = false);
    }  // namespace parameter_value
}  // namespace ompl_ip

#endif
