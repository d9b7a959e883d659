// Routes that avoid the passages of the routes before them (routeAvoiding, narrowestPassage): through a wall with
// two square holes, the field's route takes the small hole on the straight line; closing it gives the route through
// the other hole; closing both leaves none.

#include "ompl_ip/geodesic/AlternativeRoutes.h"
#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/io/ProblemFile.h"

#include <gtest/gtest.h>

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
