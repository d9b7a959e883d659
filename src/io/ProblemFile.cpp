#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/MeshFile.h"
#include "ompl_ip/io/MeshScene.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>

#include "CfgSections.h"

#include <boost/algorithm/string.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace
{
    using ompl_ip::InputError;

    using ompl_ip::cfg::Section;

    /** The pose given by prefix.x, prefix.y, prefix.theta (2D) or prefix.x/y/z, prefix.axis.x/y/z, prefix.theta. */
    Eigen::Isometry3d readPose(const Section &problem, const std::string &prefix, unsigned int dimension)
    {
        if (dimension == 2)
            return ompl_ip::rigid_body::planarPose(problem.number(prefix + ".x"), problem.number(prefix + ".y"),
                                                   problem.number(prefix + ".theta"));
        const Eigen::Vector3d position(problem.number(prefix + ".x"), problem.number(prefix + ".y"),
                                       problem.number(prefix + ".z"));
        const Eigen::Vector3d axis(problem.number(prefix + ".axis.x"), problem.number(prefix + ".axis.y"),
                                   problem.number(prefix + ".axis.z"));
        const double angle = problem.number(prefix + ".theta");
        if (axis.norm() == 0.0 && angle != 0.0)
            throw InputError(problem.where(prefix + ".axis.x") + ": the rotation axis of " + prefix +
                             " is zero but its angle is not");
        return ompl_ip::rigid_body::axisAnglePose(position, axis, angle);
    }

    /** Keys prefix.N sorted by N; N must be a whole number. */
    std::vector<std::pair<long, std::string>> numberedKeys(const Section &section, const std::string &prefix)
    {
        std::vector<std::pair<long, std::string>> keys;
        for (const std::string &key : section.keysWithPrefix(prefix))
        {
            const std::string suffix = key.substr(prefix.size());
            char *end = nullptr;
            const long n = std::strtol(suffix.c_str(), &end, 10);
            if (suffix.empty() || *end != '\0')
                throw InputError(section.where(key) + ": expected " + prefix + "N with a whole number N");
            keys.emplace_back(n, key);
        }
        std::sort(keys.begin(), keys.end());
        return keys;
    }

    ompl_ip::KeypointRobot readRobot(const Section &robot, unsigned int dimension)
    {
        std::vector<ompl_ip::Keypoint> keypoints;
        std::vector<long> ids;
        if (robot.has("bar"))
        {
            const std::vector<double> bar = robot.numbers("bar", {3});
            if (!(bar[0] > 0.0 && bar[1] > 0.0 && bar[1] <= bar[0]))
                throw InputError(robot.where("bar") + " = \"" + robot.text("bar") +
                                 "\": needs length >= thickness > 0");
            const ompl_ip::KeypointRobot r =
                ompl_ip::KeypointRobot::bar(dimension, bar[0], bar[1], robot.count("bar", bar[2]));
            keypoints = r.keypoints();
            for (std::size_t i = 0; i < keypoints.size(); ++i)
                ids.push_back(static_cast<long>(i));
        }
        for (const auto &[id, key] : numberedKeys(robot, "sphere."))
        {
            const std::vector<double> v = robot.numbers(key, {dimension + 1});
            ompl_ip::Keypoint k;
            k.position.head(dimension) = Eigen::Map<const Eigen::VectorXd>(v.data(), dimension);
            k.radius = v[dimension];
            if (!(k.radius > 0.0))
                throw InputError(robot.where(key) + " = \"" + robot.text(key) + "\": the radius must be positive");
            keypoints.push_back(k);
            ids.push_back(id);
        }
        if (keypoints.empty())
            throw InputError(robot.where("sphere.1") +
                             " is missing: the robot needs `bar = length thickness count` "
                             "or `sphere.N = x y" +
                             std::string(dimension == 3 ? " z" : "") + " r` keys");
        unsigned int endEffector = static_cast<unsigned int>(keypoints.size() / 2);
        if (robot.has("end_effector"))
        {
            const double id = robot.number("end_effector");
            auto it = std::find(ids.begin(), ids.end(), static_cast<long>(id));
            if (it == ids.end() || id != std::floor(id))
                throw InputError(robot.where("end_effector") + " = " + robot.text("end_effector") +
                                 ": no sphere has that number");
            endEffector = static_cast<unsigned int>(it - ids.begin());
        }
        return ompl_ip::KeypointRobot(dimension, keypoints, endEffector);
    }

    void readObstacles(const Section &obstacles, unsigned int dimension, std::vector<ompl_ip::OrientedBox> &boxes,
                       std::vector<std::string> &keys)
    {
        for (const auto &entry : numberedKeys(obstacles, "box."))
        {
            const std::string &key = entry.second;
            ompl_ip::OrientedBox box;
            if (dimension == 2)
            {
                const std::vector<double> v = obstacles.numbers(key, {4, 5});
                box = ompl_ip::OrientedBox::planar(v[0], v[1], v[2], v[3], v.size() == 5 ? v[4] : 0.0);
            }
            else
            {
                const std::vector<double> v = obstacles.numbers(key, {6, 9});
                box = ompl_ip::OrientedBox::spatial(Eigen::Vector3d(v[0], v[1], v[2]),
                                                    Eigen::Vector3d(v[3], v[4], v[5]), v.size() == 9 ? v[6] : 0.0,
                                                    v.size() == 9 ? v[7] : 0.0, v.size() == 9 ? v[8] : 0.0);
            }
            if (box.extents.head(dimension).minCoeff() <= 0.0)
                throw InputError(obstacles.where(key) + " = \"" + obstacles.text(key) +
                                 "\": box extents must be positive");
            boxes.push_back(box);
            keys.push_back(key);
        }
    }

    std::vector<Eigen::Isometry3d> readGoalSet(const Section &goals, unsigned int dimension,
                                               const Eigen::Isometry3d &goal)
    {
        const std::size_t d = dimension;
        const std::vector<double> lo = goals.numbers("grid.min", {d});
        const std::vector<double> hi = goals.numbers("grid.max", {d});
        const std::vector<double> n = goals.numbers("grid.count", {d});
        std::vector<unsigned int> counts;
        for (std::size_t i = 0; i < d; ++i)
        {
            counts.push_back(goals.count("grid.count", n[i]));
            if (hi[i] < lo[i])
                throw InputError(goals.where("grid.max") + " = \"" + goals.text("grid.max") +
                                 "\": must not be below grid.min");
        }
        std::vector<Eigen::Isometry3d> set;
        const unsigned int nz = d == 3 ? counts[2] : 1;
        for (unsigned int i = 0; i < counts[0]; ++i)
            for (unsigned int j = 0; j < counts[1]; ++j)
                for (unsigned int k = 0; k < nz; ++k)
                {
                    auto at = [&](std::size_t axis, unsigned int index) {
                        return counts[axis] == 1 ? lo[axis]
                                                 : lo[axis] + (hi[axis] - lo[axis]) * index / (counts[axis] - 1);
                    };
                    Eigen::Isometry3d pose = goal;
                    pose.translation() = Eigen::Vector3d(at(0, i), at(1, j), d == 3 ? at(2, k) : 0.0);
                    set.push_back(pose);
                }
        return set;
    }

    /** The [planner] section as OMPL.app's benchmark reads it: keys in lower case; each bare `planner =` line is
        one more configuration of that planner, and `planner.parameter = value` sets a parameter of its latest one
        (`.name` labels it); `planner.problem.*` settings are not supported and say so. */
    std::vector<ompl_ip::PlannerConfiguration> readPlanners(const Section &planners)
    {
        std::vector<ompl_ip::PlannerConfiguration> result;
        std::map<std::string, std::size_t> latest;  // planner key -> index of its latest configuration
        for (const ompl_ip::cfg::Entry &entry : planners.entries())
        {
            planners.use(entry.key);
            const std::string key = boost::algorithm::to_lower_copy(entry.key);
            const std::size_t dot = key.find('.');
            const std::string name = key.substr(0, dot);
            if (name.empty() || (dot != std::string::npos && dot + 1 == key.size()))
                throw InputError(planners.where(entry) + ": expected `planner =` or `planner.parameter = value`");
            if (name == "problem")
            {
                OMPL_WARN("%s: per-planner problem settings are not supported, ignored", planners.where(entry).c_str());
                continue;
            }
            auto it = latest.find(name);
            if (dot == std::string::npos || it == latest.end())
            {
                result.push_back({name, "", {}, entry.line});
                it = latest.insert_or_assign(name, result.size() - 1).first;
                if (dot == std::string::npos)
                    continue;
            }
            const std::string parameter = entry.key.substr(dot + 1);
            if (boost::algorithm::starts_with(boost::algorithm::to_lower_copy(parameter), "problem."))
                OMPL_WARN("%s: per-planner problem settings are not supported, ignored", planners.where(entry).c_str());
            else if (boost::algorithm::to_lower_copy(parameter) == "name")
                result[it->second].label = entry.value;
            else
                result[it->second].parameters[parameter] = entry.value;
        }
        return result;
    }

    ompl_ip::BenchmarkSettings readBenchmark(const Section &benchmark)
    {
        ompl_ip::BenchmarkSettings settings;
        if (benchmark.has("time_limit"))
            settings.timeLimit = benchmark.positive("time_limit");
        if (benchmark.has("mem_limit"))
            settings.memoryLimit = benchmark.positive("mem_limit");
        if (benchmark.has("run_count"))
            settings.runCount = benchmark.count("run_count", benchmark.number("run_count"));
        if (benchmark.has("output"))
            settings.output = benchmark.text("output");
        if (benchmark.has("simplify"))
            settings.simplify = benchmark.boolean("simplify");
        return settings;
    }
    /** Whether the problem is spatial: any start or goal key with a z or an axis (OMPL.app's rule). */
    bool isSpatial(const Section &problemSection)
    {
        for (const ompl_ip::cfg::Entry &entry : problemSection.entries())
            for (const char *marker : {".z", ".axis."})
                if ((boost::algorithm::starts_with(entry.key, "start") ||
                     boost::algorithm::starts_with(entry.key, "goal")) &&
                    entry.key.find(marker) != std::string::npos)
                    return true;
        return false;
    }

    /** The robot and world meshes the [problem] section names, relative to the cfg's folder (a [robot] section's
        spheres win over a robot mesh). */
    void loadMeshes(const Section &problemSection, const Section &robotSection, const std::string &file,
                    std::shared_ptr<ompl_ip::TriangleMesh> &robotMesh,
                    std::shared_ptr<ompl_ip::TriangleMesh> &worldMesh)
    {
        const std::filesystem::path folder = std::filesystem::path(file).parent_path();
        auto meshFile = [&](const std::string &key)
        {
            const std::filesystem::path name(problemSection.text(key));
            const std::string path = (name.is_absolute() ? name : folder / name).string();
            try
            {
                return std::make_shared<ompl_ip::TriangleMesh>(ompl_ip::mesh_file::load(path));
            }
            catch (const InputError &e)
            {
                throw InputError(problemSection.where(key) + " = " + problemSection.text(key) + ": " + e.what());
            }
        };
        if (problemSection.has("world"))
            worldMesh = meshFile("world");
        if (!problemSection.has("robot"))
            return;
        if (robotSection.present())
        {
            problemSection.use("robot");
            OMPL_WARN("%s: the [robot] section's spheres are the robot; the robot mesh is not used",
                      problemSection.where("robot").c_str());
        }
        else
            robotMesh = meshFile("robot");
    }

    /** The bounds of the robot's origin: volume.min/max.*, or without any of them the world mesh's box widened to
        the start and the goal, as OMPL.app does. */
    void readVolume(const Section &problemSection, const ompl_ip::TriangleMesh *worldMesh,
                    const ompl_ip::Problem &problem, unsigned int dimension, Eigen::Vector3d &lower,
                    Eigen::Vector3d &upper)
    {
        lower = upper = Eigen::Vector3d::Zero();
        const char *axes[] = {"x", "y", "z"};
        bool anyVolume = false;
        for (const ompl_ip::cfg::Entry &entry : problemSection.entries())
            anyVolume = anyVolume || boost::algorithm::starts_with(entry.key, "volume.");
        if (anyVolume || !worldMesh)
        {
            for (unsigned int i = 0; i < dimension; ++i)
            {
                lower[i] = problemSection.number(std::string("volume.min.") + axes[i]);
                upper[i] = problemSection.number(std::string("volume.max.") + axes[i]);
                if (!(lower[i] < upper[i]))
                    throw InputError(problemSection.where(std::string("volume.max.") + axes[i]) + " = " +
                                     problemSection.text(std::string("volume.max.") + axes[i]) +
                                     ": must exceed volume.min." + axes[i]);
            }
            return;
        }
        Eigen::AlignedBox3d box = worldMesh->bounds();
        box.extend(problem.start.translation());
        box.extend(problem.goal.translation());
        lower = box.min();
        upper = box.max();
        for (unsigned int i = 0; i < dimension; ++i)
            if (!(lower[i] < upper[i]))
                throw InputError(problemSection.where("world") + ": the world mesh and the start and goal span no " +
                                 "volume along " + axes[i] + "; give volume.min/max." + axes[i]);
        OMPL_INFORM(
            "%s: no volume.* bounds: the world mesh's box widened to the start and goal, [%g %g %g] - "
            "[%g %g %g]",
            problem.file.c_str(), lower.x(), lower.y(), lower.z(), upper.x(), upper.y(), upper.z());
    }

    /** The [meshes] section's options of the scene. */
    ompl_ip::MeshSceneOptions meshOptions(const Section &meshSection, const std::string &file)
    {
        ompl_ip::MeshSceneOptions options;
        options.name = file;
        options.omplAppCentring = true;  // a cfg's poses are those of the robot mesh moved by minus its vertex mean
        if (meshSection.has("sphere_count"))
            options.sphereCount = meshSection.count("sphere_count", meshSection.number("sphere_count"));
        if (meshSection.has("sdf_resolution"))
        {
            const double resolution = meshSection.number("sdf_resolution");
            if (resolution < 4)
                throw InputError(meshSection.where("sdf_resolution") + " = " + meshSection.text("sdf_resolution") +
                                 ": must be at least 4");
            options.sdfResolution = meshSection.count("sdf_resolution", resolution);
        }
        return options;
    }

    /** The other keys OMPL.app knows: the optimization objective is used, the rest said once. */
    void readOmplAppKeys(const Section &problemSection, ompl_ip::Problem &problem)
    {
        if (problemSection.has("objective"))
        {
            problem.objective = boost::algorithm::to_lower_copy(problemSection.text("objective"));
            if (problem.objective != "length" && problem.objective != "max min clearance" &&
                problem.objective != "mechanical work")
            {
                OMPL_WARN("%s = %s: unknown objective (length, max min clearance or mechanical work), ignored",
                          problemSection.where("objective").c_str(), problem.objective.c_str());
                problem.objective.clear();
            }
            if (problemSection.has("objective.threshold"))
                problem.objectiveThreshold = problemSection.number("objective.threshold");
        }
        problemSection.ignore("control",
                              "control-based planning (OMPL.app's cars, blimp, quadrotor) is not supported: "
                              "the rigid body's geometric problem is planned");
        problemSection.ignore("statespace", "the state space is SE(2) or SE(3), by the start and goal keys");
        problemSection.ignore("turningradius", "a car's turning radius does not apply to a free rigid body");
        problemSection.ignore("sampler", "OMPL's default (uniform) state sampler is used");
        problemSection.ignore("solution_length", "not used");
        problemSection.ignore("objective.threshold", "used only with an objective");
    }
}  // namespace

