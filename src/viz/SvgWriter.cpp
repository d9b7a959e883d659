#include "SvgCanvas.h"
#include "ompl_ip/viz/SvgWriter.h"
#include "ompl_ip/viz/FieldSvg.h"
#include "ompl_ip/io/AtomicFile.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <locale>
#include <random>
#include <sstream>

namespace
{
    using ompl_ip::KeypointRobot;
    using ompl_ip::OrientedBox;
    using ompl_ip::Scene;
    using ompl_ip::SvgDrawing;

    /** \brief Pixels of the longer side of the largest plot area. */
    constexpr double PLOT_SIZE = 800.0;

    using namespace ompl_ip::svg;

    /** \brief Room above a planar plot area, which has no panel label (pixels). */
    constexpr double MARGIN_TOP = 12.0;

    /** \brief The outline of the start, and the goal's fill and outline (green: the start is blue). */
    constexpr const char *START_STROKE = "#0b2f73";
    constexpr const char *GOAL_FILL = "#2ca02c";
    constexpr const char *GOAL_STROKE = "#145214";

    /** \brief The opacity of the geodesic field's underlay: faint, so that the robot stays readable. */
    constexpr const char *FIELD_UNDERLAY_OPACITY = "0.4";

    /** \brief An RGB colour with components in [0, 255]. */
    struct Colour
    {
        double r, g, b;
    };

    /** \brief The trace's colour map: purple, red, orange. */
    const Colour TRACE_COLOURS[3] = {{118, 42, 131}, {214, 96, 77}, {230, 145, 20}};

    /** \brief The opacity of the trace at \e t in [0, 1] (early to late): faint to strong. */
    double traceOpacity(double t)
    {
        return 0.3 + 0.45 * t;
    }

    /** \brief The colour at \e t in [0, 1] of the trace's colour map (piecewise linear). */
    Colour traceColour(double t)
    {
        t = std::clamp(t, 0.0, 1.0);
        const int i = t < 0.5 ? 0 : 1;
        const double a = t < 0.5 ? 2.0 * t : 2.0 * t - 1.0;
        const Colour &c0 = TRACE_COLOURS[i], &c1 = TRACE_COLOURS[i + 1];
        return {c0.r + a * (c1.r - c0.r), c0.g + a * (c1.g - c0.g), c0.b + a * (c1.b - c0.b)};
    }

    /** \brief "#rrggbb" for \e c, scaled by \e shade (< 1 darkens). */
    std::string hex(const Colour &c, double shade = 1.0)
    {
        return hexColour(Eigen::Vector3d(c.r, c.g, c.b) * (shade / 255.0));
    }

    /** \brief \e value in fixed notation with \e decimals digits, independent of the global locale, with no
        negative zero. */
    std::string num(double value, int decimals = 2)
    {
        return ompl_ip::svg::fixed(value, decimals);
    }

    /** \brief One view of the world: world axis \e u to the right, world axis \e v up, at a common scale. */
    using Panel = PlotArea;

    /** \brief "x,y x,y ..." of \e points. */
    std::string pointList(const std::vector<Eigen::Vector2d> &points)
    {
        return ompl_ip::svg::pointList(points, 2);
    }

    /** \brief The pixel outline of \e box in \e panel: its 4 corners in 2D, the hull of its 8 in 3D. */
    std::vector<Eigen::Vector2d> boxOutline(const OrientedBox &box, const Panel &panel)
    {
        std::vector<Eigen::Vector2d> corners;
        for (const Eigen::Vector3d &corner : boxCorners(box))
            corners.push_back(panel.project(corner));
        return convexHull(std::move(corners));
    }

    /** \brief The pose a fraction \e alpha of the way from \e a to \e b: linear in position, shortest rotation. */
    Eigen::Isometry3d interpolate(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, double alpha)
    {
        const Eigen::Quaterniond qa(a.rotation()), qb(b.rotation());
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = qa.slerp(alpha, qb).toRotationMatrix();
        pose.translation() = (1.0 - alpha) * a.translation() + alpha * b.translation();
        return pose;
    }

