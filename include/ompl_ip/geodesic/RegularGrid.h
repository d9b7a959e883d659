#ifndef OMPL_IP_GEODESIC_REGULAR_GRID_
#define OMPL_IP_GEODESIC_REGULAR_GRID_

#include <Eigen/Core>

#include <array>
#include <cstddef>

namespace ompl_ip
{
    /** \brief A regular grid of nodes over a box of the workspace, in 2D (nz = 1) or 3D, with the same spacing h
        on every axis. Node (i, j, k) sits at origin + h (i, j, k); values on the grid are stored x-fastest:
        index = i + nx (j + ny k). */
    struct RegularGrid
    {
        /** \brief 2 or 3. */
        unsigned int dimension{2};

        /** \brief Position of node (0, 0, 0) (z = 0 in 2D). */
        Eigen::Vector3d origin{Eigen::Vector3d::Zero()};

        /** \brief Node spacing h (> 0). */
        double spacing{1.0};

        /** \brief Nodes per axis (nz = 1 in 2D). */
        std::array<int, 3> counts{{1, 1, 1}};

        /** \brief A grid covering [\e lower, \e upper] with \e resolution nodes along the longest axis (at least 2),
            the spacing shared by all axes, the box's other sides rounded up to whole cells. */
        static RegularGrid covering(unsigned int dimension, const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                                    int resolution);

        /** \brief The number of nodes. */
        std::size_t size() const { return static_cast<std::size_t>(counts[0]) * counts[1] * counts[2]; }

        /** \brief The linear index of node (i, j, k). */
        std::size_t index(int i, int j, int k = 0) const
        {
            return static_cast<std::size_t>(i) +
                   static_cast<std::size_t>(counts[0]) * (j + static_cast<std::size_t>(counts[1]) * k);
        }

        /** \brief The node (i, j, k) of linear index \e index (the inverse of index()). */
        std::array<int, 3> node(std::size_t index) const
        {
            const std::size_t layer = static_cast<std::size_t>(counts[0]) * counts[1];
            return {{static_cast<int>(index % counts[0]), static_cast<int>((index / counts[0]) % counts[1]),
                     static_cast<int>(index / layer)}};
        }

        /** \brief The position of node (i, j, k). */
        Eigen::Vector3d position(int i, int j, int k = 0) const { return origin + spacing * Eigen::Vector3d(i, j, k); }

        /** \brief The upper corner, the position of the last node. */
        Eigen::Vector3d upper() const { return position(counts[0] - 1, counts[1] - 1, counts[2] - 1); }
    };
}  // namespace ompl_ip

#endif
