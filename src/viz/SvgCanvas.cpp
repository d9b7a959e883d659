#include "SvgCanvas.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>

std::string ompl_ip::svg::escapeXml(const std::string &text)
{
    std::string escaped;
    escaped.reserve(text.size());
    for (char c : text)
    {
        switch (c)
        {
            case '&':
                escaped += "&amp;";
                break;
            case '<':
                escaped += "&lt;";
                break;
            case '>':
                escaped += "&gt;";
                break;
            case '"':
                escaped += "&quot;";
                break;
            case '\'':
                escaped += "&apos;";
                break;
            default:
                escaped += c;
        }
    }
    return escaped;
}

std::string ompl_ip::svg::fixed(double value, int decimals)
{
    if (std::abs(value) < 0.5 * std::pow(10.0, -decimals))
        value = 0.0;
    std::ostringstream os;
    os.imbue(std::locale::classic());
    os << std::fixed << std::setprecision(decimals) << value;
    return os.str();
}

double ompl_ip::svg::niceStep(double x)
{
    const double power = std::pow(10.0, std::floor(std::log10(x)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * power >= x * (1.0 - 1e-9))
            return m * power;
    return 10.0 * power;
}

std::string ompl_ip::svg::pointList(const std::vector<Eigen::Vector2d> &points, int decimals)
{
    std::string list;
    for (const Eigen::Vector2d &p : points)
    {
        if (!list.empty())
            list += ' ';
        list += fixed(p.x(), decimals) + ',' + fixed(p.y(), decimals);
    }
    return list;
}

std::string ompl_ip::svg::meshPath(const TriangleMesh &mesh, const Eigen::Isometry3d &pose,
                                   const std::function<Eigen::Vector2d(const Eigen::Vector3d &)> &project, int decimals)
{
    std::string d;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    {
        const Eigen::Vector2d a = project(pose * mesh.corner(t, 0)), b = project(pose * mesh.corner(t, 1)),
                              c = project(pose * mesh.corner(t, 2));
        const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
        if (std::abs(area) < 1e-6)
            continue;
        const Eigen::Vector2d &second = area > 0 ? b : c, &third = area > 0 ? c : b;
        d += "M" + pointList({a}, decimals) + "L" + pointList({second}, decimals) + "L" + pointList({third}, decimals) +
             "Z";
    }
    return d;
}

namespace
{
    using ompl_ip::svg::fixed;

    /** \brief The legend: height of a line, left and right indent, estimated width of a character (pixels). */
    constexpr double LEGEND_LINE_HEIGHT = 24.0, LEGEND_INDENT = 12.0, LEGEND_CHAR_WIDTH = 7.2;

    /** \brief Pixel coordinates in the documents: 2 decimals. */
    std::string num(double value, int decimals = 2)
    {
        return fixed(value, decimals);
    }
}  // namespace

const char *ompl_ip::svg::axisName(int axis)
{
    return axis == 0 ? "x" : axis == 1 ? "y" : "z";
}

int ompl_ip::svg::decimalsOf(double step)
{
    return std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
}

std::string ompl_ip::svg::hexColour(const Eigen::Vector3d &rgb)
{
    std::ostringstream os;
    os << '#' << std::hex << std::setfill('0');
    for (int i = 0; i < 3; ++i)
        os << std::setw(2) << static_cast<int>(std::clamp(std::round(255.0 * rgb[i]), 0.0, 255.0));
    return os.str();
}

std::vector<Eigen::Vector2d> ompl_ip::svg::convexHull(std::vector<Eigen::Vector2d> points)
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
    auto turn = [](const Eigen::Vector2d &o, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    { return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x()); };
    std::vector<Eigen::Vector2d> hull(2 * points.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < points.size(); ++i)  // lower hull
    {
        while (k >= 2 && turn(hull[k - 2], hull[k - 1], points[i]) <= tolerance)
            --k;
        hull[k++] = points[i];
    }
    for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;)  // upper hull
    {
        while (k >= lower && turn(hull[k - 2], hull[k - 1], points[i]) <= tolerance)
            --k;
        hull[k++] = points[i];
    }
    hull.resize(k > 1 ? k - 1 : k);  // the last point repeats the first
    return hull;
}

