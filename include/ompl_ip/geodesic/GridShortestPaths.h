#ifndef OMPL_IP_GEODESIC_GRID_SHORTEST_PATHS_
#define OMPL_IP_GEODESIC_GRID_SHORTEST_PATHS_

#include "ompl_ip/geodesic/RegularGrid.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace ompl_ip
{
    /** \brief Shortest-path distances through the free nodes of a regular 2D or 3D grid, by Dijkstra's algorithm
        on the grid graph with long-range neighbours: the reference the heat method (HeatMethodDistance) is checked
        against.

        The moves are the primitive integer offsets in \f$ \{-r, \dots, r\}^d \f$ (the components' greatest common
        divisor is 1: (2, 2) is left out since (1, 1) covers it), each of length \f$ h \|o\| \f$; \e r = 2 gives the
        16-neighbourhood in 2D and 98 moves in 3D. A move is allowed when every node of the box it spans, both
        ends included, is free (no corner cutting). In free space the graph distance overestimates the Euclidean
        one by at most \f$ 1/\cos(\theta/2) - 1 \f$, \f$ \theta \f$ the largest angle between neighbouring move
        directions: 2.7 % for r = 2, 1.0 % for r = 3, 0.76 % for r = 4 in 2D (much less on average). */
    class GridShortestPaths
    {
    public:
        /** \brief Paths on \e grid through the nodes where \e free is 1, with moves of reach \e reach (>= 1). Throws
            ompl_ip::Exception when \e free has the wrong size or \e reach < 1. */
        GridShortestPaths(const RegularGrid &grid, std::vector<std::uint8_t> free, int reach = 2);

        /** \brief The grid. */
        const RegularGrid &grid() const { return grid_; }

        /** \brief One entry per node: 1 = free. */
        const std::vector<std::uint8_t> &freeNodes() const { return free_; }

        /** \brief The number of moves per node (16 in 2D with reach 2). */
        std::size_t moveCount() const { return moves_.size(); }

        /** \brief The shortest-path distance from node \e source (a linear index, which must be free) to every node,
            +infinity at blocked and unreachable nodes. */
        Eigen::VectorXd distance(std::size_t source) const;

        /** \brief The same from the node nearest to the point \e source (it must be free). */
        Eigen::VectorXd distance(const Eigen::Vector3d &source) const;

        /** \brief The allowed node nearest \e p among those within two cells of it (a linear index), or
            grid.size() when there is none. */
        static std::size_t nearestAllowed(const RegularGrid &grid, const std::vector<std::uint8_t> &allowed,
                                          const Eigen::Vector3d &p);

        /** \brief Grid nodes from the allowed node nearest \e start (within two cells, nearestAllowed()), each the
           allowed neighbour (26- or 8-neighbourhood) with the smallest of \e values, until one is within \e finish of
           \e goal, then \e goal itself; \e start first. Empty when no allowed node is within two cells of \e start or
           the descent stops short of the goal (a local minimum, or only infinite values around). */
        static std::vector<Eigen::Vector3d> descend(const RegularGrid &grid, const Eigen::VectorXd &values,
                                                    const std::vector<std::uint8_t> &allowed,
                                                    const Eigen::Vector3d &start, const Eigen::Vector3d &goal,
                                                    double finish);

    private:
        /** \brief One move: its integer offset, its length and the offsets of the nodes its box covers. */
        struct Move
        {
            std::array<int, 3> offset;              //!< the step in nodes
            double length;                          //!< h times the offset's norm
            std::vector<std::array<int, 3>> swept;  //!< offsets of every node of the spanned box but the start
        };

        /** \brief The grid. */
        RegularGrid grid_;

        /** \brief Free mask, one entry per node. */
        std::vector<std::uint8_t> free_;

        /** \brief The moves. */
        std::vector<Move> moves_;
    };
}  // namespace ompl_ip

#endif
