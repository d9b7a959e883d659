#include "FieldSlice.h"
#include "ompl_ip/util/Exception.h"
#include "ompl_ip/viz/FieldSvg.h"

#include <algorithm>
#include <locale>
#include <cmath>
#include <sstream>

namespace
{
    using namespace ompl_ip::svg;

    /** \brief Pixel coordinates of the field pictures: 1 decimal (a picture has one rect per grid node). */
    std::string num(double value, int decimals = 1)
    {
        return fixed(value, decimals);
    }

    /** The heat after each of \e options' times (with its peak, the count of nodes where it is not finite added to
        \e notFinite) and the panels: one row per slice, one column per time, labelled with the time and the
        normalisation. */
    std::vector<std::vector<std::pair<Slice, std::string>>> diffusionPanels(
        const ompl_ip::GeodesicField &field, const ompl_ip::DiffusionPictureOptions &options,
        const std::vector<std::pair<Slice, std::string>> &slices, std::vector<Eigen::VectorXd> &heats,
        std::vector<double> &peaks, std::size_t &notFinite)
    {
        const double h = slices.front().first.grid->spacing;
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
        return rows;
    }
}  // namespace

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
    const std::vector<std::uint8_t> &free = field.heatMethod().freeNodes();

    std::vector<Eigen::VectorXd> heats;
    std::vector<double> peaks;
    std::size_t notFinite = 0;
    const auto rows = diffusionPanels(field, options, slices, heats, peaks, notFinite);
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
                                                "\" r=\"5\" fill=\"none\" stroke=\"" + FIELD_GOAL_FILL +
                                                "\" stroke-width=\"1.5\"/>\n";
                                     },
                                     "heat source (the goal)"}};
    if (!scene.obstacles().empty())
        legend.push_back({12.0, swatchKey(OBSTACLE_FILL, OBSTACLE_STROKE), "obstacle"});
    legend.push_back({12.0, swatchKey(FIELD_BLOCKED_COLOUR, "none"), "blocked grid node (inflated obstacle)"});
    if (notFinite > 0)
        legend.push_back({12.0, swatchKey(FIELD_NOT_FINITE_COLOUR, "none"), "heat not finite (the solve failed)"});
    const double height = std::ceil(placeLegend(legend, bottom, width));

    std::ostringstream out;
    writeFieldDocumentStart(out, width, height, plots, options.title);
    for (std::size_t p = 0; p < plots.size(); ++p)
    {
        const Plot &plot = plots[p];
        const Eigen::VectorXd &u = heats[p % heats.size()];
        const double peak = peaks[p % heats.size()];
        out << "<g class=\"heat-panel\">\n";
        writePanelLabel(out, plot.area, 12.0);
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
        out << "</g>\n<g clip-path=\"url(#" << plot.area.clipId << ")\">\n";
        writeObstacles(out, scene, plot);
        // A ring rather than a dot: the heat of short times is all under it.
        const Eigen::Vector2d source = project(plot.view, field.goal());
        out << "<circle class=\"goal\" cx=\"" << num(source.x()) << "\" cy=\"" << num(source.y())
            << "\" r=\"5\" fill=\"none\" stroke=\"" << FIELD_GOAL_FILL << "\" stroke-width=\"1.5\"/>\n";
        out << "</g>\n";
        writePlotAxes(out, plot);
        out << "</g>\n";
    }
    const Plot &first = plots.front();
    writeColourBar(out, barLeft, first.view.top, first.view.top + first.area.height(), 0.0, 1.0, 0.2, "u / max u");
    writeLegend(out, legend);
    out << "</svg>\n";
    return out.str();
}
