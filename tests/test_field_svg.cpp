// Pictures of the geodesic distance field (renderFieldSvg) and of the heat diffusion (renderDiffusionSvg): the
// document is well-formed, has one colour cell per grid node of each slice, the colours follow the distance
// (cool at the goal, hot far away, grey where blocked) and the arrows follow the field's flow.

#include "ompl_ip/viz/FieldSvg.h"
#include "ompl_ip/util/Exception.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace ompl_ip;

namespace
{
    /** A planar scene: a 1 x 1 block in the middle of [-2, 2]^2. */
    ScenePtr planarScene()
    {
        return std::make_shared<Scene>(2, Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 0),
                                       std::vector<OrientedBox>{OrientedBox::planar(0.0, 0.0, 1.0, 1.0)},
                                       KeypointRobot::bar(2, 0.5, 0.1, 5));
    }

    /** A spatial scene: a wall x = 0 with a hole around (y, z) = (0.5, 0.5), in [-1, 1]^3. */
    ScenePtr spatialScene()
    {
        std::vector<OrientedBox> boxes{
            OrientedBox::spatial(Eigen::Vector3d(0.0, -0.5, 0.0), Eigen::Vector3d(0.2, 1.4, 2.4)),
            OrientedBox::spatial(Eigen::Vector3d(0.0, 0.75, -0.5), Eigen::Vector3d(0.2, 1.1, 1.4))};
        return std::make_shared<Scene>(3, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1), boxes,
                                       KeypointRobot::bar(3, 0.3, 0.06, 3));
    }

    HeatMethodSettings lowResolution(int resolution)
    {
        HeatMethodSettings settings;
        settings.resolution = resolution;
        return settings;
    }

    std::size_t count(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size()))
            ++n;
        return n;
    }

    /** The opening tags "<name ...>" of every element called \e name, in document order. */
    std::vector<std::string> tags(const std::string &svg, const std::string &name)
    {
        std::vector<std::string> found;
        const std::string open = "<" + name + " ";
        for (std::size_t at = svg.find(open); at != std::string::npos; at = svg.find(open, at + 1))
            found.push_back(svg.substr(at, svg.find('>', at) - at + 1));
        return found;
    }

    std::vector<std::string> withClass(const std::vector<std::string> &all, const std::string &cls)
    {
        std::vector<std::string> found;
        for (const std::string &tag : all)
            if (tag.find("class=\"" + cls + "\"") != std::string::npos)
                found.push_back(tag);
        return found;
    }

    std::string attribute(const std::string &tag, const std::string &name)
    {
        const std::string key = " " + name + "=\"";
        const std::size_t at = tag.find(key);
        if (at == std::string::npos)
            return "";
        const std::size_t begin = at + key.size();
        return tag.substr(begin, tag.find('"', begin) - begin);
    }

    double number(const std::string &tag, const std::string &name)
    {
        const std::string value = attribute(tag, name);
        EXPECT_FALSE(value.empty()) << "no attribute " << name << " in " << tag;
        return value.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(value);
    }

    /** Whether \e svg is well-formed XML as far as a writer can get it wrong: tags balance and nest, every '&'
        starts an entity, no '<' in attribute values, quotes balance. */
    ::testing::AssertionResult wellFormed(const std::string &svg)
    {
        std::vector<std::string> open;
        for (std::size_t at = 0; at < svg.size(); ++at)
        {
            if (svg[at] == '&')
            {
                bool entity = false;
                for (const char *e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
                    entity = entity || svg.compare(at, std::strlen(e), e) == 0;
                if (!entity)
                    return ::testing::AssertionFailure() << "a bare '&' at " << at;
                continue;
            }
            if (svg[at] != '<')
                continue;
            const std::size_t end = svg.find('>', at);
            if (end == std::string::npos)
                return ::testing::AssertionFailure() << "an unterminated tag at " << at;
            const std::string tag = svg.substr(at + 1, end - at - 1);
            if (tag.find('<') != std::string::npos)
                return ::testing::AssertionFailure() << "a '<' inside the tag at " << at;
            if (count(tag, "\"") % 2 != 0)
                return ::testing::AssertionFailure() << "unbalanced quotes in the tag at " << at;
            if (tag[0] == '/')
            {
                if (open.empty() || open.back() != tag.substr(1))
                    return ::testing::AssertionFailure()
                           << "</" << tag.substr(1) << "> does not close <" << (open.empty() ? "" : open.back()) << ">";
                open.pop_back();
            }
            else if (tag.back() != '/')
                open.push_back(tag.substr(0, tag.find_first_of(" \n")));
            at = end;
        }
        if (!open.empty())
            return ::testing::AssertionFailure() << "<" << open.back() << "> is never closed";
        if (svg.rfind("<svg ", 0) != 0 || svg.size() < 7 || svg.substr(svg.size() - 7) != "</svg>\n")
            return ::testing::AssertionFailure() << "not one <svg> element";
        return ::testing::AssertionSuccess();
    }

    /** The parts of \e svg from each occurrence of \e marker to the next. */
    std::vector<std::string> split(const std::string &svg, const std::string &marker)
    {
        std::vector<std::string> parts;
        for (std::size_t at = svg.find(marker); at != std::string::npos;)
        {
            const std::size_t next = svg.find(marker, at + 1);
            parts.push_back(svg.substr(at, next == std::string::npos ? std::string::npos : next - at));
            at = next;
        }
        return parts;
    }

    /** The pixel mapping of a panel, recovered from its frame, which shows exactly the grid's cells. */
    struct PanelMap
    {
        int u, v;
        const RegularGrid *grid;
        double left, top, scale;

        PanelMap(const std::string &panel, const RegularGrid &g, int u_, int v_) : u(u_), v(v_), grid(&g)
        {
            const std::vector<std::string> frames = withClass(tags(panel, "rect"), "frame");
            EXPECT_EQ(frames.size(), 1u);
            left = number(frames.at(0), "x");
            top = number(frames.at(0), "y");
            scale = number(frames.at(0), "width") / (g.counts[u] * g.spacing);
            EXPECT_NEAR(number(frames.at(0), "height"), g.counts[v] * g.spacing * scale, 0.02);
        }

        /** The world (u, v) coordinates of pixel (x, y). */
        Eigen::Vector2d world(double x, double y) const
        {
            const double h = grid->spacing;
            return {grid->origin[u] - 0.5 * h + (x - left) / scale,
                    grid->origin[v] + (grid->counts[v] - 0.5) * h - (y - top) / scale};
        }

        /** The slice node (a, b) whose cell holds pixel (x, y). */
        std::pair<int, int> node(double x, double y) const
        {
            const Eigen::Vector2d w = world(x, y);
            return {static_cast<int>(std::lround((w.x() - grid->origin[u]) / grid->spacing)),
                    static_cast<int>(std::lround((w.y() - grid->origin[v]) / grid->spacing))};
        }
    };

    /** The grid index of slice node (a, b) in the plane (u, v) through \e layer. */
    std::size_t gridIndex(const RegularGrid &g, int u, int v, int a, int b, int layer)
    {
        int ijk[3];
        ijk[u] = a;
        ijk[v] = b;
        ijk[3 - u - v] = layer;
        return g.index(ijk[0], ijk[1], ijk[2]);
    }

    /** The colour level of every colour of the map. */
    std::map<std::string, int> colourLevels()
    {
        std::map<std::string, int> levels;
        for (int level = 0; level < FIELD_COLOUR_LEVELS; ++level)
            levels[fieldColour((level + 0.5) / FIELD_COLOUR_LEVELS)] = level;
        return levels;
    }

    /** Checks the cells of \e panel against \e field in the plane (u, v) through node layer \e layer: one per
        node, grey exactly at blocked nodes, the colour level non-decreasing with the distance, the coolest
        colour at the goal and the hottest at the farthest reached node. */
    void expectCellsFollowTheField(const std::string &panel, const GeodesicField &field, int u, int v, int layer)
    {
        const RegularGrid &g = field.interpolation().grid();
        const PanelMap map(panel, g, u, v);
        const std::vector<std::string> cells = withClass(tags(panel, "rect"), "cell");
        ASSERT_EQ(cells.size(), static_cast<std::size_t>(g.counts[u] * g.counts[v]));
        const std::map<std::string, int> levels = colourLevels();
        const std::vector<std::uint8_t> &free = field.heatMethod().freeNodes();
        std::vector<std::pair<double, int>> distanceLevel;
        std::vector<int> seen(cells.size(), 0);
        for (const std::string &cell : cells)
        {
            const double w = number(cell, "width"), h = number(cell, "height");
            EXPECT_NEAR(w, g.spacing * map.scale, 0.15);
            EXPECT_NEAR(h, g.spacing * map.scale, 0.15);
            const auto [a, b] = map.node(number(cell, "x") + 0.5 * w, number(cell, "y") + 0.5 * h);
            ASSERT_TRUE(a >= 0 && a < g.counts[u] && b >= 0 && b < g.counts[v]) << cell;
            ++seen[a + g.counts[u] * b];
            const std::size_t node = gridIndex(g, u, v, a, b, layer);
            const std::string fill = attribute(cell, "fill");
            if (!free[node])
            {
                EXPECT_EQ(fill, FIELD_BLOCKED_COLOUR) << "blocked node " << a << ", " << b;
                continue;
            }
            ASSERT_EQ(levels.count(fill), 1u) << "free node " << a << ", " << b << " is " << fill;
            distanceLevel.emplace_back(field.nodeDistances()[node], levels.at(fill));
        }
        EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; })) << "a node without a cell";
        ASSERT_GT(distanceLevel.size(), 10u);
        std::sort(distanceLevel.begin(), distanceLevel.end());
        for (std::size_t i = 1; i < distanceLevel.size(); ++i)
            EXPECT_LE(distanceLevel[i - 1].second, distanceLevel[i].second) << "at distance " << distanceLevel[i].first;
        EXPECT_EQ(distanceLevel.front().second, 0);  // at the goal
        const std::vector<std::string> goals = withClass(tags(panel, "circle"), "goal");
        ASSERT_EQ(goals.size(), 1u);
        const auto [ga, gb] = map.node(number(goals[0], "cx"), number(goals[0], "cy"));
        for (const std::string &cell : cells)
        {
            const auto [a, b] = map.node(number(cell, "x") + 0.5 * number(cell, "width"),
                                         number(cell, "y") + 0.5 * number(cell, "height"));
            if (a == ga && b == gb)
            {
                EXPECT_EQ(attribute(cell, "fill"), fieldColour(0.0)) << "the goal's cell";
            }
        }
    }

    /** Whether every grid node within 2 h of \e p (on each axis) is free. */
    bool freeAround(const GeodesicField &field, const Eigen::Vector3d &p)
    {
        const RegularGrid &g = field.interpolation().grid();
        std::array<int, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}};
        for (unsigned int axis = 0; axis < g.dimension; ++axis)
        {
            const double c = (p[axis] - g.origin[axis]) / g.spacing;
            lo[axis] = std::max(0, static_cast<int>(std::ceil(c - 2.0)));
            hi[axis] = std::min(g.counts[axis] - 1, static_cast<int>(std::floor(c + 2.0)));
        }
        for (int k = lo[2]; k <= hi[2]; ++k)
            for (int j = lo[1]; j <= hi[1]; ++j)
                for (int i = lo[0]; i <= hi[0]; ++i)
                    if (!field.heatMethod().freeNodes()[g.index(i, j, k)])
                        return false;
        return true;
    }

    /** Checks the arrows of \e panel: each is centred on a free node and points along the field's flow there,
        projected on the plane (u, v), towards smaller distances. Returns how many there are. */
    std::size_t expectArrowsFollowTheFlow(const std::string &panel, const GeodesicField &field, int u, int v,
                                          double level)
    {
        const RegularGrid &g = field.interpolation().grid();
        const PanelMap map(panel, g, u, v);
        const std::vector<std::string> arrows = withClass(tags(panel, "line"), "arrow");
        std::size_t downhill = 0;
        for (const std::string &arrow : arrows)
        {
            const Eigen::Vector2d tail(number(arrow, "x1"), number(arrow, "y1")),
                head(number(arrow, "x2"), number(arrow, "y2"));
            const Eigen::Vector2d tailWorld = map.world(tail.x(), tail.y()), headWorld = map.world(head.x(), head.y());
            const Eigen::Vector2d centre = 0.5 * (tailWorld + headWorld);
            Eigen::Vector3d p = Eigen::Vector3d::Zero();
            p[u] = centre.x();
            p[v] = centre.y();
            if (g.dimension == 3)
                p[3 - u - v] = level;
            // Centred on a node.
            EXPECT_NEAR(std::remainder(centre.x() - g.origin[u], g.spacing), 0.0, 0.05 * g.spacing) << arrow;
            EXPECT_NEAR(std::remainder(centre.y() - g.origin[v], g.spacing), 0.0, 0.05 * g.spacing) << arrow;
            const Eigen::Vector3d flow = field.flow(p);
            const Eigen::Vector2d expected(flow[u], flow[v]);
            const Eigen::Vector2d drawn = headWorld - tailWorld;
            EXPECT_GT(expected.norm(), 0.1) << arrow;
            if (!(expected.norm() > 0.1))
                continue;
            EXPECT_GT(drawn.normalized().dot(expected.normalized()), 0.99) << arrow;
            Eigen::Vector3d headPoint = p, tailPoint = p;
            headPoint[u] = headWorld.x();
            headPoint[v] = headWorld.y();
            tailPoint[u] = tailWorld.x();
            tailPoint[v] = tailWorld.y();
            // Downhill, where the spline is not disturbed by the large values of blocked nodes (within its
            // support of 2 h around the arrow's ends).
            if (freeAround(field, headPoint) && freeAround(field, tailPoint))
            {
                EXPECT_LT(field.distance(headPoint), field.distance(tailPoint)) << arrow;
                ++downhill;
            }
        }
        EXPECT_GT(downhill, arrows.size() / 2);
        return arrows.size();
    }
}  // namespace

