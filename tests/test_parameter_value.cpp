// The checks of planner parameter values: each returns a good value and refuses a bad one with an error that
// names the parameter.

#include "ompl_ip/util/Exception.h"
#include "ompl_ip/util/ParameterValue.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

using namespace ompl_ip::parameter_value;

namespace
{
    /** The message of the ompl_ip::Exception that \e f throws, or "" when it throws none. */
    template <typename F>
    std::string errorOf(F f)
    {
        try
        {
            f();
        }
        catch (const ompl_ip::Exception &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(ParameterValue, GoodValuesPassAndBadOnesNameTheParameter)
{
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(nonNegative("margin", 0.0), 0.0);
    EXPECT_EQ(positive("margin", 0.5), 0.5);
    EXPECT_EQ(atLeastOne("rounds", 1), 1);
    EXPECT_EQ(inRange("fraction", 1.0, 0.0, 1.0), 1.0);
    EXPECT_EQ(inRange("push", 0.25, 0.0, 0.5, true), 0.25);
    for (const double bad : {-1e-12, nan, inf})
        EXPECT_NE(errorOf([&] { nonNegative("margin", bad); }).find("margin must be a number >= 0"), std::string::npos);
    for (const double bad : {0.0, -1.0, nan, inf})
        EXPECT_NE(errorOf([&] { positive("margin", bad); }).find("margin must be > 0"), std::string::npos);
    EXPECT_NE(errorOf([] { atLeastOne("rounds", 0); }).find("rounds must be >= 1"), std::string::npos);
    for (const double bad : {-0.1, 1.1, nan})
        EXPECT_NE(errorOf([&] { inRange("fraction", bad, 0.0, 1.0); }).find("fraction must be in [0.000000, 1.000000]"),
                  std::string::npos);
    EXPECT_NE(errorOf([] { inRange("push", 0.5, 0.0, 0.5, true); }).find("push must be in [0.000000, 0.500000)"),
              std::string::npos);
}
