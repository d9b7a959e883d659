#include "ompl_ip/viz/SvgWriter.h"
#include "ompl_ip/viz/FieldSvg.h"
#include "ompl_ip/util/Exception.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace ompl_ip;
namespace fs = std::filesystem;

namespace
{
    /** A planar scene: an upright box high up on the right, a turned one low down on the left. */
    ScenePtr planarScene()
    {
        std::vector<OrientedBox> boxes{OrientedBox::planar(1.0, 1.5, 1.0, 0.5),
                                       OrientedBox::planar(-1.0, -1.5, 1.0, 0.5, 0.3)};
        return std::make_shared<Scene>(2, Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 0), boxes,
                                       KeypointRobot::bar(2, 1.0, 0.1, 10));
    }

    /** A spatial scene: an axis-aligned box high up, a box turned about every axis low down. */
    ScenePtr spatialScene()
    {
        std::vector<OrientedBox> boxes{
            OrientedBox::spatial(Eigen::Vector3d(0.0, 0.0, 1.5), Eigen::Vector3d(1.0, 1.0, 0.5)),
            OrientedBox::spatial(Eigen::Vector3d(0.5, -1.0, -1.0), Eigen::Vector3d(0.6, 0.4, 0.8), 0.3, 0.4, 0.5)};
        return std::make_shared<Scene>(3, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2), boxes,
                                       KeypointRobot::bar(3, 1.0, 0.1, 10));
    }

    Eigen::Isometry3d pose(double x, double y, double z, double yaw, double pitch = 0.0)
    {
        Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
        p.translation() = Eigen::Vector3d(x, y, z);
        p.linear() =
            (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                .toRotationMatrix();
        return p;
    }

    /** A drawing with a 31-pose path, start, goal, three extra goals and a title. */
    SvgDrawing drawing(const ScenePtr &scene)
    {
        SvgDrawing d;
        d.scene = scene;
        const bool planar = scene->dimension() == 2;
        for (int i = 0; i <= 30; ++i)
        {
            const double s = i / 30.0;
            d.path.push_back(pose(-1.5 + 3.0 * s, 0.5 * s, planar ? 0.0 : 0.3 * s, 1.5 * s, planar ? 0.0 : 0.5 * s));
        }
        d.start = d.path.front();
        d.goal = d.path.back();
        for (int i = 0; i < 3; ++i)
            d.goalSet.push_back(pose(1.5, 0.2 * i, 0.0, 0.0));
        d.title = "InteriorPoint: Exact solution, length 3.2";
        return d;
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

    std::vector<Eigen::Vector2d> points(const std::string &tag)
    {
        std::vector<Eigen::Vector2d> result;
        std::istringstream in(attribute(tag, "points"));
        double x, y;
        char comma;
        while (in >> x >> comma >> y)
            result.emplace_back(x, y);
        return result;
    }

    Eigen::Vector2d mean(const std::vector<Eigen::Vector2d> &ps)
    {
        Eigen::Vector2d m = Eigen::Vector2d::Zero();
        for (const Eigen::Vector2d &p : ps)
            m += p;
        return m / static_cast<double>(ps.size());
    }

    /** Whether \e svg is well-formed XML as far as this writer can get it wrong: tags balance and nest, every
        '&' starts an entity, no '<' in attribute values. */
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
        return ::testing::AssertionSuccess();
    }

    /** A fresh, empty directory that removes itself. */
    struct TemporaryDirectory
    {
        fs::path path;
        TemporaryDirectory()
        {
            const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
            path = fs::temp_directory_path() / ("ompl_ip_test_svg_" + std::to_string(stamp));
            fs::create_directories(path);
        }
        ~TemporaryDirectory()
        {
            std::error_code ignored;
            fs::remove_all(path, ignored);
        }
        std::vector<std::string> entries() const
        {
            std::vector<std::string> names;
            for (const fs::directory_entry &entry : fs::directory_iterator(path))
                names.push_back(entry.path().filename().string());
            std::sort(names.begin(), names.end());
            return names;
        }
    };

    std::string readFile(const fs::path &file)
    {
        std::ifstream in(file, std::ios::binary);
        std::ostringstream content;
        content << in.rdbuf();
        return content.str();
    }
}  // namespace

