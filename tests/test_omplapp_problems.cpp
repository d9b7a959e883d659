// OMPL.app's own problems, unchanged, from a folder named by OMPLAPP_RESOURCES (the environment variable, else the
// CMake cache variable of the same name): OMPL.app's licence forbids redistributing them, so they are never part of
// this project and these tests are skipped when the folder is not given. Each problem file is loaded, its start and
// goal are decided as OMPL.app decides them (benchmarks/common/OmplAppWay.h: OMPL.app's own loading and FCL check),
// RRTConnect plans a short run through `ompl_ip plan`, and OMPL.app's reference paths go through `ompl_ip refine`.

#include "CliRunner.h"
#include "common/OmplAppWay.h"

#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

using namespace ompl_ip;
using namespace ompl_ip::test;

namespace
{
    /** The folder of OMPL.app's resources (holding 2D/ and 3D/), or empty. */
    std::string resources()
    {
        if (const char *env = std::getenv("OMPLAPP_RESOURCES"); env && *env)
            return env;
        return OMPLAPP_RESOURCES_DIR;
    }

    /** One OMPL.app problem and what OMPL.app's own checker makes of it on this machine (issue 11). */
    struct OmplAppProblem
    {
        const char *file;   //!< relative to the resources folder, without ".cfg"
        bool goalCollides;  //!< escape.cfg: its goal collides with its meshes as loaded
        bool quickForRrt;   //!< OMPL.app's RRTConnect solves it in well under a second
        bool hasPath;       //!< OMPL.app ships a reference path (FILE.path)
    };

    const OmplAppProblem kProblems[] = {{"2D/Maze_planar", false, true, true},
                                        {"2D/BugTrap_planar", false, true, true},
                                        {"2D/RandomPolygons_planar", false, true, true},
                                        {"2D/Barriers", false, true, true},
                                        {"2D/UniqueSolutionMaze", false, false, true},
                                        {"3D/Easy", false, true, true},
                                        {"3D/cubicles", false, true, true},
                                        {"3D/Twistycool", false, false, true},
                                        {"3D/bugtrap", false, false, false},
                                        {"3D/alpha-1.5", false, false, true},
                                        {"3D/Abstract", false, false, false},
                                        {"3D/Home", false, false, false},
                                        {"3D/Apartment", false, false, true},
                                        {"3D/spirelli", false, false, true},
                                        {"3D/escape", true, false, true}};

    class OmplAppProblems : public ::testing::TestWithParam<OmplAppProblem>
    {
    protected:
        void SetUp() override
        {
            if (resources().empty())
                GTEST_SKIP() << "OMPLAPP_RESOURCES is not set: OMPL.app's problems are not run (set it to a folder "
                                "holding OMPL.app's resources/2D and resources/3D)";
            cfg_ = resources() + "/" + GetParam().file + ".cfg";
            if (!std::filesystem::exists(cfg_))
                GTEST_SKIP() << cfg_ << " does not exist";
        }

        std::string cfg_;
    };

    std::string nameOf(const ::testing::TestParamInfo<OmplAppProblem> &info)
    {
        std::string name = info.param.file;
        for (char &c : name)
            if (!std::isalnum(static_cast<unsigned char>(c)))
                c = '_';
        return name;
    }
}  // namespace

