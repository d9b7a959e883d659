#ifndef OMPL_IP_VIZ_FIELD_SVG_
#define OMPL_IP_VIZ_FIELD_SVG_

#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/geometry/Scene.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace ompl_ip
{
    /** \brief What renderFieldSvg() draws besides the field itself. */
    struct FieldPictureOptions
    {
        /** \brief A start point (e.g. the end effector at the start pose): marked in blue, and the streamline of
            the flow from it to the goal is drawn. None: neither. */
        std::optional<Eigen::Vector3d> start;

        /** \brief A line of text on top of the picture; empty for none. */
        std::string title;

        /** \brief About how many iso-distance lines span the distance range (at multiples of a round step);
            0 draws none. */
        unsigned int contourCount{12};

        /** \brief About how many flow arrows along the longest side of a panel: one arrow every
            max(1, round(nodes / arrowsPerSide)) nodes on each axis, at free nodes only; 0 draws none. */
        unsigned int arrowsPerSide{25};

        /** \brief Pixels of the longest side of the plot areas. */
        double plotSize{640.0};
    };

    /** \brief What renderDiffusionSvg() draws. */
    struct DiffusionPictureOptions
    {
        /** \brief A line of text on top of the picture; empty for none. */
        std::string title;

        /** \brief The diffusion times in units of h^2 (h: the grid spacing), one panel per time (per slice in
            3D), left to right. Each must be finite and > 0, and there must be at least one. */
        std::vector<double> timeFactors{1.0, 10.0, 100.0, 1000.0};

        /** \brief Pixels of the longest side of each panel's plot area. */
        double plotSize{300.0};
    };

    /** \brief The number of colours of the field's colour map: values are quantised to this many levels, the
        same ones in the cells, the underlay of renderSvg() and the colour bar. */
    constexpr int FIELD_COLOUR_LEVELS = 48;

    /** \brief The colour of blocked grid nodes (obstacles grown by the heat method's inflation). */
    constexpr const char *FIELD_BLOCKED_COLOUR = "#b4b4b4";

    /** \brief The colour of free nodes that the goal cannot reach. */
    constexpr const char *FIELD_UNREACHABLE_COLOUR = "#dcdcdc";

    /** \brief The colour of nodes whose value is not finite (a failed solve: it should never be seen). */
    constexpr const char *FIELD_NOT_FINITE_COLOUR = "#ff00ff";

    /** \brief The colour ("#rrggbb") of the field's colour map at \e t in [0, 1] (clamped; NaN counts as 0):
        cool (blue) for small values through green and yellow to hot (red) for large ones (a trimmed "turbo"
        map), quantised to FIELD_COLOUR_LEVELS levels: level min(floor(t L), L - 1). */
    std::string fieldColour(double t);

    /** \brief Where a picture shows a plane of the world: world axis \e u (0: x, 1: y, 2: z) to the right and
        world axis \e v up, pixel (left, top) showing world coordinates (uMin, vMax), \e scale pixels per world
        unit; pixel x = left + (w_u - uMin) scale, pixel y = top + (vMax - w_v) scale. */
    struct FieldView
    {
        int u{0};           //!< the world axis shown to the right
        int v{1};           //!< the world axis shown up
        double uMin{0.0};   //!< the world coordinate along u at pixel column \e left
        double vMax{0.0};   //!< the world coordinate along v at pixel row \e top
        double left{0.0};   //!< pixel column of uMin
        double top{0.0};    //!< pixel row of vMax
        double scale{1.0};  //!< pixels per world unit (> 0)
    };

    /** \brief The SVG elements (no enclosing group) of the colour map of \e field in \e view: one
        `<rect class="CLS">` per grid node of the slice, a square of side h centred on the node, filled with
        fieldColour(distance / largest reachable distance), FIELD_BLOCKED_COLOUR at blocked nodes and
        FIELD_UNREACHABLE_COLOUR at free nodes the goal cannot reach, FIELD_NOT_FINITE_COLOUR where the distance is
        not finite. The slice is the whole grid in 2D (then
        view.u, view.v must be 0, 1); in 3D the layer of nodes normal to the third axis nearest to the goal
        (z = goal z for the top view (0, 1), y = goal y for the side view (0, 2)). Used by renderFieldSvg() and
        as the underlay of renderSvg(). Throws ompl_ip::Exception on a bad view. */
    std::string fieldCellsSvg(const GeodesicField &field, const FieldView &view, const std::string &cls = "cell");

    /** \brief The SVG document of \e field over \e scene, after Fig. 1 of Mainprice et al. 2020: the geodesic
        distance as a colour map over the grid (one `<rect class="cell">` per node of the slice, see
        fieldCellsSvg()), iso-distance lines (`class="contour"`), the flow \f$ -\nabla\phi / |\nabla\phi| \f$ as
        arrows on a coarser sub-grid of free nodes (`<line class="arrow">` centred on the node, from tail to
        head, length proportional to the flow projected on the panel), the obstacles' outlines (their cross
        sections with the slice in 3D), the goal (a red dot, `class="goal"`), the start and the streamline from
        it (`class="start"`, `class="streamline"`, projected in 3D), axis ticks, a colour bar with the distance
        scale and a legend. A planar field is one panel (x right, y up); a spatial one two panels with the same
        scale, the slices z = goal z (top view, x right, y up) and y = goal y (side view, x right, z up). Each
        plot area (`<rect class="frame">`) shows exactly the grid's cells, [first node - h/2, last node + h/2] on
        each axis. Throws ompl_ip::Exception when the dimensions of \e scene and \e field differ or an option is
        out of range. */
    std::string renderFieldSvg(const Scene &scene, const GeodesicField &field,
                               const FieldPictureOptions &options = FieldPictureOptions());

    /** \brief The SVG document of the heat diffusion from \e field's goal, after Fig. 2 of Mainprice et al.
        2020: for each time t = factor h^2 of \e options, the heat u(x, t) of field.heatMethod().heat(goal, t),
        normalised by its own maximum (heat decays as it spreads; values that are not finite are shown in
        FIELD_NOT_FINITE_COLOUR and counted in the label), as a colour map in a panel
        (`<g class="heat-panel">`, labelled with t and the maximum), with the obstacles' outlines and the goal;
        panels side by side, in 3D one row per slice (as renderFieldSvg()). Cells of the same colour in a row of
        a panel are merged into one rect to keep the document small. Throws ompl_ip::Exception as
        renderFieldSvg() does, or on a bad time factor. */
    std::string renderDiffusionSvg(const Scene &scene, const GeodesicField &field,
                                   const DiffusionPictureOptions &options = DiffusionPictureOptions());
}  // namespace ompl_ip

#endif