TEST(FieldSvg, ColourMapGoesFromCoolToHotInDistinctLevels)
{
    const std::map<std::string, int> levels = colourLevels();
    EXPECT_EQ(levels.size(), static_cast<std::size_t>(FIELD_COLOUR_LEVELS));
    EXPECT_EQ(fieldColour(-1.0), fieldColour(0.0));
    EXPECT_EQ(fieldColour(std::numeric_limits<double>::quiet_NaN()), fieldColour(0.0));
    EXPECT_EQ(fieldColour(2.0), fieldColour(1.0));
    EXPECT_EQ(levels.at(fieldColour(1.0)), FIELD_COLOUR_LEVELS - 1);
    // Cool is blue-dominated, hot red-dominated.
    auto channel = [](const std::string &c, int i) { return std::stoi(c.substr(1 + 2 * i, 2), nullptr, 16); };
    EXPECT_GT(channel(fieldColour(0.0), 2), channel(fieldColour(0.0), 0));
    EXPECT_GT(channel(fieldColour(1.0), 0), channel(fieldColour(1.0), 2));
    EXPECT_EQ(levels.count(FIELD_BLOCKED_COLOUR), 0u);
    EXPECT_EQ(levels.count(FIELD_UNREACHABLE_COLOUR), 0u);
}

