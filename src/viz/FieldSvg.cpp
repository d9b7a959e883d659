#include "SvgText.h"
#include "ompl_ip/viz/FieldSvg.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iomanip>
#include <locale>
#include <sstream>

namespace
{
    using ompl_ip::FieldView;
    using ompl_ip::GeodesicField;
    using ompl_ip::OrientedBox;
    using ompl_ip::RegularGrid;
    using ompl_ip::Scene;

    /** \brief Room around a plot area for the axis ticks, their labels and the panel's label (pixels). */
    constexpr double MARGIN_LEFT = 56.0, MARGIN_RIGHT = 24.0, MARGIN_BOTTOM = 46.0, MARGIN_TOP_LABEL = 30.0;

    /** \brief The height of the title line (pixels). */
    constexpr double TITLE_HEIGHT = 32.0;

    /** \brief The colour bar: gap to the last panel, width of the bar, room for its labels (pixels). */
    constexpr double BAR_GAP = 8.0, BAR_WIDTH = 16.0, BAR_LABELS = 64.0;

    /** \brief The legend: height of a line, indent, estimated width of a character (pixels). */
    constexpr double LEGEND_LINE_HEIGHT = 24.0, LEGEND_INDENT = 12.0, LEGEND_CHAR_WIDTH = 7.2;

    /** \brief The colours of renderSvg(): start ("strong blue"), obstacles; the goal is the paper's red dot. */
    constexpr const char *START_FILL = "#1f5fd6";
    constexpr const char *GOAL_FILL = "#e0201b";
    constexpr const char *OBSTACLE_FILL = "#8a8a8a";
    constexpr const char *OBSTACLE_STROKE = "#3c3c3c";
    constexpr const char *ARROW_COLOUR = "#141414";

    /** \brief \e value in fixed notation with \e decimals digits, independent of the global locale, with no
        negative zero. */
    std::string num(double value, int decimals = 1)
    {
        return ompl_ip::svg::fixed(value, decimals);
    }

    /** \brief \e value in scientific notation with 2 decimals, independent of the global locale. */
    std::string sci(double value)
    {
        std::ostringstream os;
        os.imbue(std::locale::classic());
        os << std::scientific << std::setprecision(2) << value;
        return os.str();
    }

    /** \brief \e x rounded to tenths (pixel coordinates). */
    double tenth(double x)
    {
        return std::round(10.0 * x) / 10.0;
    }

    using ompl_ip::svg::escapeXml;
    using ompl_ip::svg::niceStep;

    /** \brief The number of decimals that print multiples of \e step exactly. */
    int decimalsOf(double step)
    {
        return std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    }

    /** \brief The name of world axis \e axis. */
    const char *axisName(int axis)
    {
        return axis == 0 ? "x" : axis == 1 ? "y" : "z";
    }

    /** \brief The "turbo" colour map (A. Mikhailov's polynomial fit) at \e t in [0, 1], components in [0, 1]. */
    Eigen::Vector3d turbo(double t)
    {
        const double r =
            0.13572138 +
            t * (4.61539260 + t * (-42.66032258 + t * (132.13108234 + t * (-152.94239396 + t * 59.28637943))));
        const double g =
            0.09140261 + t * (2.19418839 + t * (4.84296658 + t * (-14.18503333 + t * (4.27729857 + t * 2.82956604))));
        const double b =
            0.10667330 +
            t * (12.64194608 + t * (-60.58204836 + t * (110.36276771 + t * (-89.90310912 + t * 27.34824973))));
        return Eigen::Vector3d(r, g, b).cwiseMax(0.0).cwiseMin(1.0);
    }

    /** \brief "#rrggbb" of \e c (components in [0, 1]). */
    std::string hex(const Eigen::Vector3d &c)
    {
        std::ostringstream os;
        os << '#' << std::hex << std::setfill('0');
        for (int i = 0; i < 3; ++i)
            os << std::setw(2) << static_cast<int>(std::clamp(std::round(255.0 * c[i]), 0.0, 255.0));
        return os.str();
    }

    /** \brief The colours of the levels of the colour map. */
    const std::vector<std::string> &levelColours()
    {
        static const std::vector<std::string> colours = []
        {
            std::vector<std::string> c;
            for (int level = 0; level < ompl_ip::FIELD_COLOUR_LEVELS; ++level)
            {
                // Trimmed: the darkest blue and the darkest red of turbo hide the arrows.
                const double t = (level + 0.5) / ompl_ip::FIELD_COLOUR_LEVELS;
                c.push_back(hex(turbo(0.07 + 0.86 * t)));
            }
            return c;
        }();
        return colours;
    }

