#ifndef OMPL_IP_GEODESIC_ALTERNATIVE_ROUTES_
#define OMPL_IP_GEODESIC_ALTERNATIVE_ROUTES_

#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/geometry/Scene.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace ompl_ip
{
    /** \brief A ball of the workspace that a route is kept out of: a passage closed to look for another way. */
    struct ClosedPassage
    {
        Eigen::Vector3d centre{Eigen::Vector3d::Zero()};  //!< the narrowest point of the route closed
        double radius{0.0};                               //!< the ball's radius
    };

    /** \brief The narrowest passage of \e route (points from a start to a goal, on \e field's grid): at each point
        of the route, the middle of its cross-section (up the obstacles' distance, over the field's reached nodes of
        the slab across the route, one spacing thick); the passage is the middle of least clearance, with a ball
        about it that holds the cross-section whole: sqrt(d) times that clearance plus two grid spacings. None when
        every such ball would hold an end of the route (the ends must stay reachable), or without obstacles. */
    std::optional<ClosedPassage> narrowestPassage(const Scene &scene, const GeodesicField &field,
                                                  const std::vector<Eigen::Vector3d> &route);

    /** \brief A route from \e start to \e field's goal through the field's reached nodes outside every ball of
        \e closed: the shortest such route on the grid (GridShortestPaths, 26- or 8-neighbourhood, from the goal),
        descended from the start; the field's own values play no part, so the route may go through another hole or
        round an obstacle the other way. Empty when \e closed leaves no way. The k best distinct routes are then
        found by closing, in turn, the narrowest passage of each route found (narrowestPassage()). */
    std::vector<Eigen::Vector3d> routeAvoiding(const GeodesicField &field, const std::vector<ClosedPassage> &closed,
                                               const Eigen::Vector3d &start);

    /** \brief \e route (points from a start to a goal, its ends kept) with each point moved up the obstacles'
        distance gradient, in moves of at most \e step, until it is \e clearance from them or stops gaining (the
        middle of a passage narrower than twice that; in the plane within the plane). A shortest route rounds
        corners at its field's inflation; a body that reaches farther than that across the route needs it farther
        out. Throws ompl_ip::Exception on a clearance or step that is not positive and finite. */
    std::vector<Eigen::Vector3d> centredRoute(const Scene &scene, std::vector<Eigen::Vector3d> route, double clearance,
                                              double step);
}  // namespace ompl_ip

#endif
