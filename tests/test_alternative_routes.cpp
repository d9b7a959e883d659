// Routes that avoid the passages of the routes before them (routeAvoiding, narrowestPassage): through a wall with
// two square holes, the field's route takes the small hole on the straight line; closing it gives the route through
// the other hole; closing both leaves none.

#include "ompl_ip/geodesic/AlternativeRoutes.h"
#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/io/ProblemFile.h"

#include <gtest/gtest.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <optional>
#include <string>

using namespace ompl_ip;

namespace
{
    const std::string problems = std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/";

    /** Where \e route crosses the plane x = 0 (the wall's middle), if it does. */
    std::optional<Eigen::Vector3d> wallCrossing(const std::vector<Eigen::Vector3d> &route)
    {
        for (std::size_t i = 1; i < route.size(); ++i)
            if (route[i - 1].x() < 0.0 && route[i].x() >= 0.0)
            {
                const double a = -route[i - 1].x() / (route[i].x() - route[i - 1].x());
                return Eigen::Vector3d((1.0 - a) * route[i - 1] + a * route[i]);
            }
        return std::nullopt;
    }

    struct TwoHoles
    {
        // cartesian_two_holes: a wall at x = 0, 0.2 thick; a 0.3 x 0.3 hole at y = z = 0 (on the straight line from
        // start to goal) and a 0.6 x 0.6 hole at y = 1.2, z = 0.
        Problem problem = loadProblem(problems + "cartesian_two_holes.cfg");
        Eigen::Vector3d start{-1.2, 0.0, 0.0}, goal{1.2, 0.0, 0.0};
        GeodesicField field = [this]
        {
            HeatMethodSettings settings;
            settings.resolution = 64;
            settings.inflation = 0.025;
            return GeodesicField(*problem.scene, goal, settings);
        }();
    };
}  // namespace

TEST(AlternativeRoutes, ClosingTheNearHoleGivesTheRouteThroughTheOther)
{
    const TwoHoles s;
    const std::vector<Eigen::Vector3d> first = s.field.descent(s.start);
    ASSERT_GE(first.size(), 3u);
    const std::optional<Eigen::Vector3d> through = wallCrossing(first);
    ASSERT_TRUE(through);
    EXPECT_LT(std::abs(through->y()), 0.15);
    EXPECT_LT(std::abs(through->z()), 0.15);

    const std::optional<ClosedPassage> near = narrowestPassage(*s.problem.scene, s.field, first);
    ASSERT_TRUE(near);
    EXPECT_LT(std::abs(near->centre.x()), 0.2);  // the hole's middle, not somewhere on the way to it
    EXPECT_LT(std::abs(near->centre.y()), 0.1);
    EXPECT_LT(std::abs(near->centre.z()), 0.1);
    EXPECT_GT(near->radius, 0.15 * std::sqrt(2.0));  // the hole's corners

    const std::vector<Eigen::Vector3d> second = routeAvoiding(s.field, {*near}, s.start);
    ASSERT_GE(second.size(), 3u);
    EXPECT_EQ(second.front(), s.start);
    EXPECT_EQ(second.back(), s.goal);
    const std::optional<Eigen::Vector3d> other = wallCrossing(second);
    ASSERT_TRUE(other);
    EXPECT_GT(other->y(), 0.9);
    EXPECT_LT(other->y(), 1.5);
    EXPECT_LT(std::abs(other->z()), 0.3);
    for (const Eigen::Vector3d &p : second)  // it keeps out of the closed ball
        EXPECT_GT((p - near->centre).norm(), near->radius - 1e-9);

    // Both holes closed: no way through the wall.
    const std::optional<ClosedPassage> far = narrowestPassage(*s.problem.scene, s.field, second);
    ASSERT_TRUE(far);
    EXPECT_GT(far->centre.y(), 1.0);  // the big hole's middle (y = 1.2), though the route hugs its edge
    EXPECT_LT(far->centre.y(), 1.4);
    EXPECT_TRUE(routeAvoiding(s.field, {*near, *far}, s.start).empty());
}

TEST(AlternativeRoutes, NoPassageWithoutObstaclesOrOnAShortRoute)
{
    const TwoHoles s;
    EXPECT_FALSE(narrowestPassage(*s.problem.scene, s.field, {s.start, s.goal}));
    // A route whose every point is so near an end that closing it would close the end too.
    EXPECT_FALSE(
        narrowestPassage(*s.problem.scene, s.field, {s.start, s.start + Eigen::Vector3d(0.01, 0, 0), s.start}));
}

