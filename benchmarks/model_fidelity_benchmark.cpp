// How well each collision model of the optimizer agrees with the real geometry, on OMPL.app's problems: the states
// of every reference path that OMPL.app's check accepts (OMPL's motion check at its default resolution),
// interpolated at that resolution, and the same states pushed toward their nearest obstacle (moved along the exact
// witness normal by a fraction 0.55-1.45 of their clearance, so that about half collide). FCL on the real meshes
// decides what is free. For each model:
//   (a) of the states FCL finds free, the fraction the model calls penetrating (model clearance < 0);
//   (b) of the states the model calls free, the fraction FCL finds colliding;
//   the clearance error |model - FCL| on the states FCL finds free (median and 95th percentile, robot sizes);
//   the time of one model query.
// Models: "spheres" (the keypoint sphere cover on the world's distance grid) and "mesh" (MeshClearance: the robot
// mesh in patches, FCL's signed distance to the world mesh).
//
//   model_fidelity_benchmark [--patches P] [--max-states N] FILE.cfg FILE.path [FILE.cfg FILE.path ...]

#include "common/Arguments.h"

#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geometry/MeshClearance.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/PathFile.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/AllocatorSettings.h"

#include <boost/program_options.hpp>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{
    /** What one model said of every state. */
    struct Agreement
    {
        std::size_t free{0}, falsePenetrating{0}, modelFree{0}, falseFree{0};
        std::vector<double> errors;  //!< |model - FCL| / robot size, FCL-free states
        double seconds{0.0};
        std::size_t queries{0};

        double quantile(double q)
        {
            if (errors.empty())
                return std::numeric_limits<double>::quiet_NaN();
            std::sort(errors.begin(), errors.end());
            return errors[std::min(errors.size() - 1, static_cast<std::size_t>(q * errors.size()))];
        }
    };

    /** One state: its pose and FCL's verdict. */
    struct Sample
    {
        Eigen::Isometry3d pose;
        bool colliding;
        double clearance;  //!< FCL's distance (free states)
    };

    void measure(const std::vector<Sample> &samples, double size,
                 const std::function<double(const Eigen::Isometry3d &)> &model, Agreement &agreement)
    {
        for (const Sample &s : samples)
        {
            const auto begin = std::chrono::steady_clock::now();
            const double value = model(s.pose);
            agreement.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            ++agreement.queries;
            if (!s.colliding)
            {
                ++agreement.free;
                agreement.falsePenetrating += value < 0.0 ? 1 : 0;
                agreement.errors.push_back(std::abs(value - s.clearance) / size);
            }
            if (value >= 0.0)
            {
                ++agreement.modelFree;
                agreement.falseFree += s.colliding ? 1 : 0;
            }
        }
    }

    double percent(std::size_t part, std::size_t whole)
    {
        return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl_ip::keepAllocatorWorkspace();  // opt-in, before any factorization (ompl_ip/util/AllocatorSettings.h)
    namespace po = boost::program_options;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    unsigned int patches = 8;
    std::size_t maxStates = 1000;
    std::vector<std::string> files;
    po::options_description options("model_fidelity_benchmark [options] FILE.cfg FILE.path ...");
    options.add_options()("patches", po::value(&patches)->default_value(8), "patches of the mesh model")(
        "max-states", po::value(&maxStates)->default_value(1000), "states per path, evenly subsampled")(
        "files", po::value(&files), "problem and path files, in pairs");
    const auto vm = benchmark_arguments::parse(argc, argv, options, "model_fidelity_benchmark", "files", -1);
    if (!vm)
        return 2;
    if (files.empty() || files.size() % 2 != 0 || patches < 1)
    {
        std::fprintf(stderr, "usage: model_fidelity_benchmark [--patches P] [--max-states N] FILE.cfg FILE.path ...\n");
        return 2;
    }
    std::printf(
        "| problem | robot size | states (pushed) | FCL-free | model | (a) free called penetrating | (b) called "
        "free but colliding | clearance error median / p95 (robot sizes) | µs per query |\n"
        "|---|---|---|---|---|---|---|---|---|\n");
    for (std::size_t f = 0; f < files.size(); f += 2)
    {
        try
        {
            const ompl_ip::Problem problem = ompl_ip::loadProblem(files[f]);
            const ompl_ip::ScenePtr &scene = problem.scene;
            if (!scene->meshes().robot)
                throw std::runtime_error("the robot has no mesh");
            auto si = ompl_ip::createSpaceInformation(scene);  // for mesh robots: OMPL.app's motion check
            const ompl_ip::FclStateValidityChecker exact(si, scene);
            ompl::geometric::PathGeometric path = ompl_ip::path_file::read(files[f + 1], si, scene->dimension());
            if (!path.check())
            {
                std::printf("| %s | – | OMPL.app's check rejects the reference path |\n", problem.name.c_str());
                continue;
            }
            path.interpolate();
            const double size = 2.0 * scene->checkedLeverArm();
            const ompl_ip::MeshClearance whole(scene), mesh(scene, patches);
            scene->worldDistance();  // built before the timing
            std::vector<Sample> samples;
            const std::size_t count = path.getStateCount(), kept = std::min(count, maxStates);
            for (std::size_t k = 0; k < kept; ++k)
            {
                const std::size_t i = kept == 1 ? 0 : k * (count - 1) / (kept - 1);
                const Eigen::Isometry3d pose = ompl_ip::rigid_body::stateToPose(path.getState(i), scene->dimension());
                const double clearance = exact.poseClearance(pose);
                samples.push_back({pose, exact.inCollision(pose), clearance});
                // Pushed toward the nearest obstacle by a fraction of the clearance (0.55 to 1.45, in turn: never
                // exactly onto the obstacle, where touching and penetrating cannot be told apart).
                const ompl_ip::ClearanceWitness witness = whole.compute(pose);
                if (clearance > 0.0 && witness.normal.norm() > 0.5)
                {
                    Eigen::Isometry3d pushed = pose;
                    Eigen::Vector3d move = -(0.55 + static_cast<double>(k % 10) / 10.0) * clearance * witness.normal;
                    if (scene->dimension() == 2)
                        move.z() = 0.0;
                    pushed.translation() += move;
                    const double c = exact.poseClearance(pushed);
                    samples.push_back({pushed, exact.inCollision(pushed), c});
                }
            }
            Agreement spheres, patched;
            measure(
                samples, size, [&](const Eigen::Isometry3d &p) { return scene->keypointClearance(p); }, spheres);
            measure(
                samples, size, [&](const Eigen::Isometry3d &p) { return mesh.compute(p).distance; }, patched);
            const std::string states = std::to_string(kept) + " (" + std::to_string(samples.size() - kept) + ")";
            const std::size_t free = spheres.free;
            for (auto [name, a] : {std::pair<std::string, Agreement *>{
                                       "spheres (" + std::to_string(scene->robot().keypointCount()) + ")", &spheres},
                                   {"mesh (" + std::to_string(mesh.patchCount()) + " patches)", &patched}})
                std::printf("| %s | %.2f | %s | %zu | %s | %.1f %% | %.1f %% | %.4f / %.4f | %.1f |\n",
                            problem.name.c_str(), size, states.c_str(), free, name.c_str(),
                            percent(a->falsePenetrating, a->free), percent(a->falseFree, a->modelFree),
                            a->quantile(0.5), a->quantile(0.95),
                            1e6 * a->seconds / std::max<std::size_t>(1, a->queries));
        }
        catch (const std::exception &e)
        {
            std::printf("| %s | %s |\n", files[f].c_str(), e.what());
        }
        std::fflush(stdout);
    }
    return 0;
}
