#ifndef OMPL_IP_SRC_VIZ_FIELD_SLICE_
#define OMPL_IP_SRC_VIZ_FIELD_SLICE_

// Private to the library: what the field and the diffusion pictures share (FieldSvg.cpp, DiffusionSvg.cpp, and the
// field underlay of SvgWriter.cpp): slices of the grid, their plots, cells, obstacle sections, the colour bar.

#include "SvgCanvas.h"
#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/geometry/Scene.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace ompl_ip
{
    namespace svg
    {
        /** \brief The colour bar: gap to the last panel, width of the bar, room for its labels (pixels). */
        constexpr double BAR_GAP = 8.0, BAR_WIDTH = 16.0, BAR_LABELS = 64.0;

        /** \brief The goal in the field pictures: the paper's red dot. */
        constexpr const char *FIELD_GOAL_FILL = "#e0201b";

        /** \brief The flow arrows' colour. */
        constexpr const char *ARROW_COLOUR = "#141414";

        /** \brief \e value in scientific notation with 2 decimals, independent of the global locale. */
        std::string sci(double value);

        /** \brief \e x rounded to tenths (pixel coordinates). */
        inline double tenth(double x)
        {
            return std::round(10.0 * x) / 10.0;
        }

        /** \brief The colours of the levels of the field's colour map (FIELD_COLOUR_LEVELS of them). */
        const std::vector<std::string> &levelColours();

        /** \brief A plane of grid nodes: axis u to the right, v up, the layer \e layer along the third axis w. */
        struct Slice
        {
            /** \brief The grid. */
            const RegularGrid *grid;

            /** \brief The axes in the plane and normal to it. */
            int u, v, w;

            /** \brief The node index along w (0 in 2D). */
            int layer;

            /** \brief Nodes along u and v. */
            int nu() const { return grid->counts[u]; }
            int nv() const { return grid->counts[v]; }

            /** \brief The grid coordinates (i, j, k) of slice node (a, b). */
            std::array<int, 3> node(int a, int b) const
            {
                std::array<int, 3> ijk{};
                ijk[u] = a;
                ijk[v] = b;
                ijk[w] = layer;
                return ijk;
            }

            /** \brief The grid index of slice node (a, b). */
            std::size_t index(int a, int b) const
            {
                const std::array<int, 3> ijk = node(a, b);
                return grid->index(ijk[0], ijk[1], ijk[2]);
            }

            /** \brief The world position of slice node (a, b). */
            Eigen::Vector3d position(int a, int b) const
            {
                const std::array<int, 3> ijk = node(a, b);
                return grid->position(ijk[0], ijk[1], ijk[2]);
            }

            /** \brief The world coordinate of the plane along w. */
            double level() const { return grid->origin[w] + grid->spacing * layer; }
        };

        /** \brief The slice of \e grid in the plane (u, v) through the node layer nearest to \e through. Throws
            ompl_ip::Exception on axes that do not fit the grid's dimension. */
        Slice makeSlice(const RegularGrid &grid, int u, int v, const Eigen::Vector3d &through);

        /** \brief The window of the world a view of \e slice shows (its axes and world window; no placement):
            its cells, [first node - h/2, last node + h/2]. */
        PlotArea cellWindow(const Slice &slice);

        /** \brief The longest side of the cell windows of \e slices (world units): what sets the plots' scale. */
        double longestWindow(const std::vector<std::pair<Slice, std::string>> &slices);

        /** \brief The pixel column of world coordinate \e wu in \e view. */
        double px(const FieldView &view, double wu);

        /** \brief The pixel row of world coordinate \e wv in \e view (y up). */
        double py(const FieldView &view, double wv);

        /** \brief The pixel position of the projection of \e p in \e view. */
        Eigen::Vector2d project(const FieldView &view, const Eigen::Vector3d &p);

        /** \brief The largest distance of a node the goal reaches (blocked and unreachable nodes get this plus the
            heat method's blockedOffset()). */
        double reachableMaximum(const GeodesicField &field);

        struct FieldColouring
        {
            const GeodesicField *field;
            double reach;  //!< the largest reachable distance: the top of the colour map

            /** \brief Whether node \e i is free and reached from the goal. */
            bool reached(std::size_t i) const
            {
                return field->reachedNodes()[i] && std::isfinite(field->nodeDistances()[i]);
            }

            /** \brief The fill of node \e i. */
            std::string operator()(std::size_t i) const
            {
                if (!field->heatMethod().freeNodes()[i])
                    return FIELD_BLOCKED_COLOUR;
                if (!std::isfinite(field->nodeDistances()[i]))
                    return FIELD_NOT_FINITE_COLOUR;
                if (!reached(i))
                    return FIELD_UNREACHABLE_COLOUR;
                return fieldColour(reach > 0.0 ? field->nodeDistances()[i] / reach : 0.0);
            }
        };

        /** \brief One rect per node of \e slice in \e view (with \e merge, one per run of equal colours in a
            row), filled with \e fill(node), class \e cls when not empty. */
        void writeCells(std::ostream &out, const Slice &slice, const FieldView &view,
                        const std::function<std::string(std::size_t)> &fill, const std::string &cls, bool merge);

        /** \brief The outline in \e view of \e box cut by the plane of \e slice (in 2D the box itself); empty
            when the plane misses the box. */
        std::vector<Eigen::Vector2d> boxSection(const OrientedBox &box, const Slice &slice, const FieldView &view);

        /** \brief A plot of a slice: its placed area (label, clip id) and the same mapping as a FieldView. */
        struct Plot
        {
            PlotArea area;
            Slice slice;
            FieldView view;
        };

        /** \brief The slices of \e field's pictures: (x, y) in 2D; the top (x, y) and side (x, z) views through
            the goal in 3D, with their labels. */
        std::vector<std::pair<Slice, std::string>> pictureSlices(const GeodesicField &field);

        /** \brief The plots of \e rows (each a list of slices with their labels), the plots of a row side by
            side, the rows one below the other from \e top, all with \e scale pixels per world unit, in row-major
            order; \e right and \e bottom receive the right end of the widest row (its margin included) and the
            top of what goes below the last row. */
        std::vector<Plot> layoutPlots(const std::vector<std::vector<std::pair<Slice, std::string>>> &rows, double scale,
                                      double top, double *right, double *bottom);

        /** \brief The obstacles' outlines in \e plot (cross sections in 3D), filled. */
        void writeObstacles(std::ostream &out, const Scene &scene, const Plot &plot);

        /** \brief A dot of class \e cls at \e p. */
        void writeDot(std::ostream &out, const FieldView &view, const Eigen::Vector3d &p, const char *cls,
                      const char *fill);

        /** \brief A vertical colour bar from \e top to \e bottom at \e left, labelled from \e low to \e high
            with ticks every \e step, with \e caption above it. */
        void writeColourBar(std::ostream &out, double left, double top, double bottom, double low, double high,
                            double step, const std::string &caption);

        /** \brief Iso-lines of \e value over the cells of \e slice whose four nodes pass \e valid, at the
            multiples of \e step below \e top (marching squares), as path data in \e view's pixels. */
        std::string contourPath(const Slice &slice, const FieldView &view,
                                const std::function<double(std::size_t)> &value,
                                const std::function<bool(std::size_t)> &valid, double step, double top);

        /** \brief The opening of a field picture: writeDocumentStart() with the plots' clip paths and the flow
            arrows' head. */
        void writeFieldDocumentStart(std::ostream &out, double width, double height, const std::vector<Plot> &plots,
                                     const std::string &title);

        /** \brief The axes and the frame of \e plot. */
        void writePlotAxes(std::ostream &out, const Plot &plot);

        /** \brief Throws unless \e scene and \e field have the same dimension. */
        void requireMatching(const Scene &scene, const GeodesicField &field);
    }  // namespace svg
}  // namespace ompl_ip

#endif