ompl_ip::Problem ompl_ip::parseProblem(const std::string &text, const std::string &file)
{
    const cfg::CfgSections sections(text, file);
    static const std::set<std::string> known{"problem", "benchmark", "planner", "obstacles",
                                             "robot",   "goal_set",  "meshes"};
    for (const std::string &name : sections.names())
        if (known.count(name) == 0)
            OMPL_WARN("%s: unknown section [%s], ignored", file.c_str(), name.c_str());
    const Section problemSection = sections.section("problem");
    if (!problemSection.present())
        throw InputError(file + ": the [problem] section is missing");
    const Section robotSection = sections.section("robot");
    const Section obstacleSection = sections.section("obstacles");
    const Section meshSection = sections.section("meshes");
    for (const Section *section : {&problemSection, &robotSection, &obstacleSection, &meshSection})
        section->rejectRepeatedKeys();

    Problem problem;
    problem.file = file;
    const std::string stem = file.substr(file.find_last_of('/') + 1);
    problem.name = problemSection.has("name") ? problemSection.text("name") : stem.substr(0, stem.rfind(".cfg"));
    const unsigned int dimension = isSpatial(problemSection) ? 3 : 2;
    if (!robotSection.present() && !problemSection.has("robot"))
        throw InputError(file + ": the robot is missing: give `[problem] robot = MESH` or a [robot] section " +
                         "(`bar = ...` or `sphere.N = ...`)");
    std::shared_ptr<TriangleMesh> robotMesh, worldMesh;
    loadMeshes(problemSection, robotSection, file, robotMesh, worldMesh);

    problem.start = readPose(problemSection, "start", dimension);
    problem.goal = readPose(problemSection, "goal", dimension);
    if (problemSection.has("threshold"))
    {
        const double threshold = problemSection.number("threshold");
        if (threshold < 0.0)
            throw InputError(problemSection.where("threshold") + " = " + problemSection.text("threshold") +
                             ": must not be negative");
        problem.threshold = threshold;
    }
    Eigen::Vector3d lower, upper;
    readVolume(problemSection, worldMesh.get(), problem, dimension, lower, upper);

    std::vector<OrientedBox> boxes;
    readObstacles(obstacleSection, dimension, boxes, problem.obstacleKeys);
    MeshSceneOptions options = meshOptions(meshSection, file);
    options.boxes = std::move(boxes);
    if (!robotMesh)
        options.keypointRobot = readRobot(robotSection, dimension);
    problem.scene = meshScene(dimension, robotMesh, worldMesh, lower, upper, options);
    if (meshSection.has("containment"))
        problem.containment = meshSection.boolean("containment");

    if (const Section goalSection = sections.section("goal_set"); goalSection.present())
    {
        goalSection.rejectRepeatedKeys();
        problem.goalSet = readGoalSet(goalSection, dimension, problem.goal);
        goalSection.warnUnused();
    }
    if (const Section benchmarkSection = sections.section("benchmark"); benchmarkSection.present())
    {
        benchmarkSection.rejectRepeatedKeys();
        problem.benchmark = readBenchmark(benchmarkSection);
        benchmarkSection.warnUnused();
    }
    problem.planners = readPlanners(sections.section("planner"));
    readOmplAppKeys(problemSection, problem);
    problemSection.use("name");
    problemSection.warnUnused();
    robotSection.warnUnused();
    obstacleSection.warnUnused();
    meshSection.warnUnused();
    return problem;
}

