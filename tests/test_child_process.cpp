// runInChildProcess: work in a forked child, its result through a pipe, its crash or hang the child's alone.

#include "ompl_ip/util/ChildProcess.h"
#include "ompl_ip/util/Exception.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <thread>

using ompl_ip::runInChildProcess;

TEST(ChildProcess, ReturnsWhatTheWorkReturnedWhateverItsSize)
{
    const std::string big(1 << 20, 'x');  // more than a pipe holds at once
    const auto result = runInChildProcess([&] { return big + "end"; });
    EXPECT_TRUE(result.completed);
    EXPECT_FALSE(result.late);
    EXPECT_EQ(result.output, big + "end");
    EXPECT_EQ(result.ending, "exited normally");
}

TEST(ChildProcess, TheWorksSideEffectsStayInTheChild)
{
    int counter = 1;
    const auto result = runInChildProcess([&] { return std::to_string(++counter); });
    EXPECT_EQ(result.output, "2");
    EXPECT_EQ(counter, 1);
}

TEST(ChildProcess, ACrashAnEscapedExceptionAndAHangCostOnlyTheChild)
{
    const auto aborted = runInChildProcess([]() -> std::string { std::abort(); });
    EXPECT_FALSE(aborted.completed);
    EXPECT_FALSE(aborted.late);
    EXPECT_NE(aborted.ending.find("killed by signal 6"), std::string::npos) << aborted.ending;

    const auto threw = runInChildProcess([]() -> std::string { throw std::runtime_error("no"); });
    EXPECT_FALSE(threw.completed);
    EXPECT_EQ(threw.ending, "exited with status 4");

    const auto hung = runInChildProcess(
        []() -> std::string
        {
            for (;;)
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
        },
        0.2);
    EXPECT_FALSE(hung.completed);
    EXPECT_TRUE(hung.late);
    EXPECT_EQ(hung.ending, "did not finish in 0.2 s");

    EXPECT_THROW(runInChildProcess([] { return std::string(); }, 0.0), ompl::Exception);
}
