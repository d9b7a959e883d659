#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ompl_ip;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    const char *spatialCfg = R"([problem]
name = spatial test
start.x = -1.0
start.y = 0.5
start.z = 0.25
start.axis.x = 0.0
start.axis.y = 0.0
start.axis.z = 2.0
start.theta = 1.5707963267948966
goal.x = 1.0
goal.y = 0.0
goal.z = 0.0
goal.axis.x = 1.0
goal.axis.y = 0.0
goal.axis.z = 0.0
goal.theta = 0.0
volume.min.x = -2
volume.min.y = -2
volume.min.z = -1
volume.max.x = 2
volume.max.y = 2
volume.max.z = 1
threshold = 0.01
some.unknown.key = 3

[robot]
sphere.1 = 0.0 0.0 0.0 0.1
sphere.2 = 0.3 0.0 0.0 0.05
sphere.10 = 0.0 0.3 0.0 0.05
end_effector = 10

[obstacles]
box.1 = 0.0 1.5 0.0 0.2 1.0 2.0
box.2 = 0.0 -1.5 0.0 0.2 1.0 2.0 0.0 0.0 0.7853981633974483

[goal_set]
grid.min = 1.0 -0.5 -0.5
grid.max = 1.5 0.5 0.5
grid.count = 2 3 1

[benchmark]
time_limit = 5.5
mem_limit = 2048
run_count = 7
output = results/
simplify = 0

[planner]
rrtconnect =
rrtconnect.range = 0.5
rrtconnect.name = fast
kpiece.goal_bias = 0.1

[extras]
whatever = 1
)";
}  // namespace

