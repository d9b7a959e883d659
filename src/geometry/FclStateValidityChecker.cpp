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

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>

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

    /** \brief The triangles of \e mesh grouped by connected part (triangles sharing a vertex index). */
    std::vector<std::vector<std::size_t>> connectedParts(const ompl_ip::TriangleMesh &mesh)
    {
        std::vector<std::size_t> parent(mesh.vertices.size());
        for (std::size_t v = 0; v < parent.size(); ++v)
            parent[v] = v;
        auto root = [&](std::size_t v)
        {
            while (parent[v] != v)
                v = parent[v] = parent[parent[v]];
            return v;
        };
        for (const Eigen::Vector3i &t : mesh.triangles)
            for (int c = 1; c < 3; ++c)
                parent[root(static_cast<std::size_t>(t[c]))] = root(static_cast<std::size_t>(t[0]));
        std::map<std::size_t, std::vector<std::size_t>> parts;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            parts[root(static_cast<std::size_t>(mesh.triangles[t][0]))].push_back(t);
        std::vector<std::vector<std::size_t>> result;
        for (auto &part : parts)
            result.push_back(std::move(part.second));
        return result;
    }

    /** \brief Whether every triangle of \e mesh that enters the open z range (low, high) (or crosses z = low
        when low == high) is vertical and spans [low, high]: the mesh is a prism over that range. */
    bool isPrismOver(const ompl_ip::TriangleMesh &mesh, double low, double high)
    {
        const double tolerance = 1e-9 * std::max(1.0, mesh.bounds().diagonal().norm());
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        {
            const Eigen::Vector3d &a = mesh.corner(t, 0), &b = mesh.corner(t, 1), &c = mesh.corner(t, 2);
            const double zmin = std::min({a.z(), b.z(), c.z()}), zmax = std::max({a.z(), b.z(), c.z()});
            const bool enters = low < high ? (zmax > low + tolerance && zmin < high - tolerance)
                                           : (zmax > low + tolerance && zmin < low - tolerance);
            if (!enters)
                continue;
            const Eigen::Vector3d normal = (b - a).cross(c - a);
            if (std::abs(normal.z()) > 1e-9 * normal.norm() || zmin > low + tolerance || zmax < high - tolerance)
                return false;
        }
        return true;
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

    /** \brief Serializes the construction of collision objects: FCL's CollisionObject constructor rewrites
        its shared geometry's local AABB (computeLocalAABB()), which must not race with another thread's. */
    mutable std::mutex construction;

    /** \brief A collision object of the shared \e geometry at \e tf. */
    fcl::CollisionObjectd objectAt(const std::shared_ptr<fcl::CollisionGeometryd> &geometry,
                                   const fcl::Transform3d &tf) const
    {
        std::lock_guard<std::mutex> lock(construction);
        return fcl::CollisionObjectd(geometry, tf);
    }

    /** \brief A collision object for keypoint \e k of \e spheres at the robot pose \e pose. */
    fcl::CollisionObjectd sphereAt(const std::vector<std::shared_ptr<fcl::Sphered>> &spheres,
                                   const Eigen::Isometry3d &pose, const Keypoint &k, std::size_t index) const
    {
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.translation() = pose * k.position;
        return objectAt(spheres[index], tf);
    }

    /** \brief One triangle corner of every connected part of the robot mesh (body frame). */
    std::vector<Eigen::Vector3d> robotPartCorners;

    /** \brief A connected part of the world mesh: one of its triangle corners and a sphere around it. */
    struct WorldPart
    {
        Eigen::Vector3d corner, centre;
        double radius;
    };
    std::vector<WorldPart> worldParts;

    /** \brief The farthest robot mesh vertex from the body origin. */
    double robotReach{0.0};

    /** \brief Whether the world's distance field describes the world wherever the robot can be: always in 3D;
        in 2D when the world is a prism over the robot's height (every triangle that enters the robot's z range
        is vertical and spans it), so that the slice is the world at every height the robot occupies. */
    bool fieldDescribesTheWorld{true};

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
        if (fieldDescribesTheWorld)
        {
            const double value = meshes.worldDistance->compute(p);
            if (std::abs(value) > meshes.worldDistance->errorBound())
                return value < 0.0;
        }
        return std::abs(ompl_ip::windingNumber(*meshes.world, p)) > 0.5;
    }

    /** \brief Whether, without any surface contact, the robot mesh at \e pose is inside the world or holds a
        part of the world inside it: each connected part of either is then wholly on one side, so one corner of
        each part tells (world parts only where they can reach the robot). */
    bool meshContained(const Eigen::Isometry3d &pose) const
    {
        for (const Eigen::Vector3d &corner : robotPartCorners)
            if (insideWorld(pose * corner))
                return true;
        const ompl_ip::TriangleMesh &robot = *scene->meshes().robot;
        const Eigen::Isometry3d toBody = pose.inverse();
        for (const WorldPart &part : worldParts)
            if ((part.centre - pose.translation()).norm() <= part.radius + robotReach &&
                std::abs(ompl_ip::windingNumber(robot, toBody * part.corner)) > 0.5)
                return true;
        return false;
    }

    /** \brief Whether the robot mesh at \e pose is closer than \e margin to an obstacle (touching when 0). */
    bool meshCollides(const Eigen::Isometry3d &pose, double margin)
    {
        fcl::CollisionObjectd robot = objectAt(robotMesh, transformOf(pose));
        fcl::DefaultCollisionData<double> data;
        manager.collide(&robot, &data, fcl::DefaultCollisionFunction);
        if (data.result.isCollision() || meshContained(pose))
            return true;
        if (margin <= 0.0)
            return false;
        // The spheres contain the mesh: where their clearance on the distance fields exceeds the margin by the
        // fields' error bound, the mesh keeps the margin too, without FCL's (ten times slower) distance query.
        if (fieldDescribesTheWorld && scene->keypointClearance(pose) > margin + distanceErrorBound)
            return false;
        return meshDistance(pose) < margin;
    }

    /** \brief The distance from the robot mesh at \e pose to the nearest obstacle (0 when they touch or it is
        inside). */
    double meshDistance(const Eigen::Isometry3d &pose)
    {
        if (meshContained(pose))
            return 0.0;
        fcl::CollisionObjectd robot = objectAt(robotMesh, transformOf(pose));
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
    {
        impl_->robotMesh = bvhModel(*robot);
        for (const std::vector<std::size_t> &part : connectedParts(*robot))
            impl_->robotPartCorners.push_back(robot->corner(part.front(), 0));
        impl_->robotReach = scene_->checkedLeverArm();
        if (const TriangleMeshPtr &world = scene_->meshes().world)
            for (const std::vector<std::size_t> &part : connectedParts(*world))
            {
                Eigen::AlignedBox3d box;
                for (std::size_t t : part)
                    for (int c = 0; c < 3; ++c)
                        box.extend(world->corner(t, c));
                impl_->worldParts.push_back(
                    {world->corner(part.front(), 0), box.center(), 0.5 * box.diagonal().norm()});
            }
    }
    if (scene_->dimension() == 2 && scene_->meshes().world)
    {
        double low = 0.0, high = 0.0;
        if (scene_->meshes().robot)
        {
            low = scene_->meshes().robot->bounds().min().z();
            high = scene_->meshes().robot->bounds().max().z();
        }
        impl_->fieldDescribesTheWorld = isPrismOver(*scene_->meshes().world, low, high);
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
        fcl::CollisionObjectd sphere = impl_->sphereAt(impl_->trueSpheres, pose, keypoints[i], i);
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
