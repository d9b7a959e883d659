// The cost of one state validity check on OMPL.app's problems: ompl_ip's FclStateValidityChecker (as
// `ompl_ip plan` builds it, OMPL.app's semantics) against a bare fcl::collide between the robot's and the world's
// BVHs built OMPL.app's way (benchmarks/common/OmplAppWay.h), on the same uniformly sampled states, and whether the
// two agree on every one of them. One table row per problem file.
//
//   omplapp_validity_benchmark [--samples N] FILE.cfg...

#include "common/OmplAppWay.h"

#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/util/AllocatorSettings.h"

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

namespace
{
    /** Seconds per call of \e check over \e states, the fastest of three passes. */
    template <typename Check>
    double secondsPerCall(const std::vector<ompl::base::State *> &states, Check check, std::vector<char> &answers)
    {
        double best = std::numeric_limits<double>::infinity();
        for (int pass = 0; pass < 3; ++pass)
        {
            const auto begin = std::chrono::steady_clock::now();
            for (std::size_t i = 0; i < states.size(); ++i)
                answers[i] = check(states[i]) ? 1 : 0;
            best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
        }
        return best / static_cast<double>(states.size());
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl_ip::keepAllocatorWorkspace();  // opt-in, before any factorization (ompl_ip/util/AllocatorSettings.h)
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(1);
    int samples = 20000;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--samples") == 0 && i + 1 < argc)
            samples = std::stoi(argv[++i]);
        else
            files.emplace_back(argv[i]);
    }
    if (files.empty())
    {
        std::fprintf(stderr, "usage: omplapp_validity_benchmark [--samples N] FILE.cfg...\n");
        return 2;
    }
    std::printf(
        "| problem | robot triangles | world triangles | valid samples | bare fcl::collide (us) | ompl_ip check "
        "(us) | ratio | disagreements |\n|---|---|---|---|---|---|---|---|\n");
    for (const std::string &file : files)
    {
        omplapp_way::Setup reference = omplapp_way::setUp(file);
        ompl_ip::Problem problem;
        try
        {
            problem = ompl_ip::loadProblem(file);
        }
        catch (const std::exception &e)
        {
            std::printf("| %s | %s |\n", file.c_str(), e.what());
            continue;
        }
        const ompl::base::SpaceInformationPtr si = ompl_ip::createSpaceInformation(problem.scene);
        const bool planar = problem.scene->dimension() == 2;

        // States sampled uniformly in ompl_ip's space (the bounds are the same as OMPL.app's).
        ompl::base::StateSamplerPtr sampler = si->allocStateSampler();
        std::vector<ompl::base::State *> states(samples);
        for (ompl::base::State *&s : states)
        {
            s = si->allocState();
            sampler->sampleUniform(s);
        }
        std::vector<char> bare(states.size()), ours(states.size());
        const omplapp_way::Model &robot = *reference.robot, &world = *reference.world;
        const double bareSeconds = secondsPerCall(
            states,
            [&](const ompl::base::State *s) {
                return si->satisfiesBounds(s) &&
                       !omplapp_way::collides(robot, world, omplapp_way::transformOf(s, planar));
            },
            bare);
        const double ourSeconds = secondsPerCall(
            states, [&](const ompl::base::State *s) { return si->isValid(s); }, ours);
        std::size_t valid = 0, disagreements = 0;
        for (std::size_t i = 0; i < states.size(); ++i)
        {
            valid += ours[i];
            if (ours[i] != bare[i])
            {
                ++disagreements;
                // Which way, and how close the meshes are there (FCL's distance; 0 when touching).
                std::fprintf(stderr, "%s: state %zu: ompl_ip says %s, bare fcl::collide %s; clearance %g\n",
                             problem.name.c_str(), i, ours[i] ? "valid" : "invalid", bare[i] ? "valid" : "invalid",
                             si->getStateValidityChecker()->clearance(states[i]));
            }
        }
        std::printf("| %s | %d | %d | %zu / %zu | %.2f | %.2f | %.2f | %zu |\n", problem.name.c_str(), robot.num_tris,
                    world.num_tris, valid, states.size(), 1e6 * bareSeconds, 1e6 * ourSeconds, ourSeconds / bareSeconds,
                    disagreements);
        std::fflush(stdout);
        for (ompl::base::State *s : states)
            si->freeState(s);
    }
    return 0;
}
