#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/planners/PlannerRegistry.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/geometric/planners/informedtrees/BITstar.h>

#include <gtest/gtest.h>

using namespace ompl_ip;

TEST(PlannerSpec, ParsesNamesAndParameters)
{
    PlannerSpec spec = PlannerSpec::parse("RRTConnect");
    EXPECT_EQ(spec.name, "RRTConnect");
    EXPECT_TRUE(spec.parameters.empty());
    spec = PlannerSpec::parse(" RRT[range=0.5, goal_bias = 0.1 ] ");
    EXPECT_EQ(spec.name, "RRT");
    EXPECT_EQ(spec.parameters.at("range"), "0.5");
    EXPECT_EQ(spec.parameters.at("goal_bias"), "0.1");
    EXPECT_EQ(spec.str(), "RRT[goal_bias=0.1,range=0.5]");
    for (const char *bad : {"", "[range=1]", "RRT[range=1", "RRT]", "RRT[range]", "RRT[=1]"})
        EXPECT_THROW(PlannerSpec::parse(bad), InputError) << bad;
}

TEST(PlannerRegistry, CreatesEveryRegisteredPlannerInSE2AndSE3)
{
    for (unsigned int dim : {2u, 3u})
    {
        auto scene = std::make_shared<Scene>(dim, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1),
                                             std::vector<OrientedBox>{}, KeypointRobot::bar(dim, 0.5, 0.1, 3));
        auto si = createSpaceInformation(scene);
        for (const std::string &name : PlannerRegistry::instance().names())
        {
            ompl::base::PlannerPtr planner = PlannerRegistry::instance().create(PlannerSpec{name, {}, ""}, si);
            ASSERT_TRUE(planner) << name;
        }
    }
}

TEST(PlannerRegistry, NamesAreCaseInsensitiveWithOmplAppAliases)
{
    auto scene = std::make_shared<Scene>(2, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1),
                                         std::vector<OrientedBox>{}, KeypointRobot::bar(2, 0.5, 0.1, 3));
    auto si = createSpaceInformation(scene);
    const PlannerRegistry &registry = PlannerRegistry::instance();
    EXPECT_EQ(registry.create(PlannerSpec::parse("rrtconnect"), si)->getName(), "RRTConnect");
    EXPECT_EQ(registry.create(PlannerSpec::parse("kpiece"), si)->getName(), "KPIECE1");
    // BIT* (which benchmark logs may call kBITstar in OMPL 1.5.2) by either name.
    EXPECT_TRUE(
        std::dynamic_pointer_cast<ompl::geometric::BITstar>(registry.create(PlannerSpec::parse("BITstar"), si)));
    EXPECT_TRUE(
        std::dynamic_pointer_cast<ompl::geometric::BITstar>(registry.create(PlannerSpec::parse("kBITstar"), si)));
    auto rrt = registry.create(PlannerSpec::parse("RRT[range=0.25]"), si);
    EXPECT_EQ(rrt->params().getParams().at("range")->getValue(), "0.25");
    // Every geometric planner key of OMPL.app's benchmark configuration files.
    for (const char *key : {"rrtconnect", "lazyrrt",    "lazyprm",     "kpiece",  "bkpiece", "lbkpiece",
                            "est",        "biest",      "projest",     "sbl",     "prm",     "rrt",
                            "rrtxstatic", "bitstar",    "abitstar",    "aitstar", "stride",  "pdst",
                            "rrtstar",    "prmstar",    "lazyprmstar", "spars",   "spars2",  "sst",
                            "lbtrrt",     "lazylbtrrt", "trrt",        "fmt",     "bfmt",    "anytimepathshortening",
                            "cforest"})
        EXPECT_TRUE(registry.has(key)) << key;
    EXPECT_EQ(registry.canonicalName("spars2"), "SPARStwo");
    EXPECT_EQ(registry.canonicalName("lbkpiece"), "LBKPIECE1");
    EXPECT_EQ(registry.canonicalName("aps"), "aps");  // not a planner: left as written
}

TEST(PlannerRegistry, RejectsUnknownPlannersAndParametersClearly)
{
    auto scene = std::make_shared<Scene>(2, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1),
                                         std::vector<OrientedBox>{}, KeypointRobot::bar(2, 0.5, 0.1, 3));
    auto si = createSpaceInformation(scene);
    const PlannerRegistry &registry = PlannerRegistry::instance();
    try
    {
        registry.create(PlannerSpec::parse("NoSuch"), si);
        ADD_FAILURE();
    }
    catch (const InputError &e)
    {
        EXPECT_NE(std::string(e.what()).find("NoSuch"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("RRTConnect"), std::string::npos);
    }
    EXPECT_THROW(registry.create(PlannerSpec::parse("RRT[nope=1]"), si), InputError);
    EXPECT_THROW(registry.create(PlannerSpec::parse("RRT[range=abc]"), si), InputError);
}

TEST(PlannerRegistry, RetiredInteriorPointParametersNameTheNewWay)
{
    auto scene = std::make_shared<Scene>(2, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1),
                                         std::vector<OrientedBox>{}, KeypointRobot::bar(2, 0.5, 0.1, 3));
    auto si = createSpaceInformation(scene);
    const PlannerRegistry &registry = PlannerRegistry::instance();
    for (const char *name : {"InteriorPoint", "SeededInteriorPoint"})
    {
        const ompl::base::PlannerPtr planner = registry.create(PlannerSpec::parse(name), si);
        const bool direct = std::string(name) == "InteriorPoint";
        for (const auto &[key, way] : InteriorPoint::retiredParameters())
        {
            SCOPED_TRACE(key);
            EXPECT_FALSE(planner->params().hasParam(key)) << "a retired parameter is still declared";
            if (!direct)
                continue;
            try
            {
                registry.create(PlannerSpec::parse(std::string(name) + "[" + key + "=1]"), si);
                ADD_FAILURE() << "accepted";
            }
            catch (const InputError &e)
            {
                EXPECT_NE(std::string(e.what()).find("no longer"), std::string::npos) << e.what();
                EXPECT_NE(std::string(e.what()).find(way), std::string::npos) << e.what();
            }
        }
    }
    // A name that never was a parameter is still unknown.
    try
    {
        registry.create(PlannerSpec::parse("InteriorPoint[nope=1]"), si);
        ADD_FAILURE();
    }
    catch (const InputError &e)
    {
        EXPECT_NE(std::string(e.what()).find("has no parameter"), std::string::npos) << e.what();
    }
}