std::vector<Eigen::Vector3d> ompl_ip::svg::boxCorners(const OrientedBox &box)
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
    return corners;
}

std::string ompl_ip::svg::cross(const Eigen::Vector2d &c, double size)
{
    return "M" + num(c.x() - size) + ',' + num(c.y() - size) + "L" + num(c.x() + size) + ',' + num(c.y() + size) + "M" +
           num(c.x() - size) + ',' + num(c.y() + size) + "L" + num(c.x() + size) + ',' + num(c.y() - size);
}

ompl_ip::FieldView ompl_ip::svg::PlotArea::view() const
{
    FieldView view;
    view.u = u;
    view.v = v;
    view.uMin = uMin;
    view.vMax = vMax;
    view.left = left;
    view.top = top;
    view.scale = scale;
    return view;
}

void ompl_ip::svg::writeDocumentStart(std::ostream &out, double width, double height,
                                      const std::vector<PlotArea> &areas, const std::string &title,
                                      const std::string &extraDefs)
{
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width, 0) << "\" height=\""
        << num(height, 0) << "\" viewBox=\"0 0 " << num(width, 0) << ' ' << num(height, 0)
        << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
    out << "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" << num(width, 0) << "\" height=\"" << num(height, 0)
        << "\" fill=\"white\"/>\n";
    out << "<defs>\n" << extraDefs;
    for (const PlotArea &area : areas)
        out << "<clipPath id=\"" << area.clipId << "\"><rect x=\"" << num(area.left) << "\" y=\"" << num(area.top)
            << "\" width=\"" << num(area.width()) << "\" height=\"" << num(area.height()) << "\"/></clipPath>\n";
    out << "</defs>\n";
    if (!title.empty())
        out << "<text class=\"title\" x=\"12\" y=\"22\" font-size=\"16\">" << escapeXml(title) << "</text>\n";
}

void ompl_ip::svg::writePanelLabel(std::ostream &out, const PlotArea &area, double fontSize)
{
    if (!area.label.empty())
        out << "<text class=\"panel-label\" x=\"" << num(area.left) << "\" y=\"" << num(area.top - 10.0)
            << "\" font-size=\"" << num(fontSize, 0) << "\" font-weight=\"bold\">" << escapeXml(area.label)
            << "</text>\n";
}

void ompl_ip::svg::writeAxes(std::ostream &out, const PlotArea &area, bool gridLines)
{
    const double step = niceStep(std::max(area.uMax - area.uMin, area.vMax - area.vMin) / 8.0);
    const int decimals = decimalsOf(step);
    std::ostringstream grid, ticks, labels;
    auto along = [&](double lo, double hi, auto &&emit)
    {
        for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0)
            emit(k * step);
    };
    const double bottom = area.top + area.height(), right = area.left + area.width();
    along(area.uMin, area.uMax,
          [&](double w)
          {
              const std::string x = num(area.x(w));
              grid << "M" << x << ',' << num(area.top) << "V" << num(bottom);
              ticks << "M" << x << ',' << num(bottom) << "v6";
              labels << "<text x=\"" << x << "\" y=\"" << num(bottom + 19.0) << "\" text-anchor=\"middle\">"
                     << num(w, decimals) << "</text>\n";
          });
    along(area.vMin, area.vMax,
          [&](double w)
          {
              const std::string y = num(area.y(w));
              grid << "M" << num(area.left) << ',' << y << "H" << num(right);
              ticks << "M" << num(area.left) << ',' << y << "h-6";
              labels << "<text x=\"" << num(area.left - 9.0) << "\" y=\"" << num(area.y(w) + 4.0)
                     << "\" text-anchor=\"end\">" << num(w, decimals) << "</text>\n";
          });
    if (gridLines)
        out << "<path class=\"grid\" d=\"" << grid.str()
            << "\" fill=\"none\" stroke=\"#e4e4e4\" stroke-width=\"1\"/>\n";
    out << "<path class=\"ticks\" d=\"" << ticks.str() << "\" fill=\"none\" stroke=\"#505050\" stroke-width=\"1\"/>\n";
    out << "<g class=\"tick-labels\" font-size=\"12\" fill=\"#303030\">\n" << labels.str();
    out << "<text x=\"" << num(area.left + 0.5 * area.width()) << "\" y=\"" << num(bottom + 38.0)
        << "\" text-anchor=\"middle\" font-size=\"14\" font-style=\"italic\">" << axisName(area.u) << "</text>\n";
    out << "<text x=\"" << num(area.left - 44.0) << "\" y=\"" << num(area.top + 0.5 * area.height())
        << "\" text-anchor=\"middle\" font-size=\"14\" font-style=\"italic\">" << axisName(area.v) << "</text>\n";
    out << "</g>\n";
}

