#include "CommandLine.h"
#include "Commands.h"

#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/viz/FieldSvg.h"
#include "ompl_ip/io/AtomicFile.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/util/Console.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace po = boost::program_options;

namespace
{
    /** \brief The largest grid the command builds (nodes): beyond it the heat method would run out of memory
        or time long before the picture is useful. */
    constexpr std::size_t MAX_NODES = 4000000;

    /** \brief The position of \e p as "(x, y)" or "(x, y, z)". */
    std::string point(const Eigen::Vector3d &p, unsigned int dimension)
    {
        char text[128];
        if (dimension == 2)
            std::snprintf(text, sizeof(text), "(%.3f, %.3f)", p.x(), p.y());
        else
            std::snprintf(text, sizeof(text), "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
        return text;
    }

    /** The heat method's settings from \e vm (--resolution, --time-factor; --inflation, a fraction of the robot's
        smallest keypoint radius, in \e inflation); throws InputError naming the option at fault. */
    ompl_ip::HeatMethodSettings heatSettings(const po::variables_map &vm, double &inflation)
    {
        using ompl_ip::InputError;
        ompl_ip::HeatMethodSettings settings;
        settings.resolution = vm["resolution"].as<int>();
        if (settings.resolution < 2 && settings.resolution != 0)
            throw InputError("--resolution " + std::to_string(settings.resolution) +
                             ": must be 0 (automatic) or an integer >= 2 (grid nodes along the longest side)");
        settings.timeFactor = vm["time-factor"].as<double>();
        if (!std::isfinite(settings.timeFactor) || settings.timeFactor <= 0.0)
            throw InputError("--time-factor " + std::to_string(settings.timeFactor) + ": must be a positive number");

        inflation = vm["inflation"].as<double>();
        if (!std::isfinite(inflation) || inflation < 0.0)
            throw InputError("--inflation " + std::to_string(inflation) + ": must be a number >= 0");
        return settings;
    }
}  // namespace

int ompl_ip::cli::field(const std::vector<std::string> &arguments)
{
    po::options_description options("ompl_ip field FILE.cfg --svg F [options]");
    // clang-format off
    options.add_options()
        ("help,h", "this help")
        ("problem", po::value<std::string>(), "the problem file (.cfg)")
        ("svg", po::value<std::string>(), "write the picture here (required)")
        ("diffusion", "draw the heat diffusion from the goal at t = 1, 10, 100, 1000 h^2 instead of the distance field")
        ("goal-index", po::value<int>(), "the field of goal N of the [goal_set] instead of the cfg goal")
        ("resolution", po::value<int>()->default_value(0), "grid nodes along the longest side of the bounds (>= 2; 0: InteriorPoint's automatic choice, from the narrowest passage the robot fits)")
        ("time-factor", po::value<double>()->default_value(HeatMethodSettings().timeFactor), "heat method time t = T h^2 (> 0)")
        ("inflation", po::value<double>()->default_value(0.5), "obstacles grown by this fraction of the robot's smallest keypoint radius (>= 0; 0.5 is what InteriorPoint's heat_inflation uses)");
    // clang-format on
    const std::optional<po::variables_map> parsed =
        parseCommand(arguments, options, "field", "ompl_ip field FILE.cfg --svg F",
                     "The goal point is the end effector at the goal pose (of goal K of the [goal_set] with\n"
                     "--goal-index K), the start point the end effector at the start pose. The picture shows the "
                     "geodesic distance\n"
                     "to it as a colour map (blue near, red far; grey: blocked grid nodes), iso-distance lines, the\n"
                     "flow arrows, the obstacles, the goal, the start's end effector and the streamline from it.\n"
                     "3D problems are shown in the slices z = goal z (top view) and y = goal y (side view).\n");
    if (!parsed)
        return SUCCESS;
    const po::variables_map &vm = *parsed;
    if (!vm.count("svg"))
        throw InputError("field: no output file given: --svg F is required");
    const std::string svgFile = vm["svg"].as<std::string>();
    if (svgFile.empty())
        throw InputError("--svg: the file name is empty");
    double inflation = 0.0;
    HeatMethodSettings settings = heatSettings(vm, inflation);

    const Problem problem = loadProblem(vm["problem"].as<std::string>());
    validateProblem(problem);
    const Scene &scene = *problem.scene;
    const unsigned int dimension = scene.dimension();
    settings.inflation = inflation * scene.robot().minRadius();
    if (settings.resolution == 0)
        settings.resolution = HeatMethodDistance::passageResolution(
            scene, settings.inflation, dimension == 2 ? 100 : 64, dimension == 2 ? 400 : 64);
    const Eigen::Isometry3d goalPose = selectedGoal(problem, vm);
    const std::string goalName =
        vm.count("goal-index") ? "goal_set[" + std::to_string(vm["goal-index"].as<int>()) + "]" : "goal";
    const Eigen::Vector3d &endEffector = scene.robot().keypoints()[scene.robot().endEffector()].position;
    Eigen::Vector3d goal = goalPose * endEffector, start = problem.start * endEffector;
    if (dimension == 2)
        goal.z() = start.z() = 0.0;

    const Eigen::Vector3d margin = Eigen::Vector3d::Constant(settings.margin);
    const RegularGrid planned =
        RegularGrid::covering(dimension, scene.lowerBound() - margin, scene.upperBound() + margin, settings.resolution);
    if (planned.size() > MAX_NODES)
        throw InputError("--resolution " + std::to_string(settings.resolution) + ": the grid would have " +
                         std::to_string(planned.size()) + " nodes, more than " + std::to_string(MAX_NODES));

    std::shared_ptr<const HeatMethodDistance> heat = std::make_shared<HeatMethodDistance>(scene, settings);
    try
    {
        heat->sourceNode(goal);
    }
    catch (const Exception &)
    {
        throw InputError(problem.file + ": the end effector at the " + goalName + " pose, " + point(goal, dimension) +
                         ", is not within 2 grid cells of a free grid node; try a finer --resolution or a smaller "
                         "--inflation");
    }
    const GeodesicField field(heat, goal);

    const RegularGrid &grid = heat->grid();
    char gridText[128];
    std::snprintf(gridText, sizeof(gridText), "%d x %d%s nodes, h = %.3g", grid.counts[0], grid.counts[1],
                  dimension == 3 ? (" x " + std::to_string(grid.counts[2])).c_str() : "", grid.spacing);
    char title[512];
    std::string document;
    if (vm.count("diffusion"))
    {
        DiffusionPictureOptions picture;
        std::snprintf(title, sizeof(title), "%s: heat u(x, t) from the %s, each t normalised by its maximum (%s)",
                      problem.name.c_str(), goalName.c_str(), gridText);
        picture.title = title;
        document = renderDiffusionSvg(scene, field, picture);
    }
    else
    {
        FieldPictureOptions picture;
        picture.start = start;
        std::snprintf(title, sizeof(title), "%s: geodesic distance to the %s (heat method, %s, t = %g h\xC2\xB2)",
                      problem.name.c_str(), goalName.c_str(), gridText, settings.timeFactor);
        picture.title = title;
        document = renderFieldSvg(scene, field, picture);
    }
    if (document.find(FIELD_NOT_FINITE_COLOUR) != std::string::npos)
        OMPL_WARN("field: the heat method gave values that are not finite (drawn in %s); the picture shows them",
                  FIELD_NOT_FINITE_COLOUR);
    writeFileAtomically(svgFile, document);
    return SUCCESS;
}
