#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/SpaceInformation.h>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>

#include <cmath>
#include <limits>

struct ompl_ip::FclStateValidityChecker::Impl
{
    /** \brief One collision object per obstacle box, registered in the broad phase. */
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;

    /** \brief Broad phase over the obstacles. */
    fcl::DynamicAABBTreeCollisionManagerd manager;

    /** \brief One sphere per keypoint, inflated by the safety margin, for validity. */
    std::vector<std::shared_ptr<fcl::Sphered>> inflatedSpheres;

    /** \brief One sphere per keypoint with its true radius, for clearance. */
    std::vector<std::shared_ptr<fcl::Sphered>> trueSpheres;

    /** \brief A collision object for keypoint \e k of \e spheres at the robot pose \e pose. */
    static fcl::CollisionObjectd sphereAt(const std::vector<std::shared_ptr<fcl::Sphered>> &spheres,
                                          const Eigen::Isometry3d &pose, const Keypoint &k, std::size_t index)
    {
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.translation() = pose * k.position;
        return fcl::CollisionObjectd(spheres[index], tf);
    }

    /** \brief Whether any of \e spheres at \e pose collides with an obstacle. */
    bool collides(const std::vector<std::shared_ptr<fcl::Sphered>> &spheres, const Eigen::Isometry3d &pose,
                  const std::vector<Keypoint> &keypoints)
    {
        for (std::size_t i = 0; i < keypoints.size(); ++i)
        {
            fcl::CollisionObjectd sphere = sphereAt(spheres, pose, keypoints[i], i);
            fcl::DefaultCollisionData<double> data;
            manager.collide(&sphere, &data, fcl::DefaultCollisionFunction);
            if (data.result.isCollision())
                return true;
        }
        return false;
    }
};

ompl_ip::FclStateValidityChecker::FclStateValidityChecker(const ompl::base::SpaceInformationPtr &si, ScenePtr scene,
                                                          double safetyMargin)
    : ompl::base::StateValidityChecker(si),
      scene_(std::move(scene)),
      safetyMargin_(safetyMargin),
      impl_(std::make_unique<Impl>())
{
    OMPL_IP_REQUIRE(safetyMargin >= 0.0 && std::isfinite(safetyMargin), "The safety margin must be >= 0");
    specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;

    // Planar boxes are extruded along z well beyond anything a sphere at z = 0 can reach.
    const double extrusion =
        2.0 * ((scene_->upperBound() - scene_->lowerBound()).norm() + scene_->robot().boundingRadius() + 1.0);
    std::vector<fcl::CollisionObjectd *> objects;
    for (const OrientedBox &box : scene_->obstacles())
    {
        Eigen::Vector3d sides = box.extents;
        if (box.dimension == 2)
            sides.z() = extrusion;
        auto shape = std::make_shared<fcl::Boxd>(sides);
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.linear() = box.rotation;
        tf.translation() = box.center;
        impl_->obstacles.push_back(std::make_unique<fcl::CollisionObjectd>(shape, tf));
        objects.push_back(impl_->obstacles.back().get());
    }
    impl_->manager.registerObjects(objects);
    impl_->manager.setup();
    for (const Keypoint &k : scene_->robot().keypoints())
    {
        impl_->inflatedSpheres.push_back(std::make_shared<fcl::Sphered>(k.radius + safetyMargin_));
        impl_->trueSpheres.push_back(std::make_shared<fcl::Sphered>(k.radius));
    }
}

ompl_ip::FclStateValidityChecker::~FclStateValidityChecker() = default;

bool ompl_ip::FclStateValidityChecker::isValid(const ompl::base::State *state) const
{
    return si_->satisfiesBounds(state) && !inCollision(rigid_body::stateToPose(state, scene_->dimension()));
}

double ompl_ip::FclStateValidityChecker::clearance(const ompl::base::State *state) const
{
    return poseClearance(rigid_body::stateToPose(state, scene_->dimension()));
}

bool ompl_ip::FclStateValidityChecker::inCollision(const Eigen::Isometry3d &pose) const
{
    return !impl_->obstacles.empty() && impl_->collides(impl_->inflatedSpheres, pose, scene_->robot().keypoints());
}

double ompl_ip::FclStateValidityChecker::poseClearance(const Eigen::Isometry3d &pose) const
{
    if (impl_->obstacles.empty())
        return std::numeric_limits<double>::infinity();
    const auto &keypoints = scene_->robot().keypoints();
    // Separated spheres get FCL's exact unsigned distance; only penetration needs its signed distance.
    const bool colliding = impl_->collides(impl_->trueSpheres, pose, keypoints);
    double clearance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < keypoints.size(); ++i)
    {
        fcl::CollisionObjectd sphere = Impl::sphereAt(impl_->trueSpheres, pose, keypoints[i], i);
        fcl::DefaultDistanceData<double> data;  // a fresh result per query
        data.request.enable_signed_distance = colliding;
        impl_->manager.distance(&sphere, &data, fcl::DefaultDistanceFunction);
        clearance = std::min(clearance, data.result.min_distance);
    }
    return clearance;
}