namespace
{
    /** A planar problem of \e obstacles in [-2, 2] x [-2, 2] (start and goal do not matter here). */
    Problem planarBoxes(const std::string &obstacles)
    {
        return parseProblem(
            "[problem]\nname = boxes\nstart.x = -1.5\nstart.y = -1.5\nstart.theta = 0\n"
            "goal.x = 1.5\ngoal.y = 1.5\ngoal.theta = 0\nvolume.min.x = -2\nvolume.min.y = -2\n"
            "volume.max.x = 2\nvolume.max.y = 2\n[robot]\nsphere.1 = 0 0 0.05\n[obstacles]\n" +
                obstacles,
            "boxes.cfg");
    }

    /** \e corners joined by straight pieces no longer than \e spacing. */
    std::vector<Eigen::Vector3d> densified(const std::vector<Eigen::Vector3d> &corners, double spacing)
    {
        std::vector<Eigen::Vector3d> route{corners.front()};
        for (std::size_t i = 1; i < corners.size(); ++i)
        {
            const int pieces = static_cast<int>(std::ceil((corners[i] - corners[i - 1]).norm() / spacing));
            for (int k = 1; k <= pieces; ++k)
                route.push_back(corners[i - 1] + (corners[i] - corners[i - 1]) * (static_cast<double>(k) / pieces));
        }
        return route;
    }
}  // namespace

TEST(AlternativeRoutes, ACentredRouteKeepsItsClearanceRoundAWallsEnd)
{
    // A thin wall from the left edge to x = 1; the route rounds its end 0.05 away, as a shortest route does.
    const Problem problem = planarBoxes("box.1 = -0.5 0 3 0.05\n");
    const std::vector<Eigen::Vector3d> route =
        densified({{-1, -1, 0}, {1.0, -0.06, 0}, {1.05, 0, 0}, {1.0, 0.06, 0}, {-1, 1, 0}}, 0.02);
    ASSERT_LT(problem.scene->signedDistance(Eigen::Vector3d(1.05, 0, 0)), 0.06);
    const double clearance = 0.35, step = 0.01;
    const std::vector<Eigen::Vector3d> centred = centredRoute(*problem.scene, route, clearance, step);
    ASSERT_EQ(centred.size(), route.size());
    EXPECT_EQ(centred.front(), route.front());
    EXPECT_EQ(centred.back(), route.back());
    for (std::size_t i = 1; i + 1 < route.size(); ++i)
    {
        EXPECT_GE(problem.scene->signedDistance(centred[i]), clearance - 1e-6) << "point " << i;
        EXPECT_LE((centred[i] - route[i]).norm(), clearance + 1e-9) << "point " << i;
        EXPECT_EQ(centred[i].z(), 0.0);
    }
    // Where the route already kept its clearance, it is where it was.
    EXPECT_EQ(centred[1], route[1]);
}

TEST(AlternativeRoutes, ACentredRouteTakesTheMiddleOfAGapNarrowerThanItsClearance)
{
    // A wall at x = 0 with a gap 0.4 wide at y = 0; the route through it runs 0.05 above the gap's lower edge.
    const Problem problem = planarBoxes("box.1 = 0 -1.2 0.2 2\nbox.2 = 0 1.2 0.2 2\n");
    const std::vector<Eigen::Vector3d> route = densified({{-1, -0.15, 0}, {1, -0.15, 0}}, 0.02);
    const double step = 0.01;
    const std::vector<Eigen::Vector3d> centred = centredRoute(*problem.scene, route, 0.35, step);
    bool inGap = false;
    for (std::size_t i = 1; i + 1 < route.size(); ++i)
        if (std::abs(centred[i].x()) < 0.1)
        {
            inGap = true;
            EXPECT_LE(std::abs(centred[i].y()), step + 1e-9) << "point " << i << " at x = " << centred[i].x();
        }
    EXPECT_TRUE(inGap);
}

TEST(AlternativeRoutes, ACentredRouteRefusesAClearanceOrStepThatIsNotPositive)
{
    const Problem problem = planarBoxes("box.1 = 0 0 0.2 0.2\n");
    const std::vector<Eigen::Vector3d> route{{-1, 0, 0}, {0, 0.2, 0}, {1, 0, 0}};
    EXPECT_THROW(centredRoute(*problem.scene, route, 0.0, 0.01), ompl::Exception);
    EXPECT_THROW(centredRoute(*problem.scene, route, 0.3, -1.0), ompl::Exception);
    EXPECT_THROW(centredRoute(*problem.scene, route, std::nan(""), 0.01), ompl::Exception);
}
