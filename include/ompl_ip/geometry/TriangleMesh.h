#ifndef OMPL_IP_GEOMETRY_TRIANGLE_MESH_
#define OMPL_IP_GEOMETRY_TRIANGLE_MESH_

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace ompl_ip
{
    /** \brief An indexed triangle mesh in one frame (the world's, or the robot's body frame): what OMPL.app
        makes of a mesh file, and what FCL's BVH models, the sphere cover and the signed distance grid are built
        from. */
    struct TriangleMesh
    {
        /** \brief The vertices. */
        std::vector<Eigen::Vector3d> vertices;

        /** \brief Three vertex indices per triangle. */
        std::vector<Eigen::Vector3i> triangles;

        /** \brief Where the mesh came from (a file name), for messages. */
        std::string source;

        /** \brief True without triangles. */
        bool empty() const { return triangles.empty(); }

        /** \brief The axis-aligned bounding box of the vertices that triangles use (empty box when empty()). */
        Eigen::AlignedBox3d bounds() const;

        /** \brief Corner \e c (0, 1, 2) of triangle \e t. */
        const Eigen::Vector3d &corner(std::size_t t, int c) const { return vertices[triangles[t][c]]; }

        /** \brief Move every vertex by \e offset. */
        void translate(const Eigen::Vector3d &offset);

        /** \brief Append \e other's triangles (its vertices moved by \e transform). */
        void append(const TriangleMesh &other, const Eigen::Isometry3d &transform = Eigen::Isometry3d::Identity());

        /** \brief A closed box of full extents \e extents at \e pose (12 triangles, normals outward). */
        static TriangleMesh box(const Eigen::Vector3d &extents,
                                const Eigen::Isometry3d &pose = Eigen::Isometry3d::Identity());
    };

    /** \brief Shared pointer to an immutable mesh. */
    using TriangleMeshPtr = std::shared_ptr<const TriangleMesh>;

    /** \brief The generalized winding number of \e mesh at \e p (the sum of the triangles' signed solid angles
        over 4 pi, van Oosterom and Strackee's formula): about 1 inside a closed mesh with outward normals (-1 with
        inward ones, n inside n overlapping parts), 0 outside, robust to small gaps. O(triangles). */
    double windingNumber(const TriangleMesh &mesh, const Eigen::Vector3d &p);

    /** \brief The point of triangle (a, b, c) closest to \e p (Ericson, Real-Time Collision Detection, 5.1.5:
        Voronoi regions of the vertices, edges and face). Degenerate triangles (coincident corners, collinear
        ones, slivers whose corner angle has a sine below 1e-5) are taken as their three edges, within 1e-5 of
        their size of the exact answer, with no division by a vanishing area. */
    Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                           const Eigen::Vector3d &c);
}  // namespace ompl_ip

#endif
