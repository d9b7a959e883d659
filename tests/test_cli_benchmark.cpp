// `ompl_ip benchmark` and `ompl_ip refine` end to end: a short benchmark whose log ompl_benchmark_statistics
// loads into a Planner Arena database (checked by reading it), a refined path file, and bad input (exit 2).

#include "CliRunner.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

using namespace ompl_ip::test;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    /** The output of a shell command (its exit status must be 0). */
    std::string shell(const std::string &command, const std::string &dir)
    {
        const std::string out = dir + "/shell.out";
        EXPECT_EQ(std::system((command + " > '" + out + "' 2>&1").c_str()), 0) << command << "\n" << readText(out);
        return readText(out);
    }
}  // namespace

TEST(CliBenchmark, WritesALogThatPlannerArenaLoads)
{
    const std::string dir = temporaryDirectory();
    const CliResult r =
        runCli("benchmark '" + problems + "planar_easy.cfg' --runs 2 --time 60 --seed 3 --log '" + dir +
               "/easy.log' --planners 'RRTConnect,InteriorPoint,SeededInteriorPoint,RRTConnect[range=0.5]'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("[8/8]"), std::string::npos) << r.err;  // progress on the terminal
    ASSERT_TRUE(fileExists(dir + "/easy.log"));
    shell("ompl_benchmark_statistics '" + dir + "/easy.log' -d '" + dir + "/easy.db'", dir);
    const std::string query =
        "import sqlite3; c = sqlite3.connect('" + dir +
        "/easy.db'); "
        "rows = c.execute('SELECT plannerConfigs.name, COUNT(*), SUM(runs.solved), SUM(runs.independently_valid), "
        "MIN(runs.final_length), MAX(runs.acceleration_cost) FROM runs JOIN plannerConfigs ON "
        "runs.plannerid = plannerConfigs.id GROUP BY plannerConfigs.name ORDER BY plannerConfigs.name').fetchall(); "
        "[print(*r) for r in rows]; "
        "print('ipopt', c.execute('SELECT COUNT(runs.ipopt_iterations) FROM runs').fetchone()[0])";
    const std::string table = shell("python3 -c \"" + query + "\"", dir);
    std::istringstream in(table);
    std::string name;
    int runs = 0, solved = 0, valid = 0, planners = 0;
    double length = 0.0, acceleration = 0.0;
    while (in >> name && name != "ipopt")
    {
        ASSERT_TRUE(in >> runs >> solved >> valid >> length >> acceleration) << table;
        ++planners;
        EXPECT_EQ(runs, 2) << name;
        EXPECT_EQ(solved, 2) << name;
        EXPECT_EQ(valid, 2) << name;
        EXPECT_NEAR(length, 2.4, 0.05) << name;  // the straight line of the easy scene
        // Nearly straight paths: OMPL's (shortcut to the line) and ours (the line, eased in and out) accelerate
        // little; a detour around the scene's obstacles would cost hundreds.
        EXPECT_TRUE(acceleration >= 0.0 && acceleration < 20.0) << name << ": " << acceleration;
    }
    EXPECT_EQ(planners, 4) << table;  // the two RRTConnect configurations are told apart
    EXPECT_NE(table.find("geometric_RRTConnect[range=0.5]"), std::string::npos) << table;
    int ipopt = 0;
    in >> ipopt;
    EXPECT_EQ(ipopt, 4) << table;  // our two planners, two runs each
}

TEST(CliBenchmarkBadInput, UnknownPlannerZeroRunsAndMissingFile)
{
    const std::string easy = "'" + problems + "planar_easy.cfg'";
    CliResult r = runCli("benchmark " + easy + " --planners 'RRTConnect,NoSuchPlanner' --runs 1");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("NoSuchPlanner"), std::string::npos) << r.err;
    r = runCli("benchmark " + easy + " --planners RRTConnect --runs 0");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--runs"), std::string::npos) << r.err;
    r = runCli("benchmark " + easy + " --planners 'InteriorPoint[no_such_key=1]' --runs 1");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("no_such_key"), std::string::npos) << r.err;
    r = runCli("benchmark /no/such/problem.cfg --planners RRTConnect");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/no/such/problem.cfg"), std::string::npos) << r.err;
}

TEST(CliRefine, RefinesAPlannedPathAndRefusesAnInvalidOne)
{
    const std::string dir = temporaryDirectory();
    const std::string cfg = "'" + problems + "planar_narrow.cfg'";
    CliResult r = runCli("plan " + cfg + " --planner RRTConnect --seed 2 --simplify-time 0 --time 60 --path-out '" +
                         dir + "/seed.path'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runCli("refine " + cfg + " --path-in '" + dir + "/seed.path' --path-out '" + dir + "/refined.path' --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"refined\": true"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"after_valid\": true"), std::string::npos) << r.out;
    ASSERT_TRUE(fileExists(dir + "/refined.path"));
    const auto number = [&](const std::string &key)
    {
        const std::size_t at = r.out.find("\"" + key + "\": ");
        EXPECT_NE(at, std::string::npos) << key;
        return std::stod(r.out.substr(at + key.size() + 4));
    };
    EXPECT_LT(number("after_acceleration_cost"), number("before_acceleration_cost"));
    EXPECT_LT(number("after_length"), number("before_length"));

    // A path through the wall: bad input, named.
    writeText(dir + "/wall.path", "-1.0 1.0 0.0\n1.0 1.0 0.0\n");
    r = runCli("refine " + cfg + " --path-in '" + dir + "/wall.path' --json");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("wall.path"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    r = runCli("refine " + cfg);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--path-in"), std::string::npos) << r.err;
}

TEST(CliBenchmark, RunsTheCfgPlannerListAsOmplAppDoes)
{
    // OMPL.app's [planner] section: short names, repeated keys, and a planner it cannot make (skipped, as
    // OMPL.app's benchmark skips it).
    const std::string dir = temporaryDirectory();
    std::string cfg = readText(problems + "planar_easy.cfg");
    cfg = cfg.substr(0, cfg.find("[planner]")) +
          "[planner]\nrrtconnect=\nrrtconnect.name=near\nrrtconnect.range=0.5\nrrtconnect=\nrrtconnect.name=far\n"
          "aps=\naps.num_planners=4\nkpiece=\n";
    writeText(dir + "/easy.cfg", cfg);
    const CliResult r = runCli("benchmark '" + dir + "/easy.cfg' --runs 1 --time 1 --log '" + dir + "/easy.log'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("[planner] aps: not a geometric planner ompl_ip knows, skipped"), std::string::npos) << r.err;
    const std::string log = readText(dir + "/easy.log");
    for (const char *name : {"geometric_near", "geometric_far", "geometric_KPIECE1"})
        EXPECT_NE(log.find(name), std::string::npos) << name;
    EXPECT_EQ(log.find("aps"), std::string::npos);
    EXPECT_NE(log.find("3 planners"), std::string::npos) << log.substr(0, 600);
}
