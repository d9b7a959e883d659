// The program an OMPL user with meshes and a validity checker of their own writes: their own SE(3) state space
// and FCL checker (nothing of ompl_ip's), RRTConnect through OMPL's SimpleSetup, then ompl_ip's
// InteriorPointSimplifier on RRTConnect's path and InteriorPoint on the same problem, both given the scene of the
// same meshes in one call (ompl_ip::loadMeshScene). The user's checker stays the judge: every path is checked
// with it (PathGeometric::check()). Prints what each did and draws the paths (top and side views); exits 0 when
// every path it has (planned, simplified, refined, or kept by the refiner) passes the user's check, 1 when one does
// not or RRTConnect found none, 2 on bad input.
//
//   demo_RefineUserPath [robot mesh] [world mesh] [picture.svg] [time limit, s]
//
// The defaults are ompl_ip's own L through a hole in a wall (benchmarks/problems/meshes/wall_hole_L_*.dae).

#include <ompl_ip/io/MeshFile.h>
#include <ompl_ip/io/MeshScene.h>
#include <ompl_ip/optimization/PathMetrics.h>
#include <ompl_ip/planners/InteriorPoint.h>
#include <ompl_ip/planners/InteriorPointSimplifier.h>
#include <ompl_ip/util/AllocatorSettings.h>
#include <ompl_ip/viz/SvgWriter.h>

#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Time.h>

#include <fcl/narrowphase/collision.h>

#include <cstdio>
#include <iostream>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** The user's own validity checker: the robot mesh against the world mesh with FCL, in bounds. */
    class MeshCollisionChecker : public ob::StateValidityChecker
    {
    public:
        MeshCollisionChecker(const ob::SpaceInformationPtr &si, const ompl_ip::TriangleMesh &robot,
                             const ompl_ip::TriangleMesh &world)
            : ob::StateValidityChecker(si), robot_(model(robot)), world_(model(world))
        {
        }

        bool isValid(const ob::State *state) const override
        {
            if (!si_->satisfiesBounds(state))
                return false;
            const auto *se3 = state->as<ob::SE3StateSpace::StateType>();
            const ob::SO3StateSpace::StateType &r = se3->rotation();
            fcl::Transform3d pose = fcl::Transform3d::Identity();
            pose.translation() = fcl::Vector3d(se3->getX(), se3->getY(), se3->getZ());
            pose.linear() = fcl::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            return fcl::collide(robot_.get(), pose, world_.get(), fcl::Transform3d::Identity(), request, result) == 0;
        }

    private:
        using Model = fcl::BVHModel<fcl::OBBRSSd>;
        static std::shared_ptr<Model> model(const ompl_ip::TriangleMesh &mesh)
        {
            auto bvh = std::make_shared<Model>();
            std::vector<fcl::Triangle> triangles;
            for (const Eigen::Vector3i &t : mesh.triangles)
                triangles.emplace_back(t[0], t[1], t[2]);
            bvh->beginModel();
            bvh->addSubModel(mesh.vertices, triangles);
            bvh->endModel();
            return bvh;
        }
        std::shared_ptr<Model> robot_, world_;
    };

    /** What one step did. */
    struct Outcome
    {
        std::string name;
        bool solved{false};
        double time{0.0};
        og::PathGeometric path;
    };

    ob::ScopedState<ob::SE3StateSpace> pose(const ob::SpaceInformationPtr &si, double x, double y, double z, double yaw)
    {
        ob::ScopedState<ob::SE3StateSpace> state(si);
        state->setXYZ(x, y, z);
        state->rotation().setAxisAngle(0.0, 0.0, 1.0, yaw);
        return state;
    }

    std::vector<Eigen::Isometry3d> poses(const og::PathGeometric &path)
    {
        std::vector<Eigen::Isometry3d> out;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const auto *s = path.getState(i)->as<ob::SE3StateSpace::StateType>();
            const ob::SO3StateSpace::StateType &r = s->rotation();
            Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
            p.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
            p.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
            out.push_back(p);
        }
        return out;
    }
}  // namespace

