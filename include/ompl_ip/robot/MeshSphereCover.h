#ifndef OMPL_IP_ROBOT_MESH_SPHERE_COVER_
#define OMPL_IP_ROBOT_MESH_SPHERE_COVER_

#include "ompl_ip/geometry/TriangleMesh.h"
#include "ompl_ip/robot/KeypointRobot.h"

namespace ompl_ip
{
    /** \brief The keypoint robot of a mesh robot: \e count spheres whose union contains every triangle of
        \e mesh (body frame), so that clearance of the spheres implies clearance of the mesh (DESIGN.md §3).

        For a planar robot (\e dimension 2) the mesh is projected onto z = 0 and the spheres are discs in that
        plane, covering the projection (the robot's footprint).

        The guarantee is exact, not sampled: the triangles are split (at edge midpoints) into pieces no longer
        than a fraction of the mesh's size, and every piece belongs to one sphere that contains its three
        corners, hence (a ball is convex) the whole piece. The spheres are chosen to be small: k-means on the
        pieces' centroids from a farthest-point start, then rounds that assign each piece to the sphere whose
        centre needs the smallest radius to hold it and re-centre each sphere on the box of its corners, keeping
        the round with the smallest sum of radii; each radius is its farthest corner. The end effector is the sphere
       nearest the body origin (the centred robot's centre).

        Throws ompl::Exception for an empty mesh, a count of 0 or a dimension other than 2 or 3. */
    KeypointRobot coverMeshWithSpheres(const TriangleMesh &mesh, unsigned int dimension, unsigned int count);
}  // namespace ompl_ip

#endif
