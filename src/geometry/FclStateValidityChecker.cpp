#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/SpaceInformation.h>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_object.h>

#include <cmath>
#include <limits>

namespace
{
    /** \brief FCL's BVH model (OBBRSS bounding volumes) of \e mesh. */
    std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvhModel(const ompl_ip::TriangleMesh &mesh)
    {
        auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
        std::vector<fcl::Triangle> triangles;
        triangles.reserve(mesh.triangles.size());
        for (const Eigen::Vector3i &t : mesh.triangles)
            triangles.emplace_back(t[0], t[1], t[2]);
        model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
        model->addSubModel(vertices, triangles);
        model->endModel();
        model->computeLocalAABB();
        return model;
    }

    fcl::Transform3d transformOf(const Eigen::Isometry3d &pose)
    {
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.linear() = pose.linear();
        tf.translation() = pose.translation();
        return tf;
    }
}  // namespace

struct ompl_ip::FclStateValidityChecker::Impl
{
    /** \brief The robot mesh (null for a sphere robot). */
    std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> robotMesh;

    /** \brief One collision object per obstacle box and one for the world mesh, in the broad phase. */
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

    /** \brief The scene. */
    ompl_ip::ScenePtr scene;

    /** \brief The largest error bound of the scene's distance fields. */
    double distanceErrorBound{0.0};

    /** \brief Whether \e p is inside the world mesh. FCL sees meshes as surfaces, so a robot wholly inside a
        wall touches no triangle; this closes that gap: the distance grid's sign where it is certain, else the
        exact winding number. */
    bool insideWorld(const Eigen::Vector3d &p) const
    {
        const ompl_ip::SceneMeshes &meshes = scene->meshes();
        if (!meshes.world)
            return false;
        const double value = meshes.worldDistance->compute(p);
        if (std::abs(value) > meshes.worldDistance->errorBound())
            return value < 0.0;
        return std::abs(ompl_ip::windingNumber(*meshes.world, p)) > 0.5;
    }

    /** \brief Whether the robot mesh at \e pose is closer than \e margin to an obstacle (touching when 0). */
    bool meshCollides(const Eigen::Isometry3d &pose, double margin)
    {
        fcl::CollisionObjectd robot(robotMesh, transformOf(pose));
        fcl::DefaultCollisionData<double> data;
        manager.collide(&robot, &data, fcl::DefaultCollisionFunction);
        if (data.result.isCollision())
            return true;
        // No surface meets: the robot is wholly outside or wholly inside (one vertex tells, the robot being one
        // connected body).
        if (insideWorld(pose * scene->meshes().robot->vertices.front()))
            return true;
        if (margin <= 0.0)
            return false;
        // The spheres contain the mesh: where their clearance on the distance fields exceeds the margin by the
        // fields' error bound, the mesh keeps the margin too, without FCL's (ten times slower) distance query.
        if (scene->keypointClearance(pose) > margin + distanceErrorBound)
            return false;
        return meshDistance(pose) < margin;
    }

    /** \brief The distance from the robot mesh at \e pose to the nearest obstacle (0 when they touch or it is
        inside). */
    double meshDistance(const Eigen::Isometry3d &pose)
    {
        if (insideWorld(pose * scene->meshes().robot->vertices.front()))
            return 0.0;
        fcl::CollisionObjectd robot(robotMesh, transformOf(pose));
        fcl::DefaultDistanceData<double> data;
        manager.distance(&robot, &data, fcl::DefaultDistanceFunction);
        return std::max(0.0, data.result.min_distance);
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
            if (data.result.isCollision() || insideWorld(pose * keypoints[i].position))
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
    impl_->scene = scene_;
    for (const SignedDistanceFieldPtr &field : scene_->obstacleDistances())
        impl_->distanceErrorBound = std::max(impl_->distanceErrorBound, field->errorBound());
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
    if (const TriangleMeshPtr &world = scene_->meshes().world)
    {
        impl_->obstacles.push_back(std::make_unique<fcl::CollisionObjectd>(bvhModel(*world)));
        impl_->obstacles.back()->computeAABB();
        objects.push_back(impl_->obstacles.back().get());
    }
    if (const TriangleMeshPtr &robot = scene_->meshes().robot)
        impl_->robotMesh = bvhModel(*robot);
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
    if (impl_->obstacles.empty())
        return false;
    if (impl_->robotMesh)
        return impl_->meshCollides(pose, safetyMargin_);
    return impl_->collides(impl_->inflatedSpheres, pose, scene_->robot().keypoints());
}

double ompl_ip::FclStateValidityChecker::poseClearance(const Eigen::Isometry3d &pose) const
{
    if (impl_->obstacles.empty())
        return std::numeric_limits<double>::infinity();
    if (impl_->robotMesh)
        return impl_->meshDistance(pose);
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
        const Eigen::Vector3d centre = pose * keypoints[i].position;
        if (colliding && impl_->insideWorld(centre))
            clearance = std::min(clearance, scene_->meshes().worldDistance->compute(centre) - keypoints[i].radius);
    }
    return clearance;
}

double ompl_ip::FclStateValidityChecker::firstContact(const Eigen::Isometry3d &from, const Eigen::Isometry3d &to,
                                                      double limit) const
{
    if (impl_->obstacles.empty())
        return -1.0;
    // Conservative advancement on FCL's distance queries: no point of the robot moves faster (per unit of t)
    // than |translation change| + lever x rotation angle, so after a clearance d it is safe to advance by d / speed.
    // (FCL 0.7's own continuousCollide misses contacts of meshes and crashes on sphere-mesh pairs.)
    const double lever = scene_->checkedLeverArm();
    const Eigen::Quaterniond qa(from.linear()), qb(to.linear());
    const double speed = (to.translation() - from.translation()).norm() + lever * qa.angularDistance(qb);
    const double tolerance = 1e-4 * std::max(lever, 1e-3);
    double t = 0.0;
    for (int iteration = 0; iteration < 10000; ++iteration)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = qa.slerp(t, qb).toRotationMatrix();
        pose.translation() = (1.0 - t) * from.translation() + t * to.translation();
        const double clearance = poseClearance(pose) - limit;
        if (clearance <= tolerance)
            return t;
        if (speed <= 0.0)
            return -1.0;
        t += (clearance - 0.5 * tolerance) / speed;
        if (t > 1.0)
            return -1.0;
    }
    return t;  // too many steps grazing an obstacle: reported as a contact
}