int main(int argc, char **argv)
{
    // Opt-in, before any factorization: blocks of the solver's size come from glibc's heap and are reused
    // (ompl_ip/util/AllocatorSettings.h); the library leaves the process's allocator as it is otherwise.
    ompl_ip::keepAllocatorWorkspace();
    const std::string robotFile = argc > 1 ? argv[1] : "benchmarks/problems/meshes/wall_hole_L_robot.dae";
    const std::string worldFile = argc > 2 ? argv[2] : "benchmarks/problems/meshes/wall_hole_L_env.dae";
    const std::string svg = argc > 3 ? argv[3] : "refine_user_path.svg";
    const double seconds = argc > 4 ? std::atof(argv[4]) : 10.0;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        // The user's own problem: an SE(3) space, their bounds, their checker on their meshes.
        const Eigen::Vector3d lower(-2.5, -1.5, -1.5), upper(2.5, 1.5, 1.5);
        auto space = std::make_shared<ob::SE3StateSpace>();
        ob::RealVectorBounds bounds(3);
        for (int i = 0; i < 3; ++i)
        {
            bounds.setLow(i, lower[i]);
            bounds.setHigh(i, upper[i]);
        }
        space->setBounds(bounds);
        og::SimpleSetup setup(space);
        const ob::SpaceInformationPtr &si = setup.getSpaceInformation();
        setup.setStateValidityChecker(std::make_shared<MeshCollisionChecker>(si, ompl_ip::mesh_file::load(robotFile),
                                                                             ompl_ip::mesh_file::load(worldFile)));
        const double quarter = 1.5707963267948966;
        setup.setStartAndGoalStates(pose(si, -1.5, 0.0, 0.0, quarter), pose(si, 1.5, 0.0, 0.0, quarter));
        setup.setup();

        // ompl_ip's model of the same robot and world, in one call: the meshes as given (the user's checker places
        // them so), spheres covering the robot and a distance grid of the world for the optimizer.
        const ompl_ip::ScenePtr scene = ompl_ip::loadMeshScene(3, robotFile, worldFile, lower, upper);

        std::vector<Outcome> outcomes;
        // 1. RRTConnect, as the user had it.
        setup.setPlanner(std::make_shared<og::RRTConnect>(si));
        Outcome rrt{"RRTConnect", setup.solve(seconds) == ob::PlannerStatus::EXACT_SOLUTION,
                    setup.getLastPlanComputationTime(), og::PathGeometric(si)};
        if (!rrt.solved)
        {
            std::cerr << "RRTConnect found no path in " << seconds << " s\n";
            return 1;
        }
        rrt.path = setup.getSolutionPath();
        outcomes.push_back(rrt);

        // 2. OMPL's own simplifier on it, for comparison.
        Outcome simplified{"RRTConnect + PathSimplifier", true, 0.0, rrt.path};
        ompl::time::point begin = ompl::time::now();
        og::PathSimplifier(si).simplify(simplified.path, 1.0);
        simplified.time = ompl::time::seconds(ompl::time::now() - begin);
        outcomes.push_back(simplified);

        // 3. InteriorPointSimplifier on RRTConnect's path, ending at the goal state.
        ompl_ip::InteriorPointSimplifier refiner(si, setup.getGoal(), nullptr, scene);
        Outcome refined{"RRTConnect + InteriorPointSimplifier", false, 0.0, rrt.path};
        refined.solved = refiner.refine(refined.path, seconds);
        refined.time = refiner.lastResult().time;
        if (!refined.solved)
            std::printf("InteriorPointSimplifier kept the input: %s\n", refiner.lastResult().reason.c_str());
        else if (!refiner.lastResult().optimized)
            std::printf("InteriorPointSimplifier: %s\n", refiner.lastResult().reason.c_str());
        outcomes.push_back(refined);

        // 4. InteriorPoint on the same problem.
        setup.clear();
        setup.setPlanner(std::make_shared<ompl_ip::InteriorPoint>(si, scene));
        setup.setup();
        Outcome direct{"InteriorPoint", setup.solve(seconds) == ob::PlannerStatus::EXACT_SOLUTION,
                       setup.getLastPlanComputationTime(), og::PathGeometric(si)};
        if (direct.solved)
            direct.path = setup.getSolutionPath();
        outcomes.push_back(direct);

        std::printf("%s in %s, %.0f s per planner, paths checked by the user's own checker:\n", robotFile.c_str(),
                    worldFile.c_str(), seconds);
        std::printf("  %-38s %-8s %8s %8s %12s  %s\n", "planner", "solved", "time (s)", "length", "accel. cost",
                    "user's check");
        // Whatever each step has (the refiner's input when it kept it), the user's own check must accept it.
        bool allValid = true;
        for (const Outcome &o : outcomes)
        {
            const bool valid = o.path.getStateCount() > 0 && o.path.check();
            allValid = allValid && (valid || o.path.getStateCount() == 0);
            std::printf("  %-38s %-8s %8.3f %8.3f %12.1f  %s\n", o.name.c_str(), o.solved ? "exact" : "no", o.time,
                        o.solved ? o.path.length() : 0.0, o.solved ? ompl_ip::accelerationCost(o.path, *scene) : 0.0,
                        !o.solved ? "-"
                        : valid   ? "valid"
                                  : "INVALID");
        }

        ompl_ip::SvgDrawing drawing;
        drawing.scene = scene;
        drawing.start = poses(outcomes.front().path).front();
        drawing.goal = poses(outcomes.front().path).back();
        drawing.title = "A user's own checker: RRTConnect's path, refined";
        const char *colours[] = {"#7f7f7f", "#d62728", "#1f77b4", "#9467bd"};
        for (std::size_t k = 0; k < outcomes.size(); ++k)
            if (outcomes[k].solved)
            {
                char label[160];
                std::snprintf(label, sizeof(label), "%s: %.2f s, length %.2f", outcomes[k].name.c_str(),
                              outcomes[k].time, outcomes[k].path.length());
                drawing.comparedPaths.push_back({label, colours[k], poses(outcomes[k].path)});
            }
        ompl_ip::writeSvg(svg, drawing);
        std::cout << "wrote " << svg << "\n";
        return allValid ? 0 : 1;
    }
    catch (const ompl::Exception &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
}
