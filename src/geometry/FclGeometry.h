#ifndef OMPL_IP_SRC_GEOMETRY_FCL_GEOMETRY_
#define OMPL_IP_SRC_GEOMETRY_FCL_GEOMETRY_

// Private to the library: a scene's geometry as FCL sees it, shared by the validity checker and the mesh clearance.

#include "ompl_ip/geometry/Scene.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <vector>

namespace ompl_ip
{
    namespace fcl_geometry
    {
        /** \brief FCL's BVH of OBBRSS volumes, what OMPL.app builds of its meshes. */
        using BvhModel = fcl::BVHModel<fcl::OBBRSSd>;

        /** \brief The BVH of \e mesh. */
        std::shared_ptr<BvhModel> bvhModel(const TriangleMesh &mesh);

        /** \brief An obstacle: its geometry, where it is, and its world-frame box. */
        struct Obstacle
        {
            std::shared_ptr<fcl::CollisionGeometryd> geometry;
            fcl::Transform3d transform;
            Eigen::AlignedBox3d box;

            /** \brief Whether a ball of \e radius at \e centre reaches the obstacle's box. */
            bool reachedBy(const Eigen::Vector3d &centre, double radius) const
            {
                return box.squaredExteriorDistance(centre) <= radius * radius;
            }
        };

        /** \brief The obstacles of \e scene: its boxes (planar ones extruded along z far beyond anything at z = 0
            can reach, which gives exactly the planar answer), then its world mesh. */
        std::vector<Obstacle> obstacles(const Scene &scene);

        /** \brief The FCL transform of \e pose. */
        fcl::Transform3d transformOf(const Eigen::Isometry3d &pose);

        /** \brief The FCL transform of a translation by \e p. */
        fcl::Transform3d translationOf(const Eigen::Vector3d &p);
    }  // namespace fcl_geometry
}  // namespace ompl_ip

#endif
