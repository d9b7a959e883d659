#include "FuzzEntries.h"

#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/AtomicFile.h"
#include "ompl_ip/io/MeshFile.h"
#include "ompl_ip/io/PathFile.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/util/Console.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <unistd.h>

namespace
{
    namespace fs = std::filesystem;

    /** \brief A folder of this process's own for the temporary inputs. */
    const fs::path &scratch()
    {
        static const fs::path folder = []
        {
            std::string pattern = (fs::temp_directory_path() / "ompl_ip_fuzz.XXXXXX").string();
            if (!::mkdtemp(pattern.data()))
                throw std::runtime_error("fuzz: cannot make a temporary folder");
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // warnings about every odd input are noise here
            return fs::path(pattern);
        }();
        return folder;
    }

    void requireFinite(bool finite, const char *what)
    {
        if (!finite)
            throw std::logic_error(std::string("fuzz: a number that is not finite in the ") + what + " read");
    }

    /** \brief REFUSED, after checking that \e error names \e file. */
    ompl_ip::fuzz::Outcome refused(const ompl_ip::InputError &error, const std::string &file, std::string *message)
    {
        const std::string what = error.what();
        if (what.find(file) == std::string::npos)
            throw std::logic_error("fuzz: an InputError that does not name the file " + file + ": " + what);
        if (message)
            *message = what;
        return ompl_ip::fuzz::Outcome::REFUSED;
    }

    /** \brief \e size bytes of \e data written to the scratch file \e name. */
    std::string writeInput(const std::uint8_t *data, std::size_t size, const std::string &name)
    {
        const std::string file = (scratch() / name).string();
        ompl_ip::writeFileAtomically(file, std::string(reinterpret_cast<const char *>(data), size));
        return file;
    }
}  // namespace

ompl_ip::fuzz::Outcome ompl_ip::fuzz::problemFile(const std::uint8_t *data, std::size_t size, const std::string &file,
                                                  std::string *message)
{
    scratch();
    try
    {
        const Problem problem = parseProblem(std::string(reinterpret_cast<const char *>(data), size), file);
        const Scene &scene = *problem.scene;
        requireFinite(scene.lowerBound().allFinite() && scene.upperBound().allFinite(), "bounds");
        requireFinite(problem.start.matrix().allFinite() && problem.goal.matrix().allFinite(), "start or goal");
        for (const Eigen::Isometry3d &goal : problem.goalSet)
            requireFinite(goal.matrix().allFinite(), "goal set");
        for (const OrientedBox &box : scene.obstacles())
            requireFinite(box.center.allFinite() && box.halfExtents().allFinite() && box.rotation.allFinite(),
                          "obstacles");
        for (const Keypoint &keypoint : scene.robot().keypoints())
            requireFinite(keypoint.position.allFinite() && std::isfinite(keypoint.radius), "robot");
        validateProblem(problem);
        return Outcome::READ;
    }
    catch (const InputError &error)
    {
        return refused(error, file, message);
    }
}

ompl_ip::fuzz::Outcome ompl_ip::fuzz::pathFile(const std::uint8_t *data, std::size_t size, std::string *message)
{
    if (size == 0)
        return Outcome::REFUSED;
    const unsigned int dimension = data[0] % 2 == 0 ? 2 : 3;
    static const ScenePtr scenes[2] = {
        std::make_shared<Scene>(2, Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(5, 5, 0), std::vector<OrientedBox>{},
                                KeypointRobot::bar(2, 0.5, 0.1, 3)),
        std::make_shared<Scene>(3, Eigen::Vector3d::Constant(-5), Eigen::Vector3d::Constant(5),
                                std::vector<OrientedBox>{}, KeypointRobot::bar(3, 0.5, 0.1, 3))};
    static const ompl::base::SpaceInformationPtr spaces[2] = {createSpaceInformation(scenes[0]),
                                                              createSpaceInformation(scenes[1])};
    const std::string file = writeInput(data + 1, size - 1, "input.path");
    try
    {
        const ompl::geometric::PathGeometric path = path_file::read(file, spaces[dimension - 2], dimension);
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            requireFinite(rigid_body::stateToPose(path.getState(i), dimension).matrix().allFinite(), "path");
        return Outcome::READ;
    }
    catch (const InputError &error)
    {
        return refused(error, file, message);
    }
}

namespace
{
    /** \brief \e data as a mesh file read by \e load. */
    ompl_ip::fuzz::Outcome readMesh(const std::uint8_t *data, std::size_t size, std::string *message,
                                    const std::function<ompl_ip::TriangleMesh(const std::string &)> &load)
    {
        using ompl_ip::fuzz::Outcome;
        if (size == 0)
            return Outcome::REFUSED;
        static const char *const extensions[] = {".stl", ".obj", ".dae", ".ply"};
        const std::string file = writeInput(data + 1, size - 1, std::string("input") + extensions[data[0] % 4]);
        try
        {
            const ompl_ip::TriangleMesh mesh = load(file);
            for (const Eigen::Vector3d &vertex : mesh.vertices)
                requireFinite(vertex.allFinite(), "mesh");
            for (const Eigen::Vector3i &triangle : mesh.triangles)
                if ((triangle.array() < 0).any() || (triangle.array() >= static_cast<int>(mesh.vertices.size())).any())
                    throw std::logic_error("fuzz: a triangle of the mesh read refers to a vertex it does not have");
            return Outcome::READ;
        }
        catch (const ompl_ip::InputError &error)
        {
            return refused(error, file, message);
        }
    }
}  // namespace

ompl_ip::fuzz::Outcome ompl_ip::fuzz::meshFile(const std::uint8_t *data, std::size_t size, std::string *message)
{
    // The fuzzer's own limit is 10 s.
    return readMesh(data, size, message, [](const std::string &file) { return mesh_file::load(file, 2.0); });
}

ompl_ip::fuzz::Outcome ompl_ip::fuzz::meshFileInThisProcess(const std::uint8_t *data, std::size_t size,
                                                            std::string *message)
{
    return readMesh(data, size, message, mesh_file::loadInThisProcess);
}