    /** \brief The poses of the motion trace: \e count poses evenly spaced along \e path by the keypoints' arc
        length, the first and the last included (see SvgDrawing::traceCount). */
    std::vector<Eigen::Isometry3d> tracePoses(const std::vector<Eigen::Isometry3d> &path, unsigned int count,
                                              double leverArm)
    {
        if (path.empty() || count == 0)
            return {};
        if (path.size() == 1 || count == 1)
            return {path.front()};
        std::vector<double> arc(path.size(), 0.0);
        for (std::size_t i = 1; i < path.size(); ++i)
        {
            const double turn = Eigen::AngleAxisd(path[i - 1].rotation().transpose() * path[i].rotation()).angle();
            arc[i] = arc[i - 1] + (path[i].translation() - path[i - 1].translation()).norm() + leverArm * turn;
        }
        if (!(arc.back() > 0.0))  // the robot does not move: space the poses by index
            for (std::size_t i = 0; i < path.size(); ++i)
                arc[i] = static_cast<double>(i);
        std::vector<Eigen::Isometry3d> poses;
        poses.reserve(count);
        std::size_t segment = 0;
        for (unsigned int k = 0; k < count; ++k)
        {
            const double target = arc.back() * k / (count - 1);
            while (segment + 2 < path.size() && arc[segment + 1] < target)
                ++segment;
            const double length = arc[segment + 1] - arc[segment];
            const double alpha = length > 0.0 ? std::clamp((target - arc[segment]) / length, 0.0, 1.0) : 0.0;
            poses.push_back(interpolate(path[segment], path[segment + 1], alpha));
        }
        return poses;
    }

    /** \brief Builds the document. */
    class SvgBuilder
    {
    public:
        /** \brief A builder for \e drawing (already validated). */
        explicit SvgBuilder(const SvgDrawing &drawing) : drawing_(drawing), scene_(*drawing.scene) {}

        /** \brief The document. */
        std::string build()
        {
            layout();
            writeDocumentStart(out_, width_, height_, panels_, drawing_.title);
            const std::vector<Eigen::Isometry3d> trace =
                tracePoses(drawing_.path, drawing_.traceCount, scene_.robot().leverArm());
            for (const Panel &panel : panels_)
                drawPanel(panel, trace);
            writeLegend(out_, legend_);
            out_ << "</svg>\n";
            return out_.str();
        }

    private:
        /** \brief Chooses the panels, the common scale and the picture's size. */
        void layout()
        {
            if (scene_.dimension() == 2)
                panels_.push_back(makePanel(0, 1, ""));
            else
            {
                panels_.push_back(makePanel(0, 1, "top view (x, y)"));
                panels_.push_back(makePanel(0, 2, "side view (x, z)"));
            }
            double longest = 0.0;
            for (const Panel &panel : panels_)
                longest = std::max({longest, panel.uMax - panel.uMin, panel.vMax - panel.vMin});
            const double scale = PLOT_SIZE / longest;
            const double top = (drawing_.title.empty() ? 0.0 : TITLE_HEIGHT) +
                               (scene_.dimension() == 2 ? MARGIN_TOP : MARGIN_TOP_LABEL);
            double left = 0.0, bottom = 0.0;
            for (std::size_t i = 0; i < panels_.size(); ++i)
            {
                Panel &panel = panels_[i];
                panel.scale = scale;
                panel.left = left + MARGIN_LEFT;
                panel.top = top;
                panel.clipId = "ompl_ip-plot-" + std::to_string(i);
                left = panel.left + panel.width() + MARGIN_RIGHT;
                bottom = std::max(bottom, panel.top + panel.height());
            }
            width_ = std::ceil(left);
            legendTop_ = bottom + MARGIN_BOTTOM;
            height_ = std::ceil(layoutLegend());
        }

        /** \brief A panel showing world axes \e u and \e v: the bounds of the origin widened by the robot's
            bounding radius. */
        Panel makePanel(int u, int v, const std::string &label) const
        {
            const double widen = scene_.robot().boundingRadius();
            Panel panel;
            panel.u = u;
            panel.v = v;
            panel.label = label;
            panel.uMin = scene_.lowerBound()[u] - widen;
            panel.uMax = scene_.upperBound()[u] + widen;
            panel.vMin = scene_.lowerBound()[v] - widen;
            panel.vMax = scene_.upperBound()[v] + widen;
            return panel;
        }

