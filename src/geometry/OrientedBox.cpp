#include "ompl_ip/geometry/OrientedBox.h"

ompl_ip::OrientedBox ompl_ip::OrientedBox::planar(double cx, double cy, double sx, double sy, double yaw)
{
    OrientedBox box;
    box.dimension = 2;
    box.center = Eigen::Vector3d(cx, cy, 0.0);
    box.extents = Eigen::Vector3d(sx, sy, 1.0);
    box.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return box;
}

ompl_ip::OrientedBox ompl_ip::OrientedBox::spatial(const Eigen::Vector3d &c, const Eigen::Vector3d &s, double roll,
                                                   double pitch, double yaw)
{
    OrientedBox box;
    box.dimension = 3;
    box.center = c;
    box.extents = s;
    box.rotation =
        (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    return box;
}