ompl_ip::Problem ompl_ip::loadProblem(const std::string &file)
{
    std::ifstream in(file);
    if (!in)
        throw InputError(file + ": cannot open the problem file");
    std::stringstream text;
    text << in.rdbuf();
    return parseProblem(text.str(), file);
}

ompl::base::OptimizationObjectivePtr ompl_ip::problemObjective(const Problem &problem,
                                                               const ompl::base::SpaceInformationPtr &si)
{
    ompl::base::OptimizationObjectivePtr objective;
    if (problem.objective == "length")
        objective = std::make_shared<ompl::base::PathLengthOptimizationObjective>(si);
    else if (problem.objective == "max min clearance")
        objective = std::make_shared<ompl::base::MaximizeMinClearanceObjective>(si);
    else if (problem.objective == "mechanical work")
        objective = std::make_shared<ompl::base::MechanicalWorkOptimizationObjective>(si);
    if (objective && problem.objectiveThreshold)
        objective->setCostThreshold(ompl::base::Cost(*problem.objectiveThreshold));
    return objective;
}

void ompl_ip::validateProblem(const Problem &problem)
{
    const Scene &scene = *problem.scene;
    auto si = createSpaceInformation(problem.scene);
    ompl::base::ScopedState<> state(si);
    auto describe = [&](const Eigen::Isometry3d &pose)
    {
        std::ostringstream out;
        const Eigen::Vector3d p = pose.translation();
        if (scene.dimension() == 2)
            out << "(" << p.x() << " " << p.y() << " " << rigid_body::yaw(pose) << ")";
        else
            out << "(" << p.x() << " " << p.y() << " " << p.z() << ")";
        return out.str();
    };
    auto check = [&](const Eigen::Isometry3d &pose, const std::string &what)
    {
        rigid_body::poseToState(pose, state.get(), scene.dimension());
        if (!si->satisfiesBounds(state.get()))
            throw InputError(problem.file + ": " + what + " " + describe(pose) +
                             " is outside the [problem] volume.* bounds");
        if (!si->isValid(state.get()))
        {
            // Name the obstacle the robot hits: the box deepest in a keypoint, else the world mesh.
            std::string hit;
            double worst = 0.0;
            for (std::size_t i = 0; i < scene.obstacles().size(); ++i)
                for (const Keypoint &k : scene.robot().keypoints())
                {
                    const double c = scene.obstacleDistances()[i]->compute(pose * k.position) - k.radius;
                    if (c < worst)
                    {
                        worst = c;
                        hit = "[obstacles] " + problem.obstacleKeys[i];
                    }
                }
            if (hit.empty() && scene.meshes().world)
                hit = "the world mesh";
            throw InputError(problem.file + ": " + what + " " + describe(pose) + " is in collision" +
                             (hit.empty() ? std::string() : " with " + hit));
        }
    };
    check(problem.start, "[problem] start");
    check(problem.goal, "[problem] goal");
    for (std::size_t i = 0; i < problem.goalSet.size(); ++i)
        check(problem.goalSet[i], "[goal_set] grid goal " + std::to_string(i));
}
