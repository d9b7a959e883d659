// The `ompl_ip plan` command end to end: a solved problem, and one test per kind of bad input, each of which
// must exit 2 with one line on stderr that names what is wrong, and leave no output file behind.

#include "CliRunner.h"

#include <gtest/gtest.h>

#include <cmath>

#include <boost/algorithm/string.hpp>

using namespace ompl_ip::test;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    const char *validCfg = R"([problem]
name = tiny
start.x = -1.0
start.y = 0.0
start.theta = 0.0
goal.x = 1.0
goal.y = 0.0
goal.theta = 0.0
volume.min.x = -2.0
volume.min.y = -2.0
volume.max.x = 2.0
volume.max.y = 2.0

[robot]
bar = 0.5 0.1 5

[obstacles]
box.1 = 0.0 1.5 0.2 2.0
)";

    /** A copy of the valid cfg with \e from replaced by \e to (which must occur). */
    std::string variant(const std::string &from, const std::string &to)
    {
        std::string text = validCfg;
        EXPECT_NE(text.find(from), std::string::npos) << from;
        boost::algorithm::replace_first(text, from, to);
        return text;
    }

    /** Run plan on \e cfg text with an --svg and --path-out, expect exit 2, the message on one line
        containing every one of \e mentions, and no output files. */
    void expectBadInput(const std::string &cfg, std::initializer_list<std::string> mentions,
                        const std::string &extra = "")
    {
        const std::string dir = temporaryDirectory();
        writeText(dir + "/p.cfg", cfg);
        const CliResult r =
            runCli("plan '" + dir + "/p.cfg' --svg '" + dir + "/out.svg' --path-out '" + dir + "/out.path' " + extra);
        EXPECT_EQ(r.exitCode, 2) << r.err;
        std::vector<std::string> lines;
        const std::string trimmed = boost::algorithm::trim_copy(r.err);
        boost::algorithm::split(lines, trimmed, boost::algorithm::is_any_of("\n"));
        ASSERT_FALSE(lines.empty());
        const std::string &message = lines.back();
        for (const std::string &m : mentions)
            EXPECT_NE(message.find(m), std::string::npos) << "\"" << m << "\" not in: " << message;
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_FALSE(fileExists(dir + "/out.svg"));
        EXPECT_FALSE(fileExists(dir + "/out.path"));
    }
}  // namespace

TEST(CliPlan, SolvesTheEasyProblemAndWritesItsOutputs)
{
    const std::string dir = temporaryDirectory();
    const CliResult r =
        runCli("plan '" + problems + "planar_easy.cfg' --planner RRTConnect --time 60 --seed 1 --json --svg '" + dir +
               "/easy.svg' --path-out '" + dir + "/easy.path'");
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("\"exact\": true"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"valid\": true"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"planner\": \"RRTConnect\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"source\": \"RRTConnect\""), std::string::npos) << r.out;
    for (const char *key :
         {"status", "solved", "time", "length", "smoothness", "clearance_min", "states", "iterations"})
        EXPECT_NE(r.out.find(std::string("\"") + key + "\":"), std::string::npos) << key;
    EXPECT_NE(readText(dir + "/easy.svg").find("</svg>"), std::string::npos);
    // The path file: 3 numbers a line, first line the start.
    const std::string path = readText(dir + "/easy.path");
    std::istringstream lines(path);
    std::string first;
    std::getline(lines, first);
    double x, y, theta;
    std::istringstream(first) >> x >> y >> theta;
    EXPECT_NEAR(x, -1.2, 1e-9);
    EXPECT_NEAR(y, 0.0, 1e-9);
    EXPECT_NEAR(theta, M_PI / 2, 1e-9);
}

TEST(CliPlan, WithoutAPlannerItPlansWithOursAndPrintsTheSetupApart)
{
    const std::string dir = temporaryDirectory();
    const CliResult json = runCli("plan '" + problems + "planar_easy.cfg' --time 60 --seed 1 --json");
    ASSERT_EQ(json.exitCode, 0) << json.out << json.err;
    EXPECT_NE(json.out.find("\"planner\": \"SeededInteriorPoint\""), std::string::npos) << json.out;
    EXPECT_NE(json.out.find("\"setup_time\":"), std::string::npos) << json.out;
    // Which part of SeededInteriorPoint gave the path.
    const bool named = json.out.find("\"source\": \"seed\"") != std::string::npos ||
                       json.out.find("\"source\": \"refinement") != std::string::npos ||
                       json.out.find("\"source\": \"direct") != std::string::npos;
    EXPECT_TRUE(named) << json.out;

    // Without --json: one line naming the planner, the outcome, and setup and solve times apart.
    const CliResult text = runCli("plan '" + problems + "planar_easy.cfg' --time 60 --seed 1");
    ASSERT_EQ(text.exitCode, 0) << text.out << text.err;
    for (const char *part : {"planar_easy: SeededInteriorPoint, exact, independently valid", "setup ", "solve "})
        EXPECT_NE(text.out.find(part), std::string::npos) << part << " not in: " << text.out;
    EXPECT_LT(text.out.find("setup "), text.out.find("solve ")) << text.out;
}

