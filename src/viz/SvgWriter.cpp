#include "SvgText.h"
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

    /** \brief Room around a plot area for the axis ticks, their labels and the panel's label (pixels). */
    constexpr double MARGIN_LEFT = 56.0, MARGIN_RIGHT = 24.0, MARGIN_BOTTOM = 46.0, MARGIN_TOP_LABEL = 30.0,
                     MARGIN_TOP = 12.0;

    /** \brief The height of the title line (pixels). */
    constexpr double TITLE_HEIGHT = 32.0;

    /** \brief The legend: height of a line, left and right indent, estimated width of a character (pixels). */
    constexpr double LEGEND_LINE_HEIGHT = 24.0, LEGEND_INDENT = 12.0, LEGEND_CHAR_WIDTH = 7.2;

    /** \brief The fill and outline colours of the start ("strong blue", as in the paper's figures), of the goal
        and of the obstacles. */
    constexpr const char *START_FILL = "#1f5fd6";
    constexpr const char *START_STROKE = "#0b2f73";
    constexpr const char *GOAL_FILL = "#2ca02c";
    constexpr const char *GOAL_STROKE = "#145214";
    constexpr const char *OBSTACLE_FILL = "#8a8a8a";
    constexpr const char *OBSTACLE_STROKE = "#3c3c3c";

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
        std::ostringstream os;
        os << '#' << std::hex << std::setfill('0');
        for (double component : {c.r, c.g, c.b})
            os << std::setw(2) << static_cast<int>(std::clamp(std::round(component * shade), 0.0, 255.0));
        return os.str();
    }

    using ompl_ip::svg::escapeXml;
    using ompl_ip::svg::niceStep;

    /** \brief \e value in fixed notation with \e decimals digits, independent of the global locale, with no
        negative zero. */
    std::string num(double value, int decimals = 2)
    {
        return ompl_ip::svg::fixed(value, decimals);
    }

    /** \brief One view of the world: world axis \e u to the right, world axis \e v up, at a common scale. */
    struct Panel
    {
        /** \brief The world axes shown horizontally and vertically (0: x, 1: y, 2: z). */
        int u, v;

        /** \brief The label above the plot area (empty in 2D). */
        std::string label;

        /** \brief The world window shown. */
        double uMin, uMax, vMin, vMax;

        /** \brief The pixel position of the plot area's top-left corner. */
        double left{0.0}, top{0.0};

        /** \brief Pixels per world unit. */
        double scale{1.0};

        /** \brief The id of the clip path of the plot area. */
        std::string clipId;

        /** \brief The pixel column of world coordinate \e wu. */
        double x(double wu) const { return left + (wu - uMin) * scale; }

        /** \brief The pixel row of world coordinate \e wv (y up: the row decreases as \e wv grows). */
        double y(double wv) const { return top + (vMax - wv) * scale; }

        /** \brief The pixel position of the projection of world point \e p. */
        Eigen::Vector2d project(const Eigen::Vector3d &p) const { return {x(p[u]), y(p[v])}; }

        /** \brief The width of the plot area in pixels. */
        double width() const { return (uMax - uMin) * scale; }

        /** \brief The height of the plot area in pixels. */
        double height() const { return (vMax - vMin) * scale; }
    };

    /** \brief The name of world axis \e axis. */
    const char *axisName(int axis)
    {
        return axis == 0 ? "x" : axis == 1 ? "y" : "z";
    }

    /** \brief "x,y x,y ..." of \e points. */
    std::string pointList(const std::vector<Eigen::Vector2d> &points)
    {
        return ompl_ip::svg::pointList(points, 2);
    }

    /** \brief The convex hull of \e points, counter-clockwise, without repeated or collinear points (Andrew's
        monotone chain). */
    std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points)
    {
        std::sort(points.begin(), points.end(),
                  [](const Eigen::Vector2d &a, const Eigen::Vector2d &b)
                  { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
        if (points.size() < 3)
            return points;
        double extent = 0.0;
        for (const Eigen::Vector2d &p : points)
            extent = std::max(extent, (p - points.front()).cwiseAbs().maxCoeff());
        const double tolerance = 1e-9 * extent * extent;  // rounding of rotated corners is not a turn
        auto cross = [](const Eigen::Vector2d &o, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        { return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x()); };
        std::vector<Eigen::Vector2d> hull(2 * points.size());
        std::size_t k = 0;
        for (std::size_t i = 0; i < points.size(); ++i)  // lower hull
        {
            while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= tolerance)
                --k;
            hull[k++] = points[i];
        }
        for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;)  // upper hull
        {
            while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= tolerance)
                --k;
            hull[k++] = points[i];
        }
        hull.resize(k > 1 ? k - 1 : k);  // the last point repeats the first
        return hull;
    }

    /** \brief The pixel outline of \e box in \e panel: its 4 corners in 2D, the hull of its 8 in 3D. */
    std::vector<Eigen::Vector2d> boxOutline(const OrientedBox &box, const Panel &panel)
    {
        const Eigen::Vector3d half = box.halfExtents();
        std::vector<Eigen::Vector2d> corners;
        const int zSigns = box.dimension == 2 ? 1 : 2;
        for (int i = 0; i < 4 * zSigns; ++i)
        {
            const Eigen::Vector3d local((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                        box.dimension == 2 ? 0.0 : ((i & 4) ? half.z() : -half.z()));
            corners.push_back(panel.project(box.center + box.rotation * local));
        }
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
            out_ << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width_, 0)
                 << "\" height=\"" << num(height_, 0) << "\" viewBox=\"0 0 " << num(width_, 0) << ' ' << num(height_, 0)
                 << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
            out_ << "<rect x=\"0\" y=\"0\" width=\"" << num(width_, 0) << "\" height=\"" << num(height_, 0)
                 << "\" fill=\"white\"/>\n";
            out_ << "<defs>\n";
            for (const Panel &panel : panels_)
                out_ << "<clipPath id=\"" << panel.clipId << "\"><rect x=\"" << num(panel.left) << "\" y=\""
                     << num(panel.top) << "\" width=\"" << num(panel.width()) << "\" height=\"" << num(panel.height())
                     << "\"/></clipPath>\n";
            out_ << "</defs>\n";
            if (!drawing_.title.empty())
                out_ << "<text class=\"title\" x=\"12\" y=\"22\" font-size=\"16\">" << escapeXml(drawing_.title)
                     << "</text>\n";
            const std::vector<Eigen::Isometry3d> trace =
                tracePoses(drawing_.path, drawing_.traceCount, scene_.robot().leverArm());
            for (const Panel &panel : panels_)
                drawPanel(panel, trace);
            drawLegend();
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
            if (!panel.label.empty())
                out_ << "<text class=\"panel-label\" x=\"" << num(panel.left) << "\" y=\"" << num(panel.top - 10.0)
                     << "\" font-size=\"15\" font-weight=\"bold\">" << escapeXml(panel.label) << "</text>\n";
            out_ << "<rect class=\"workspace\" x=\"" << num(panel.left) << "\" y=\"" << num(panel.top) << "\" width=\""
                 << num(panel.width()) << "\" height=\"" << num(panel.height())
                 << "\" fill=\"#fbfbfb\" stroke=\"none\"/>\n";
            drawAxes(panel);

            out_ << "<g clip-path=\"url(#" << panel.clipId << ")\">\n";
            if (drawing_.field)
            {
                ompl_ip::FieldView view;
                view.u = panel.u;
                view.v = panel.v;
                view.uMin = panel.uMin;
                view.vMax = panel.vMax;
                view.left = panel.left;
                view.top = panel.top;
                view.scale = panel.scale;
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

            out_ << "<rect class=\"frame\" x=\"" << num(panel.left) << "\" y=\"" << num(panel.top) << "\" width=\""
                 << num(panel.width()) << "\" height=\"" << num(panel.height())
                 << "\" fill=\"none\" stroke=\"#505050\" stroke-width=\"1\"/>\n";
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

        /** \brief A grid, ticks and tick labels along the bottom and left sides of the plot area, and the axis
            names: the picture's scale. */
        void drawAxes(const Panel &panel)
        {
            const double step = niceStep(std::max(panel.uMax - panel.uMin, panel.vMax - panel.vMin) / 8.0);
            const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
            std::ostringstream grid, ticks, labels;
            auto along = [&](double lo, double hi, auto &&emit)
            {
                for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0)
                    emit(k * step);
            };
            const double bottom = panel.top + panel.height(), right = panel.left + panel.width();
            along(panel.uMin, panel.uMax,
                  [&](double w)
                  {
                      const std::string x = num(panel.x(w));
                      grid << "M" << x << ',' << num(panel.top) << "V" << num(bottom);
                      ticks << "M" << x << ',' << num(bottom) << "v6";
                      labels << "<text x=\"" << x << "\" y=\"" << num(bottom + 19.0) << "\" text-anchor=\"middle\">"
                             << num(w, decimals) << "</text>\n";
                  });
            along(panel.vMin, panel.vMax,
                  [&](double w)
                  {
                      const std::string y = num(panel.y(w));
                      grid << "M" << num(panel.left) << ',' << y << "H" << num(right);
                      ticks << "M" << num(panel.left) << ',' << y << "h-6";
                      labels << "<text x=\"" << num(panel.left - 9.0) << "\" y=\"" << num(panel.y(w) + 4.0)
                             << "\" text-anchor=\"end\">" << num(w, decimals) << "</text>\n";
                  });
            out_ << "<path class=\"grid\" d=\"" << grid.str() << "\" fill=\"none\" stroke=\"#e4e4e4\" "
                 << "stroke-width=\"1\"/>\n";
            out_ << "<path class=\"ticks\" d=\"" << ticks.str() << "\" fill=\"none\" stroke=\"#505050\" "
                 << "stroke-width=\"1\"/>\n";
            out_ << "<g class=\"tick-labels\" font-size=\"12\" fill=\"#303030\">\n" << labels.str();
            out_ << "<text x=\"" << num(panel.left + 0.5 * panel.width()) << "\" y=\"" << num(bottom + 38.0)
                 << "\" text-anchor=\"middle\" font-size=\"14\" font-style=\"italic\">" << axisName(panel.u)
                 << "</text>\n";
            out_ << "<text x=\"" << num(panel.left - 44.0) << "\" y=\"" << num(panel.top + 0.5 * panel.height())
                 << "\" text-anchor=\"middle\" font-size=\"14\" font-style=\"italic\">" << axisName(panel.v)
                 << "</text>\n";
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

        /** \brief The path data of an "x" of half size \e size centred at \e c. */
        static std::string cross(const Eigen::Vector2d &c, double size)
        {
            return "M" + num(c.x() - size) + ',' + num(c.y() - size) + "L" + num(c.x() + size) + ',' +
                   num(c.y() + size) + "M" + num(c.x() - size) + ',' + num(c.y() + size) + "L" + num(c.x() + size) +
                   ',' + num(c.y() - size);
        }

        /** \brief An entry of the legend: a key (an SVG snippet drawn from its left end) and a label. */
        struct LegendEntry
        {
            /** \brief The width of the key in pixels. */
            double keyWidth;

            /** \brief The key's SVG at left end x, middle line y. */
            std::function<std::string(double x, double y)> key;

            /** \brief The text after the key. */
            std::string label;

            /** \brief Where the entry starts (left end, middle line), set by layout(). */
            double x{0.0}, y{0.0};
        };

        /** \brief The legend's entries: only what the picture shows. */
        std::vector<LegendEntry> legendEntries() const
        {
            auto swatches = [](std::vector<std::array<std::string, 3>> styles)
            {
                return [styles](double x, double y)
                {
                    std::string svg;
                    for (const std::array<std::string, 3> &style : styles)
                    {
                        svg += "<rect x=\"" + num(x) + "\" y=\"" + num(y - 6.0) +
                               "\" width=\"12\" height=\"12\" fill=\"" + style[0] + "\" stroke=\"" + style[1] +
                               "\" opacity=\"" + style[2] + "\"/>\n";
                        x += 16.0;
                    }
                    return svg;
                };
            };
            auto crossKey = [](const std::string &colour, double size, double width)
            {
                return [=](double x, double y)
                {
                    return "<path d=\"" + cross(Eigen::Vector2d(x + 6.0, y), size) + "\" stroke=\"" + colour +
                           "\" stroke-width=\"" + num(width, 1) + "\"/>\n";
                };
            };
            std::vector<LegendEntry> entries;
            if (drawing_.field)
            {
                std::vector<std::array<std::string, 3>> styles;
                for (double t : {0.0, 0.5, 1.0})
                    styles.push_back({ompl_ip::fieldColour(t), "none", FIELD_UNDERLAY_OPACITY});
                entries.push_back({44.0, swatches(styles), "geodesic distance to the goal, near to far"});
            }
            if (!scene_.obstacles().empty())
                entries.push_back({12.0, swatches({{OBSTACLE_FILL, OBSTACLE_STROKE, "0.9"}}), "obstacle"});
            if (drawing_.start)
                entries.push_back({12.0, swatches({{START_FILL, START_STROKE, "0.9"}}), "start"});
            if (drawing_.goal)
                entries.push_back({12.0, swatches({{GOAL_FILL, GOAL_STROKE, "0.9"}}), "goal"});
            if (drawing_.path.size() >= 2)
                entries.push_back({24.0,
                                   [](double x, double y) {
                                       return "<path d=\"M" + num(x) + ',' + num(y) +
                                              "h24\" stroke=\"#202020\" stroke-width=\"1.5\"/>\n";
                                   },
                                   "path of the origin"});
            for (const ompl_ip::SvgComparedPath &compared : drawing_.comparedPaths)
                if (compared.poses.size() >= 2)
                {
                    const std::string colour = escapeXml(compared.colour);
                    entries.push_back({24.0,
                                       [colour](double x, double y) {
                                           return "<path d=\"M" + num(x) + ',' + num(y) + "h24\" stroke=\"" + colour +
                                                  "\" stroke-width=\"2.5\"/>\n";
                                       },
                                       compared.label});
                }
            if (!drawing_.path.empty() && drawing_.traceCount > 0)
            {
                std::vector<std::array<std::string, 3>> styles;
                for (double t : {0.0, 0.5, 1.0})
                    styles.push_back({hex(traceColour(t)), hex(traceColour(t), 0.55), num(traceOpacity(t))});
                entries.push_back({44.0, swatches(styles), "robot along the path, early to late"});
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
            double x = LEGEND_INDENT;
            int line = 0;
            for (LegendEntry &entry : legend_)
            {
                const double entryWidth = entry.keyWidth + 6.0 + LEGEND_CHAR_WIDTH * entry.label.size();
                if (x > LEGEND_INDENT && x + entryWidth > width_ - LEGEND_INDENT)
                {
                    x = LEGEND_INDENT;
                    ++line;
                }
                entry.x = x;
                entry.y = legendTop_ + (line + 0.5) * LEGEND_LINE_HEIGHT;
                x += entryWidth + 22.0;
            }
            return legendTop_ + (legend_.empty() ? 0 : line + 1) * LEGEND_LINE_HEIGHT + 6.0;
        }

        /** \brief The legend below the panels. */
        void drawLegend()
        {
            out_ << "<g class=\"legend\" font-size=\"13\" fill=\"#202020\">\n";
            for (const LegendEntry &entry : legend_)
                out_ << entry.key(entry.x, entry.y) << "<text x=\"" << num(entry.x + entry.keyWidth + 6.0) << "\" y=\""
                     << num(entry.y + 4.5) << "\">" << escapeXml(entry.label) << "</text>\n";
            out_ << "</g>\n";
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