TEST(SvgWriter, PlanarDocumentIsAWellFormedSvg)
{
    const std::string svg = renderSvg(drawing(planarScene()));
    EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
    ASSERT_GE(svg.size(), 7u);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    EXPECT_EQ(count(svg, "<svg "), 1u);
    EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
    EXPECT_NE(svg.find("fill=\"white\""), std::string::npos);
    EXPECT_TRUE(wellFormed(svg));
    EXPECT_EQ(svg.find("nan"), std::string::npos);
    EXPECT_EQ(svg.find("inf"), std::string::npos);
}

TEST(SvgWriter, PlanarSceneHasOnePolygonPerObstacleAndTheRobotAtEveryDrawnPose)
{
    const SvgDrawing d = drawing(planarScene());
    const std::string svg = renderSvg(d);
    const std::vector<std::string> polygons = tags(svg, "polygon");
    EXPECT_EQ(polygons.size(), 2u);
    EXPECT_EQ(withClass(polygons, "obstacle").size(), 2u);
    for (const std::string &polygon : polygons)
        EXPECT_EQ(points(polygon).size(), 4u) << polygon;

    // 10 keypoints at 20 trace poses, the start and the goal; no other circle.
    const std::vector<std::string> circles = tags(svg, "circle");
    EXPECT_EQ(withClass(circles, "keypoint").size(), 10u * (d.traceCount + 2));
    EXPECT_EQ(circles.size(), 10u * (d.traceCount + 2));
    EXPECT_EQ(withClass(tags(svg, "polyline"), "path").size(), 1u);
    EXPECT_EQ(withClass(tags(svg, "path"), "goal-marker").size(), 3u);
    EXPECT_EQ(withClass(tags(svg, "path"), "end-effector").size(), 2u);
}

TEST(SvgWriter, TheNumberOfDrawnPosesFollowsThePathAndTheTraceCount)
{
    SvgDrawing d = drawing(planarScene());
    d.traceCount = 7;
    EXPECT_EQ(withClass(tags(renderSvg(d), "circle"), "keypoint").size(), 10u * (7 + 2));

    d.path.clear();  // start and goal only
    std::string svg = renderSvg(d);
    EXPECT_EQ(withClass(tags(svg, "circle"), "keypoint").size(), 10u * 2);
    EXPECT_TRUE(withClass(tags(svg, "polyline"), "path").empty());

    d.path = {pose(0.0, 0.0, 0.0, 0.0)};  // one pose, drawn once
    d.start.reset();
    d.goal.reset();
    svg = renderSvg(d);
    EXPECT_EQ(withClass(tags(svg, "circle"), "keypoint").size(), 10u);
    EXPECT_TRUE(withClass(tags(svg, "path"), "end-effector").empty());
    EXPECT_TRUE(wellFormed(svg));
}

TEST(SvgWriter, ComparedPathsAreDrawnInTheirColoursAndNamedInTheLegend)
{
    SvgDrawing d = drawing(planarScene());
    const std::size_t ownCircles = withClass(tags(renderSvg(d), "circle"), "keypoint").size();
    d.comparedPaths.push_back(
        {"InteriorPoint <ours>", "#1f77b4", {pose(-1, -1, 0, 0), pose(0, 0.5, 0, 1), pose(1, 1, 0, 0)}});
    d.comparedPaths.push_back({"RRTConnect", "#d62728", {pose(-1, 1, 0, 0), pose(1, -1, 0, 0)}});
    d.comparedPaths.push_back({"too short to draw", "#00ff00", {pose(0, 0, 0, 0)}});
    d.comparedTraceCount = 4;
    const std::string svg = renderSvg(d);
    EXPECT_TRUE(wellFormed(svg));

    const std::vector<std::string> polylines = withClass(tags(svg, "polyline"), "path");
    ASSERT_EQ(polylines.size(), 3u);  // the main path and two compared ones; the one-pose path is not drawn
    EXPECT_EQ(count(svg, "stroke=\"#1f77b4\" stroke-width=\"2.5\""), 2u);  // its polyline and its legend key
    EXPECT_EQ(count(svg, "stroke=\"#d62728\" stroke-width=\"2.5\""), 2u);
    EXPECT_EQ(count(svg, "#00ff00"), 0u);
    // Each drawn compared path shows the 10 keypoints at comparedTraceCount poses, its first and last included.
    EXPECT_EQ(withClass(tags(svg, "circle"), "keypoint").size(), ownCircles + 2u * 4u * 10u);
    EXPECT_EQ(withClass(tags(svg, "g"), "robot compared").size(), 2u * 4u);
    // Compared paths lie below the main path: drawn first, in their order.
    EXPECT_EQ(points(polylines[0]).size(), 3u);
    EXPECT_EQ(points(polylines[1]).size(), 2u);
    EXPECT_EQ(points(polylines[2]).size(), d.path.size());
    // Labels are escaped in the legend.
    EXPECT_NE(svg.find(">InteriorPoint &lt;ours&gt;</text>"), std::string::npos);
    EXPECT_NE(svg.find(">RRTConnect</text>"), std::string::npos);

    d.comparedPaths[1].poses[1].translation().y() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(renderSvg(d), ompl_ip::Exception);
}

