#ifndef OMPL_IP_SRC_VIZ_SVG_CANVAS_
#define OMPL_IP_SRC_VIZ_SVG_CANVAS_

// Private to the library: the canvas every SVG picture of the project is drawn on (the scene and path pictures of
// SvgWriter, the field and diffusion pictures of FieldSvg and DiffusionSvg): text primitives, plot areas with
// their axes, legends, the document's opening, and the colours they share.

#include "ompl_ip/geometry/OrientedBox.h"
#include "ompl_ip/geometry/TriangleMesh.h"

#include <Eigen/Core>

#include "ompl_ip/viz/FieldSvg.h"

#include <array>
#include <functional>
#include <ostream>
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

        /** \brief Room around a plot area for the axis ticks, their labels and the panel's label (pixels). */
        constexpr double MARGIN_LEFT = 56.0, MARGIN_RIGHT = 24.0, MARGIN_BOTTOM = 46.0, MARGIN_TOP_LABEL = 30.0;

        /** \brief The height of the title line (pixels). */
        constexpr double TITLE_HEIGHT = 32.0;

        /** \brief The start's fill ("strong blue", as in the paper's figures) and the obstacles' fill and outline. */
        constexpr const char *START_FILL = "#1f5fd6";
        constexpr const char *OBSTACLE_FILL = "#8a8a8a";
        constexpr const char *OBSTACLE_STROKE = "#3c3c3c";

        /** \brief The name of world axis \e axis ("x", "y", "z"). */
        const char *axisName(int axis);

        /** \brief The number of decimals that print multiples of \e step (> 0) exactly. */
        int decimalsOf(double step);

        /** \brief "#rrggbb" of \e rgb, components in [0, 1] (clamped). */
        std::string hexColour(const Eigen::Vector3d &rgb);

        /** \brief The convex hull of \e points, counter-clockwise, without repeated or collinear points (Andrew's
            monotone chain). */
        std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

        /** \brief The world positions of the corners of \e box: 4 in 2D, 8 in 3D (corner i has the signs of bits
            0, 1, 2 of i along the box's x, y, z). */
        std::vector<Eigen::Vector3d> boxCorners(const OrientedBox &box);

        /** \brief Path data of an "x" of half size \e size centred at \e c. */
        std::string cross(const Eigen::Vector2d &c, double size);

        /** \brief A plot area: world axis \e u to the right, world axis \e v up, the world window [uMin, uMax] x
            [vMin, vMax] at \e scale pixels per world unit, its top-left corner at pixel (left, top). */
        struct PlotArea
        {
            int u{0}, v{1};                                     //!< the world axes shown (0: x, 1: y, 2: z)
            std::string label;                                  //!< the text above the plot area (may be empty)
            double uMin{0.0}, uMax{1.0}, vMin{0.0}, vMax{1.0};  //!< the world window shown
            double left{0.0}, top{0.0};                         //!< the pixel position of the top-left corner
            double scale{1.0};                                  //!< pixels per world unit
            std::string clipId;                                 //!< the id of the plot area's clip path

            /** \brief The pixel column of world coordinate \e wu. */
            double x(double wu) const { return left + (wu - uMin) * scale; }

            /** \brief The pixel row of world coordinate \e wv (y up: the row decreases as \e wv grows). */
            double y(double wv) const { return top + (vMax - wv) * scale; }

            /** \brief The pixel position of the projection of world point \e p. */
            Eigen::Vector2d project(const Eigen::Vector3d &p) const { return {x(p[u]), y(p[v])}; }

            /** \brief The width of the plot area in pixels. */
            double width() const { return (uMax - uMin) * scale; }

            /** \brief The height of the plot area in pixels. */
            double height() const { return (vMax - vMin) * scale; }

            /** \brief The same mapping as a public FieldView (for fieldCellsSvg()). */
            FieldView view() const;
        };

        /** \brief The opening of a document of \e width x \e height pixels: the svg element, a white background,
            the definitions (\e extraDefs, then one clip path per plot area of \e areas) and, when not empty, the
            title. */
        void writeDocumentStart(std::ostream &out, double width, double height, const std::vector<PlotArea> &areas,
                                const std::string &title, const std::string &extraDefs = "");

        /** \brief The label of \e area above it, in bold at \e fontSize, when not empty. */
        void writePanelLabel(std::ostream &out, const PlotArea &area, double fontSize);

        /** \brief The scale of \e area: ticks every round step along its bottom and left sides (about 8 along
            the longer side), their labels, the axis names, and with \e gridLines a light grid across it. */
        void writeAxes(std::ostream &out, const PlotArea &area, bool gridLines);

        /** \brief The frame of \e area (`class="frame"`, exactly the plot area). */
        void writeFrame(std::ostream &out, const PlotArea &area);

        /** \brief An entry of a legend: a key (an SVG snippet drawn from its left end) and a label. */
        struct LegendEntry
        {
            double keyWidth;                                     //!< the width of the key in pixels
            std::function<std::string(double x, double y)> key;  //!< the key's SVG at left end x, middle line y
            std::string label;                                   //!< the text after the key
            double x{0.0}, y{0.0};                               //!< where the entry starts, set by placeLegend()
        };

        /** \brief Places \e entries in lines from \e top, wrapping at \e width; returns the legend's bottom. */
        double placeLegend(std::vector<LegendEntry> &entries, double top, double width);

        /** \brief The legend of placed \e entries (`class="legend"`). */
        void writeLegend(std::ostream &out, const std::vector<LegendEntry> &entries);

        /** \brief Square swatches side by side, each (fill, stroke, opacity; an empty opacity for none). */
        std::function<std::string(double, double)> swatchesKey(const std::vector<std::array<std::string, 3>> &styles);

        /** \brief One square swatch. */
        std::function<std::string(double, double)> swatchKey(const std::string &fill, const std::string &stroke);

        /** \brief A horizontal line 24 pixels long. */
        std::function<std::string(double, double)> lineKey(const std::string &colour, double width);

        /** \brief A dot. */
        std::function<std::string(double, double)> dotKey(const std::string &fill);

        /** \brief An "x" of half size \e size. */
        std::function<std::string(double, double)> crossKey(const std::string &colour, double size, double width);
    }  // namespace svg
}  // namespace ompl_ip

#endif