    /** \brief The convex hull of \e points, counter-clockwise (Andrew's monotone chain). */
    std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points)
    {
        std::sort(points.begin(), points.end(),
                  [](const Eigen::Vector2d &a, const Eigen::Vector2d &b)
                  { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
        if (points.size() < 3)
            return points;
        auto cross = [](const Eigen::Vector2d &o, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        { return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x()); };
        std::vector<Eigen::Vector2d> hull(2 * points.size());
        std::size_t k = 0;
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 1e-12)
                --k;
            hull[k++] = points[i];
        }
        for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;)
        {
            while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 1e-12)
                --k;
            hull[k++] = points[i];
        }
        hull.resize(k > 1 ? k - 1 : k);
        return hull;
    }

    /** \brief A plane of grid nodes: axis u to the right, v up, the layer \e layer along the third axis w. */
    struct Slice
    {
        /** \brief The grid. */
        const RegularGrid *grid;

        /** \brief The axes in the plane and normal to it. */
        int u, v, w;

        /** \brief The node index along w (0 in 2D). */
        int layer;

        /** \brief Nodes along u and v. */
        int nu() const { return grid->counts[u]; }
        int nv() const { return grid->counts[v]; }

        /** \brief The grid index of slice node (a, b). */
        std::size_t index(int a, int b) const
        {
            std::array<int, 3> ijk{};
            ijk[u] = a;
            ijk[v] = b;
            ijk[w] = layer;
            return grid->index(ijk[0], ijk[1], ijk[2]);
        }

        /** \brief The world position of slice node (a, b). */
        Eigen::Vector3d position(int a, int b) const
        {
            std::array<int, 3> ijk{};
            ijk[u] = a;
            ijk[v] = b;
            ijk[w] = layer;
            return grid->position(ijk[0], ijk[1], ijk[2]);
        }

        /** \brief The world coordinate of the plane along w. */
        double level() const { return grid->origin[w] + grid->spacing * layer; }
    };

    /** \brief The slice of \e grid in the plane (u, v) through the node layer nearest to \e through. Throws
        ompl_ip::Exception on axes that do not fit the grid's dimension. */
    Slice makeSlice(const RegularGrid &grid, int u, int v, const Eigen::Vector3d &through)
    {
        if (grid.dimension == 2)
            OMPL_IP_REQUIRE(u == 0 && v == 1, "a planar field is shown in the (x, y) plane only");
        else
            OMPL_IP_REQUIRE(u >= 0 && u < 3 && v >= 0 && v < 3 && u != v,
                            "a field view needs two different axes among 0, 1, 2");
        Slice slice{&grid, u, v, 3 - u - v, 0};
        if (grid.dimension == 3)
        {
            const double k = std::round((through[slice.w] - grid.origin[slice.w]) / grid.spacing);
            slice.layer = static_cast<int>(std::clamp(k, 0.0, static_cast<double>(grid.counts[slice.w] - 1)));
        }
        return slice;
    }

    /** \brief The window of the world a view of \e slice shows: its cells, [first node - h/2, last node + h/2]. */
    struct Window
    {
        double uMin, uMax, vMin, vMax;
    };

    Window cellWindow(const Slice &slice)
    {
        const RegularGrid &g = *slice.grid;
        const double h = g.spacing;
        return {g.origin[slice.u] - 0.5 * h, g.origin[slice.u] + (slice.nu() - 0.5) * h, g.origin[slice.v] - 0.5 * h,
                g.origin[slice.v] + (slice.nv() - 0.5) * h};
    }

    /** \brief The longest side of the cell windows of \e slices (world units): what sets the plots' scale. */
    double longestWindow(const std::vector<std::pair<Slice, std::string>> &slices)
    {
        double longest = 0.0;
        for (const auto &entry : slices)
        {
            const Window w = cellWindow(entry.first);
            longest = std::max({longest, w.uMax - w.uMin, w.vMax - w.vMin});
        }
        return longest;
    }

    /** \brief The pixel column of world coordinate \e wu in \e view. */
    double px(const FieldView &view, double wu)
    {
        return view.left + (wu - view.uMin) * view.scale;
    }

    /** \brief The pixel row of world coordinate \e wv in \e view (y up). */
    double py(const FieldView &view, double wv)
    {
        return view.top + (view.vMax - wv) * view.scale;
    }

    /** \brief The pixel position of the projection of \e p in \e view. */
    Eigen::Vector2d project(const FieldView &view, const Eigen::Vector3d &p)
    {
        return {px(view, p[view.u]), py(view, p[view.v])};
    }

    /** \brief The largest distance of a node the goal reaches (blocked and unreachable nodes get this plus the
        heat method's blockedOffset()). */
    double reachableMaximum(const GeodesicField &field)
    {
        const Eigen::VectorXd &d = field.nodeDistances();
        const std::vector<std::uint8_t> &reached = field.reachedNodes();
        double largest = 0.0;
        for (Eigen::Index i = 0; i < d.size(); ++i)
            if (reached[i] && std::isfinite(d[i]))
                largest = std::max(largest, d[i]);
        return largest;
    }

    /** \brief How the nodes of a field are coloured. */
    struct FieldColouring
    {
        const GeodesicField *field;
        double reach;  //!< the largest reachable distance: the top of the colour map

        /** \brief Whether node \e i is free and reached from the goal. */
        bool reached(std::size_t i) const
        {
            return field->reachedNodes()[i] && std::isfinite(field->nodeDistances()[i]);
        }

        /** \brief The fill of node \e i. */
        std::string operator()(std::size_t i) const
        {
            if (!field->heatMethod().freeNodes()[i])
                return ompl_ip::FIELD_BLOCKED_COLOUR;
            if (!std::isfinite(field->nodeDistances()[i]))
                return ompl_ip::FIELD_NOT_FINITE_COLOUR;
            if (!reached(i))
                return ompl_ip::FIELD_UNREACHABLE_COLOUR;
            return ompl_ip::fieldColour(reach > 0.0 ? field->nodeDistances()[i] / reach : 0.0);
        }
    };

    /** \brief One rect per node of \e slice in \e view (with \e merge, one per run of equal colours in a row),
        filled with \e fill(node), class \e cls when not empty. */
    void writeCells(std::ostream &out, const Slice &slice, const FieldView &view,
                    const std::function<std::string(std::size_t)> &fill, const std::string &cls, bool merge)
    {
        const double h = slice.grid->spacing;
        const std::string classAttribute = cls.empty() ? "" : " class=\"" + cls + "\"";
        std::vector<std::string> row(slice.nu());
        for (int b = 0; b < slice.nv(); ++b)
        {
            const double wv = slice.position(0, b)[slice.v];
            const double y0 = tenth(py(view, wv + 0.5 * h)), y1 = tenth(py(view, wv - 0.5 * h));
            for (int a = 0; a < slice.nu(); ++a)
                row[a] = fill(slice.index(a, b));
            for (int a = 0; a < slice.nu();)
            {
                int last = a;
                while (merge && last + 1 < slice.nu() && row[last + 1] == row[a])
                    ++last;
                const double x0 = tenth(px(view, slice.position(a, b)[slice.u] - 0.5 * h));
                const double x1 = tenth(px(view, slice.position(last, b)[slice.u] + 0.5 * h));
                out << "<rect" << classAttribute << " x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\""
                    << num(x1 - x0) << "\" height=\"" << num(y1 - y0) << "\" fill=\"" << row[a] << "\"/>\n";
                a = last + 1;
            }
        }
    }

    /** \brief The outline in \e view of \e box cut by the plane of \e slice (in 2D the box itself); empty when
        the plane misses the box. */
    std::vector<Eigen::Vector2d> boxSection(const OrientedBox &box, const Slice &slice, const FieldView &view)
    {
        const Eigen::Vector3d half = box.halfExtents();
        std::vector<Eigen::Vector3d> corners;
        const int count = box.dimension == 2 ? 4 : 8;
        for (int i = 0; i < count; ++i)
        {
            const Eigen::Vector3d local((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                        box.dimension == 2 ? 0.0 : ((i & 4) ? half.z() : -half.z()));
            corners.push_back(box.center + box.rotation * local);
        }
        std::vector<Eigen::Vector2d> points;
        if (box.dimension == 2 || slice.grid->dimension == 2)
        {
            for (const Eigen::Vector3d &c : corners)
                points.push_back(project(view, c));
            return convexHull(points);
        }
        const double level = slice.level();
        for (int i = 0; i < 8; ++i)
            for (int bit : {1, 2, 4})
            {
                const int j = i | bit;
                if (j == i)
                    continue;
                const double a = corners[i][slice.w] - level, b = corners[j][slice.w] - level;
                if ((a < 0.0) == (b < 0.0) && a != 0.0)
                    continue;
                const double t = a == b ? 0.0 : a / (a - b);
                points.push_back(project(view, corners[i] + t * (corners[j] - corners[i])));
            }
        return points.size() >= 3 ? convexHull(points) : std::vector<Eigen::Vector2d>{};
    }

    /** \brief "x,y x,y ..." of \e points. */
    std::string pointList(const std::vector<Eigen::Vector2d> &points)
    {
        return ompl_ip::svg::pointList(points, 1);
    }

    /** \brief A plot area: a view of a slice with a label. */
    struct Plot
    {
        FieldView view;
        Slice slice;
        Window window;
        std::string label;
        std::string clipId;
        double width() const { return (window.uMax - window.uMin) * view.scale; }
        double height() const { return (window.vMax - window.vMin) * view.scale; }
    };

    /** \brief The slices of \e field's pictures: (x, y) in 2D; the top (x, y) and side (x, z) views through the
        goal in 3D. */
    std::vector<std::pair<Slice, std::string>> pictureSlices(const GeodesicField &field)
    {
        const RegularGrid &grid = field.interpolation().grid();
        if (grid.dimension == 2)
            return {{makeSlice(grid, 0, 1, field.goal()), ""}};
        const Slice top = makeSlice(grid, 0, 1, field.goal()), side = makeSlice(grid, 0, 2, field.goal());
        return {{top, "top view, z = " + num(top.level(), 2)}, {side, "side view, y = " + num(side.level(), 2)}};
    }

    /** \brief Axis ticks, tick labels and axis names along the bottom and left sides of \e plot, and its frame
        (`class="frame"`, exactly the plot area). */
    void writeAxes(std::ostream &out, const Plot &plot)
    {
        const FieldView &view = plot.view;
        const Window &w = plot.window;
        const double step = niceStep(std::max(w.uMax - w.uMin, w.vMax - w.vMin) / 8.0);
        const int decimals = decimalsOf(step);
        std::ostringstream ticks, labels;
        const double bottom = view.top + plot.height();
        for (double k = std::ceil(w.uMin / step - 1e-9); k * step <= w.uMax + 1e-9 * step; k += 1.0)
        {
            const std::string x = num(px(view, k * step));
            ticks << "M" << x << ',' << num(bottom) << "v6";
            labels << "<text x=\"" << x << "\" y=\"" << num(bottom + 19.0) << "\" text-anchor=\"middle\">"
                   << num(k * step, decimals) << "</text>\n";
        }
        for (double k = std::ceil(w.vMin / step - 1e-9); k * step <= w.vMax + 1e-9 * step; k += 1.0)
        {
            const double y = py(view, k * step);
            ticks << "M" << num(view.left) << ',' << num(y) << "h-6";
            labels << "<text x=\"" << num(view.left - 9.0) << "\" y=\"" << num(y + 4.0) << "\" text-anchor=\"end\">"
                   << num(k * step, decimals) << "</text>\n";
        }
        out << "<path class=\"ticks\" d=\"" << ticks.str() << "\" fill=\"none\" stroke=\"#505050\"/>\n";
        out << "<g class=\"tick-labels\" font-size=\"12\" fill=\"#303030\">\n" << labels.str();
        out << "<text x=\"" << num(view.left + 0.5 * plot.width()) << "\" y=\"" << num(bottom + 38.0)
            << "\" text-anchor=\"middle\" font-size=\"14\" font-style=\"italic\">" << axisName(view.u) << "</text>\n";
        out << "<text x=\"" << num(view.left - 44.0) << "\" y=\"" << num(view.top + 0.5 * plot.height())
            << "\" text-anchor=\"middle\" font-size=\"14\" font-style=\"italic\">" << axisName(view.v) << "</text>\n";
        out << "</g>\n";
        out << "<rect class=\"frame\" x=\"" << num(view.left, 2) << "\" y=\"" << num(view.top, 2) << "\" width=\""
            << num(plot.width(), 2) << "\" height=\"" << num(plot.height(), 2)
            << "\" fill=\"none\" stroke=\"#505050\" stroke-width=\"1\"/>\n";
    }

    /** \brief The obstacles' outlines in \e plot (cross sections in 3D), filled. */
    void writeObstacles(std::ostream &out, const Scene &scene, const Plot &plot)
    {
        for (const OrientedBox &box : scene.obstacles())
        {
            const std::vector<Eigen::Vector2d> outline = boxSection(box, plot.slice, plot.view);
            if (outline.size() >= 3)
                out << "<polygon class=\"obstacle\" points=\"" << pointList(outline) << "\" fill=\"" << OBSTACLE_FILL
                    << "\" stroke=\"" << OBSTACLE_STROKE << "\" stroke-width=\"1.2\" stroke-linejoin=\"round\"/>\n";
        }
    }

    /** \brief A dot of class \e cls at \e p. */
    void writeDot(std::ostream &out, const FieldView &view, const Eigen::Vector3d &p, const char *cls, const char *fill)
    {
        const Eigen::Vector2d c = project(view, p);
        out << "<circle class=\"" << cls << "\" cx=\"" << num(c.x()) << "\" cy=\"" << num(c.y())
            << "\" r=\"5.5\" fill=\"" << fill << "\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
    }

    /** \brief A vertical colour bar from \e top to \e bottom at \e left, labelled from \e low to \e high with
        ticks every \e step, with \e caption above it. */
    void writeColourBar(std::ostream &out, double left, double top, double bottom, double low, double high, double step,
                        const std::string &caption)
    {
        const int levels = ompl_ip::FIELD_COLOUR_LEVELS;
        const double height = bottom - top;
        out << "<g class=\"colour-bar\" font-size=\"12\" fill=\"#303030\">\n";
        out << "<g shape-rendering=\"crispEdges\">\n";
        for (int level = 0; level < levels; ++level)
        {
            const double y0 = tenth(bottom - height * (level + 1) / levels),
                         y1 = tenth(bottom - height * level / levels);
            out << "<rect x=\"" << num(left) << "\" y=\"" << num(y0) << "\" width=\"" << num(BAR_WIDTH)
                << "\" height=\"" << num(y1 - y0) << "\" fill=\"" << levelColours()[level] << "\"/>\n";
        }
        out << "</g>\n";
        out << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(BAR_WIDTH) << "\" height=\""
            << num(height) << "\" fill=\"none\" stroke=\"#505050\"/>\n";
        const int decimals = decimalsOf(step);
        std::ostringstream ticks;
        for (double k = 0.0; low + k * step <= high + 1e-9 * step; k += 1.0)
        {
            const double value = low + k * step;
            const double y = bottom - height * (value - low) / (high - low);
            ticks << "M" << num(left + BAR_WIDTH) << ',' << num(y) << "h5";
            out << "<text x=\"" << num(left + BAR_WIDTH + 8.0) << "\" y=\"" << num(y + 4.0) << "\">"
                << num(value, decimals) << "</text>\n";
        }
        out << "<path d=\"" << ticks.str() << "\" stroke=\"#505050\"/>\n";
        out << "<text x=\"" << num(left) << "\" y=\"" << num(top - 10.0) << "\">" << escapeXml(caption) << "</text>\n";
        out << "</g>\n";
    }

    /** \brief An entry of a legend: an SVG snippet drawn from its left end (the key) and a label. */
    struct LegendEntry
    {
        double keyWidth;
        std::function<std::string(double x, double y)> key;
        std::string label;
    };

    /** \brief The legend's entries in lines from \e top, wrapping at \e width; returns its bottom. */
    double writeLegend(std::ostream &out, const std::vector<LegendEntry> &entries, double top, double width)
    {
        out << "<g class=\"legend\" font-size=\"13\" fill=\"#202020\">\n";
        double x = LEGEND_INDENT;
        int line = 0;
        for (const LegendEntry &entry : entries)
        {
            const double entryWidth = entry.keyWidth + 6.0 + LEGEND_CHAR_WIDTH * entry.label.size();
            if (x > LEGEND_INDENT && x + entryWidth > width - LEGEND_INDENT)
            {
                x = LEGEND_INDENT;
                ++line;
            }
            const double y = top + (line + 0.5) * LEGEND_LINE_HEIGHT;
            out << entry.key(x, y) << "<text x=\"" << num(x + entry.keyWidth + 6.0) << "\" y=\"" << num(y + 4.5)
                << "\">" << escapeXml(entry.label) << "</text>\n";
            x += entryWidth + 22.0;
        }
        out << "</g>\n";
        return top + (entries.empty() ? 0 : line + 1) * LEGEND_LINE_HEIGHT + 6.0;
    }

    /** \brief A square swatch key. */
    std::function<std::string(double, double)> swatch(const std::string &fill, const std::string &stroke)
    {
        return [=](double x, double y)
        {
            return "<rect x=\"" + num(x) + "\" y=\"" + num(y - 6.0) + "\" width=\"12\" height=\"12\" fill=\"" + fill +
                   "\" stroke=\"" + stroke + "\"/>\n";
        };
    }

    /** \brief A dot key. */
    std::function<std::string(double, double)> dotKey(const std::string &fill)
    {
        return [=](double x, double y)
        {
            return "<circle cx=\"" + num(x + 6.0) + "\" cy=\"" + num(y) + "\" r=\"5.5\" fill=\"" + fill +
                   "\" stroke=\"#404040\" stroke-width=\"0.8\"/>\n";
        };
    }

    /** \brief The opening of the document: the svg element, a white background, the arrow head, the clip paths
        of \e plots and the title. */
    void writeHeader(std::ostream &out, double width, double height, const std::vector<Plot> &plots,
                     const std::string &title)
    {
        out << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width, 0) << "\" height=\""
            << num(height, 0) << "\" viewBox=\"0 0 " << num(width, 0) << ' ' << num(height, 0)
            << "\" font-family=\"Helvetica, Arial, sans-serif\">\n";
        out << "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" << num(width, 0) << "\" height=\""
            << num(height, 0) << "\" fill=\"white\"/>\n";
        out << "<defs>\n<marker id=\"ompl_ip-arrow-head\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" "
               "markerWidth=\"4.5\" markerHeight=\"4.5\" orient=\"auto\"><path d=\"M0,1L10,5L0,9z\" fill=\""
            << ARROW_COLOUR << "\"/></marker>\n";
        for (const Plot &plot : plots)
            out << "<clipPath id=\"" << plot.clipId << "\"><rect x=\"" << num(plot.view.left, 2) << "\" y=\""
                << num(plot.view.top, 2) << "\" width=\"" << num(plot.width(), 2) << "\" height=\""
                << num(plot.height(), 2) << "\"/></clipPath>\n";
        out << "</defs>\n";
        if (!title.empty())
            out << "<text class=\"title\" x=\"12\" y=\"22\" font-size=\"14\">" << escapeXml(title) << "</text>\n";
    }

    /** \brief Iso-lines of \e value over the cells of \e slice whose four nodes pass \e valid, at the multiples
        of \e step below \e top (marching squares), as path data in \e view's pixels. */
    std::string contourPath(const Slice &slice, const FieldView &view, const std::function<double(std::size_t)> &value,
                            const std::function<bool(std::size_t)> &valid, double step, double top)
    {
        std::ostringstream d;
        for (int b = 0; b + 1 < slice.nv(); ++b)
            for (int a = 0; a + 1 < slice.nu(); ++a)
            {
                const std::array<std::size_t, 4> nodes{slice.index(a, b), slice.index(a + 1, b),
                                                       slice.index(a + 1, b + 1), slice.index(a, b + 1)};
                if (!std::all_of(nodes.begin(), nodes.end(), valid))
                    continue;
                std::array<double, 4> c;
                std::array<Eigen::Vector2d, 4> p;
                const std::array<std::array<int, 2>, 4> offsets{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
                for (int n = 0; n < 4; ++n)
                {
                    c[n] = value(nodes[n]);
                    p[n] = project(view, slice.position(a + offsets[n][0], b + offsets[n][1]));
                }
                const double lo = *std::min_element(c.begin(), c.end()), hi = *std::max_element(c.begin(), c.end());
                for (double k = std::max(1.0, std::ceil(lo / step)); k * step <= std::min(hi, top); k += 1.0)
                {
                    const double level = k * step;
                    std::vector<Eigen::Vector2d> crossings;
                    for (int e = 0; e < 4; ++e)
                    {
                        const int f = (e + 1) % 4;
                        if ((c[e] < level) != (c[f] < level))
                            crossings.push_back(p[e] + (level - c[e]) / (c[f] - c[e]) * (p[f] - p[e]));
                    }
                    for (std::size_t s = 0; s + 1 < crossings.size(); s += 2)
                        d << 'M' << num(crossings[s].x()) << ',' << num(crossings[s].y()) << 'L'
                          << num(crossings[s + 1].x()) << ',' << num(crossings[s + 1].y());
                }
            }
        return d.str();
    }

    /** \brief The plots of \e rows (each a list of slices with their labels), the plots of a row side by side,
        the rows one below the other from \e top, all with \e scale pixels per world unit, in row-major order;
        \e right and \e bottom receive the right end of the widest row (its margin included) and the top of
        what goes below the last row. */
    std::vector<Plot> layoutPlots(const std::vector<std::vector<std::pair<Slice, std::string>>> &rows, double scale,
                                  double top, double *right, double *bottom)
    {
        std::vector<Plot> plots;
        *right = 0.0;
        double rowTop = top;
        for (const auto &row : rows)
        {
            double left = 0.0, rowBottom = rowTop;
            for (const auto &[slice, label] : row)
            {
                Plot plot{FieldView{}, slice, cellWindow(slice), label, ""};
                plot.view.u = slice.u;
                plot.view.v = slice.v;
                plot.view.uMin = plot.window.uMin;
                plot.view.vMax = plot.window.vMax;
                plot.view.scale = scale;
                plot.view.left = left + MARGIN_LEFT;
                plot.view.top = rowTop;
                plot.clipId = "ompl_ip-field-" + std::to_string(plots.size());
                left = plot.view.left + plot.width() + MARGIN_RIGHT;
                rowBottom = std::max(rowBottom, rowTop + plot.height());
                plots.push_back(plot);
            }
            *right = std::max(*right, left);
            rowTop = rowBottom + MARGIN_BOTTOM + MARGIN_TOP_LABEL;
        }
        *bottom = rowTop - MARGIN_TOP_LABEL;
        return plots;
    }

    /** \brief Throws unless \e scene and \e field have the same dimension. */
    void requireMatching(const Scene &scene, const GeodesicField &field)
    {
        OMPL_IP_REQUIRE(scene.dimension() == field.interpolation().grid().dimension,
                        "the scene and the geodesic field have different dimensions");
    }
}  // namespace