        /** \brief Everything in one panel. */
        void drawPanel(const Panel &panel, const std::vector<Eigen::Isometry3d> &trace)
        {
            out_ << "<g class=\"panel\">\n";
            writePanelLabel(out_, panel, 15.0);
            out_ << "<rect class=\"workspace\" x=\"" << num(panel.left) << "\" y=\"" << num(panel.top) << "\" width=\""
                 << num(panel.width()) << "\" height=\"" << num(panel.height())
                 << "\" fill=\"#fbfbfb\" stroke=\"none\"/>\n";
            writeAxes(out_, panel, true);

            out_ << "<g clip-path=\"url(#" << panel.clipId << ")\">\n";
            if (drawing_.field)
            {
                const ompl_ip::FieldView view = panel.view();
                // Group opacity: the cells are composited once, so their shared edges leave no seams.
                out_ << "<g class=\"field-underlay\" opacity=\"" << FIELD_UNDERLAY_OPACITY
                     << "\" shape-rendering=\"crispEdges\">\n"
                     << ompl_ip::fieldCellsSvg(*drawing_.field, view, "field-cell") << "</g>\n";
            }
            const Eigen::Vector2d low = panel.project(scene_.lowerBound()), high = panel.project(scene_.upperBound());
            out_ << "<rect class=\"bounds\" x=\"" << num(low.x()) << "\" y=\"" << num(high.y()) << "\" width=\""
                 << num(high.x() - low.x()) << "\" height=\"" << num(low.y() - high.y())
                 << "\" fill=\"none\" stroke=\"#9a9a9a\" stroke-width=\"1\" stroke-dasharray=\"6 4\"/>\n";
            for (const OrientedBox &box : scene_.obstacles())
                out_ << "<polygon class=\"obstacle\" points=\"" << pointList(boxOutline(box, panel)) << "\" fill=\""
                     << OBSTACLE_FILL << "\" fill-opacity=\"" << (scene_.dimension() == 2 ? "1" : "0.55")
                     << "\" stroke=\"" << OBSTACLE_STROKE << "\" stroke-width=\"1\" stroke-linejoin=\"round\"/>\n";
            if (const ompl_ip::TriangleMeshPtr &world = scene_.meshes().world)
                out_ << "<path class=\"obstacle world-mesh\" d=\""
                     << meshPath(*world, Eigen::Isometry3d::Identity(), panel) << "\" fill=\"" << OBSTACLE_FILL
                     << "\" fill-opacity=\"" << (scene_.dimension() == 2 ? "1" : "0.35") << "\" stroke=\"none\"/>\n";

            for (const ompl_ip::SvgComparedPath &compared : drawing_.comparedPaths)
                drawComparedPath(panel, compared);
            for (std::size_t k = 0; k < trace.size(); ++k)
            {
                const double t = trace.size() > 1 ? static_cast<double>(k) / (trace.size() - 1) : 1.0;
                const Colour colour = traceColour(t);
                drawRobot(panel, trace[k], hex(colour), hex(colour, 0.55), traceOpacity(t), "robot trace", false);
            }
            if (drawing_.path.size() >= 2)
            {
                std::vector<Eigen::Vector2d> points;
                points.reserve(drawing_.path.size());
                for (const Eigen::Isometry3d &pose : drawing_.path)
                    points.push_back(panel.project(pose.translation()));
                out_ << "<polyline class=\"path\" points=\"" << pointList(points)
                     << "\" fill=\"none\" stroke=\"#202020\" stroke-width=\"1.5\" stroke-linejoin=\"round\" "
                        "stroke-linecap=\"round\"/>\n";
            }
            const Eigen::Vector3d &endEffector = scene_.robot().keypoints()[scene_.robot().endEffector()].position;
            for (const Eigen::Isometry3d &goal : drawing_.goalSet)
                out_ << "<path class=\"goal-marker\" d=\"" << cross(panel.project(goal * endEffector), 5.0)
                     << "\" fill=\"none\" stroke=\"" << GOAL_FILL
                     << "\" stroke-width=\"2\" stroke-linecap=\"round\"/>\n";
            if (drawing_.start)
                drawRobot(panel, *drawing_.start, START_FILL, START_STROKE, 0.9, "robot start", true);
            if (drawing_.goal)
                drawRobot(panel, *drawing_.goal, GOAL_FILL, GOAL_STROKE, 0.9, "robot goal", true);
            out_ << "</g>\n";

            writeFrame(out_, panel);
            out_ << "</g>\n";
        }

