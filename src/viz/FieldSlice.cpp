#include "FieldSlice.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>

namespace
{
    using namespace ompl_ip::svg;

    /** \brief Pixel coordinates of the field pictures: 1 decimal (a picture has one rect per grid node). */
    std::string num(double value, int decimals = 1)
    {
        return fixed(value, decimals);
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

}  // namespace

std::string ompl_ip::svg::sci(double value)
{
    std::ostringstream os;
    os.imbue(std::locale::classic());
    os << std::scientific << std::setprecision(2) << value;
    return os.str();
}

const std::vector<std::string> &ompl_ip::svg::levelColours()
{
    static const std::vector<std::string> colours = []
    {
        std::vector<std::string> c;
        for (int level = 0; level < ompl_ip::FIELD_COLOUR_LEVELS; ++level)
        {
            // Trimmed: the darkest blue and the darkest red of turbo hide the arrows.
            const double t = (level + 0.5) / ompl_ip::FIELD_COLOUR_LEVELS;
            c.push_back(hexColour(turbo(0.07 + 0.86 * t)));
        }
        return c;
    }();
    return colours;
}

ompl_ip::svg::Slice ompl_ip::svg::makeSlice(const RegularGrid &grid, int u, int v, const Eigen::Vector3d &through)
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

ompl_ip::svg::PlotArea ompl_ip::svg::cellWindow(const Slice &slice)
{
    const RegularGrid &g = *slice.grid;
    const double h = g.spacing;
    PlotArea area;
    area.u = slice.u;
    area.v = slice.v;
    area.uMin = g.origin[slice.u] - 0.5 * h;
    area.uMax = g.origin[slice.u] + (slice.nu() - 0.5) * h;
    area.vMin = g.origin[slice.v] - 0.5 * h;
    area.vMax = g.origin[slice.v] + (slice.nv() - 0.5) * h;
    return area;
}

double ompl_ip::svg::longestWindow(const std::vector<std::pair<Slice, std::string>> &slices)
{
    double longest = 0.0;
    for (const auto &entry : slices)
    {
        const PlotArea w = cellWindow(entry.first);
        longest = std::max({longest, w.uMax - w.uMin, w.vMax - w.vMin});
    }
    return longest;
}

double ompl_ip::svg::px(const FieldView &view, double wu)
{
    return view.left + (wu - view.uMin) * view.scale;
}

double ompl_ip::svg::py(const FieldView &view, double wv)
{
    return view.top + (view.vMax - wv) * view.scale;
}

Eigen::Vector2d ompl_ip::svg::project(const FieldView &view, const Eigen::Vector3d &p)
{
    return {px(view, p[view.u]), py(view, p[view.v])};
}

double ompl_ip::svg::reachableMaximum(const GeodesicField &field)
{
    const Eigen::VectorXd &d = field.nodeDistances();
    const std::vector<std::uint8_t> &reached = field.reachedNodes();
    double largest = 0.0;
    for (Eigen::Index i = 0; i < d.size(); ++i)
        if (reached[i] && std::isfinite(d[i]))
            largest = std::max(largest, d[i]);
    return largest;
}

void ompl_ip::svg::writeCells(std::ostream &out, const Slice &slice, const FieldView &view,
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

std::vector<Eigen::Vector2d> ompl_ip::svg::boxSection(const OrientedBox &box, const Slice &slice, const FieldView &view)
{
    const std::vector<Eigen::Vector3d> corners = boxCorners(box);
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

std::vector<std::pair<ompl_ip::svg::Slice, std::string>> ompl_ip::svg::pictureSlices(const GeodesicField &field)
{
    const RegularGrid &grid = field.interpolation().grid();
    if (grid.dimension == 2)
        return {{makeSlice(grid, 0, 1, field.goal()), ""}};
    const Slice top = makeSlice(grid, 0, 1, field.goal()), side = makeSlice(grid, 0, 2, field.goal());
    return {{top, "top view, z = " + num(top.level(), 2)}, {side, "side view, y = " + num(side.level(), 2)}};
}

void ompl_ip::svg::writeObstacles(std::ostream &out, const Scene &scene, const Plot &plot)
{
    for (const OrientedBox &box : scene.obstacles())
    {
        const std::vector<Eigen::Vector2d> outline = boxSection(box, plot.slice, plot.view);
        if (outline.size() >= 3)
            out << "<polygon class=\"obstacle\" points=\"" << pointList(outline, 1) << "\" fill=\"" << OBSTACLE_FILL
                << "\" stroke=\"" << OBSTACLE_STROKE << "\" stroke-width=\"1.2\" stroke-linejoin=\"round\"/>\n";
    }
}

void ompl_ip::svg::writeDot(std::ostream &out, const FieldView &view, const Eigen::Vector3d &p, const char *cls,
                            const char *fill)
{
    const Eigen::Vector2d c = project(view, p);
    out << "<circle class=\"" << cls << "\" cx=\"" << num(c.x()) << "\" cy=\"" << num(c.y()) << "\" r=\"5.5\" fill=\""
        << fill << "\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
}

void ompl_ip::svg::writeColourBar(std::ostream &out, double left, double top, double bottom, double low, double high,
                                  double step, const std::string &caption)
{
    const int levels = ompl_ip::FIELD_COLOUR_LEVELS;
    const double height = bottom - top;
    out << "<g class=\"colour-bar\" font-size=\"12\" fill=\"#303030\">\n";
    out << "<g shape-rendering=\"crispEdges\">\n";
    for (int level = 0; level < levels; ++level)
    {
        const double y0 = tenth(bottom - height * (level + 1) / levels), y1 = tenth(bottom - height * level / levels);
        out << "<rect x=\"" << num(left) << "\" y=\"" << num(y0) << "\" width=\"" << num(BAR_WIDTH) << "\" height=\""
            << num(y1 - y0) << "\" fill=\"" << levelColours()[level] << "\"/>\n";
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
        out << "<text x=\"" << num(left + BAR_WIDTH + 8.0) << "\" y=\"" << num(y + 4.0) << "\">" << num(value, decimals)
            << "</text>\n";
    }
    out << "<path d=\"" << ticks.str() << "\" stroke=\"#505050\"/>\n";
    out << "<text x=\"" << num(left) << "\" y=\"" << num(top - 10.0) << "\">" << escapeXml(caption) << "</text>\n";
    out << "</g>\n";
}

std::string ompl_ip::svg::contourPath(const Slice &slice, const FieldView &view,
                                      const std::function<double(std::size_t)> &value,
                                      const std::function<bool(std::size_t)> &valid, double step, double top)
{
    std::ostringstream d;
    for (int b = 0; b + 1 < slice.nv(); ++b)
        for (int a = 0; a + 1 < slice.nu(); ++a)
        {
            const std::array<std::size_t, 4> nodes{slice.index(a, b), slice.index(a + 1, b), slice.index(a + 1, b + 1),
                                                   slice.index(a, b + 1)};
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

std::vector<ompl_ip::svg::Plot> ompl_ip::svg::layoutPlots(
    const std::vector<std::vector<std::pair<Slice, std::string>>> &rows, double scale, double top, double *right,
    double *bottom)
{
    std::vector<Plot> plots;
    *right = 0.0;
    double rowTop = top;
    for (const auto &row : rows)
    {
        double left = 0.0, rowBottom = rowTop;
        for (const auto &[slice, label] : row)
        {
            Plot plot{cellWindow(slice), slice, FieldView{}};
            plot.area.label = label;
            plot.area.scale = scale;
            plot.area.left = left + MARGIN_LEFT;
            plot.area.top = rowTop;
            plot.area.clipId = "ompl_ip-field-" + std::to_string(plots.size());
            plot.view = plot.area.view();
            left = plot.area.left + plot.area.width() + MARGIN_RIGHT;
            rowBottom = std::max(rowBottom, rowTop + plot.area.height());
            plots.push_back(plot);
        }
        *right = std::max(*right, left);
        rowTop = rowBottom + MARGIN_BOTTOM + MARGIN_TOP_LABEL;
    }
    *bottom = rowTop - MARGIN_TOP_LABEL;
    return plots;
}

void ompl_ip::svg::requireMatching(const Scene &scene, const GeodesicField &field)
{
    OMPL_IP_REQUIRE(scene.dimension() == field.interpolation().grid().dimension,
                    "the scene and the geodesic field have different dimensions");
}

void ompl_ip::svg::writeFieldDocumentStart(std::ostream &out, double width, double height,
                                           const std::vector<Plot> &plots, const std::string &title)
{
    std::vector<PlotArea> areas;
    for (const Plot &plot : plots)
        areas.push_back(plot.area);
    const std::string arrowHead = std::string(
                                      "<marker id=\"ompl_ip-arrow-head\" viewBox=\"0 0 10 10\" refX=\"8\" "
                                      "refY=\"5\" markerWidth=\"4.5\" markerHeight=\"4.5\" orient=\"auto\">"
                                      "<path d=\"M0,1L10,5L0,9z\" fill=\"") +
                                  ARROW_COLOUR + "\"/></marker>\n";
    writeDocumentStart(out, width, height, areas, title, arrowHead);
}

void ompl_ip::svg::writePlotAxes(std::ostream &out, const Plot &plot)
{
    writeAxes(out, plot.area, false);
    writeFrame(out, plot.area);
}
