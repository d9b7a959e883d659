// How well InteriorPoint's geodesic field (the heat method on its automatic grid, obstacles grown by heat_inflation)
// follows the true shortest paths on real maps: against Dijkstra on a grid twice as fine (reach 3 in 2D, 2 in 3D)
// through the free space of the same grown obstacles, from the goal's end effector. Reported over the fine nodes
// that coincide with the field's own nodes (its node values, before interpolation) and are farther than four of
// its spacings from the goal: the relative
// error |phi - D| / D (mean, 90th percentile), the share of nodes where the field is shorter than 0.8 D (it would
// lead through a wall: a leak), and the share Dijkstra reaches but the field does not.
//
//   field_accuracy_benchmark [--resolution N] [--rasterization node_margin|exact_links] FILE.cfg...
//     (e.g. $OMPLAPP_RESOURCES/2D/Maze_planar.cfg; N: the planner's heat_resolution, 0 = automatic; the
//     rasterization of the compared field, GridRasterization: the planner's own, node_margin, by default)
//
// The compared field is built again from the planner's grid and goal with the rasterization asked for; "field (s)" is
// what that took (heat method and distance), "setup (s)" the planner's setup.

#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/geodesic/GridRasterization.h"
#include "ompl_ip/geodesic/GridShortestPaths.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/AllocatorSettings.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