std::string ompl_ip::fieldColour(double t)
{
    if (!(t > 0.0))
        t = 0.0;
    const int level =
        std::min(static_cast<int>(std::floor(std::min(t, 1.0) * FIELD_COLOUR_LEVELS)), FIELD_COLOUR_LEVELS - 1);
    return levelColours()[level];
}

std::string ompl_ip::fieldCellsSvg(const GeodesicField &field, const FieldView &view, const std::string &cls)
{
    OMPL_IP_REQUIRE(view.scale > 0.0 && std::isfinite(view.scale), "fieldCellsSvg: the scale must be positive");
    const Slice slice = makeSlice(field.interpolation().grid(), view.u, view.v, field.goal());
    std::ostringstream out;
    writeCells(out, slice, view, FieldColouring{&field, reachableMaximum(field)}, cls, false);
    return out.str();
}

std::string ompl_ip::renderFieldSvg(const Scene &scene, const GeodesicField &field, const FieldPictureOptions &options)
{
    requireMatching(scene, field);
    OMPL_IP_REQUIRE(options.plotSize >= 50.0 && std::isfinite(options.plotSize),
                    "renderFieldSvg: the plot size must be at least 50 pixels");
    OMPL_IP_REQUIRE(!options.start || options.start->allFinite(), "renderFieldSvg: the start is not finite");
    const std::vector<std::pair<Slice, std::string>> slices = pictureSlices(field);
    const RegularGrid &grid = *slices.front().first.grid;
    const double h = grid.spacing;
    const double longest = longestWindow(slices);
    const double top = (options.title.empty() ? 0.0 : TITLE_HEIGHT) + MARGIN_TOP_LABEL;
    double right = 0.0, bottom = 0.0;
    const std::vector<Plot> plots = layoutPlots({slices}, options.plotSize / longest, top, &right, &bottom);
    const double barLeft = right - MARGIN_RIGHT + BAR_GAP;
    const double width = std::ceil(barLeft + BAR_WIDTH + BAR_LABELS);

    const FieldColouring colouring{&field, reachableMaximum(field)};
    const double reach = colouring.reach;
    const Eigen::VectorXd &distances = field.nodeDistances();
    const std::vector<std::uint8_t> &free = field.heatMethod().freeNodes();
    const bool anyUnreached = [&]
    {
        for (std::size_t i = 0; i < free.size(); ++i)
            if (free[i] && std::isfinite(distances[i]) && !colouring.reached(i))
                return true;
        return false;
    }();

    std::vector<Eigen::Vector3d> streamline;
    if (options.start)
    {
        const std::size_t maxPoints = 20 * static_cast<std::size_t>(grid.counts[0] + grid.counts[1] + grid.counts[2]);
        streamline = field.streamline(*options.start, 0.5 * h, maxPoints);
    }

    // The legend goes below the plots; its height is known once its lines are placed.
    std::vector<LegendEntry> legend;
    legend.push_back({12.0, dotKey(GOAL_FILL), "goal"});
    if (options.start)
        legend.push_back({12.0, dotKey(START_FILL), "start"});
    if (streamline.size() >= 2)
    {
        legend.push_back({24.0,
                          [](double x, double y)
                          {
                              return "<path d=\"M" + num(x) + ',' + num(y) +
                                     "h24\" stroke=\"#141414\" stroke-width=\"3.6\"/>\n<path d=\"M" + num(x) + ',' +
                                     num(y) + "h24\" stroke=\"white\" stroke-width=\"1.8\"/>\n";
                          },
                          grid.dimension == 3 ? "streamline of the flow (projected)" : "streamline of the flow"});
    }
    if (options.arrowsPerSide > 0)
        legend.push_back(
            {24.0,
             [](double x, double y)
             {
                 return "<line x1=\"" + num(x + 2.0) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x + 22.0) + "\" y2=\"" +
                        num(y) + "\" stroke=\"" + ARROW_COLOUR +
                        "\" stroke-width=\"1.2\" marker-end=\"url(#ompl_ip-arrow-head)\"/>\n";
             },
             grid.dimension == 3 ? "flow -grad(phi)/|grad(phi)| (projected)" : "flow -grad(phi)/|grad(phi)|"});
    if (options.contourCount > 0)
        legend.push_back({24.0,
                          [](double x, double y)
                          {
                              return "<rect x=\"" + num(x) + "\" y=\"" + num(y - 6.0) +
                                     "\" width=\"24\" height=\"12\" fill=\"" + fieldColour(0.2) + "\"/>\n<path d=\"M" +
                                     num(x) + ',' + num(y) + "h24\" stroke=\"white\" stroke-opacity=\"0.7\"/>\n";
                          },
                          "iso-distance line"});
    if (!scene.obstacles().empty())
        legend.push_back({12.0, swatch(OBSTACLE_FILL, OBSTACLE_STROKE), "obstacle"});
    legend.push_back({12.0, swatch(FIELD_BLOCKED_COLOUR, "none"), "blocked grid node (inflated obstacle)"});
    if (anyUnreached)
        legend.push_back({12.0, swatch(FIELD_UNREACHABLE_COLOUR, "#a0a0a0"), "not reached from the goal"});
    if (!distances.allFinite())
        legend.push_back({12.0, swatch(FIELD_NOT_FINITE_COLOUR, "none"), "distance not finite (the solve failed)"});

    std::ostringstream body;
    const double legendBottom = writeLegend(body, legend, bottom, width);
    const double height = std::ceil(legendBottom);

    std::ostringstream out;
    writeHeader(out, width, height, plots, options.title);
    const double contourStep = options.contourCount > 0 && reach > 0.0 ? niceStep(reach / options.contourCount) : 0.0;
    for (const Plot &plot : plots)
    {
        const FieldView &view = plot.view;
        const Slice &slice = plot.slice;
        out << "<g class=\"panel\">\n";
        if (!plot.label.empty())
            out << "<text class=\"panel-label\" x=\"" << num(view.left) << "\" y=\"" << num(view.top - 10.0)
                << "\" font-size=\"15\" font-weight=\"bold\">" << escapeXml(plot.label) << "</text>\n";
        out << "<g class=\"cells\" shape-rendering=\"crispEdges\">\n";
        writeCells(out, slice, view, colouring, "cell", false);
        out << "</g>\n";
        out << "<g clip-path=\"url(#" << plot.clipId << ")\">\n";
        if (contourStep > 0.0)
            out << "<path class=\"contour\" d=\""
                << contourPath(
                       slice, view, [&](std::size_t i) { return distances[i]; },
                       [&](std::size_t i) { return colouring.reached(i); }, contourStep, reach)
                << "\" fill=\"none\" stroke=\"white\" stroke-opacity=\"0.7\" stroke-width=\"0.9\"/>\n";
        writeObstacles(out, scene, plot);
        if (options.arrowsPerSide > 0)
        {
            const int stride = std::max(
                1, static_cast<int>(std::lround(std::max(slice.nu(), slice.nv()) / double(options.arrowsPerSide))));
            out << "<g class=\"flow\" stroke=\"" << ARROW_COLOUR
                << "\" stroke-width=\"1.2\" stroke-linecap=\"round\">\n";
            for (int b = stride / 2; b < slice.nv(); b += stride)
                for (int a = stride / 2; a < slice.nu(); a += stride)
                {
                    const std::size_t node = slice.index(a, b);
                    if (!colouring.reached(node) || distances[node] < h)
                        continue;
                    const Eigen::Vector3d p = slice.position(a, b);
                    const Eigen::Vector3d flow = field.flow(p);
                    const Eigen::Vector2d planar(flow[slice.u], flow[slice.v]);
                    const double norm = planar.norm();
                    if (norm < 0.2)
                        continue;
                    // Pixel direction: v is up, rows go down.
                    const Eigen::Vector2d direction(planar.x() / norm, -planar.y() / norm);
                    const double length = 0.8 * stride * h * view.scale * std::min(norm, 1.0);
                    const Eigen::Vector2d centre = project(view, p);
                    const Eigen::Vector2d tail = centre - 0.5 * length * direction,
                                          head = centre + 0.5 * length * direction;
                    out << "<line class=\"arrow\" x1=\"" << num(tail.x()) << "\" y1=\"" << num(tail.y()) << "\" x2=\""
                        << num(head.x()) << "\" y2=\"" << num(head.y())
                        << "\" marker-end=\"url(#ompl_ip-arrow-head)\"/>\n";
                }
            out << "</g>\n";
        }
        if (streamline.size() >= 2)
        {
            std::vector<Eigen::Vector2d> points{project(view, streamline.front())};
            for (std::size_t i = 1; i < streamline.size(); ++i)
            {
                const Eigen::Vector2d q = project(view, streamline[i]);
                if ((q - points.back()).norm() >= 1.5 || i + 1 == streamline.size())
                    points.push_back(q);
            }
            const std::string list = pointList(points);
            out << "<g class=\"streamline\" fill=\"none\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n"
                << "<polyline points=\"" << list << "\" stroke=\"#141414\" stroke-width=\"3.6\"/>\n"
                << "<polyline points=\"" << list << "\" stroke=\"white\" stroke-width=\"1.8\"/>\n</g>\n";
        }
        if (options.start)
            writeDot(out, view, *options.start, "start", START_FILL);
        writeDot(out, view, field.goal(), "goal", GOAL_FILL);
        out << "</g>\n";
        writeAxes(out, plot);
        out << "</g>\n";
    }
    const Plot &first = plots.front();
    const double barStep = reach > 0.0 ? niceStep(reach / 6.0) : 1.0;
    writeColourBar(out, barLeft, first.view.top, first.view.top + first.height(), 0.0, std::max(reach, 1e-9), barStep,
                   "distance");
    out << body.str();
    out << "</svg>\n";
    return out.str();
}

