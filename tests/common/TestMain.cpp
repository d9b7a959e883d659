// The main of every test executable: OMPL's random numbers are seeded before any generator exists, so that
// every run of a test samples the same states.

#include <cstdlib>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

int main(int argc, char **argv)
{
    ompl::RNG::setSeed(42);
    ompl::msg::setLogLevel(std::getenv("OMPL_IP_TEST_DEBUG") ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_WARN);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
