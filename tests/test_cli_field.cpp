// The `ompl_ip field` command end to end: pictures of the benchmark problems' fields and diffusion, and one
// test per kind of bad input, each of which must exit 2 with one line on stderr that names what is wrong and
// leave no output file behind.

#include "CliRunner.h"

#include <gtest/gtest.h>

#include <boost/algorithm/string.hpp>

#include <string>
#include <vector>

using namespace ompl_ip::test;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    std::size_t count(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size()))
            ++n;
        return n;
    }

    /** Run field with \e arguments and --svg into a fresh directory; expect success and return the picture. */
    std::string picture(const std::string &arguments)
    {
        const std::string dir = temporaryDirectory();
        const CliResult r = runCli("field " + arguments + " --svg '" + dir + "/field.svg'");
        EXPECT_EQ(r.exitCode, 0) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
        const std::string svg = readText(dir + "/field.svg");
        EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
        EXPECT_GE(svg.size(), 7u);
        EXPECT_EQ(svg.substr(svg.size() - std::min<std::size_t>(7, svg.size())), "</svg>\n");
        return svg;
    }

    /** Run field with \e arguments (and --svg into a fresh directory when \e withSvg), expect exit 2, the
        message on one line containing every one of \e mentions, and no output file. */
    void expectBadInput(const std::string &arguments, std::initializer_list<std::string> mentions, bool withSvg = true)
    {
        const std::string dir = temporaryDirectory();
        const CliResult r = runCli("field " + arguments + (withSvg ? " --svg '" + dir + "/out.svg'" : ""));
        EXPECT_EQ(r.exitCode, 2) << r.err;
        const std::string trimmed = boost::algorithm::trim_copy(r.err);
        EXPECT_EQ(trimmed.find('\n'), std::string::npos) << "more than one line: " << r.err;
        for (const std::string &m : mentions)
            EXPECT_NE(trimmed.find(m), std::string::npos) << "\"" << m << "\" not in: " << trimmed;
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_FALSE(fileExists(dir + "/out.svg"));
    }
}  // namespace

TEST(CliField, PlanarNarrowFieldAtTheDefaultResolution)
{
    const std::string svg = picture("'" + problems + "planar_narrow.cfg'");
    // [-2, 2]^2 at the automatic resolution, for a robot of spheres the 100 nodes a side its scenes were tuned
    // with (a mesh robot's comes from its narrowest extent: test_heat_method), one panel.
    EXPECT_EQ(count(svg, "<rect class=\"cell\""), 100u * 100u);
    EXPECT_EQ(count(svg, "<g class=\"panel\">"), 1u);
    EXPECT_GT(count(svg, "class=\"arrow\""), 100u);
    EXPECT_EQ(count(svg, "class=\"goal\""), 1u);
    EXPECT_EQ(count(svg, "class=\"start\""), 1u);
    EXPECT_EQ(count(svg, "class=\"streamline\""), 1u);
    EXPECT_EQ(count(svg, "class=\"obstacle\""), 2u);
    EXPECT_NE(svg.find("planar_narrow: geodesic distance"), std::string::npos);
    EXPECT_LT(svg.size(), 3u * 1024 * 1024);
}

TEST(CliField, PlanarNarrowDiffusion)
{
    const std::string svg = picture("'" + problems + "planar_narrow.cfg' --diffusion --resolution 60");
    EXPECT_EQ(count(svg, "<g class=\"heat-panel\">"), 4u);
    for (const char *t : {"t = 1 h", "t = 10 h", "t = 100 h", "t = 1000 h"})
        EXPECT_NE(svg.find(t), std::string::npos) << t;
    EXPECT_EQ(count(svg, "<rect class=\"cell\""), 0u);
}