TEST(ProblemFile, ReadsEverySpatialKey)
{
    const Problem p = parseProblem(spatialCfg, "spatial.cfg");
    EXPECT_EQ(p.name, "spatial test");
    ASSERT_EQ(p.scene->dimension(), 3u);
    EXPECT_TRUE(p.start.translation().isApprox(Eigen::Vector3d(-1.0, 0.5, 0.25)));
    // Axis-angle (0, 0, 2) with pi/2: a quarter turn about z, the axis normalised.
    EXPECT_TRUE(p.start.linear().isApprox(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
    EXPECT_TRUE(p.goal.linear().isApprox(Eigen::Matrix3d::Identity()));
    EXPECT_TRUE(p.scene->lowerBound().isApprox(Eigen::Vector3d(-2, -2, -1)));
    EXPECT_TRUE(p.scene->upperBound().isApprox(Eigen::Vector3d(2, 2, 1)));
    ASSERT_TRUE(p.threshold);
    EXPECT_DOUBLE_EQ(*p.threshold, 0.01);

    const KeypointRobot &robot = p.scene->robot();
    ASSERT_EQ(robot.keypointCount(), 3u);  // sorted by number: 1, 2, 10
    EXPECT_DOUBLE_EQ(robot.keypoints()[0].radius, 0.1);
    EXPECT_TRUE(robot.keypoints()[2].position.isApprox(Eigen::Vector3d(0.0, 0.3, 0.0)));
    EXPECT_EQ(robot.endEffector(), 2u);

    ASSERT_EQ(p.scene->obstacles().size(), 2u);
    EXPECT_EQ(p.obstacleKeys, (std::vector<std::string>{"box.1", "box.2"}));
    EXPECT_TRUE(p.scene->obstacles()[1].extents.isApprox(Eigen::Vector3d(0.2, 1.0, 2.0)));
    EXPECT_TRUE(p.scene->obstacles()[1].rotation.isApprox(
        Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix()));

    ASSERT_EQ(p.goalSet.size(), 6u);
    EXPECT_TRUE(p.goalSet.front().translation().isApprox(Eigen::Vector3d(1.0, -0.5, -0.5)));
    EXPECT_TRUE(p.goalSet.back().translation().isApprox(Eigen::Vector3d(1.5, 0.5, -0.5)));
    EXPECT_TRUE(p.goalSet.back().linear().isApprox(p.goal.linear()));

    EXPECT_DOUBLE_EQ(*p.benchmark.timeLimit, 5.5);
    EXPECT_DOUBLE_EQ(*p.benchmark.memoryLimit, 2048);
    EXPECT_EQ(*p.benchmark.runCount, 7u);
    EXPECT_EQ(*p.benchmark.output, "results/");
    EXPECT_FALSE(*p.benchmark.simplify);

    ASSERT_EQ(p.planners.size(), 2u);
    EXPECT_EQ(p.planners[0].planner, "rrtconnect");
    EXPECT_EQ(p.planners[0].label, "fast");
    EXPECT_EQ(p.planners[0].parameters.at("range"), "0.5");
    EXPECT_EQ(p.planners[1].planner, "kpiece");
    EXPECT_EQ(p.planners[1].parameters.at("goal_bias"), "0.1");
}

TEST(ProblemFile, PlanarWhenThereAreNoZOrAxisKeys)
{
    const Problem p = loadProblem(problems + "planar_narrow.cfg");
    EXPECT_EQ(p.scene->dimension(), 2u);
    EXPECT_EQ(p.name, "planar_narrow");
    EXPECT_NEAR(rigid_body::yaw(p.start), M_PI / 2, 1e-12);
    EXPECT_EQ(p.scene->robot().keypointCount(), 10u);
    EXPECT_EQ(p.scene->obstacles().size(), 2u);
    EXPECT_FALSE(p.threshold);
}

TEST(ProblemFile, ThePaperScenesHaveTheirGoalSetsAllValid)
{
    const std::pair<const char *, std::size_t> scenes[] = {
        {"planar_narrow.cfg", 28}, {"cartesian_narrow.cfg", 32}, {"cartesian_maze.cfg", 36}, {"planar_easy.cfg", 6}};
    for (const auto &[file, goals] : scenes)
    {
        const Problem p = loadProblem(problems + file);
        EXPECT_EQ(p.goalSet.size(), goals) << file;
        EXPECT_NO_THROW(validateProblem(p)) << file;  // start, goal and every goal of the set are valid
    }
}

TEST(ProblemFile, ThePassagesAreNarrowerThanTheRobotAndWiderThanItsThickness)
{
    // planar_narrow: the slot between the two boxes.
    const Problem planar = loadProblem(problems + "planar_narrow.cfg");
    const auto &b = planar.scene->obstacles();
    const double slot = (b[0].center.y() - 0.5 * b[0].extents.y()) - (b[1].center.y() + 0.5 * b[1].extents.y());
    EXPECT_NEAR(slot, 0.14, 1e-12);
    EXPECT_GT(slot, 2 * planar.scene->robot().minRadius());
    EXPECT_LT(slot, 2 * planar.scene->robot().boundingRadius());
    // The robot cannot cross the wall upright at the passage: it must turn.
    Eigen::Isometry3d upright = rigid_body::planarPose(0.0, 0.0, M_PI / 2);
    EXPECT_LT(planar.scene->keypointClearance(upright), 0.0);
    EXPECT_GT(planar.scene->keypointClearance(rigid_body::planarPose(0.0, 0.0, 0.0)), 0.0);
}

TEST(ProblemFile, RejectsInconsistentOrBadValues)
{
    auto expectError = [](const std::string &text, std::initializer_list<std::string> mentions)
    {
        try
        {
            parseProblem(text, "bad.cfg");
            ADD_FAILURE() << "no error for:\n" << text;
        }
        catch (const InputError &e)
        {
            for (const std::string &m : mentions)
                EXPECT_NE(std::string(e.what()).find(m), std::string::npos) << m << " not in: " << e.what();
        }
    };
    const std::string base = spatialCfg;
    auto replace = [&](const std::string &from, const std::string &to)
    {
        std::string s = base;
        const std::size_t at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return s.replace(at, from.size(), to);
    };
    expectError(replace("start.z = 0.25\n", ""), {"bad.cfg", "start.z", "missing"});
    expectError(replace("sphere.2 = 0.3 0.0 0.0 0.05", "sphere.2 = 0.3 0.0 0.0 -0.05"),
                {"bad.cfg:28", "sphere.2", "radius"});
    expectError(replace("end_effector = 10", "end_effector = 4"), {"end_effector", "4", "no sphere"});
    expectError(replace("grid.count = 2 3 1", "grid.count = 2 3.5 1"), {"grid.count", "whole number"});
    expectError(replace("run_count = 7", "run_count = 0"), {"run_count", "whole number"});
    expectError(replace("time_limit = 5.5", "time_limit = -1"), {"time_limit", "positive"});
    expectError(replace("simplify = 0", "simplify = maybe"), {"simplify", "maybe"});
    expectError(replace("volume.max.z = 1", "volume.max.z = -1"), {"volume.max.z", "must exceed"});
    expectError(replace("threshold = 0.01", "threshold = inf"), {"threshold", "not a finite number"});
    expectError(replace("[robot]\n", "[robot]\nsphere.x = 0 0 0 1\n"), {"sphere.x", "whole number"});
    expectError(replace("start.axis.z = 2.0", "start.axis.z = 0.0"), {"start", "axis", "zero"});
    expectError("name = outside\n[problem]\n", {"bad.cfg", "outside any [section]"});
    expectError("[robot]\nbar = 1 0.1 3\n", {"bad.cfg", "[problem] section is missing"});
    expectError(replace("[robot]\nsphere.1 = 0.0 0.0 0.0 0.1\nsphere.2 = 0.3 0.0 0.0 0.05\nsphere.10 = 0.0 0.3 0.0 "
                        "0.05\nend_effector = 10\n",
                        ""),
                {"the robot is missing"});
}

TEST(ProblemFile, ValidateNamesTheObstacleHit)
{
    std::string text = spatialCfg;
    text.replace(text.find("goal.y = 0.0"), 12, "goal.y = 1.5");
    text.replace(text.find("goal.x = 1.0"), 12, "goal.x = 0.0");
    const Problem p = parseProblem(text, "hit.cfg");
    try
    {
        validateProblem(p);
        ADD_FAILURE() << "the goal is inside box.1";
    }
    catch (const InputError &e)
    {
        EXPECT_NE(std::string(e.what()).find("[problem] goal"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("box.1"), std::string::npos) << e.what();
    }
}

namespace
{
    /** A planar sphere-robot problem with \e extra appended to its [problem] section and \e planners as its
        [planner] section. */
    std::string planarCfg(const std::string &extra, const std::string &planners = "")
    {
        return "[problem]\nstart.x = -1\nstart.y = 0\nstart.theta = 0\ngoal.x = 1\ngoal.y = 0\ngoal.theta = 0\n"
               "volume.min.x = -2\nvolume.min.y = -2\nvolume.max.x = 2\nvolume.max.y = 2\n" +
               extra + "\n[robot]\nsphere.0 = 0 0 0.1\n\n[planner]\n" + planners;
    }

    /** The message of the InputError parsing \e text throws (empty when it throws none). */
    std::string inputError(const std::string &text)
    {
        try
        {
            parseProblem(text, "p.cfg");
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(ProblemFile, RepeatedPlannerKeysAreConfigurationsAsInOmplApp)
{
    // OMPL.app's Home.cfg and Barriers.cfg: each bare `planner =` line is one more configuration, and the keys
    // after it set the latest one.
    const Problem p = parseProblem(planarCfg("",
                                             "prm=\nAPS=\naps.name=APS1\naps.num_planners=1\naps=\n"
                                             "aps.name=APS4\naps.num_planners=4\nrrtstar.name=RRT*\n"),
                                   "p.cfg");
    ASSERT_EQ(p.planners.size(), 4u);
    EXPECT_EQ(p.planners[0].planner, "prm");
    EXPECT_TRUE(p.planners[0].parameters.empty());
    EXPECT_EQ(p.planners[1].planner, "aps");  // keys in lower case, as OMPL.app reads them
    EXPECT_EQ(p.planners[1].label, "APS1");
    EXPECT_EQ(p.planners[1].parameters.at("num_planners"), "1");
    EXPECT_EQ(p.planners[2].label, "APS4");
    EXPECT_EQ(p.planners[2].parameters.at("num_planners"), "4");
    EXPECT_EQ(p.planners[2].line, 21);
    EXPECT_EQ(p.planners[3].planner, "rrtstar");  // a parameter before any bare line starts one
    EXPECT_EQ(p.planners[3].label, "RRT*");
}

TEST(ProblemFile, ReadsEveryProblemKeyOmplAppKnows)
{
    const Problem p =
        parseProblem(planarCfg("objective = length\nobjective.threshold = 0\nsampler = obstacle_based\n"
                               "control = kinematic_car\nstatespace = SE2\nturningradius = 2\nsolution_length = 9"),
                     "p.cfg");
    EXPECT_EQ(p.objective, "length");
    ASSERT_TRUE(p.objectiveThreshold.has_value());
    EXPECT_EQ(*p.objectiveThreshold, 0.0);
    const Problem unknown = parseProblem(planarCfg("objective = happiness"), "p.cfg");
    EXPECT_EQ(unknown.objective, "");  // warned about and ignored, as an unknown key
}

TEST(ProblemFile, CommentsAsOmplAppsParserReadsThem)
{
    // '#' starts a comment anywhere on a line (Program_options), ';' at its start (INI).
    const Problem p = parseProblem(planarCfg("; an INI comment\nthreshold = 0.25 # the goal tolerance"), "p.cfg");
    ASSERT_TRUE(p.threshold.has_value());
    EXPECT_EQ(*p.threshold, 0.25);
}

TEST(ProblemFileBadInput, RepeatedProblemKeyNamesBothLines)
{
    const std::string message = inputError(planarCfg("start.x = 0.5"));
    EXPECT_NE(message.find("p.cfg:12: [problem] start.x"), std::string::npos) << message;
    EXPECT_NE(message.find("given twice (first on line 2)"), std::string::npos) << message;
}

TEST(ProblemFileBadInput, MalformedLinesNameTheirLine)
{
    EXPECT_NE(inputError(planarCfg("just some words")).find("p.cfg:12: \"just some words\" is neither"),
              std::string::npos);
    EXPECT_NE(inputError("x = 1\n" + planarCfg("")).find("p.cfg:1: \"x = 1\" stands outside any [section]"),
              std::string::npos);
    EXPECT_NE(inputError(planarCfg("[meshes")).find("p.cfg:12: \"[meshes\" is not a [section] header"),
              std::string::npos);
}
