// An OMPL user's own program: their SpaceInformation and validity checker (a lambda over FCL on geometry of their
// own, stricter than the scene, looser, or over a moved world), ompl_ip's planners and refiner given the scene as
// their model. Whatever checker is installed, every path they return passes the user's own
// PathGeometric::check(); a state space that does not fit the scene is refused; a model that does not fit the
// checker is said so.

#include "common/ProblemDefinition.h"
#include "common/UserCheckers.h"

#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/planners/InteriorPointSimplifier.h"
#include "ompl_ip/geometry/PathAcceptance.h"
#include "ompl_ip/planners/SeededInteriorPoint.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <mutex>

using namespace ompl_ip;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using user_checker::Kind;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    ob::ScopedState<> planarState(const ob::SpaceInformationPtr &si, double x, double y, double theta)
    {
        ob::ScopedState<> state(si);
        rigid_body::poseToState(rigid_body::planarPose(x, y, theta), state.get(), 2);
        return state;
    }

    /** Collects OMPL's warnings, and restores the previous output handler when it goes. */
    class WarningCollector : public ompl::msg::OutputHandler
    {
    public:
        WarningCollector() : previous_(ompl::msg::getOutputHandler()) { ompl::msg::useOutputHandler(this); }
        ~WarningCollector() override { ompl::msg::useOutputHandler(previous_); }
        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            if (level == ompl::msg::LOG_WARN)
                warnings_.push_back(text);
        }
        std::vector<std::string> warnings() const
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            return warnings_;
        }

    private:
        ompl::msg::OutputHandler *previous_;
        mutable std::mutex mutex_;
        std::vector<std::string> warnings_;
    };

    /** The planar slot with the user's checker of \e kind (its robot stretched by a twentieth of its length at
        each end, trimmed, or the walls moved by 0.02 robot lengths). */
    struct UserProblem
    {
        Problem problem;
        ScenePtr user;
        ob::SpaceInformationPtr si;
    };

    UserProblem userProblem(const std::string &file, Kind kind)
    {
        UserProblem p{loadProblem(problems + file), nullptr, nullptr};
        p.user = user_checker::userScene(*p.problem.scene, kind, kind == Kind::SHIFTED ? 0.02 : 0.05);
        p.si = user_checker::userSpaceInformation(*p.problem.scene, p.user);
        return p;
    }
}  // namespace

TEST(PathAcceptance, TheSpaceInformationsOwnCheckerDecides)
{
    const UserProblem p = userProblem("planar_narrow.cfg", Kind::STRETCHED);
    const PathAcceptance acceptance(p.si, p.problem.scene);
    EXPECT_FALSE(acceptance.checkerIsOurs());
    // The bar lies along x in front of the upper wall, its tip 0.02 from the wall's face: free for the scene's
    // bar, not for the user's, which reaches 0.05 farther.
    og::PathGeometric path(p.si);
    path.append(planarState(p.si, -1.2, 0.5, 0.0).get());
    path.append(planarState(p.si, -0.77, 0.5, 0.0).get());
    EXPECT_TRUE(acceptance.modelAccepts(path));
    const PathCheck check = acceptance.check(path);
    EXPECT_FALSE(check.accepted);
    EXPECT_EQ(check.defect, PathCheck::Defect::STATE);
    EXPECT_EQ(check.index, 1u);
    EXPECT_NE(check.reason.find("state 1"), std::string::npos) << check.reason;
    EXPECT_FALSE(path.check());
    EXPECT_NEAR(acceptance.modelClearance(path.getState(1)), 0.02, 1e-6);

    // A motion through the wall between two free states: a motion defect, located on the segment.
    og::PathGeometric through(p.si);
    through.append(planarState(p.si, -1.2, 0.5, 0.0).get());
    through.append(planarState(p.si, 1.2, 0.5, 0.0).get());
    const PathCheck motion = acceptance.check(through);
    EXPECT_EQ(motion.defect, PathCheck::Defect::MOTION);
    EXPECT_EQ(motion.index, 0u);
    EXPECT_GT(motion.invalidFraction, motion.lastValidFraction);
    EXPECT_LT(motion.lastValidFraction, 0.5);

    // The first state is checked too.
    og::PathGeometric startsInside(p.si);
    startsInside.append(planarState(p.si, -0.77, 0.5, 0.0).get());
    startsInside.append(planarState(p.si, -1.2, 0.5, 0.0).get());
    EXPECT_EQ(acceptance.check(startsInside).defect, PathCheck::Defect::STATE);
    EXPECT_EQ(acceptance.check(startsInside).index, 0u);

    // With ompl_ip's own checker, the independent check applies, and the path above is accepted.
    auto ours = createSpaceInformation(p.problem.scene);
    const PathAcceptance own(ours, p.problem.scene);
    EXPECT_TRUE(own.checkerIsOurs());
    og::PathGeometric free(ours);
    free.append(planarState(ours, -1.2, 0.5, 0.0).get());
    free.append(planarState(ours, -0.77, 0.5, 0.0).get());
    const PathCheck accepted = own.check(free);
    EXPECT_TRUE(accepted.accepted) << accepted.reason;
    EXPECT_TRUE(accepted.verification.valid);
}