TEST(FieldSvg, PlanarFieldHasOneCellPerNodeColouredByDistance)
{
    const ScenePtr scene = planarScene();
    const GeodesicField field(*scene, Eigen::Vector3d(1.5, 0.2, 0.0), lowResolution(30));
    FieldPictureOptions options;
    options.start = Eigen::Vector3d(-1.5, -0.1, 0.0);
    options.title = "a <planar> field & its flow";
    const std::string svg = renderFieldSvg(*scene, field, options);
    EXPECT_TRUE(wellFormed(svg));
    EXPECT_NE(svg.find("a &lt;planar&gt; field &amp; its flow"), std::string::npos);
    EXPECT_EQ(svg.find("nan"), std::string::npos);
    const std::vector<std::string> panels = split(svg, "<g class=\"panel\">");
    ASSERT_EQ(panels.size(), 1u);
    expectCellsFollowTheField(panels[0], field, 0, 1, 0);
    // Blocked nodes exist (the block) and the farthest reached node (behind the block) is hot.
    const std::vector<std::string> cells = withClass(tags(svg, "rect"), "cell");
    EXPECT_GT(count(svg, std::string("fill=\"") + FIELD_BLOCKED_COLOUR + "\""), 20u);
    EXPECT_GE(count(svg, "fill=\"" + fieldColour(1.0) + "\""), 1u);
    EXPECT_EQ(withClass(tags(svg, "polygon"), "obstacle").size(), 1u);
    EXPECT_EQ(withClass(tags(svg, "path"), "contour").size(), 1u);
    EXPECT_EQ(withClass(tags(svg, "circle"), "start").size(), 1u);
    EXPECT_EQ(count(svg, "class=\"colour-bar\""), 1u);
}

