#ifndef OMPL_IP_GEODESIC_GRID_RASTERIZATION_
#define OMPL_IP_GEODESIC_GRID_RASTERIZATION_

#include "ompl_ip/geodesic/RegularGrid.h"

#include <cstdint>
#include <vector>

namespace ompl_ip
{
    class Scene;

    /** \brief How a grid's nodes and the links between neighbouring nodes are kept out of the obstacles grown by
        an inflation, for the heat method (HeatMethodDistance). */
    enum class GridRasterization
    {
        /** \brief A node is free when the scene's signed distance there exceeds the inflation plus half a node
            spacing plus the distance fields' error bound; every two free axis neighbours are linked. No wall
            thinner than a cell lets anything pass between two free neighbours, but every node within that margin
            of an obstacle is blocked: passages narrower than a spacing plus twice the error bound close, and a
            shell of that thickness around every obstacle is cut off. */
        NODE_MARGIN,

        /** \brief A node is free when its exact distance to the obstacles exceeds the inflation: the world mesh's
            exact point–triangle distance at the node (MeshDistanceGrid on the same grid, exact within its band),
            boxes by their own distance. Two free axis neighbours are linked when the segment between them keeps
            more than the inflation from every obstacle, by bisection on the 1-Lipschitz distance: a segment of
            length L whose ends have distances a and b keeps at least (a + b - L) / 2; where that bound does not
            clear the inflation the segment is halved (its midpoint's distance read from the scene's distance
            field), down to 1/64 of a spacing, and is cut when a midpoint or the deepest halves do not clear it.
            Nodes near a wall stay free and linked to the side away from it; a passage stays open where a line of
            nodes through it keeps half a spacing above the inflation. The field's routes then run as close to the
            walls as the inflation lets them (InteriorPoint keeps NODE_MARGIN: its initial routes need the margin's
            clearance, benchmarks/README.md). */
        EXACT_LINKS
    };

    /** \brief Free nodes and links of a grid (HeatMethodDistance's input). */
    struct GridOccupancy
    {
        /** \brief One entry per node: 1 = free. */
        std::vector<std::uint8_t> free;

        /** \brief One entry per node and axis (index node * dimension + axis): 1 when the node and its neighbour
            along +axis are linked. Empty: every two free neighbours are linked. */
        std::vector<std::uint8_t> links;
    };

    /** \brief The occupancy of \e grid for \e scene with obstacles grown by \e inflation, as \e rasterization says.
        \e grid must be the covering grid of (\e lower, \e upper,
        \e resolution) (RegularGrid::covering), which EXACT_LINKS rebuilds for the world mesh's exact distances.
        Throws ompl_ip::Exception when it is not. */
    GridOccupancy rasterizeScene(const Scene &scene, const RegularGrid &grid, const Eigen::Vector3d &lower,
                                 const Eigen::Vector3d &upper, int resolution, double inflation,
                                 GridRasterization rasterization);
}  // namespace ompl_ip

#endif
