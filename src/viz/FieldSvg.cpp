#include "FieldSlice.h"
#include "ompl_ip/util/Exception.h"
#include "ompl_ip/viz/FieldSvg.h"

#include <algorithm>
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

    /** \brief "x,y x,y ..." of \e points, 1 decimal. */
    std::string pointList(const std::vector<Eigen::Vector2d> &points)
    {
        return ompl_ip::svg::pointList(points, 1);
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

namespace
{
    using namespace ompl_ip;
    using namespace ompl_ip::svg;

    /** The flow's arrows over \e plot, about \e arrowsPerSide along its longer side, at reached nodes farther than a
        spacing from the goal. */
    void writeFlowArrows(std::ostringstream &out, const Plot &plot, const ompl_ip::GeodesicField &field,
                         const FieldColouring &colouring, int arrowsPerSide)
    {
        const FieldView &view = plot.view;
        const Slice &slice = plot.slice;
        const Eigen::VectorXd &distances = field.nodeDistances();
        const double h = field.spacing();
        const int stride =
            std::max(1, static_cast<int>(std::lround(std::max(slice.nu(), slice.nv()) / double(arrowsPerSide))));
        out << "<g class=\"flow\" stroke=\"" << ARROW_COLOUR << "\" stroke-width=\"1.2\" stroke-linecap=\"round\">\n";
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
                    << num(head.x()) << "\" y2=\"" << num(head.y()) << "\" marker-end=\"url(#ompl_ip-arrow-head)\"/>\n";
            }
        out << "</g>\n";
    }

    /** \e streamline projected into \e view, as a white line on a dark one. */
    void writeStreamline(std::ostringstream &out, const FieldView &view, const std::vector<Eigen::Vector3d> &streamline)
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

    /** The legend of a field picture: what it draws. */
    std::vector<LegendEntry> fieldLegend(const ompl_ip::Scene &scene, const ompl_ip::FieldPictureOptions &options,
                                         unsigned int dimension, bool streamline, bool anyUnreached, bool allFinite)
    {
        std::vector<LegendEntry> legend;
        legend.push_back({12.0, dotKey(FIELD_GOAL_FILL), "goal"});
        if (options.start)
            legend.push_back({12.0, dotKey(START_FILL), "start"});
        if (streamline)
        {
            legend.push_back({24.0,
                              [](double x, double y)
                              {
                                  return "<path d=\"M" + num(x) + ',' + num(y) +
                                         "h24\" stroke=\"#141414\" stroke-width=\"3.6\"/>\n<path d=\"M" + num(x) + ',' +
                                         num(y) + "h24\" stroke=\"white\" stroke-width=\"1.8\"/>\n";
                              },
                              dimension == 3 ? "streamline of the flow (projected)" : "streamline of the flow"});
        }
        if (options.arrowsPerSide > 0)
            legend.push_back(
                {24.0,
                 [](double x, double y)
                 {
                     return "<line x1=\"" + num(x + 2.0) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x + 22.0) +
                            "\" y2=\"" + num(y) + "\" stroke=\"" + ARROW_COLOUR +
                            "\" stroke-width=\"1.2\" marker-end=\"url(#ompl_ip-arrow-head)\"/>\n";
                 },
                 dimension == 3 ? "flow -grad(phi)/|grad(phi)| (projected)" : "flow -grad(phi)/|grad(phi)|"});
        if (options.contourCount > 0)
            legend.push_back({24.0,
                              [](double x, double y)
                              {
                                  return "<rect x=\"" + num(x) + "\" y=\"" + num(y - 6.0) +
                                         "\" width=\"24\" height=\"12\" fill=\"" + fieldColour(0.2) +
                                         "\"/>\n<path d=\"M" + num(x) + ',' + num(y) +
                                         "h24\" stroke=\"white\" stroke-opacity=\"0.7\"/>\n";
                              },
                              "iso-distance line"});
        if (!scene.obstacles().empty())
            legend.push_back({12.0, swatchKey(OBSTACLE_FILL, OBSTACLE_STROKE), "obstacle"});
        legend.push_back({12.0, swatchKey(FIELD_BLOCKED_COLOUR, "none"), "blocked grid node (inflated obstacle)"});
        if (anyUnreached)
            legend.push_back({12.0, swatchKey(FIELD_UNREACHABLE_COLOUR, "#a0a0a0"), "not reached from the goal"});
        if (!allFinite)
            legend.push_back(
                {12.0, swatchKey(FIELD_NOT_FINITE_COLOUR, "none"), "distance not finite (the solve failed)"});

        return legend;
    }
}  // namespace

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
    std::vector<LegendEntry> legend =
        fieldLegend(scene, options, grid.dimension, streamline.size() >= 2, anyUnreached, distances.allFinite());
    const double height = std::ceil(placeLegend(legend, bottom, width));

    std::ostringstream out;
    writeFieldDocumentStart(out, width, height, plots, options.title);
    const double contourStep = options.contourCount > 0 && reach > 0.0 ? niceStep(reach / options.contourCount) : 0.0;
    for (const Plot &plot : plots)
    {
        const FieldView &view = plot.view;
        const Slice &slice = plot.slice;
        out << "<g class=\"panel\">\n";
        writePanelLabel(out, plot.area, 15.0);
        out << "<g class=\"cells\" shape-rendering=\"crispEdges\">\n";
        writeCells(out, slice, view, colouring, "cell", false);
        out << "</g>\n";
        out << "<g clip-path=\"url(#" << plot.area.clipId << ")\">\n";
        if (contourStep > 0.0)
            out << "<path class=\"contour\" d=\""
                << contourPath(
                       slice, view, [&](std::size_t i) { return distances[i]; },
                       [&](std::size_t i) { return colouring.reached(i); }, contourStep, reach)
                << "\" fill=\"none\" stroke=\"white\" stroke-opacity=\"0.7\" stroke-width=\"0.9\"/>\n";
        writeObstacles(out, scene, plot);
        if (options.arrowsPerSide > 0)
            writeFlowArrows(out, plot, field, colouring, options.arrowsPerSide);
        if (streamline.size() >= 2)
            writeStreamline(out, view, streamline);
        if (options.start)
            writeDot(out, view, *options.start, "start", START_FILL);
        writeDot(out, view, field.goal(), "goal", FIELD_GOAL_FILL);
        out << "</g>\n";
        writePlotAxes(out, plot);
        out << "</g>\n";
    }
    const Plot &first = plots.front();
    const double barStep = reach > 0.0 ? niceStep(reach / 6.0) : 1.0;
    writeColourBar(out, barLeft, first.view.top, first.view.top + first.area.height(), 0.0, std::max(reach, 1e-9),
                   barStep, "distance");
    writeLegend(out, legend);
    out << "</svg>\n";
    return out.str();
}