TEST(SvgWriter, TitleIsEscaped)
{
    SvgDrawing d = drawing(planarScene());
    d.title = "RRT<Connect> & \"quoted\" 'title'";
    const std::string svg = renderSvg(d);
    EXPECT_NE(svg.find(">RRT&lt;Connect&gt; &amp; &quot;quoted&quot; &apos;title&apos;</text>"), std::string::npos);
    EXPECT_EQ(svg.find("<Connect>"), std::string::npos);
    EXPECT_TRUE(wellFormed(svg));

    d.title.clear();
    EXPECT_TRUE(withClass(tags(renderSvg(d), "text"), "title").empty());
}

TEST(SvgWriter, PlanarAxesPointRightAndUpWithOneScale)
{
    const std::string svg = renderSvg(drawing(planarScene()));
    const std::vector<std::string> polygons = withClass(tags(svg, "polygon"), "obstacle");
    ASSERT_EQ(polygons.size(), 2u);
    const Eigen::Vector2d high = mean(points(polygons[0])), low = mean(points(polygons[1]));
    EXPECT_LT(high.y(), low.y()) << "the obstacle at y = 1.5 must be drawn above the one at y = -1.5";
    EXPECT_GT(high.x(), low.x()) << "the obstacle at x = 1 must be drawn right of the one at x = -1";

    // The workspace is the origin's bounds [-2, 2] widened by the bar's bounding radius 0.5: 5 units wide.
    const std::vector<std::string> workspace = withClass(tags(svg, "rect"), "workspace");
    ASSERT_EQ(workspace.size(), 1u);
    const double scale = number(workspace[0], "width") / 5.0;
    EXPECT_NEAR(number(workspace[0], "height") / 5.0, scale, 1e-9);
    EXPECT_GT(scale * 5.0, 400.0);  // a picture of sensible size

    // The upright 1.0 x 0.5 box at (1, 1.5) drawn at that scale; top-left of the workspace is (-2.5, 2.5).
    const double left = number(workspace[0], "x"), top = number(workspace[0], "y");
    Eigen::Vector2d lo = points(polygons[0])[0], hi = lo;
    for (const Eigen::Vector2d &p : points(polygons[0]))
    {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    EXPECT_NEAR(lo.x(), left + (0.5 + 2.5) * scale, 0.02);
    EXPECT_NEAR(hi.x(), left + (1.5 + 2.5) * scale, 0.02);
    EXPECT_NEAR(lo.y(), top + (2.5 - 1.75) * scale, 0.02);
    EXPECT_NEAR(hi.y(), top + (2.5 - 1.25) * scale, 0.02);

    // Keypoint circles have the sphere radius 0.05 at the same scale.
    for (const std::string &circle : withClass(tags(svg, "circle"), "keypoint"))
        EXPECT_NEAR(number(circle, "r"), 0.05 * scale, 0.01);
}

TEST(SvgWriter, TheTraceIsEvenlySpacedAlongThePath)
{
    // Uneven waypoints: a short first segment, a long second one. The trace must be even in arc length.
    SvgDrawing d;
    d.scene = planarScene();
    d.path = {pose(-1.5, 0.0, 0.0, 0.0), pose(-1.2, 0.0, 0.0, 0.0), pose(1.5, 0.0, 0.0, 0.0)};
    d.traceCount = 10;
    const std::string svg = renderSvg(d);
    const std::vector<std::string> circles = withClass(tags(svg, "circle"), "keypoint");
    ASSERT_EQ(circles.size(), 10u * 10u);
    const double scale = number(withClass(tags(svg, "rect"), "workspace").at(0), "width") / 5.0;
    for (std::size_t k = 1; k < 10; ++k)
    {
        EXPECT_NEAR(number(circles[10 * k], "cx") - number(circles[10 * (k - 1)], "cx"), 3.0 / 9.0 * scale, 0.02);
        EXPECT_NEAR(number(circles[10 * k], "cy"), number(circles[0], "cy"), 1e-9);
    }
    // The trace begins and ends on the path's end poses: the first keypoint sits at x = -1.5 - 0.45.
    const double left = number(withClass(tags(svg, "rect"), "workspace").at(0), "x");
    EXPECT_NEAR(number(circles.front(), "cx"), left + (-1.95 + 2.5) * scale, 0.02);
    EXPECT_NEAR(number(circles[90], "cx"), left + (1.05 + 2.5) * scale, 0.02);
}

TEST(SvgWriter, SpatialSceneHasTopAndSideViews)
{
    const SvgDrawing d = drawing(spatialScene());
    const std::string svg = renderSvg(d);
    EXPECT_TRUE(wellFormed(svg));
    EXPECT_NE(svg.find(">top view (x, y)</text>"), std::string::npos);
    EXPECT_NE(svg.find(">side view (x, z)</text>"), std::string::npos);
    EXPECT_EQ(withClass(tags(svg, "g"), "panel").size(), 2u);

    const std::vector<std::string> polygons = withClass(tags(svg, "polygon"), "obstacle");
    ASSERT_EQ(polygons.size(), 4u);  // 2 obstacles in each of 2 panels
    EXPECT_EQ(tags(svg, "polygon").size(), 4u);
    EXPECT_EQ(withClass(tags(svg, "circle"), "keypoint").size(), 2u * 10u * (d.traceCount + 2));

    // Convex hulls of the projected corners: a rectangle for the axis-aligned box, a hexagon for the turned one.
    EXPECT_EQ(points(polygons[0]).size(), 4u);
    EXPECT_EQ(points(polygons[1]).size(), 6u);
    EXPECT_EQ(points(polygons[2]).size(), 4u);
    EXPECT_EQ(points(polygons[3]).size(), 6u);

    // Side view: z up, so the box at z = 1.5 is above the one at z = -1.
    EXPECT_LT(mean(points(polygons[2])).y(), mean(points(polygons[3])).y());
    // Top view: y up, so the box at y = 0 is above the one at y = -1.
    EXPECT_LT(mean(points(polygons[0])).y(), mean(points(polygons[1])).y());

    // Both panels share x and the scale: the side view is the top view shifted right by the panel offset.
    const std::vector<std::string> workspaces = withClass(tags(svg, "rect"), "workspace");
    ASSERT_EQ(workspaces.size(), 2u);
    const double offset = number(workspaces[1], "x") - number(workspaces[0], "x");
    EXPECT_GT(offset, number(workspaces[0], "width"));
    EXPECT_NEAR(number(workspaces[1], "width"), number(workspaces[0], "width"), 1e-9);
    EXPECT_NEAR(mean(points(polygons[2])).x() - mean(points(polygons[0])).x(), offset, 0.02);

    // The axis-aligned 1 x 1 x 0.5 box at (0, 0, 1.5): 1 x 1 from the top, 1 x 0.5 from the side.
    const double scale = number(workspaces[0], "width") / 5.0;
    auto size = [](const std::vector<Eigen::Vector2d> &ps)
    {
        Eigen::Vector2d lo = ps[0], hi = ps[0];
        for (const Eigen::Vector2d &p : ps)
        {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        return Eigen::Vector2d(hi - lo);
    };
    EXPECT_NEAR(size(points(polygons[0])).x(), scale, 0.02);
    EXPECT_NEAR(size(points(polygons[0])).y(), scale, 0.02);
    EXPECT_NEAR(size(points(polygons[2])).x(), scale, 0.02);
    EXPECT_NEAR(size(points(polygons[2])).y(), 0.5 * scale, 0.02);
}

TEST(SvgWriter, MisuseThrows)
{
    EXPECT_THROW(renderSvg(SvgDrawing{}), ompl_ip::Exception);
    SvgDrawing d = drawing(planarScene());
    d.path[3].translation().x() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(renderSvg(d), ompl_ip::Exception);
}

TEST(SvgWriter, WriteSvgWritesTheDocumentAndReplacesAnOldOne)
{
    TemporaryDirectory directory;
    const fs::path file = directory.path / "scene.svg";
    SvgDrawing d = drawing(planarScene());
    writeSvg(file.string(), d);
    EXPECT_EQ(readFile(file), renderSvg(d));
    EXPECT_EQ(directory.entries(), std::vector<std::string>{"scene.svg"});

    d.title = "a second picture";
    writeSvg(file.string(), d);
    EXPECT_EQ(readFile(file), renderSvg(d));
    EXPECT_EQ(directory.entries(), std::vector<std::string>{"scene.svg"});
}

TEST(SvgWriter, WriteSvgThrowsAnInputErrorAndLeavesNothingBehind)
{
    TemporaryDirectory directory;
    const SvgDrawing d = drawing(planarScene());

    const fs::path missing = directory.path / "missing" / "scene.svg";
    try
    {
        writeSvg(missing.string(), d);
        ADD_FAILURE() << "no exception for a file in a missing directory";
    }
    catch (const InputError &e)
    {
        EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
    }
    EXPECT_THROW(writeSvg(missing.string(), d), ompl::Exception);
    EXPECT_FALSE(fs::exists(missing));
    EXPECT_TRUE(directory.entries().empty());

    // The temporary file can be written but not renamed over a directory: it must be removed.
    fs::create_directory(directory.path / "taken.svg");
    EXPECT_THROW(writeSvg((directory.path / "taken.svg").string(), d), InputError);
    EXPECT_EQ(directory.entries(), std::vector<std::string>{"taken.svg"});
    EXPECT_TRUE(fs::is_directory(directory.path / "taken.svg"));

    EXPECT_THROW(writeSvg((directory.path / "").string(), d), InputError);
    EXPECT_EQ(directory.entries(), std::vector<std::string>{"taken.svg"});
}

TEST(SvgWriter, FieldUnderlayHasOneCellPerNodeBelowTheObstacles)
{
    SvgDrawing d = drawing(planarScene());
    EXPECT_TRUE(withClass(tags(renderSvg(d), "rect"), "field-cell").empty());

    HeatMethodSettings settings;
    settings.resolution = 16;
    d.field = std::make_shared<GeodesicField>(*d.scene, d.goal->translation(), settings);
    const std::string svg = renderSvg(d);
    EXPECT_TRUE(wellFormed(svg));
    const std::vector<std::string> cells = withClass(tags(svg, "rect"), "field-cell");
    EXPECT_EQ(cells.size(), d.field->interpolation().grid().size());
    // Below (before) the obstacles and the robot, inside the clipped plot area, and faint.
    const std::size_t underlay = svg.find("<g class=\"field-underlay\"");
    ASSERT_NE(underlay, std::string::npos);
    EXPECT_LT(underlay, svg.find("class=\"obstacle\""));
    EXPECT_LT(underlay, svg.find("class=\"keypoint\""));
    EXPECT_GT(underlay, svg.find("clip-path=\"url(#"));
    const std::string group = svg.substr(underlay, svg.find('>', underlay) - underlay);
    EXPECT_LT(std::stod(attribute(group + ">", "opacity")), 0.6);
    // The cell at the goal has the coolest colour; the others keep their counts.
    EXPECT_GE(count(svg, "fill=\"" + fieldColour(0.0) + "\""), 1u);
    EXPECT_EQ(withClass(tags(svg, "polygon"), "obstacle").size(), 2u);
    EXPECT_EQ(withClass(tags(svg, "circle"), "keypoint").size(), 10u * (d.traceCount + 2));
    EXPECT_NE(svg.find("geodesic distance to the goal"), std::string::npos);

    // The size of a cell is the grid spacing at the picture's scale (the workspace widened by the robot).
    const std::vector<std::string> workspaces = withClass(tags(svg, "rect"), "workspace");
    ASSERT_EQ(workspaces.size(), 1u);
    const double scale = number(workspaces[0], "width") / (4.0 + 2.0 * d.scene->robot().boundingRadius());
    EXPECT_NEAR(number(cells[0], "width"), d.field->spacing() * scale, 0.15);
}

TEST(SvgWriter, SpatialFieldUnderlayShowsTheSlicesThroughTheGoal)
{
    SvgDrawing d = drawing(spatialScene());
    HeatMethodSettings settings;
    settings.resolution = 10;
    d.field = std::make_shared<GeodesicField>(*d.scene, d.goal->translation(), settings);
    const std::string svg = renderSvg(d);
    EXPECT_TRUE(wellFormed(svg));
    const std::array<int, 3> n = d.field->interpolation().grid().counts;
    EXPECT_EQ(withClass(tags(svg, "rect"), "field-cell").size(), static_cast<std::size_t>(n[0] * n[1] + n[0] * n[2]));
    EXPECT_EQ(count(svg, "<g class=\"field-underlay\""), 2u);

    // A field of the wrong dimension is misuse.
    SvgDrawing planar = drawing(planarScene());
    planar.field = d.field;
    EXPECT_THROW(renderSvg(planar), ompl_ip::Exception);
}
