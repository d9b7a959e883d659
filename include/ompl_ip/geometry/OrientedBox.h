#ifndef OMPL_IP_GEOMETRY_ORIENTED_BOX_
#define OMPL_IP_GEOMETRY_ORIENTED_BOX_

#include <Eigen/Geometry>

namespace ompl_ip
{
    /** \brief An oriented box obstacle in a planar (2D) or spatial (3D) workspace.

        Extents are full side lengths, as in the problem files and in FCL's fcl::Box. A planar box lives in the
        plane z = 0 and may only turn about z; its z components are ignored by every 2D computation. */
    struct OrientedBox
    {
        /** \brief The dimension of the workspace the box lives in: 2 or 3. */
        unsigned int dimension{3};

        /** \brief The centre of the box in the world frame. */
        Eigen::Vector3d center{Eigen::Vector3d::Zero()};

        /** \brief Full side lengths along the box's own axes (z unused for planar boxes). */
        Eigen::Vector3d extents{Eigen::Vector3d::Ones()};

        /** \brief World-from-box rotation (a rotation about z for planar boxes). */
        Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};

        /** \brief A planar box centred at (\e cx, \e cy) with side lengths \e sx, \e sy, turned by \e yaw. */
        static OrientedBox planar(double cx, double cy, double sx, double sy, double yaw = 0.0);

        /** \brief A spatial box with centre \e c, side lengths \e s and orientation given by roll, pitch, yaw
            (fixed axes x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll)). */
        static OrientedBox spatial(const Eigen::Vector3d &c, const Eigen::Vector3d &s, double roll = 0.0,
                                   double pitch = 0.0, double yaw = 0.0);

        /** \brief Half side lengths. */
        Eigen::Vector3d halfExtents() const { return 0.5 * extents; }
    };
}  // namespace ompl_ip

#endif