TEST_P(OmplAppProblems, StartAndGoalAreDecidedAsOmplAppDecidesThem)
{
    const Problem problem = loadProblem(cfg_);
    const omplapp_way::Setup reference = omplapp_way::setUp(cfg_);
    auto si = createSpaceInformation(problem.scene);
    const ompl::base::SpaceInformationPtr &referenceSi = reference.simple->getSpaceInformation();
    const ompl::base::ProblemDefinitionPtr &referencePdef = reference.simple->getProblemDefinition();
    // The same bounds and the same answer for the start and the goal.
    const auto &bounds = referenceSi->getStateSpace()
                             ->as<ompl::base::CompoundStateSpace>()
                             ->getSubspace(0)
                             ->as<ompl::base::RealVectorStateSpace>()
                             ->getBounds();
    for (unsigned int a = 0; a < problem.scene->dimension(); ++a)
    {
        EXPECT_NEAR(problem.scene->lowerBound()[a], bounds.low[a], 1e-9) << a;
        EXPECT_NEAR(problem.scene->upperBound()[a], bounds.high[a], 1e-9) << a;
    }
    ompl::base::ScopedState<> start(si), goal(si);
    rigid_body::poseToState(problem.start, start.get(), problem.scene->dimension());
    rigid_body::poseToState(problem.goal, goal.get(), problem.scene->dimension());
    const auto *referenceGoal = referencePdef->getGoal()->as<ompl::base::GoalState>();
    EXPECT_TRUE(referenceSi->isValid(referencePdef->getStartState(0)));
    EXPECT_TRUE(si->isValid(start.get()));
    EXPECT_EQ(si->isValid(goal.get()), referenceSi->isValid(referenceGoal->getState()));
    EXPECT_EQ(si->isValid(goal.get()), !GetParam().goalCollides);
    if (GetParam().goalCollides)
    {
        try
        {
            validateProblem(problem);
            ADD_FAILURE() << "validateProblem accepted a goal in collision";
        }
        catch (const InputError &e)
        {
            EXPECT_NE(std::string(e.what()).find("[problem] goal"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("in collision with the world mesh"), std::string::npos) << e.what();
        }
    }
    else
        EXPECT_NO_THROW(validateProblem(problem));
}

TEST_P(OmplAppProblems, RrtConnectPlansThroughOmplIpPlan)
{
    if (GetParam().goalCollides)
    {
        const CliResult r = runCli("plan '" + cfg_ + "' --planner RRTConnect --time 1 --json");
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_NE(r.err.find("goal"), std::string::npos) << r.err;
        return;
    }
    const double limit = GetParam().quickForRrt ? 10.0 : 2.0;
    const CliResult r =
        runCli("plan '" + cfg_ + "' --planner RRTConnect --seed 1 --json --time " + std::to_string(limit));
    ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1) << r.err;
    // The exit code tells the outcome, and never a path reported valid that the independent check refuses.
    EXPECT_EQ(r.exitCode == 0, jsonField(r.out, "valid") == "true") << r.out;
    if (jsonField(r.out, "valid") == "true")
    {
        EXPECT_EQ(jsonField(r.out, "exact"), "true") << r.out;
    }
    if (GetParam().quickForRrt)
    {
        EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
        EXPECT_EQ(jsonField(r.out, "valid"), "true") << r.out;
    }
    EXPECT_EQ(jsonField(r.out, "setup_time").empty(), false) << r.out;
}

TEST_P(OmplAppProblems, OurPlannersReportOnlyIndependentlyValidPathsAndSeededSolvesTheQuickOnes)
{
    if (GetParam().goalCollides || !GetParam().quickForRrt)
        GTEST_SKIP() << GetParam().file << ": not one of the quick problems";
    for (const char *planner : {"InteriorPoint", "SeededInteriorPoint"})
    {
        const CliResult r = runCli("plan '" + cfg_ + "' --planner " + planner + " --seed 2 --json --time 60");
        ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1) << planner << ": " << r.err;
        EXPECT_EQ(jsonField(r.out, "exact"), jsonField(r.out, "valid")) << planner << ": " << r.out;
        EXPECT_EQ(r.exitCode == 0, jsonField(r.out, "valid") == "true") << planner << ": " << r.out;
        // SeededInteriorPoint solves every quick problem in every run of the benchmarks (at most 20 s; it ends when
        // solved): it must here. InteriorPoint alone must solve the planar ones (below).
        if (std::string(planner) == "SeededInteriorPoint")
        {
            EXPECT_EQ(r.exitCode, 0) << planner << ": " << r.out << r.err;
        }
    }
}

TEST_P(OmplAppProblems, InteriorPointAloneSolvesThePlanarProblems)
{
    // The planar mazes' thin walls: the flow's route rounds their ends closer than the robot's body reaches, and
    // the route kept off them (centredRoute()) is what the first solves start from.
    if (std::string(GetParam().file).rfind("2D/", 0) != 0)
        GTEST_SKIP() << GetParam().file << ": not planar";
    const CliResult r = runCli("plan '" + cfg_ + "' --planner InteriorPoint --seed 1 --json --time 20");
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_EQ(jsonField(r.out, "valid"), "true") << r.out;
}

TEST_P(OmplAppProblems, RefineAcceptsOmplAppsReferencePathAndKeepsItValid)
{
    if (!GetParam().hasPath || GetParam().goalCollides)
        GTEST_SKIP() << GetParam().file << " has no reference path to refine";
    const std::string path = resources() + "/" + GetParam().file + ".path";
    const CliResult r = runCli("refine '" + cfg_ + "' --path-in '" + path + "' --time 10 --json");
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_EQ(jsonField(r.out, "after_valid"), "true") << r.out;
    if (jsonField(r.out, "refined") == "true")
    {
        EXPECT_LE(std::stod(jsonField(r.out, "after_length")), std::stod(jsonField(r.out, "before_length")) + 1e-9)
            << r.out;
    }
}

INSTANTIATE_TEST_SUITE_P(Files, OmplAppProblems, ::testing::ValuesIn(kProblems), nameOf);