TEST(PathAcceptance, AStateSpaceThatDoesNotFitTheSceneIsRefused)
{
    const Problem problem = loadProblem(problems + "planar_narrow.cfg");
    auto expectRefused = [&](const ob::SpaceInformationPtr &si, const std::string &words)
    {
        for (int planner = 0; planner < 3; ++planner)
            try
            {
                if (planner == 0)
                    InteriorPoint(si, problem.scene);
                else if (planner == 1)
                    InteriorPointSimplifier(si, nullptr, nullptr, problem.scene);
                else
                    SeededInteriorPoint(si, problem.scene);
                ADD_FAILURE() << "planner " << planner << " accepted a space that does not fit: " << words;
            }
            catch (const ompl::Exception &e)
            {
                EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
            }
    };
    // SE(3) for a planar scene.
    expectRefused(std::make_shared<ob::SpaceInformation>(
                      rigid_body::createStateSpace(3, Eigen::Vector3d(-2, -2, -2), Eigen::Vector3d(2, 2, 2))),
                  "must be an ompl::base::SE2StateSpace");
    // A vector space.
    auto vector = std::make_shared<ob::RealVectorStateSpace>(3);
    vector->setBounds(-2, 2);
    expectRefused(std::make_shared<ob::SpaceInformation>(vector), "must be an ompl::base::SE2StateSpace");
    // Other bounds.
    expectRefused(std::make_shared<ob::SpaceInformation>(
                      rigid_body::createStateSpace(2, Eigen::Vector3d(-2, -3, 0), Eigen::Vector3d(2, 2, 0))),
                  "bounds along y, [-3, 2], are not the scene's, [-2, 2]");
}

class UserChecker : public ::testing::TestWithParam<Kind>
{
};

TEST_P(UserChecker, InteriorPointReturnsOnlyPathsTheUsersCheckerAccepts)
{
    const UserProblem p = userProblem("planar_narrow.cfg", GetParam());
    unsigned int solved = 0;
    for (unsigned long seed = 1; seed <= 4; ++seed)
    {
        auto pdef = problemDefinition(p.si, p.problem);
        InteriorPoint planner(p.si, p.problem.scene);
        planner.setRandomSeed(seed);
        planner.setProblemDefinition(pdef);
        planner.setup();
        const ob::PlannerStatus status = planner.solve(ob::timedPlannerTerminationCondition(5.0));
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            ++solved;
            EXPECT_TRUE(pdef->getSolutionPath()->as<og::PathGeometric>()->check())
                << user_checker::name(GetParam()) << ", seed " << seed;
        }
        else
            EXPECT_NE(status, ob::PlannerStatus::APPROXIMATE_SOLUTION) << "no approximate path fails the check";
    }
    // A robot that reaches farther is met by a larger margin where the checker disagrees; walls that are elsewhere
    // than the model's are no model to optimize on (the checker's slot is narrower than the model's by its shift):
    // only that nothing wrong comes out is asked there.
    if (GetParam() != Kind::SHIFTED)
    {
        EXPECT_GT(solved, 0u) << user_checker::name(GetParam());
    }
}