        /** \brief A compared path: its robot (faint, in its colour) and the polyline of its origin. */
        void drawComparedPath(const Panel &panel, const ompl_ip::SvgComparedPath &compared)
        {
            if (compared.poses.size() < 2)
                return;
            out_ << "<g class=\"compared-path\">\n";
            for (const Eigen::Isometry3d &pose :
                 tracePoses(compared.poses, drawing_.comparedTraceCount, scene_.robot().leverArm()))
                drawRobot(panel, pose, compared.colour, compared.colour, 0.3, "robot compared", false);
            std::vector<Eigen::Vector2d> points;
            points.reserve(compared.poses.size());
            for (const Eigen::Isometry3d &pose : compared.poses)
                points.push_back(panel.project(pose.translation()));
            out_ << "<polyline class=\"path\" points=\"" << pointList(points) << "\" fill=\"none\" stroke=\""
                 << escapeXml(compared.colour)
                 << "\" stroke-width=\"2.5\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
            out_ << "</g>\n";
        }

        /** \brief The robot at \e pose: one circle per keypoint, a thin line through consecutive keypoint
            centres, with \e markEndEffector a cross on the end effector. */
        void drawRobot(const Panel &panel, const Eigen::Isometry3d &pose, const std::string &fill,
                       const std::string &stroke, double opacity, const char *cls, bool markEndEffector)
        {
            const KeypointRobot &robot = scene_.robot();
            out_ << "<g class=\"" << cls << "\" opacity=\"" << num(opacity) << "\">\n";
            if (const ompl_ip::TriangleMeshPtr &mesh = scene_.meshes().robot)
            {
                // The robot as the validity check sees it; its keypoint spheres as thin outlines.
                out_ << "<path class=\"robot-mesh\" d=\"" << meshPath(*mesh, pose, panel) << "\" fill=\"" << fill
                     << "\" stroke=\"none\"/>\n";
                for (const ompl_ip::Keypoint &k : robot.keypoints())
                {
                    const Eigen::Vector2d c = panel.project(pose * k.position);
                    out_ << "<circle class=\"keypoint\" cx=\"" << num(c.x()) << "\" cy=\"" << num(c.y()) << "\" r=\""
                         << num(k.radius * panel.scale) << "\" fill=\"none\" stroke=\"" << stroke
                         << "\" stroke-width=\"0.4\"/>\n";
                }
                if (markEndEffector)
                    out_ << "<path class=\"end-effector\" d=\""
                         << cross(panel.project(pose * robot.keypoints()[robot.endEffector()].position), 4.0)
                         << "\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
                out_ << "</g>\n";
                return;
            }
            std::vector<Eigen::Vector2d> centres;
            centres.reserve(robot.keypointCount());
            for (const ompl_ip::Keypoint &k : robot.keypoints())
            {
                const Eigen::Vector2d c = panel.project(pose * k.position);
                const double r = k.radius * panel.scale;
                centres.push_back(c);
                out_ << "<circle class=\"keypoint\" cx=\"" << num(c.x()) << "\" cy=\"" << num(c.y()) << "\" r=\""
                     << num(r) << "\" fill=\"" << fill << "\" stroke=\"" << stroke << "\" stroke-width=\""
                     << num(std::min(1.0, 0.2 * r)) << "\"/>\n";
            }
            if (centres.size() >= 2)
                out_ << "<polyline class=\"skeleton\" points=\"" << pointList(centres) << "\" fill=\"none\" stroke=\""
                     << stroke << "\" stroke-width=\"0.75\"/>\n";
            if (markEndEffector)
                out_ << "<path class=\"end-effector\" d=\""
                     << cross(panel.project(pose * robot.keypoints()[robot.endEffector()].position), 4.0)
                     << "\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
            out_ << "</g>\n";
        }

        /** \brief The path data of \e mesh at \e pose projected into \e panel. */
        static std::string meshPath(const ompl_ip::TriangleMesh &mesh, const Eigen::Isometry3d &pose,
                                    const Panel &panel)
        {
            return ompl_ip::svg::meshPath(
                mesh, pose, [&](const Eigen::Vector3d &p) { return panel.project(p); }, 2);
        }