TEST(CliField, GoalOfTheGoalSetAndTimeFactor)
{
    const std::string first = picture("'" + problems + "planar_narrow.cfg' --resolution 40 --goal-index 0");
    const std::string last =
        picture("'" + problems + "planar_narrow.cfg' --resolution 40 --goal-index 27 --time-factor 2");
    EXPECT_NE(first.find("goal_set[0]"), std::string::npos);
    EXPECT_NE(last.find("goal_set[27]"), std::string::npos);
    EXPECT_NE(last.find("t = 2 h"), std::string::npos);
    EXPECT_EQ(count(first, "<rect class=\"cell\""), 40u * 40u);
    const auto goalTag = [](const std::string &svg) { return svg.substr(svg.find("class=\"goal\""), 40); };
    EXPECT_NE(goalTag(first), goalTag(last));
}

TEST(CliField, CartesianNarrowSlices)
{
    const std::string svg = picture("'" + problems + "cartesian_narrow.cfg' --resolution 32");
    // [-2, 2]^3 at 32 nodes: top and side slices of 32 x 32 nodes each.
    EXPECT_EQ(count(svg, "<g class=\"panel\">"), 2u);
    EXPECT_EQ(count(svg, "<rect class=\"cell\""), 2u * 32u * 32u);
    EXPECT_NE(svg.find("top view"), std::string::npos);
    EXPECT_NE(svg.find("side view"), std::string::npos);
    EXPECT_EQ(count(svg, "class=\"goal\""), 2u);

    const std::string heat = picture("'" + problems + "cartesian_narrow.cfg' --resolution 24 --diffusion");
    EXPECT_EQ(count(heat, "<g class=\"heat-panel\">"), 8u);
}

TEST(CliField, Help)
{
    const CliResult r = runCli("field --help");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    for (const char *option : {"--svg", "--diffusion", "--goal-index", "--resolution", "--time-factor"})
        EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

TEST(CliFieldBadInput, MissingSvg)
{
    expectBadInput("'" + problems + "planar_narrow.cfg'", {"--svg"}, false);
}

TEST(CliFieldBadInput, MissingProblem)
{
    expectBadInput("", {"no problem file"});
}

TEST(CliFieldBadInput, MissingFile)
{
    expectBadInput("'" + problems + "no_such_problem.cfg'", {"no_such_problem.cfg"});
}

TEST(CliFieldBadInput, GoalIndexOutOfRange)
{
    expectBadInput("'" + problems + "planar_narrow.cfg' --goal-index 28", {"--goal-index 28", "28 goals"});
    expectBadInput("'" + problems + "planar_narrow.cfg' --goal-index -1", {"--goal-index -1"});
    expectBadInput("'" + problems + "planar_narrow.cfg' --goal-index two", {"goal-index"});
}

TEST(CliFieldBadInput, NonPositiveResolution)
{
    expectBadInput("'" + problems + "planar_narrow.cfg' --resolution 1", {"--resolution 1"});
    expectBadInput("'" + problems + "planar_narrow.cfg' --resolution -3", {"--resolution -3"});
    expectBadInput("'" + problems + "planar_narrow.cfg' --resolution 100000", {"--resolution 100000", "nodes"});
}

TEST(CliFieldBadInput, NonPositiveTimeFactor)
{
    expectBadInput("'" + problems + "planar_narrow.cfg' --time-factor 0", {"--time-factor"});
}

TEST(CliFieldBadInput, UnknownOption)
{
    expectBadInput("'" + problems + "planar_narrow.cfg' --colour red", {"colour"});
}

TEST(CliFieldBadInput, ProblemFileErrorsAreReported)
{
    const std::string dir = temporaryDirectory();
    std::string cfg = readText(problems + "planar_narrow.cfg");
    boost::algorithm::replace_first(cfg, "goal.x = 1.2", "goal.x = 0.0");  // inside the wall
    writeText(dir + "/p.cfg", cfg);
    expectBadInput("'" + dir + "/p.cfg'", {"goal"});
    boost::algorithm::replace_first(cfg, "goal.x = 0.0", "goal.x = abc");
    writeText(dir + "/q.cfg", cfg);
    expectBadInput("'" + dir + "/q.cfg'", {"q.cfg", "goal.x"});
}