int main(int argc, char **argv)
{
    ompl_ip::keepAllocatorWorkspace();  // opt-in, before any factorization (ompl_ip/util/AllocatorSettings.h)
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto usage = []
    {
        std::fprintf(stderr,
                     "usage: field_accuracy_benchmark [--resolution N] [--rasterization node_margin|exact_links] "
                     "FILE.cfg...\n");
        return 2;
    };
    if (argc < 2)
        return usage();
    for (int a = 1; a < argc; ++a)
        if (std::string(argv[a]) == "--help" || std::string(argv[a]) == "-h")
            return usage();
    std::printf(
        "| problem | d | rasterization | field nodes | spacing | setup (s) | field (s) | Dijkstra nodes | Dijkstra (s) "
        "| "
        "compared | mean error | 90th pct error | leaks | unreached |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    unsigned int resolution = 0;
    ompl_ip::GridRasterization rasterization = ompl_ip::GridRasterization::NODE_MARGIN;
    for (int a = 1; a < argc; ++a)
    {
        if (std::string(argv[a]) == "--resolution" && a + 1 < argc)
        {
            const std::string value = argv[++a];
            if (value.empty() || value.find_first_not_of("0123456789") != std::string::npos || value.size() > 6)
            {
                std::fprintf(stderr, "field_accuracy_benchmark: --resolution takes a node count, not '%s'\n",
                             value.c_str());
                return usage();
            }
            resolution = static_cast<unsigned int>(std::stoul(value));
            continue;
        }
        if (std::string(argv[a]) == "--rasterization" && a + 1 < argc)
        {
            const std::string value = argv[++a];
            if (value != "node_margin" && value != "exact_links")
            {
                std::fprintf(stderr,
                             "field_accuracy_benchmark: --rasterization is node_margin or exact_links, not '%s'\n",
                             value.c_str());
                return usage();
            }
            rasterization = value == "node_margin" ? ompl_ip::GridRasterization::NODE_MARGIN
                                                   : ompl_ip::GridRasterization::EXACT_LINKS;
            continue;
        }
        try
        {
            const ompl_ip::Problem problem = ompl_ip::loadProblem(argv[a]);
            const unsigned int d = problem.scene->dimension();
            auto si = ompl_ip::createSpaceInformation(problem.scene);
            auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
            ompl::base::ScopedState<> start(si), goal(si);
            ompl_ip::rigid_body::poseToState(problem.start, start.get(), d);
            ompl_ip::rigid_body::poseToState(problem.goal, goal.get(), d);
            pdef->setStartAndGoalStates(start, goal);
            ompl_ip::InteriorPoint planner(si, problem.scene);
            planner.setHeatResolution(resolution);
            planner.setProblemDefinition(pdef);
            const ompl::time::point setupBegin = ompl::time::now();
            planner.setup();
            const double setupTime = ompl::time::seconds(ompl::time::now() - setupBegin);
            const ompl_ip::GeodesicFieldPtr plannerField = planner.problemField();
            if (!plannerField)
                throw std::runtime_error("no geodesic field");
            // The planner's grid covers the scene's bounds with its resolution along the longest side.
            const ompl_ip::RegularGrid &plannerGrid = plannerField->interpolation().grid();
            ompl_ip::HeatMethodSettings settings;
            settings.resolution = *std::max_element(plannerGrid.counts.begin(), plannerGrid.counts.end());
            settings.inflation = planner.getHeatInflation() * problem.scene->robot().minRadius();
            settings.rasterization = rasterization;
            const ompl::time::point fieldBegin = ompl::time::now();
            auto field = std::make_shared<const ompl_ip::GeodesicField>(
                std::make_shared<const ompl_ip::HeatMethodDistance>(*problem.scene, settings), plannerField->goal());
            const double fieldTime = ompl::time::seconds(ompl::time::now() - fieldBegin);
            const ompl_ip::RegularGrid &coarse = field->interpolation().grid();
            if (coarse.counts != plannerGrid.counts || (coarse.origin - plannerGrid.origin).norm() > 1e-9)
                throw std::runtime_error("the compared field's grid is not the planner's");

            // The reference grid: half the spacing, over the same box; free where the grown obstacles are not.
            ompl_ip::RegularGrid fine = coarse;
            fine.spacing = coarse.spacing / 2.0;
            for (unsigned int i = 0; i < d; ++i)
                fine.counts[i] = 2 * (coarse.counts[i] - 1) + 1;
            const double inflation = planner.getHeatInflation() * problem.scene->robot().minRadius();
            std::vector<std::uint8_t> free(fine.size());
            for (int k = 0; k < fine.counts[2]; ++k)
                for (int j = 0; j < fine.counts[1]; ++j)
                    for (int i = 0; i < fine.counts[0]; ++i)
                        free[fine.index(i, j, k)] =
                            problem.scene->signedDistance(fine.position(i, j, k)) > inflation ? 1 : 0;
            const ompl::time::point dijkstraBegin = ompl::time::now();
            const ompl_ip::GridShortestPaths reference(fine, free, d == 2 ? 3 : 2);
            const Eigen::VectorXd D = reference.distance(field->goal());
            const double dijkstraTime = ompl::time::seconds(ompl::time::now() - dijkstraBegin);

            std::vector<double> errors;
            std::size_t leaks = 0, unreached = 0;
            for (int k = 0; k < fine.counts[2]; k += 2)
                for (int j = 0; j < fine.counts[1]; j += 2)
                    for (int i = 0; i < fine.counts[0]; i += 2)
                    {
                        const double exact = D[static_cast<Eigen::Index>(fine.index(i, j, k))];
                        if (!std::isfinite(exact) || exact < 4.0 * coarse.spacing)
                            continue;
                        const std::size_t node = coarse.index(i / 2, j / 2, k / 2);
                        if (!field->reachedNodes()[node])
                        {
                            ++unreached;
                            continue;
                        }
                        const double phi = field->nodeDistances()[static_cast<Eigen::Index>(node)];
                        errors.push_back(std::abs(phi - exact) / exact);
                        leaks += phi < 0.8 * exact;
                    }
            const std::size_t compared = errors.size();
            double mean = 0.0, p90 = 0.0;
            if (compared > 0)
            {
                for (double e : errors)
                    mean += e / compared;
                std::nth_element(errors.begin(), errors.begin() + static_cast<long>(0.9 * (compared - 1)),
                                 errors.end());
                p90 = errors[static_cast<std::size_t>(0.9 * (compared - 1))];
            }
            std::printf(
                "| %s | %u | %s | %zu | %.4g | %.2f | %.2f | %zu | %.2f | %zu | %.1f %% | %.1f %% | %.2f %% | "
                "%.2f %% |\n",
                problem.name.c_str(), d,
                rasterization == ompl_ip::GridRasterization::NODE_MARGIN ? "node margin" : "exact links", coarse.size(),
                coarse.spacing, setupTime, fieldTime, fine.size(), dijkstraTime, compared, 100.0 * mean, 100.0 * p90,
                compared ? 100.0 * leaks / compared : 0.0,
                100.0 * unreached / std::max<std::size_t>(1, compared + unreached));
            std::fflush(stdout);
        }
        catch (const std::exception &e)
        {
            std::fprintf(stderr, "%s: %s\n", argv[a], e.what());
            return 2;
        }
    }
    return 0;
}
