// Evaluating the trajectory NLP allocates nothing once it is set up: every term's storage is made at setup, so
// Ipopt's callbacks (new point, objective, gradient, constraints, Jacobian, Hessian with multipliers) touch the heap
// not once over many rounds. Counted by replacing the global operator new of this test program.

#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/optimization/MotionProblem.h"
#include "ompl_ip/planners/InteriorPoint.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

namespace
{
    std::atomic<bool> counting{false};
    std::atomic<unsigned long> allocations{0};
}  // namespace

// The replaced global operator new and delete below pair malloc with free; GCC 12 sees through the replacement at
// -O2 -g and warns of a mismatch that is not one (every new and delete of the program is these).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void *operator new(std::size_t size)
{
    if (counting)
        ++allocations;
    if (void *p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}

void operator delete(void *p) noexcept
{
    std::free(p);
}

void operator delete(void *p, std::size_t) noexcept
{
    std::free(p);
}

using namespace ompl_ip;

namespace
{
    /** Allocations over \e rounds evaluation rounds of \e nlp at points near its initial one. */
    unsigned long allocationsOverRounds(TrajectoryNlp &nlp, int rounds)
    {
        std::vector<double> x(nlp.variableCount()), x0(x.size()), gradient(x.size()), g(nlp.constraintCount()),
            jacobian(nlp.jacobianNonzeroCount()), hessian(nlp.hessianNonzeroCount()), lambda(g.size());
        nlp.initialPoint(x0.data());
        std::mt19937 rng(3);
        std::normal_distribution<double> noise(0.0, 0.05);
        for (double &l : lambda)
            l = -std::abs(noise(rng));
        std::vector<std::vector<double>> points(static_cast<std::size_t>(rounds), x0);
        for (auto &point : points)
            for (double &v : point)
                v += noise(rng);
        allocations = 0;
        counting = true;
        for (const auto &point : points)
        {
            nlp.setVariables(point.data());
            volatile double f = nlp.objective();
            (void)f;
            nlp.gradient(gradient.data());
            nlp.constraints(g.data());
            nlp.jacobianValues(jacobian.data());
            nlp.hessianValues(1.0, lambda.data(), hessian.data());
            volatile double violation = nlp.constraintViolation();
            (void)violation;
        }
        counting = false;
        return allocations;
    }

    /** The problem InteriorPoint solves on \e file (its settings, the geodesic field to the cfg goal). */
    std::unique_ptr<TrajectoryNlp> productionNlp(const std::string &file, bool curvature)
    {
        const Problem problem = loadProblem(std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/" + file);
        InteriorPoint planner(createSpaceInformation(problem.scene), problem.scene);
        MotionProblemSettings settings = planner.scaledSettings();
        settings.constraintCurvature = curvature;
        settings.maxStep = 0.0;  // StepBoundConstraint too
        const unsigned int d = problem.scene->dimension();
        const Trajectory initial = Trajectory::straightLine(problem.start, problem.goal, d, 50);
        const Eigen::Vector3d effector =
            problem.goal * problem.scene->robot().keypoints()[problem.scene->robot().endEffector()].position;
        HeatMethodSettings heat;
        heat.resolution = d == 2 ? 100 : 32;
        settings.field = std::make_shared<GeodesicField>(*problem.scene, effector, heat);
        settings.flowWeight = 1.0;
        settings.geodesicWeight = 1.0;
        MotionGoal goal;
        goal.pose = problem.goal;
        goal.angle = initial.configurations()(d == 2 ? 2 : 0, initial.steps());
        return buildMotionProblem(problem.scene, initial, settings, goal);
    }
}  // namespace

class NlpAllocations : public ::testing::TestWithParam<std::pair<const char *, bool>>
{
};

TEST_P(NlpAllocations, NoneOverAHundredEvaluationRounds)
{
    auto nlp = productionNlp(GetParam().first, GetParam().second);
    allocationsOverRounds(*nlp, 1);  // the first round may fill lazily built caches of the geodesic field
    EXPECT_EQ(allocationsOverRounds(*nlp, 100), 0u);
}

TEST(NlpAllocations, TheCounterSeesAnAllocation)
{
    allocations = 0;
    counting = true;
    auto *p = new std::vector<double>(10);
    counting = false;
    delete p;
    EXPECT_GE(allocations.load(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Scenes, NlpAllocations,
                         ::testing::Values(std::make_pair("planar_narrow.cfg", false),
                                           std::make_pair("planar_narrow.cfg", true),
                                           std::make_pair("cartesian_narrow.cfg", false),
                                           std::make_pair("cartesian_maze.cfg", true)),
                         [](const ::testing::TestParamInfo<std::pair<const char *, bool>> &info)
                         {
                             std::string name = info.param.first;
                             return name.substr(0, name.find('.')) + (info.param.second ? "_curvature" : "");
                         });
