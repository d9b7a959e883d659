#include "ompl_ip/geometry/MeshClearance.h"
#include "FclGeometry.h"
#include "ompl_ip/util/Exception.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <limits>

struct ompl_ip::MeshClearance::Impl
{
    std::vector<fcl_geometry::Obstacle> obstacles;
    std::shared_ptr<fcl_geometry::BvhModel> robot;
    double reach{0.0};  //!< the farthest robot vertex from the body origin
};

ompl_ip::MeshClearance::MeshClearance(ScenePtr scene) : scene_(std::move(scene)), impl_(std::make_unique<Impl>())
{
    OMPL_IP_REQUIRE(scene_ && scene_->meshes().robot, "MeshClearance needs a scene with a robot mesh");
    impl_->obstacles = fcl_geometry::obstacles(*scene_);
    impl_->robot = fcl_geometry::bvhModel(*scene_->meshes().robot);
    impl_->reach = scene_->checkedLeverArm();
}

ompl_ip::MeshClearance::~MeshClearance() = default;

ompl_ip::ClearanceWitness ompl_ip::MeshClearance::compute(const Eigen::Isometry3d &pose) const
{
    ClearanceWitness witness;
    witness.distance = std::numeric_limits<double>::infinity();
    const fcl::Transform3d tf = fcl_geometry::transformOf(pose);
    const Eigen::Isometry3d toBody = pose.inverse();
    const fcl_geometry::Obstacle *touching = nullptr;
    for (const fcl_geometry::Obstacle &o : impl_->obstacles)
    {
        // An obstacle whose box is farther than the best gap plus the robot's reach cannot be nearer.
        if (std::sqrt(o.box.squaredExteriorDistance(pose.translation())) - impl_->reach >= witness.distance)
            continue;
        fcl::DistanceRequestd request(true);  // with the nearest points (world frame)
        fcl::DistanceResultd result;
        fcl::distance(impl_->robot.get(), tf, o.geometry.get(), o.transform, request, result);
        if (result.min_distance >= witness.distance)
            continue;
        witness.distance = std::max(0.0, result.min_distance);
        const Eigen::Vector3d onRobot = result.nearest_points[0], onObstacle = result.nearest_points[1];
        witness.bodyPoint = toBody * onRobot;
        const Eigen::Vector3d gap = onRobot - onObstacle;
        witness.normal = gap.norm() > 0.0 ? Eigen::Vector3d(gap.normalized()) : Eigen::Vector3d::Zero();
        if (witness.distance <= 0.0)
        {
            touching = &o;
            break;
        }
    }
    if (!touching)
        return witness;

    // Intersecting: the deepest contact of the colliding triangle pairs.
    fcl::CollisionRequestd request(1000, true);
    fcl::CollisionResultd result;
    witness.distance = 0.0;
    witness.normal.setZero();
    for (const fcl_geometry::Obstacle &o : impl_->obstacles)
    {
        if (!o.reachedBy(pose.translation(), impl_->reach))
            continue;
        result.clear();
        fcl::collide(impl_->robot.get(), tf, o.geometry.get(), o.transform, request, result);
        for (std::size_t c = 0; c < result.numContacts(); ++c)
        {
            const fcl::Contactd &contact = result.getContact(c);
            if (-contact.penetration_depth < witness.distance || witness.normal.isZero())
            {
                witness.distance = -contact.penetration_depth;
                witness.bodyPoint = toBody * contact.pos;
                // FCL's contact normal points from the first object (the robot) into the second.
                witness.normal = -contact.normal.normalized();
            }
        }
    }
    return witness;
}