void ompl_ip::svg::writeFrame(std::ostream &out, const PlotArea &area)
{
    out << "<rect class=\"frame\" x=\"" << num(area.left) << "\" y=\"" << num(area.top) << "\" width=\""
        << num(area.width()) << "\" height=\"" << num(area.height())
        << "\" fill=\"none\" stroke=\"#505050\" stroke-width=\"1\"/>\n";
}

double ompl_ip::svg::placeLegend(std::vector<LegendEntry> &entries, double top, double width)
{
    double x = LEGEND_INDENT;
    int line = 0;
    for (LegendEntry &entry : entries)
    {
        const double entryWidth = entry.keyWidth + 6.0 + LEGEND_CHAR_WIDTH * entry.label.size();
        if (x > LEGEND_INDENT && x + entryWidth > width - LEGEND_INDENT)
        {
            x = LEGEND_INDENT;
            ++line;
        }
        entry.x = x;
        entry.y = top + (line + 0.5) * LEGEND_LINE_HEIGHT;
        x += entryWidth + 22.0;
    }
    return top + (entries.empty() ? 0 : line + 1) * LEGEND_LINE_HEIGHT + 6.0;
}

void ompl_ip::svg::writeLegend(std::ostream &out, const std::vector<LegendEntry> &entries)
{
    out << "<g class=\"legend\" font-size=\"13\" fill=\"#202020\">\n";
    for (const LegendEntry &entry : entries)
        out << entry.key(entry.x, entry.y) << "<text x=\"" << num(entry.x + entry.keyWidth + 6.0) << "\" y=\""
            << num(entry.y + 4.5) << "\">" << escapeXml(entry.label) << "</text>\n";
    out << "</g>\n";
}

std::function<std::string(double, double)> ompl_ip::svg::swatchesKey(
    const std::vector<std::array<std::string, 3>> &styles)
{
    return [styles](double x, double y)
    {
        std::string svg;
        for (const std::array<std::string, 3> &style : styles)
        {
            svg += "<rect x=\"" + num(x) + "\" y=\"" + num(y - 6.0) + "\" width=\"12\" height=\"12\" fill=\"" +
                   style[0] + "\" stroke=\"" + style[1] + "\"" +
                   (style[2].empty() ? std::string() : " opacity=\"" + style[2] + "\"") + "/>\n";
            x += 16.0;
        }
        return svg;
    };
}

std::function<std::string(double, double)> ompl_ip::svg::swatchKey(const std::string &fill, const std::string &stroke)
{
    return swatchesKey({{fill, stroke, ""}});
}

std::function<std::string(double, double)> ompl_ip::svg::lineKey(const std::string &colour, double width)
{
    return [=](double x, double y)
    {
        return "<path d=\"M" + num(x) + ',' + num(y) + "h24\" stroke=\"" + escapeXml(colour) + "\" stroke-width=\"" +
               num(width, 1) + "\"/>\n";
    };
}

std::function<std::string(double, double)> ompl_ip::svg::dotKey(const std::string &fill)
{
    return [=](double x, double y)
    {
        return "<circle cx=\"" + num(x + 6.0) + "\" cy=\"" + num(y) + "\" r=\"5.5\" fill=\"" + fill +
               "\" stroke=\"#404040\" stroke-width=\"0.8\"/>\n";
    };
}

std::function<std::string(double, double)> ompl_ip::svg::crossKey(const std::string &colour, double size, double width)
{
    return [=](double x, double y)
    {
        return "<path d=\"" + cross(Eigen::Vector2d(x + 6.0, y), size) + "\" stroke=\"" + colour +
               "\" stroke-width=\"" + num(width, 1) + "\"/>\n";
    };
}