        /** \brief The legend's entries: only what the picture shows. */
        std::vector<LegendEntry> legendEntries() const
        {
            std::vector<LegendEntry> entries;
            if (drawing_.field)
            {
                std::vector<std::array<std::string, 3>> styles;
                for (double t : {0.0, 0.5, 1.0})
                    styles.push_back({ompl_ip::fieldColour(t), "none", FIELD_UNDERLAY_OPACITY});
                entries.push_back({44.0, swatchesKey(styles), "geodesic distance to the goal, near to far"});
            }
            if (!scene_.obstacles().empty())
                entries.push_back({12.0, swatchesKey({{OBSTACLE_FILL, OBSTACLE_STROKE, "0.9"}}), "obstacle"});
            if (drawing_.start)
                entries.push_back({12.0, swatchesKey({{START_FILL, START_STROKE, "0.9"}}), "start"});
            if (drawing_.goal)
                entries.push_back({12.0, swatchesKey({{GOAL_FILL, GOAL_STROKE, "0.9"}}), "goal"});
            if (drawing_.path.size() >= 2)
                entries.push_back({24.0, lineKey("#202020", 1.5), "path of the origin"});
            for (const ompl_ip::SvgComparedPath &compared : drawing_.comparedPaths)
                if (compared.poses.size() >= 2)
                {
                    entries.push_back({24.0, lineKey(compared.colour, 2.5), compared.label});
                }
            if (!drawing_.path.empty() && drawing_.traceCount > 0)
            {
                std::vector<std::array<std::string, 3>> styles;
                for (double t : {0.0, 0.5, 1.0})
                    styles.push_back({hex(traceColour(t)), hex(traceColour(t), 0.55), num(traceOpacity(t))});
                entries.push_back({44.0, swatchesKey(styles), "robot along the path, early to late"});
            }
            if (drawing_.start || drawing_.goal)
                entries.push_back({12.0, crossKey("black", 4.0, 1.5), "end effector"});
            if (!drawing_.goalSet.empty())
                entries.push_back({12.0, crossKey(GOAL_FILL, 5.0, 2.0), "goal set"});
            return entries;
        }

        /** \brief Places the legend's entries in lines below the panels, wrapping at the picture's width;
            returns the bottom of the legend. */
        double layoutLegend()
        {
            legend_ = legendEntries();
            return placeLegend(legend_, legendTop_, width_);
        }

        /** \brief What to draw. */
        const SvgDrawing &drawing_;

        /** \brief The scene of drawing_. */
        const Scene &scene_;

        /** \brief One panel in 2D, the top and side views in 3D. */
        std::vector<Panel> panels_;

        /** \brief The picture's size in pixels. */
        double width_{0.0}, height_{0.0};

        /** \brief The top of the legend in pixels. */
        double legendTop_{0.0};

        /** \brief The legend's entries, placed. */
        std::vector<LegendEntry> legend_;

        /** \brief The document. */
        std::ostringstream out_;
    };

    /** \brief Throws ompl_ip::Exception unless every pose of \e poses is finite. */
    void requireFinite(const std::vector<Eigen::Isometry3d> &poses, const char *what)
    {
        for (const Eigen::Isometry3d &pose : poses)
            OMPL_IP_REQUIRE(pose.matrix().allFinite(),
                            std::string("renderSvg: a pose of the ") + what + " is not finite");
    }
}  // namespace

std::string ompl_ip::renderSvg(const SvgDrawing &drawing)
{
    OMPL_IP_REQUIRE(drawing.scene, "renderSvg needs a scene");
    requireFinite(drawing.path, "path");
    requireFinite(drawing.goalSet, "goal set");
    for (const SvgComparedPath &compared : drawing.comparedPaths)
        requireFinite(compared.poses, "compared path");
    OMPL_IP_REQUIRE(!drawing.start || drawing.start->matrix().allFinite(), "renderSvg: the start is not finite");
    OMPL_IP_REQUIRE(!drawing.goal || drawing.goal->matrix().allFinite(), "renderSvg: the goal is not finite");
    OMPL_IP_REQUIRE(!drawing.field || drawing.field->interpolation().grid().dimension == drawing.scene->dimension(),
                    "renderSvg: the geodesic field and the scene have different dimensions");
    return SvgBuilder(drawing).build();
}

void ompl_ip::writeSvg(const std::string &file, const SvgDrawing &drawing)
{
    writeFileAtomically(file, renderSvg(drawing));  // misuse is reported before the disk is touched
}
