#ifndef OMPL_IP_GEODESIC_MESH_DISTANCE_GRID_
#define OMPL_IP_GEODESIC_MESH_DISTANCE_GRID_

#include "ompl_ip/geodesic/GridInterpolation.h"
#include "ompl_ip/geometry/SignedDistanceField.h"
#include "ompl_ip/geometry/TriangleMesh.h"

#include <chrono>
#include <vector>

namespace ompl_ip
{
    /** \brief The signed distance to a triangle mesh world, sampled once on a RegularGrid and interpolated by
        the C2 tricubic (bicubic in 2D) B-spline of GridInterpolation, for the optimizer (DESIGN.md §3). The
        validity check keeps using the real mesh (FCL); this field is what the collision constraints see.

        <b>Distances.</b> Exact point–triangle distances (closestPointOnTriangle) in a narrow band: every node
        within \e band grid spacings of a triangle's bounding box gets the distance to that triangle, the
        minimum over the triangles that reach it. Outside the band the closest triangle is propagated by fast
        sweeping (Batty's SDFGen scheme: in every sweep direction each node tries its predecessors' closest
        triangles), and each node gets the exact distance to its candidate; the result is exact in the band and
        an upper bound within rounding of exact beyond it, where the optimizer only needs the value to be large.
        This costs O(band cells per triangle + sweeps x nodes) instead of nodes x triangles.

        <b>Sign.</b> Along every grid row parallel to x a ray is cast once; its crossings with the triangles
        (projected point-in-triangle tests, the ray offset by an irrational fraction of a cell so that it misses
        shared edges) are counted with the sign of the triangle normal's x component: a node is inside when the
        winding number, the signed count of crossings before it, is not 0. Closed, consistently oriented meshes
        (either orientation) and overlapping closed parts (walls built from several boxes) come out right; an
        open mesh has no inside, and its sign is whatever the rays through its holes count.

        <b>2D.</b> A planar problem's world is a 3D mesh (an extruded maze); the grid is the slice at height
        \e sliceHeight (the robot mesh's mid height) and the distance is the 3D distance within that slice, the
        planar distance wherever the walls span the robot's height.

        Outside the grid the spline continues linearly (GridInterpolation), so the grid should cover everything
        a keypoint can reach: the bounds of the robot's origin widened by the robot's bounding radius. */
    class MeshDistanceGrid : public SignedDistanceField
    {
    public:
        /** \brief The distance grid of \e mesh over [\e lower, \e upper] (2D: x and y) with \e resolution nodes
            along the longest axis. Throws ompl::Exception for an empty mesh, a dimension other than 2 or 3, a
            resolution below 4 or a band below 1. */
        MeshDistanceGrid(const TriangleMesh &mesh, unsigned int dimension, const Eigen::Vector3d &lower,
                         const Eigen::Vector3d &upper, int resolution, double sliceHeight = 0.0, int band = 2);

        unsigned int inputDimension() const override { return grid_.dimension; }
        std::string name() const override;
        double compute(const Eigen::Vector3d &p, Eigen::Vector3d *gradient = nullptr,
                       Eigen::Matrix3d *hessian = nullptr) const override;
        bool coversManyObstacles() const override { return true; }

        /** \brief The grid spacing (the measured interpolation error is below a fifth of it, tests/test_meshes). */
        double errorBound() const override { return grid_.spacing; }

        /** \brief The grid. */
        const RegularGrid &grid() const { return interpolation_.grid(); }

        /** \brief The signed distances at the nodes (before interpolation). */
        const Eigen::VectorXd &nodeDistances() const { return interpolation_.values(); }

        /** \brief The bytes the grid's values and spline coefficients take. */
        std::size_t memoryBytes() const { return interpolation_.memoryBytes(); }

        /** \brief The height of the 2D slice (unused in 3D). */
        double sliceHeight() const { return sliceHeight_; }

        /** \brief Wall-clock seconds the constructor took. */
        double buildSeconds() const { return buildSeconds_; }

        /** \brief Point–triangle distances the constructor evaluated. */
        std::size_t triangleDistanceEvaluations() const { return evaluations_; }

        /** \brief The exact unsigned distance from \e p to \e mesh by brute force over its triangles. */
        static double exactDistance(const TriangleMesh &mesh, const Eigen::Vector3d &p);

    private:
        /** \brief The grid of the interpolation, built first. */
        RegularGrid grid_;

        /** \brief Height of the 2D slice. */
        double sliceHeight_;

        /** \brief Statistics; the start time is set by nodeValues(), which runs first. */
        std::chrono::steady_clock::time_point started_;
        double buildSeconds_{0.0};
        std::size_t evaluations_{0};

        /** \brief The spline through the node distances. */
        GridInterpolation interpolation_;

        /** \brief The node distances (signed) of \e mesh on grid_: the constructor's work. */
        Eigen::VectorXd nodeValues(const TriangleMesh &mesh, int band);

        /** \brief The unsigned distance of every node and the triangle it was measured to (-1: none yet). */
        struct Closest
        {
            std::vector<double> distance;
            std::vector<int> triangle;
        };

        /** \brief Node (i, j, k)'s position, at the slice height in 2D. */
        Eigen::Vector3d nodePosition(int i, int j, int k) const;

        /** \brief Measures node \e n at \e p to triangle \e t of \e mesh, keeping it when nearer. */
        void tryTriangle(const TriangleMesh &mesh, std::size_t n, const Eigen::Vector3d &p, int t, Closest &closest);

        /** \brief Step 1: exact distances to every triangle at the nodes within \e band cells of it. */
        void measureBand(const TriangleMesh &mesh, int band, Closest &closest);

        /** \brief Step 2: fast sweeping of the closest triangle, two rounds over every sweep direction. */
        void sweepClosest(const TriangleMesh &mesh, Closest &closest);

        /** \brief Step 3: the distances signed by the winding number along a ray parallel to x through every row. */
        Eigen::VectorXd signedByWinding(const TriangleMesh &mesh, const Closest &closest) const;
    };
}  // namespace ompl_ip

#endif