TEST(FieldSvg, PlanarArrowsPointAlongTheFlow)
{
    const ScenePtr scene = planarScene();
    const GeodesicField field(*scene, Eigen::Vector3d(1.5, 0.2, 0.0), lowResolution(30));
    FieldPictureOptions options;
    options.arrowsPerSide = 10;
    const std::string svg = renderFieldSvg(*scene, field, options);
    const std::size_t arrows = expectArrowsFollowTheFlow(split(svg, "<g class=\"panel\">").at(0), field, 0, 1, 0.0);
    // About (30 / 3)^2 sub-grid nodes, minus those in the block and at the goal.
    EXPECT_GT(arrows, 60u);
    EXPECT_LE(arrows, 100u);

    options.arrowsPerSide = 0;
    options.contourCount = 0;
    const std::string bare = renderFieldSvg(*scene, field, options);
    EXPECT_TRUE(withClass(tags(bare, "line"), "arrow").empty());
    EXPECT_TRUE(withClass(tags(bare, "path"), "contour").empty());
    EXPECT_TRUE(withClass(tags(bare, "circle"), "start").empty());
    EXPECT_EQ(count(bare, "class=\"streamline\""), 0u);
}

TEST(FieldSvg, TheStreamlineRunsFromTheStartToTheGoal)
{
    const ScenePtr scene = planarScene();
    const GeodesicField field(*scene, Eigen::Vector3d(1.5, 0.2, 0.0), lowResolution(30));
    FieldPictureOptions options;
    options.start = Eigen::Vector3d(-0.5, 1.6, 0.0);
    const std::string svg = renderFieldSvg(*scene, field, options);
    const std::vector<std::string> parts = split(svg, "<g class=\"streamline\"");
    ASSERT_EQ(parts.size(), 1u);
    const std::vector<std::string> lines = tags(parts[0], "polyline");
    ASSERT_GE(lines.size(), 1u);
    std::istringstream in(attribute(lines[0], "points"));
    std::vector<Eigen::Vector2d> points;
    double x, y;
    char comma;
    while (in >> x >> comma >> y)
        points.emplace_back(x, y);
    ASSERT_GE(points.size(), 10u);
    const std::string start = withClass(tags(svg, "circle"), "start").at(0);
    const std::string goal = withClass(tags(svg, "circle"), "goal").at(0);
    EXPECT_NEAR((points.front() - Eigen::Vector2d(number(start, "cx"), number(start, "cy"))).norm(), 0.0, 0.2);
    EXPECT_NEAR((points.back() - Eigen::Vector2d(number(goal, "cx"), number(goal, "cy"))).norm(), 0.0, 0.2);
}

