#include "ompl_ip/geodesic/GeodesicFieldCache.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>

using namespace ompl_ip;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    HeatMethodSettings coarse()
    {
        HeatMethodSettings settings;
        settings.resolution = 40;
        return settings;
    }
}  // namespace

TEST(GeodesicFieldCache, OneHeatMethodPerSceneAndSettingsAndOneFieldPerGoal)
{
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    const Problem again = loadProblem(problems + "planar_narrow.cfg");  // the same file: another scene object
    const auto heat = GeodesicFieldCache::heatMethod(problem.scene, coarse());
    EXPECT_EQ(GeodesicFieldCache::heatMethod(problem.scene, coarse()), heat);
    HeatMethodSettings finer = coarse();
    finer.resolution = 50;
    EXPECT_NE(GeodesicFieldCache::heatMethod(problem.scene, finer), heat);
    EXPECT_NE(GeodesicFieldCache::heatMethod(again.scene, coarse()), heat);

    const Eigen::Vector3d goal = problem.goal.translation(), other = problem.start.translation();
    const GeodesicFieldPtr field = GeodesicFieldCache::field(heat, goal);
    EXPECT_EQ(GeodesicFieldCache::field(heat, goal), field);
    EXPECT_NE(GeodesicFieldCache::field(heat, other), field);
    // Held by no one, an entry goes; asked again, it is built again.
    const std::pair<std::size_t, std::size_t> before = GeodesicFieldCache::liveEntries();
    const GeodesicField *address = field.get();
    {
        GeodesicFieldPtr dropped = GeodesicFieldCache::field(heat, other);
        EXPECT_EQ(GeodesicFieldCache::liveEntries().second, before.second + 1);
    }
    EXPECT_EQ(GeodesicFieldCache::liveEntries().second, before.second);
    EXPECT_EQ(GeodesicFieldCache::field(heat, goal).get(), address) << "still held";
}

TEST(GeodesicFieldCache, TwoThreadsAskingForOneFieldGetOneObject)
{
    const Problem problem = loadProblem(problems + "cartesian_narrow.cfg");
    const auto heat = GeodesicFieldCache::heatMethod(problem.scene, coarse());
    GeodesicFieldPtr first, second;
    std::thread a([&] { first = GeodesicFieldCache::field(heat, problem.goal.translation()); });
    std::thread b([&] { second = GeodesicFieldCache::field(heat, problem.goal.translation()); });
    a.join();
    b.join();
    ASSERT_TRUE(first);
    EXPECT_EQ(first, second);
}

TEST(GeodesicFieldCache, AnInterruptedBuildLeavesNothingBehind)
{
    const Problem problem = loadProblem(problems + "cartesian_narrow.cfg");
    const auto heat = GeodesicFieldCache::heatMethod(problem.scene, coarse());
    const Eigen::Vector3d goal = problem.goal.translation() + Eigen::Vector3d(0.01, 0.0, 0.0);
    EXPECT_THROW(GeodesicFieldCache::field(heat, goal, [] { return true; }), Interrupted);
    const GeodesicFieldPtr field = GeodesicFieldCache::field(heat, goal);
    ASSERT_TRUE(field);
    EXPECT_LT((field->goal() - goal).norm(), 1e-12);
}

TEST(GeodesicFieldCache, PlannersOnOneSceneAndGoalShareTheirField)
{
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    std::vector<std::shared_ptr<InteriorPoint>> planners;
    for (int i = 0; i < 2; ++i)
    {
        auto si = createSpaceInformation(problem.scene);
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        ompl::base::ScopedState<> start(si), goal(si);
        start[0] = problem.start.translation().x();
        start[1] = problem.start.translation().y();
        start[2] = Eigen::Rotation2Dd(problem.start.linear().topLeftCorner<2, 2>()).angle();
        goal[0] = problem.goal.translation().x();
        goal[1] = problem.goal.translation().y();
        goal[2] = Eigen::Rotation2Dd(problem.goal.linear().topLeftCorner<2, 2>()).angle();
        pdef->setStartAndGoalStates(start, goal);
        auto planner = std::make_shared<InteriorPoint>(si, problem.scene);
        planner->setProblemDefinition(pdef);
        planner->setup();
        planners.push_back(planner);
    }
    ASSERT_TRUE(planners[0]->problemField());
    EXPECT_EQ(planners[0]->problemField(), planners[1]->problemField());
}
