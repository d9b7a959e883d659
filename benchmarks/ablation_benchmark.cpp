// The paper's Table III: InteriorPoint on the goal sets of planar_narrow, cartesian_narrow and cartesian_maze
// under every attractor (euclidean, natural, geodesic) and geodesic-term weight (0, 10, 50), and on the planar
// scene also with the geodesic flow term. One optimization per run (no restarts), like the paper; the goal is
// the end effector at the goal set's point (orientation free, KeypointGoal). A run succeeds when the goal is
// reached and the whole path passes the independent check.
//
//   ablation_benchmark [TIME_LIMIT=5] [SHARD=0] [SHARDS=1] [--scene S]... [--attractor A]...
//                      [--initialization straight|stationary|flow] [--optimizer ours|paper] > rows.csv
//
// (default: the three scenes, the three attractors, the straight-line initialization, as in Table III; the
// optimizer: InteriorPoint's defaults, or the paper's: one softmin row per step and midpoint over every obstacle,
// no trust region)
// Prints one CSV line per run: scene,attractor,geodesic_weight,flow_weight,goal,success,collision_free,
// goal_reached,time. benchmarks/run_ablation.sh runs two shards on two cores and makes the table.

#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/planners/KeypointGoal.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/AllocatorSettings.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char **argv)
{
    ompl_ip::keepAllocatorWorkspace();  // opt-in, before any factorization (ompl_ip/util/AllocatorSettings.h)
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    double limit = 5.0;
    int shard = 0, shards = 1;
    try
    {
        limit = argc > 1 ? std::stod(argv[1]) : 5.0;
        shard = argc > 2 ? std::stoi(argv[2]) : 0;
        shards = argc > 3 ? std::stoi(argv[3]) : 1;
    }
    catch (const std::exception &)
    {
        std::fprintf(stderr,
                     "usage: ablation_benchmark [TIME_LIMIT] [SHARD] [SHARDS] [--scene S]... [--attractor A]... "
                     "[--initialization I] [--optimizer ours|paper]\n");
        return 2;
    }
    std::vector<std::string> scenes, attractors;
    std::string initialization = "straight", optimizer = "ours";
    for (int i = 4; i + 1 < argc; i += 2)
    {
        const std::string flag = argv[i];
        if (flag == "--scene")
            scenes.push_back(argv[i + 1]);
        else if (flag == "--attractor")
            attractors.push_back(argv[i + 1]);
        else if (flag == "--initialization")
            initialization = argv[i + 1];
        else if (flag == "--optimizer" && (std::string(argv[i + 1]) == "ours" || std::string(argv[i + 1]) == "paper"))
            optimizer = argv[i + 1];
        else
        {
            std::fprintf(stderr, "ablation_benchmark: unknown option %s\n", flag.c_str());
            return 2;
        }
    }
    if (scenes.empty())
        scenes = {"planar_narrow", "cartesian_narrow", "cartesian_maze"};
    if (attractors.empty())
        attractors = {"euclidean", "natural", "geodesic"};
    int run = 0;
    for (const std::string &scene : scenes)
    {
        const ompl_ip::Problem problem =
            ompl_ip::loadProblem(std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/" + scene + ".cfg");
        const unsigned int d = problem.scene->dimension();
        const Eigen::Vector3d effector =
            problem.scene->robot().keypoints()[problem.scene->robot().endEffector()].position;
        auto si = ompl_ip::createSpaceInformation(problem.scene);
        std::vector<double> flows{0.0};
        if (scene == "planar_narrow")
            flows.push_back(10.0);
        for (double flow : flows)
            for (const std::string &attractor : attractors)
                for (double weight : {0.0, 10.0, 50.0})
                {
                    // One planner per condition: the heat method's factorization is reused across goals.
                    ompl_ip::InteriorPoint planner(si);
                    planner.setAttractor(attractor);
                    planner.setGeodesicWeight(weight);
                    planner.setFlowWeight(flow);
                    planner.setRestarts(0);
                    planner.setInitialization(initialization);
                    if (optimizer == "paper")
                    {
                        planner.setCollisionPerObstacle(false);
                        planner.setTrustRegion(0.0);
                        planner.setCollisionSampling("midpoints");
                    }
                    for (std::size_t g = 0; g < problem.goalSet.size(); ++g)
                    {
                        if (run++ % shards != shard)
                            continue;
                        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
                        ompl::base::ScopedState<> start(si);
                        ompl_ip::rigid_body::poseToState(problem.start, start.get(), d);
                        pdef->addStartState(start);
                        pdef->setGoal(std::make_shared<ompl_ip::KeypointGoal>(si, problem.scene,
                                                                              problem.goalSet[g] * effector, 1e-3));
                        planner.clear();
                        planner.setProblemDefinition(pdef);
                        const ompl::time::point begin = ompl::time::now();
                        const ompl::base::PlannerStatus status = planner.solve(limit);
                        const double elapsed = ompl::time::seconds(ompl::time::now() - begin);
                        const bool success = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
                        std::printf("%s,%s,%g,%g,%zu,%d,%d,%d,%.4f\n", scene.c_str(), attractor.c_str(), weight, flow,
                                    g, success, planner.lastPathValid(), planner.lastPathReachedGoal(), elapsed);
                        std::fflush(stdout);
                    }
                }
    }
    return 0;
}
