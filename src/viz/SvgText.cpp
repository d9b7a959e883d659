#include "SvgText.h"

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