TEST(FieldSvg, SpatialFieldShowsTheTopAndSideSlicesThroughTheGoal)
{
    const ScenePtr scene = spatialScene();
    const Eigen::Vector3d goal(0.6, 0.1, -0.2);
    const GeodesicField field(*scene, goal, lowResolution(14));
    const RegularGrid &g = field.interpolation().grid();
    FieldPictureOptions options;
    options.start = Eigen::Vector3d(-0.6, 0.0, 0.0);
    options.arrowsPerSide = 7;
    const std::string svg = renderFieldSvg(*scene, field, options);
    EXPECT_TRUE(wellFormed(svg));
    const std::vector<std::string> panels = split(svg, "<g class=\"panel\">");
    ASSERT_EQ(panels.size(), 2u);
    EXPECT_NE(panels[0].find("top view"), std::string::npos);
    EXPECT_NE(panels[1].find("side view"), std::string::npos);
    const int zLayer = static_cast<int>(std::lround((goal.z() - g.origin.z()) / g.spacing));
    const int yLayer = static_cast<int>(std::lround((goal.y() - g.origin.y()) / g.spacing));
    expectCellsFollowTheField(panels[0], field, 0, 1, zLayer);
    expectCellsFollowTheField(panels[1], field, 0, 2, yLayer);
    EXPECT_GT(expectArrowsFollowTheFlow(panels[0], field, 0, 1, g.origin.z() + zLayer * g.spacing), 5u);
    EXPECT_GT(expectArrowsFollowTheFlow(panels[1], field, 0, 2, g.origin.y() + yLayer * g.spacing), 5u);
    // The wall x = 0 is cut by both slices.
    for (const std::string &panel : panels)
        EXPECT_GE(withClass(tags(panel, "polygon"), "obstacle").size(), 1u);
    EXPECT_EQ(count(svg, "class=\"streamline\""), 2u);
}

