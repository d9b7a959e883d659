#ifndef OMPL_IP_TESTS_FCL_REFERENCE_
#define OMPL_IP_TESTS_FCL_REFERENCE_

#include "ompl_ip/geometry/OrientedBox.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/distance.h>

namespace ompl_ip::test
{
    /** \brief FCL's distance (independent GJK, to \e tolerance) between \e shape at \e pose and \e box (a planar
        box extruded far along z): the reference the exact distances are checked against. */
    inline double fclDistanceToBox(const OrientedBox &box, const fcl::CollisionGeometryd &shape,
                                   const fcl::Transform3d &pose, double tolerance = 1e-6)
    {
        Eigen::Vector3d sides = box.extents;
        if (box.dimension == 2)
            sides.z() = 100.0;
        const fcl::Boxd boxShape(sides);
        fcl::Transform3d boxPose = fcl::Transform3d::Identity();
        boxPose.linear() = box.rotation;
        boxPose.translation() = box.center;
        fcl::DistanceRequestd request;
        request.gjk_solver_type = fcl::GST_INDEP;
        request.distance_tolerance = tolerance;
        fcl::DistanceResultd result;
        fcl::distance(&boxShape, boxPose, &shape, pose, request, result);
        return result.min_distance;
    }
}  // namespace ompl_ip::test

#endif