TEST(CliPlan, SvgFieldDrawsTheGeodesicFieldUnderThePath)
{
    const std::string dir = temporaryDirectory();
    for (const char *planner : {"InteriorPoint", "RRTConnect"})  // the planner's own field, and one built for it
    {
        const std::string svg = dir + "/" + planner + ".svg";
        const CliResult r = runCli("plan '" + problems + "planar_easy.cfg' --planner " + planner +
                                   " --time 60 --seed 1 --svg '" + svg + "' --svg-field");
        ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
        const std::string picture = readText(svg);
        EXPECT_NE(picture.find("class=\"field-underlay\""), std::string::npos) << planner;
        EXPECT_NE(picture.find("class=\"field-cell\""), std::string::npos) << planner;
    }
    // Without --svg-field, no field.
    const CliResult r = runCli(
        "plan '" + problems + "planar_easy.cfg' --planner RRTConnect --time 60 --seed 1 --svg '" + dir + "/plain.svg'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readText(dir + "/plain.svg").find("field-cell"), std::string::npos);
}

TEST(CliPlanBadInput, SvgFieldWithoutSvg)
{
    const std::string dir = temporaryDirectory();
    writeText(dir + "/p.cfg", validCfg);
    const CliResult r = runCli("plan '" + dir + "/p.cfg' --svg-field --path-out '" + dir + "/out.path'");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("--svg-field"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--svg F"), std::string::npos) << r.err;
    EXPECT_FALSE(fileExists(dir + "/out.path"));
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliPlan, PlannerParametersAreApplied)
{
    const std::string dir = temporaryDirectory();
    writeText(dir + "/p.cfg", validCfg);
    const CliResult r = runCli("plan '" + dir + "/p.cfg' --planner 'RRT[range=0.3,goal_bias=0.2]' --time 60 --json");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("RRT[goal_bias=0.2,range=0.3]"), std::string::npos) << r.out;
}

TEST(CliPlanBadInput, MalformedSectionSyntax)
{
    expectBadInput(variant("[robot]", "[robot"), {"p.cfg:14", "[robot", "not a [section] header"});
}

TEST(CliPlanBadInput, NotANumber)
{
    expectBadInput(variant("start.x = -1.0", "start.x = abc"), {"p.cfg:3", "start.x", "abc", "not a number"});
}

TEST(CliPlanBadInput, NaNValue)
{
    expectBadInput(variant("goal.y = 0.0", "goal.y = nan"), {"p.cfg:7", "goal.y", "nan", "not a finite number"});
}

TEST(CliPlanBadInput, MissingRequiredKey)
{
    expectBadInput(variant("volume.max.y = 2.0\n", ""), {"p.cfg", "[problem] volume.max.y", "missing"});
}

TEST(CliPlanBadInput, MissingFile)
{
    const CliResult r = runCli("plan /nonexistent/problem.cfg");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/nonexistent/problem.cfg"), std::string::npos) << r.err;
}

TEST(CliPlanBadInput, UnknownPlanner)
{
    expectBadInput(validCfg, {"unknown planner", "NoSuchPlanner", "RRTConnect"}, "--planner NoSuchPlanner");
}

TEST(CliPlanBadInput, UnknownPlannerParameter)
{
    expectBadInput(validCfg, {"RRTConnect", "no parameter", "bogus", "range"}, "--planner 'RRTConnect[bogus=1]'");
}

TEST(CliPlanBadInput, RejectedPlannerParameterValue)
{
    expectBadInput(validCfg, {"range", "abc", "rejected"}, "--planner 'RRTConnect[range=abc]'");
}

TEST(CliPlanBadInput, StartOutOfBounds)
{
    expectBadInput(variant("start.x = -1.0", "start.x = -3.0"), {"p.cfg", "start", "-3", "outside", "bounds"});
}

TEST(CliPlanBadInput, GoalInCollision)
{
    expectBadInput(variant("goal.x = 1.0\ngoal.y = 0.0", "goal.x = 0.0\ngoal.y = 1.0"),
                   {"p.cfg", "goal", "in collision", "box.1"});
}

TEST(CliPlanBadInput, BoxWithNonPositiveExtent)
{
    expectBadInput(variant("box.1 = 0.0 1.5 0.2 2.0", "box.1 = 0.0 1.5 0.0 2.0"),
                   {"p.cfg:18", "[obstacles] box.1", "0.0 1.5 0.0 2.0", "positive"});
}

TEST(CliPlanBadInput, WrongCountOfNumbers)
{
    expectBadInput(variant("box.1 = 0.0 1.5 0.2 2.0", "box.1 = 0.0 1.5 0.2"), {"p.cfg:18", "box.1", "expected 4 or 5"});
}

TEST(CliPlanBadInput, BadTimeLimit)
{
    expectBadInput(validCfg, {"--time", "positive"}, "--time -1");
    expectBadInput(validCfg, {"--time"}, "--time nan");
}

TEST(CliPlanBadInput, UnknownOption)
{
    expectBadInput(validCfg, {"--frobnicate"}, "--frobnicate");
}

TEST(CliPlan, NoExactSolutionExitsOne)
{
    // A wall with no gap: the goal is unreachable.
    const std::string dir = temporaryDirectory();
    writeText(dir + "/p.cfg", variant("box.1 = 0.0 1.5 0.2 2.0", "box.1 = 0.0 0.0 0.2 8.0"));
    const CliResult r = runCli("plan '" + dir + "/p.cfg' --time 0.5 --json");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.out.find("\"exact\": false"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"valid\": false"), std::string::npos) << r.out;
}