TEST(FieldSvg, DiffusionHasOnePanelPerTimeAndSliceHottestAtTheSource)
{
    const ScenePtr scene = planarScene();
    const GeodesicField field(*scene, Eigen::Vector3d(1.5, 0.2, 0.0), lowResolution(30));
    DiffusionPictureOptions options;
    options.title = "diffusion";
    const std::string svg = renderDiffusionSvg(*scene, field, options);
    EXPECT_TRUE(wellFormed(svg));
    const std::vector<std::string> panels = split(svg, "<g class=\"heat-panel\">");
    ASSERT_EQ(panels.size(), options.timeFactors.size());
    const RegularGrid &g = field.interpolation().grid();
    std::vector<double> warmAreas;
    for (const std::string &panel : panels)
    {
        const PanelMap map(panel, g, 0, 1);
        const std::string goal = withClass(tags(panel, "circle"), "goal").at(0);
        const double gx = number(goal, "cx"), gy = number(goal, "cy");
        // The cells (merged runs) tile the plot area; the one under the source is the hottest colour.
        double area = 0.0, warm = 0.0;
        std::string under;
        for (const std::string &rect : tags(panel.substr(panel.find("<g class=\"cells\"")), "rect"))
        {
            const double x = number(rect, "x"), y = number(rect, "y"), w = number(rect, "width"),
                         h = number(rect, "height");
            if (rect.find("class=") != std::string::npos)
                break;  // the frame
            area += w * h;
            const std::string fill = attribute(rect, "fill");
            if (fill != fieldColour(0.0) && fill != FIELD_BLOCKED_COLOUR)
                warm += w * h;
            if (gx >= x && gx < x + w && gy >= y && gy < y + h)
                under = attribute(rect, "fill");
        }
        EXPECT_NEAR(area, g.counts[0] * g.counts[1] * std::pow(g.spacing * map.scale, 2), 0.01 * area);
        EXPECT_EQ(under, fieldColour(1.0));
        warmAreas.push_back(warm);
    }
    // Heat spreads: the area warmer than the coolest level grows with time.
    for (std::size_t i = 1; i < warmAreas.size(); ++i)
        EXPECT_GE(warmAreas[i], warmAreas[i - 1]);
    EXPECT_GT(warmAreas[1], warmAreas[0]);

    DiffusionPictureOptions two;
    two.timeFactors = {2.0, 50.0};
    const ScenePtr spatial = spatialScene();
    const GeodesicField field3(*spatial, Eigen::Vector3d(0.6, 0.1, -0.2), lowResolution(12));
    const std::string svg3 = renderDiffusionSvg(*spatial, field3, two);
    EXPECT_TRUE(wellFormed(svg3));
    EXPECT_EQ(count(svg3, "<g class=\"heat-panel\">"), 4u);  // 2 times x 2 slices
    EXPECT_NE(svg3.find("side, t = 50 h"), std::string::npos);
}

TEST(FieldSvg, FieldCellsFollowTheViewAndMisuseThrows)
{
    const ScenePtr scene = planarScene();
    const GeodesicField field(*scene, Eigen::Vector3d(1.5, 0.2, 0.0), lowResolution(12));
    FieldView view;
    view.uMin = -2.0;
    view.vMax = 2.0;
    view.left = 10.0;
    view.top = 20.0;
    view.scale = 50.0;
    const std::string cells = fieldCellsSvg(field, view, "c");
    const std::vector<std::string> rects = withClass(tags(cells, "rect"), "c");
    ASSERT_EQ(rects.size(), field.interpolation().grid().size());
    // Node (0, 0) at the lower left corner (-2, -2): its cell spans pixels [10 - h/2 s, ...] at the bottom.
    const double h = field.spacing();
    double minX = 1e9, maxY = -1e9;
    for (const std::string &rect : rects)
    {
        minX = std::min(minX, number(rect, "x"));
        maxY = std::max(maxY, number(rect, "y") + number(rect, "height"));
    }
    EXPECT_NEAR(minX, 10.0 - 0.5 * h * 50.0, 0.1);
    EXPECT_NEAR(maxY, 20.0 + (4.0 + 0.5 * h) * 50.0, 0.1);

    view.v = 2;
    EXPECT_THROW(fieldCellsSvg(field, view), Exception);
    view.v = 1;
    view.scale = 0.0;
    EXPECT_THROW(fieldCellsSvg(field, view), Exception);
    EXPECT_THROW(renderFieldSvg(*spatialScene(), field), Exception);
    EXPECT_THROW(renderDiffusionSvg(*spatialScene(), field), Exception);
    DiffusionPictureOptions bad;
    bad.timeFactors = {};
    EXPECT_THROW(renderDiffusionSvg(*scene, field, bad), Exception);
    bad.timeFactors = {1.0, -2.0};
    EXPECT_THROW(renderDiffusionSvg(*scene, field, bad), Exception);
    FieldPictureOptions badStart;
    badStart.start = Eigen::Vector3d(NAN, 0.0, 0.0);
    EXPECT_THROW(renderFieldSvg(*scene, field, badStart), Exception);
}