std::string ompl_ip::renderDiffusionSvg(const Scene &scene, const GeodesicField &field,
                                        const DiffusionPictureOptions &options)
{
    requireMatching(scene, field);
    OMPL_IP_REQUIRE(!options.timeFactors.empty(), "renderDiffusionSvg: no diffusion time given");
    for (double factor : options.timeFactors)
        OMPL_IP_REQUIRE(std::isfinite(factor) && factor > 0.0, "renderDiffusionSvg: a time factor must be > 0");
    OMPL_IP_REQUIRE(options.plotSize >= 50.0 && std::isfinite(options.plotSize),
                    "renderDiffusionSvg: the plot size must be at least 50 pixels");
    const std::vector<std::pair<Slice, std::string>> slices = pictureSlices(field);
    const RegularGrid &grid = *slices.front().first.grid;
    const double h = grid.spacing;
    const std::vector<std::uint8_t> &free = field.heatMethod().freeNodes();

    // One row per slice, one column per time; the labels carry the time and the normalisation.
    std::vector<Eigen::VectorXd> heats;
    std::vector<double> peaks;
    std::size_t notFinite = 0;
    std::vector<std::vector<std::pair<Slice, std::string>>> rows(slices.size());
    for (double factor : options.timeFactors)
    {
        heats.push_back(field.heatMethod().heat(field.goal(), factor * h * h));
        double peak = 0.0;
        std::size_t bad = 0;
        for (Eigen::Index i = 0; i < heats.back().size(); ++i)
        {
            const double value = heats.back()[i];
            if (std::isfinite(value))
                peak = std::max(peak, value);
            else
                ++bad;
        }
        peaks.push_back(peak);
        notFinite += bad;
        std::ostringstream text;
        text.imbue(std::locale::classic());
        text << "t = " << factor << " h\xC2\xB2, ";
        if (bad > 0)
            text << "not finite at " << bad << " nodes";
        else
            text << "max u " << sci(peak);
        for (std::size_t r = 0; r < slices.size(); ++r)
        {
            const std::string where = slices.size() > 1 ? (r == 0 ? "top, " : "side, ") : "";
            rows[r].push_back({slices[r].first, where + text.str()});
        }
    }
    const double longest = longestWindow(slices);
    const double top = (options.title.empty() ? 0.0 : TITLE_HEIGHT) + MARGIN_TOP_LABEL;
    double right = 0.0, bottom = 0.0;
    const std::vector<Plot> plots = layoutPlots(rows, options.plotSize / longest, top, &right, &bottom);
    const double barLeft = right - MARGIN_RIGHT + BAR_GAP;
    const double width = std::ceil(barLeft + BAR_WIDTH + BAR_LABELS);

    std::vector<LegendEntry> legend{{12.0,
                                     [](double x, double y)
                                     {
                                         return "<circle cx=\"" + num(x + 6.0) + "\" cy=\"" + num(y) +
                                                "\" r=\"5\" fill=\"none\" stroke=\"" + GOAL_FILL +
                                                "\" stroke-width=\"1.5\"/>\n";
                                     },
                                     "heat source (the goal)"}};
    if (!scene.obstacles().empty())
        legend.push_back({12.0, swatch(OBSTACLE_FILL, OBSTACLE_STROKE), "obstacle"});
    legend.push_back({12.0, swatch(FIELD_BLOCKED_COLOUR, "none"), "blocked grid node (inflated obstacle)"});
    if (notFinite > 0)
        legend.push_back({12.0, swatch(FIELD_NOT_FINITE_COLOUR, "none"), "heat not finite (the solve failed)"});
    std::ostringstream body;
    const double height = std::ceil(writeLegend(body, legend, bottom, width));

    std::ostringstream out;
    writeHeader(out, width, height, plots, options.title);
    for (std::size_t p = 0; p < plots.size(); ++p)
    {
        const Plot &plot = plots[p];
        const Eigen::VectorXd &u = heats[p % heats.size()];
        const double peak = peaks[p % heats.size()];
        out << "<g class=\"heat-panel\">\n";
        out << "<text class=\"panel-label\" x=\"" << num(plot.view.left) << "\" y=\"" << num(plot.view.top - 10.0)
            << "\" font-size=\"12\" font-weight=\"bold\">" << escapeXml(plot.label) << "</text>\n";
        out << "<g class=\"cells\" shape-rendering=\"crispEdges\">\n";
        writeCells(
            out, plot.slice, plot.view,
            [&](std::size_t i)
            {
                if (!free[i])
                    return std::string(FIELD_BLOCKED_COLOUR);
                if (!std::isfinite(u[i]))
                    return std::string(FIELD_NOT_FINITE_COLOUR);
                return fieldColour(peak > 0.0 ? u[i] / peak : 0.0);
            },
            "", true);
        out << "</g>\n<g clip-path=\"url(#" << plot.clipId << ")\">\n";
        writeObstacles(out, scene, plot);
        // A ring rather than a dot: the heat of short times is all under it.
        const Eigen::Vector2d source = project(plot.view, field.goal());
        out << "<circle class=\"goal\" cx=\"" << num(source.x()) << "\" cy=\"" << num(source.y())
            << "\" r=\"5\" fill=\"none\" stroke=\"" << GOAL_FILL << "\" stroke-width=\"1.5\"/>\n";
        out << "</g>\n";
        writeAxes(out, plot);
        out << "</g>\n";
    }
    const Plot &first = plots.front();
    writeColourBar(out, barLeft, first.view.top, first.view.top + first.height(), 0.0, 1.0, 0.2, "u / max u");
    out << body.str();
    out << "</svg>\n";
    return out.str();
}
