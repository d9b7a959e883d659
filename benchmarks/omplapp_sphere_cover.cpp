// What the optimizer's sphere cover costs on OMPL.app's problems: along OMPL.app's reference path of each problem
// (interpolated to 400 states), the robot mesh's clearance (FCL, what validity sees) against its sphere cover's
// clearance on the world's distance grid (what the optimizer's collision rows see); the cover contains the mesh,
// so its clearance is smaller, and where it is negative the cover blocks a passage the robot itself passes.
//
//   omplapp_sphere_cover FILE.cfg FILE.path [FILE.cfg FILE.path ...]

#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/PathFile.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/robot/RigidBodyState.h"

#include <ompl/util/Console.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i)
        files.emplace_back(argv[i]);
    if (files.empty() || files.size() % 2 != 0)
    {
        std::fprintf(stderr, "usage: omplapp_sphere_cover FILE.cfg FILE.path [FILE.cfg FILE.path ...]\n");
        return 2;
    }
    std::printf(
        "| problem | robot size | spheres (smallest radius) | distance grid (s) | min mesh clearance | "
        "min cover clearance | states where the cover penetrates | largest mesh - cover gap |\n"
        "|---|---|---|---|---|---|---|---|\n");
    for (std::size_t f = 0; f < files.size(); f += 2)
    {
        try
        {
            const ompl_ip::Problem problem = ompl_ip::loadProblem(files[f]);
            const ompl_ip::Scene &scene = *problem.scene;
            auto si = ompl_ip::createSpaceInformation(problem.scene);
            const auto &checker =
                dynamic_cast<const ompl_ip::FclStateValidityChecker &>(*si->getStateValidityChecker());
            ompl::geometric::PathGeometric path = ompl_ip::path_file::read(files[f + 1], si, scene.dimension());
            path.interpolate(400);
            scene.worldDistance();  // built here, and timed
            double minMesh = std::numeric_limits<double>::infinity(), minCover = minMesh, gap = 0.0;
            int penetrating = 0;
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
            {
                const Eigen::Isometry3d pose = ompl_ip::rigid_body::stateToPose(path.getState(i), scene.dimension());
                const double mesh = checker.poseClearance(pose), cover = scene.keypointClearance(pose);
                minMesh = std::min(minMesh, mesh);
                minCover = std::min(minCover, cover);
                gap = std::max(gap, mesh - cover);
                penetrating += cover < 0.0 ? 1 : 0;
            }
            std::printf("| %s | %.2f | %u (%.2f) | %.2f | %.3f | %.3f | %d / %zu | %.3f |\n", problem.name.c_str(),
                        2.0 * scene.checkedLeverArm(), scene.robot().keypointCount(), scene.robot().minRadius(),
                        scene.worldDistanceSeconds(), minMesh, minCover, penetrating, path.getStateCount(), gap);
        }
        catch (const std::exception &e)
        {
            std::printf("| %s | %s |\n", files[f].c_str(), e.what());
        }
        std::fflush(stdout);
    }
    return 0;
}