TEST_P(UserChecker, TheSimplifierReturnsOnlyPathsTheUsersCheckerAccepts)
{
    const UserProblem p = userProblem("planar_narrow.cfg", GetParam());
    InteriorPointSimplifier refiner(p.si, nullptr, nullptr, p.problem.scene);
    unsigned int refined = 0;
    for (int run = 0; run < 4; ++run)
    {
        auto pdef = problemDefinition(p.si, p.problem);
        og::RRTConnect rrt(p.si);
        rrt.setProblemDefinition(pdef);
        rrt.setup();
        ASSERT_EQ(static_cast<ob::Planner &>(rrt).solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
        const og::PathGeometric seed = *pdef->getSolutionPath()->as<og::PathGeometric>();
        ASSERT_TRUE(seed.check());
        og::PathGeometric path = seed;
        if (refiner.refine(path, 5.0))
        {
            ++refined;
            EXPECT_TRUE(path.check()) << user_checker::name(GetParam()) << ", run " << run << ": "
                                      << refiner.lastResult().reason;
            EXPECT_LT(path.length(), seed.length());
        }
        else
        {
            // Not refined: the input as it was.
            ASSERT_EQ(path.getStateCount(), seed.getStateCount());
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                EXPECT_EQ(p.si->distance(path.getState(i), seed.getState(i)), 0.0);
        }
    }
    EXPECT_GT(refined, 0u) << user_checker::name(GetParam());
}

TEST_P(UserChecker, SeededInteriorPointReturnsOnlyPathsTheUsersCheckerAccepts)
{
    const UserProblem p = userProblem("planar_narrow.cfg", GetParam());
    for (int run = 0; run < 3; ++run)
    {
        auto pdef = problemDefinition(p.si, p.problem);
        SeededInteriorPoint planner(p.si, p.problem.scene);
        planner.setProblemDefinition(pdef);
        planner.setup();
        const ob::PlannerStatus status = planner.solve(ob::timedPlannerTerminationCondition(5.0));
        if (GetParam() != Kind::SHIFTED)
        {
            EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << user_checker::name(GetParam());
        }
        // Every path it added, not only the best (an approximate seed's too).
        for (const ob::PlannerSolution &solution : pdef->getSolutions())
            EXPECT_TRUE(solution.path_->as<og::PathGeometric>()->check())
                << user_checker::name(GetParam()) << ", run " << run << ", " << solution.plannerName_;
    }
}

INSTANTIATE_TEST_SUITE_P(Kinds, UserChecker, ::testing::Values(Kind::STRETCHED, Kind::TRIMMED, Kind::SHIFTED),
                         [](const ::testing::TestParamInfo<Kind> &info)
                         { return std::string(user_checker::name(info.param)); });

TEST(UserChecker, ASpatialProblemToo)
{
    const UserProblem p = userProblem("cartesian_narrow.cfg", Kind::STRETCHED);
    auto pdef = problemDefinition(p.si, p.problem);
    InteriorPoint planner(p.si, p.problem.scene);
    planner.setProblemDefinition(pdef);
    planner.setup();
    if (planner.solve(ob::timedPlannerTerminationCondition(10.0)) == ob::PlannerStatus::EXACT_SOLUTION)
    {
        EXPECT_TRUE(pdef->getSolutionPath()->as<og::PathGeometric>()->check());
    }
    og::PathGeometric path(p.si);
    {
        auto seedDefinition = problemDefinition(p.si, p.problem);
        og::RRTConnect rrt(p.si);
        rrt.setProblemDefinition(seedDefinition);
        rrt.setup();
        ASSERT_EQ(static_cast<ob::Planner &>(rrt).solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
        path = *seedDefinition->getSolutionPath()->as<og::PathGeometric>();
    }
    InteriorPointSimplifier refiner(p.si, nullptr, nullptr, p.problem.scene);
    if (refiner.refine(path, 10.0))
    {
        EXPECT_TRUE(path.check()) << refiner.lastResult().reason;
    }
}

TEST(UserChecker, InteriorPointSaysWhenTheModelDoesNotFitTheChecker)
{
    const UserProblem p = userProblem("planar_narrow.cfg", Kind::STRETCHED);
    WarningCollector collector;
    auto pdef = problemDefinition(p.si, p.problem);
    InteriorPoint planner(p.si, p.problem.scene);
    planner.setRandomSeed(1);
    planner.setProblemDefinition(pdef);
    planner.setup();
    const ob::PlannerStatus status = planner.solve(ob::timedPlannerTerminationCondition(10.0));
    const std::vector<std::string> warnings = collector.warnings();
    std::size_t disagreements = 0;
    for (const std::string &warning : warnings)
        if (warning.find("the SpaceInformation's validity checker rejects") != std::string::npos)
        {
            ++disagreements;
            EXPECT_NE(warning.find("the model's clearance there"), std::string::npos) << warning;
        }
    EXPECT_EQ(disagreements, 1u) << "once per solve";
    EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << "the raised margin lets it pass";
    if (status == ob::PlannerStatus::EXACT_SOLUTION)
    {
        EXPECT_TRUE(pdef->getSolutionPath()->as<og::PathGeometric>()->check());
    }
}
