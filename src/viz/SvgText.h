#ifndef OMPL_IP_SRC_VIZ_SVG_TEXT_
#define OMPL_IP_SRC_VIZ_SVG_TEXT_

// Private to the library: the text primitives every SVG writer of the project shares.

#include "ompl_ip/geometry/TriangleMesh.h"

#include <Eigen/Core>

#include <functional>

#include <string>
#include <vector>

namespace ompl_ip
{
    namespace svg
    {
        /** \brief \e text with the five XML special characters replaced by entities. */
        std::string escapeXml(const std::string &text);

        /** \brief \e value in fixed notation with \e decimals digits, independent of the global locale, with no
            negative zero. */
        std::string fixed(double value, int decimals);

        /** \brief The smallest of 1, 2, 5 times a power of ten that is at least \e x (> 0). */
        double niceStep(double x);

        /** \brief "x,y x,y ..." of \e points with \e decimals digits. */
        std::string pointList(const std::vector<Eigen::Vector2d> &points, int decimals);

        /** \brief Path data of the triangles of \e mesh at \e pose, each point through \e project (to pixels):
            one closed subpath per triangle that does not project to a segment, all counter-clockwise on screen
            so that overlapping ones do not cancel under the nonzero fill rule (the union of the projections). */
        std::string meshPath(const TriangleMesh &mesh, const Eigen::Isometry3d &pose,
                             const std::function<Eigen::Vector2d(const Eigen::Vector3d &)> &project, int decimals);
    }  // namespace svg
}  // namespace ompl_ip

#endif
