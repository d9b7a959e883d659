// OMPL.app's way of setting up a geometric rigid-body problem, written anew for the benchmarks from what
// OMPL.app's sources decide (DESIGN.md §6), independent of ompl_ip's library: the reference the figures
// compare against. It reads a `.cfg` with Boost.Program_options allowing unknown keys, loads the meshes with
// assimp (GenNormals | Triangulate | JoinIdenticalVertices | SortByPType | OptimizeGraph), keeps assimp's
// coordinates, moves the robot by minus the mean of all its vertices (z kept at 0 for planar problems), builds one
// FCL BVH of OBBRSS volumes per mesh from the triangles as a vertex soup, and calls a state valid when it is in
// the volume bounds and fcl::collide finds no contact between the robot and the world. Motions are checked by
// OMPL's discrete validator at SimpleSetup's default resolution (1 % of the space's extent).

#ifndef OMPL_IP_BENCHMARKS_OMPLAPP_WAY_
#define OMPL_IP_BENCHMARKS_OMPLAPP_WAY_

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <boost/program_options.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace omplapp_way
{
    using Model = fcl::BVHModel<fcl::OBBRSSd>;

    /** The `[problem]` section as OMPL.app reads it. */
    struct Problem
    {
        std::string name, robot, world;
        bool planar{true};
        double start[7]{}, goal[7]{};  // x y z theta axis.x axis.y axis.z (planar: x y theta)
        bool hasVolume{false};
        double volumeMin[3]{}, volumeMax[3]{};
        double threshold{std::numeric_limits<double>::epsilon()};
    };

    inline Problem readProblem(const std::string &file)
    {
        namespace po = boost::program_options;
        po::options_description options;
        const char *keys[] = {"name",         "robot",        "world",        "start.x",      "start.y",
                              "start.z",      "start.theta",  "start.axis.x", "start.axis.y", "start.axis.z",
                              "goal.x",       "goal.y",       "goal.z",       "goal.theta",   "goal.axis.x",
                              "goal.axis.y",  "goal.axis.z",  "volume.min.x", "volume.min.y", "volume.min.z",
                              "volume.max.x", "volume.max.y", "volume.max.z", "threshold"};
        for (const char *key : keys)
            options.add_options()((std::string("problem.") + key).c_str(), po::value<std::string>());
        std::ifstream in(file);
        if (!in)
            throw std::runtime_error(file + ": cannot open");
        po::variables_map vm;
        po::store(po::parse_config_file(in, options, true), vm);
        auto has = [&](const std::string &key) { return vm.count("problem." + key) > 0; };
        auto text = [&](const std::string &key) { return vm["problem." + key].as<std::string>(); };
        auto number = [&](const std::string &key, double fallback = 0.0)
        { return has(key) ? std::stod(text(key)) : fallback; };
        const std::filesystem::path folder = std::filesystem::path(file).parent_path();
        Problem p;
        p.name = has("name") ? text("name") : std::filesystem::path(file).stem().string();
        p.robot = (folder / text("robot")).string();
        p.world = (folder / text("world")).string();
        p.planar = !(has("start.z") || has("start.axis.x") || has("goal.z") || has("goal.axis.x"));
        for (int g = 0; g < 2; ++g)
        {
            const std::string prefix = g == 0 ? "start." : "goal.";
            double *pose = g == 0 ? p.start : p.goal;
            pose[0] = number(prefix + "x");
            pose[1] = number(prefix + "y");
            pose[2] = number(prefix + "z");
            pose[3] = number(prefix + "theta");
            pose[4] = number(prefix + "axis.x");
            pose[5] = number(prefix + "axis.y");
            pose[6] = number(prefix + "axis.z");
        }
        p.hasVolume = has("volume.min.x");
        const char *axes[] = {"x", "y", "z"};
        for (int a = 0; a < 3; ++a)
        {
            p.volumeMin[a] = number(std::string("volume.min.") + axes[a]);
            p.volumeMax[a] = number(std::string("volume.max.") + axes[a]);
        }
        p.threshold = number("threshold", p.threshold);
        return p;
    }

    /** The vertices (after the node transforms) and the triangle corners of a mesh file. */
    struct Mesh
    {
        std::vector<aiVector3D> vertices, corners;
    };

    inline void collect(const aiScene *scene, const aiNode *node, aiMatrix4x4 transform, Mesh &mesh)
    {
        transform *= node->mTransformation;
        for (unsigned int m = 0; m < node->mNumMeshes; ++m)
        {
            const aiMesh *part = scene->mMeshes[node->mMeshes[m]];
            for (unsigned int v = 0; v < part->mNumVertices; ++v)
                mesh.vertices.push_back(transform * part->mVertices[v]);
            for (unsigned int f = 0; f < part->mNumFaces; ++f)
                if (part->mFaces[f].mNumIndices == 3)
                    for (int c = 0; c < 3; ++c)
                        mesh.corners.push_back(transform * part->mVertices[part->mFaces[f].mIndices[c]]);
        }
        for (unsigned int c = 0; c < node->mNumChildren; ++c)
            collect(scene, node->mChildren[c], transform, mesh);
    }

    inline Mesh loadMesh(const std::string &file)
    {
        Assimp::Importer importer;
        const aiScene *scene =
            importer.ReadFile(file, aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                        aiProcess_SortByPType | aiProcess_OptimizeGraph);
        if (scene == nullptr || !scene->HasMeshes())
            throw std::runtime_error(file + ": assimp cannot read it");
        Mesh mesh;
        collect(scene, scene->mRootNode, aiMatrix4x4(), mesh);
        return mesh;
    }

    /** The BVH of the triangle corners moved by \e shift, as a vertex soup. */
    inline std::shared_ptr<Model> model(const Mesh &mesh, const aiVector3D &shift)
    {
        std::vector<fcl::Vector3d> points;
        std::vector<fcl::Triangle> triangles;
        for (const aiVector3D &c : mesh.corners)
            points.emplace_back(c.x - shift.x, c.y - shift.y, c.z - shift.z);
        for (std::size_t i = 0; i + 2 < points.size(); i += 3)
            triangles.emplace_back(i, i + 1, i + 2);
        auto bvh = std::make_shared<Model>();
        bvh->beginModel();
        bvh->addSubModel(points, triangles);
        bvh->endModel();
        bvh->computeLocalAABB();
        return bvh;
    }

    /** The FCL transform of a state of \e planar (SE(2)) or SE(3) space, as OMPL.app places the robot. */
    inline fcl::Transform3d transformOf(const ompl::base::State *state, bool planar)
    {
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        if (planar)
        {
            const auto *s = state->as<ompl::base::SE2StateSpace::StateType>();
            tf.translation() = fcl::Vector3d(s->getX(), s->getY(), 0.0);
            tf.linear() = Eigen::AngleAxisd(s->getYaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
            return tf;
        }
        const auto *s = state->as<ompl::base::SE3StateSpace::StateType>();
        const auto &r = s->rotation();
        tf.translation() = fcl::Vector3d(s->getX(), s->getY(), s->getZ());
        tf.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
        return tf;
    }

    /** Bare FCL: whether the robot at \e tf touches the world. */
    inline bool collides(const Model &robot, const Model &world, const fcl::Transform3d &tf)
    {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        return fcl::collide(&robot, tf, &world, fcl::Transform3d::Identity(), request, result) > 0;
    }

    /** OMPL.app's validity: in bounds and no contact. Counts its calls and the time they take. */
    class ValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        ValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<Model> robot,
                        std::shared_ptr<Model> world, bool planar)
            : ompl::base::StateValidityChecker(si), robot_(std::move(robot)), world_(std::move(world)), planar_(planar)
        {
        }

        bool isValid(const ompl::base::State *state) const override
        {
            const auto begin = std::chrono::steady_clock::now();
            const bool valid = si_->satisfiesBounds(state) && !collides(*robot_, *world_, transformOf(state, planar_));
            nanoseconds_ +=
                std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - begin).count();
            ++calls_;
            return valid;
        }

        std::size_t calls() const { return calls_; }
        double seconds() const { return 1e-9 * nanoseconds_; }

    private:
        std::shared_ptr<Model> robot_, world_;
        bool planar_;
        mutable std::atomic<std::size_t> calls_{0};
        mutable std::atomic<long long> nanoseconds_{0};
    };

    /** A problem set up as OMPL.app sets it up. */
    struct Setup
    {
        Problem problem;
        std::shared_ptr<Model> robot, world;
        std::shared_ptr<ompl::geometric::SimpleSetup> simple;
        std::shared_ptr<ValidityChecker> checker;
    };

    inline Setup setUp(const std::string &file)
    {
        Setup s;
        s.problem = readProblem(file);
        const Problem &p = s.problem;
        const Mesh robot = loadMesh(p.robot), world = loadMesh(p.world);
        aiVector3D centre(0, 0, 0);
        for (const aiVector3D &v : robot.vertices)
            centre += v;
        centre /= static_cast<float>(robot.vertices.size());
        if (p.planar)
            centre.z = 0;
        s.robot = model(robot, centre);
        s.world = model(world, aiVector3D(0, 0, 0));

        // Bounds: the volume keys, else the world's box; then widened to hold the start and the goal.
        const unsigned int d = p.planar ? 2 : 3;
        ompl::base::RealVectorBounds bounds(d);
        for (unsigned int a = 0; a < d; ++a)
        {
            double lo = p.volumeMin[a], hi = p.volumeMax[a];
            if (!p.hasVolume)
            {
                lo = std::numeric_limits<double>::infinity();
                hi = -lo;
                for (const aiVector3D &v : world.vertices)
                {
                    lo = std::min<double>(lo, v[a]);
                    hi = std::max<double>(hi, v[a]);
                }
            }
            const double sx = p.start[a], gx = p.goal[a];
            bounds.setLow(a, std::min({lo, sx, gx}));
            bounds.setHigh(a, std::max({hi, sx, gx}));
        }
        ompl::base::StateSpacePtr space;
        if (p.planar)
        {
            auto se2 = std::make_shared<ompl::base::SE2StateSpace>();
            se2->setBounds(bounds);
            space = se2;
        }
        else
        {
            auto se3 = std::make_shared<ompl::base::SE3StateSpace>();
            se3->setBounds(bounds);
            space = se3;
        }
        s.simple = std::make_shared<ompl::geometric::SimpleSetup>(space);
        s.checker = std::make_shared<ValidityChecker>(s.simple->getSpaceInformation(), s.robot, s.world, p.planar);
        s.simple->setStateValidityChecker(s.checker);
        ompl::base::ScopedState<> start(space), goal(space);
        for (int g = 0; g < 2; ++g)
        {
            const double *pose = g == 0 ? p.start : p.goal;
            ompl::base::ScopedState<> &state = g == 0 ? start : goal;
            if (p.planar)
            {
                auto *se2 = state->as<ompl::base::SE2StateSpace::StateType>();
                se2->setXY(pose[0], pose[1]);
                se2->setYaw(pose[3]);
            }
            else
            {
                auto *se3 = state->as<ompl::base::SE3StateSpace::StateType>();
                se3->setXYZ(pose[0], pose[1], pose[2]);
                const Eigen::Vector3d axis(pose[4], pose[5], pose[6]);
                if (axis.norm() > 0.0)
                    se3->rotation().setAxisAngle(axis.x(), axis.y(), axis.z(), pose[3]);
                else
                    se3->rotation().setIdentity();
            }
        }
        s.simple->setStartAndGoalStates(start, goal, p.threshold);
        return s;
    }
}  // namespace omplapp_way

#endif
