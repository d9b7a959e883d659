#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "FclGeometry.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/SpaceInformation.h>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace
{
    using ompl_ip::fcl_geometry::transformOf;
    using ompl_ip::fcl_geometry::translationOf;

    /** \brief The triangles of \e mesh grouped by connected part: triangles sharing a corner position (not only
        a vertex index: assimp keeps a vertex per face where normals differ, so a box's faces share no index). */
    std::vector<std::vector<std::size_t>> connectedParts(const ompl_ip::TriangleMesh &mesh)
    {
        // One representative vertex per distinct position.
        std::map<std::array<double, 3>, std::size_t> byPosition;
        std::vector<std::size_t> parent(mesh.vertices.size());
        for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
        {
            const Eigen::Vector3d &p = mesh.vertices[v];
            parent[v] = byPosition.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, v).first->second;
        }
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

    /** \brief Whether FCL finds a contact between \e a at \e ta and \e b at \e tb. */
    bool touch(const fcl::CollisionGeometryd *a, const fcl::Transform3d &ta, const fcl::CollisionGeometryd *b,
               const fcl::Transform3d &tb)
    {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        return fcl::collide(a, ta, b, tb, request, result) > 0;
    }

    /** \brief FCL's distance between \e a at \e ta and \e b at \e tb (signed for shapes when asked). */
    double separation(const fcl::CollisionGeometryd *a, const fcl::Transform3d &ta, const fcl::CollisionGeometryd *b,
                      const fcl::Transform3d &tb, bool signedDistance = false)
    {
        fcl::DistanceRequestd request;
        request.enable_signed_distance = signedDistance;
        fcl::DistanceResultd result;  // a fresh result per query
        fcl::distance(a, ta, b, tb, request, result);
        return result.min_distance;
    }
}  // namespace

struct ompl_ip::FclStateValidityChecker::Impl
{
    /** \brief The boxes, then the world mesh. */
    std::vector<fcl_geometry::Obstacle> obstacles;

    /** \brief The robot mesh (null for a sphere robot). */
    std::shared_ptr<fcl_geometry::BvhModel> robotMesh;

    /** \brief One sphere per keypoint, inflated by the safety margin, for validity. */
    std::vector<std::shared_ptr<fcl::Sphered>> inflatedSpheres;

    /** \brief One sphere per keypoint with its true radius, for clearance. */
    std::vector<std::shared_ptr<fcl::Sphered>> trueSpheres;

    /** \brief The farthest robot mesh vertex from the body origin. */
    double robotReach{0.0};

    /** \brief The scene. */
    ompl_ip::ScenePtr scene;

    /** \brief Whether the world's distance field describes the world wherever the robot can be: always in 3D;
        in 2D when the world is a prism over the robot's height (every triangle that enters the robot's z range
        is vertical and spans it), so that the slice is the world at every height the robot occupies. */
    bool fieldDescribesTheWorld{true};

    // Containment (built only when asked for).

    /** \brief One triangle corner of every connected part of the robot mesh (body frame). */
    std::vector<Eigen::Vector3d> robotPartCorners;

    /** \brief One corner of every connected world part small enough to fit inside the robot. */
    std::vector<Eigen::Vector3d> smallWorldPartCorners;

    /** \brief The bounding spheres of those parts, in a broad phase (their user data is the part's index). */
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> smallWorldPartObjects;
    fcl::DynamicAABBTreeCollisionManagerd smallWorldParts;

    /** \brief Whether the robot mesh at \e pose touches an obstacle. */
    bool meshTouches(const Eigen::Isometry3d &pose) const
    {
        const fcl::Transform3d tf = transformOf(pose);
        for (const fcl_geometry::Obstacle &o : obstacles)
            if (o.reachedBy(pose.translation(), robotReach) &&
                touch(robotMesh.get(), tf, o.geometry.get(), o.transform))
                return true;
        return false;
    }

    /** \brief The distance from the robot mesh at \e pose to the nearest obstacle (0 when they touch). */
    double meshDistance(const Eigen::Isometry3d &pose) const
    {
        const fcl::Transform3d tf = transformOf(pose);
        double best = std::numeric_limits<double>::infinity();
        for (const fcl_geometry::Obstacle &o : obstacles)
            if (std::sqrt(o.box.squaredExteriorDistance(pose.translation())) - robotReach < best)
                best = std::min(best, separation(robotMesh.get(), tf, o.geometry.get(), o.transform));
        return std::max(0.0, best);
    }

    /** \brief Whether any of \e spheres at \e pose touches an obstacle. */
    bool spheresTouch(const std::vector<std::shared_ptr<fcl::Sphered>> &spheres, const Eigen::Isometry3d &pose) const
    {
        const std::vector<Keypoint> &keypoints = scene->robot().keypoints();
        for (std::size_t i = 0; i < keypoints.size(); ++i)
        {
            const Eigen::Vector3d centre = pose * keypoints[i].position;
            const fcl::Transform3d tf = translationOf(centre);
            for (const fcl_geometry::Obstacle &o : obstacles)
                if (o.reachedBy(centre, spheres[i]->radius) &&
                    touch(spheres[i].get(), tf, o.geometry.get(), o.transform))
                    return true;
        }
        return false;
    }

    /** \brief Whether \e p is inside the world mesh: the distance field's sign where it is certain, else the
        exact winding number. */
    bool insideWorld(const Eigen::Vector3d &p) const
    {
        const ompl_ip::SceneMeshes &meshes = scene->meshes();
        if (!meshes.world)
            return false;
        if (fieldDescribesTheWorld)
        {
            const ompl_ip::SignedDistanceFieldPtr field = scene->worldDistance();
            const double value = field->compute(p);
            if (std::abs(value) > field->errorBound())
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
        if (smallWorldPartCorners.empty())
            return false;
        // The world parts whose bounding spheres meet the robot's.
        fcl::CollisionObjectd reach(std::make_shared<fcl::Sphered>(robotReach), translationOf(pose.translation()));
        std::vector<std::size_t> candidates;
        smallWorldParts.collide(&reach, &candidates,
                                [](fcl::CollisionObjectd *a, fcl::CollisionObjectd *b, void *data)
                                {
                                    auto *found = static_cast<std::vector<std::size_t> *>(data);
                                    for (fcl::CollisionObjectd *o : {a, b})
                                        if (o->getUserData())
                                            found->push_back(reinterpret_cast<std::size_t>(o->getUserData()) - 1);
                                    return false;
                                });
        const ompl_ip::TriangleMesh &robot = *scene->meshes().robot;
        const Eigen::Isometry3d toBody = pose.inverse();
        for (std::size_t part : candidates)
            if (std::abs(ompl_ip::windingNumber(robot, toBody * smallWorldPartCorners[part])) > 0.5)
                return true;
        return false;
    }
};

ompl_ip::FclStateValidityChecker::FclStateValidityChecker(const ompl::base::SpaceInformationPtr &si, ScenePtr scene,
                                                          double safetyMargin, bool containment)
    : ompl::base::StateValidityChecker(si),
      scene_(std::move(scene)),
      safetyMargin_(safetyMargin),
      containment_(containment),
      impl_(std::make_unique<Impl>())
{
    OMPL_IP_REQUIRE(scene_ != nullptr, "An FclStateValidityChecker needs a scene");
    OMPL_IP_REQUIRE(safetyMargin >= 0.0 && std::isfinite(safetyMargin), "The safety margin must be >= 0");
    impl_->scene = scene_;
    specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;

    impl_->obstacles = fcl_geometry::obstacles(*scene_);
    const TriangleMeshPtr &world = scene_->meshes().world;
    const TriangleMeshPtr &robot = scene_->meshes().robot;
    if (robot)
    {
        impl_->robotMesh = fcl_geometry::bvhModel(*robot);
        impl_->robotReach = scene_->checkedLeverArm();
    }
    if (scene_->dimension() == 2 && world)
    {
        double low = 0.0, high = 0.0;
        if (robot)
        {
            low = robot->bounds().min().z();
            high = robot->bounds().max().z();
        }
        impl_->fieldDescribesTheWorld = isPrismOver(*world, low, high);
    }
    for (const Keypoint &k : scene_->robot().keypoints())
    {
        impl_->inflatedSpheres.push_back(std::make_shared<fcl::Sphered>(k.radius + safetyMargin_));
        impl_->trueSpheres.push_back(std::make_shared<fcl::Sphered>(k.radius));
    }

    if (containment_ && world)
    {
        scene_->worldDistance();  // built now, not in the first check
        if (robot)
        {
            for (const std::vector<std::size_t> &part : connectedParts(*robot))
                impl_->robotPartCorners.push_back(robot->corner(part.front(), 0));
            std::vector<fcl::CollisionObjectd *> objects;
            for (const std::vector<std::size_t> &part : connectedParts(*world))
            {
                Eigen::AlignedBox3d box;
                for (std::size_t t : part)
                    for (int c = 0; c < 3; ++c)
                        box.extend(world->corner(t, c));
                const double radius = 0.5 * box.diagonal().norm();
                if (radius > impl_->robotReach)
                    continue;  // too large to fit inside the robot
                impl_->smallWorldPartCorners.push_back(world->corner(part.front(), 0));
                impl_->smallWorldPartObjects.push_back(std::make_unique<fcl::CollisionObjectd>(
                    std::make_shared<fcl::Sphered>(radius), translationOf(box.center())));
                impl_->smallWorldPartObjects.back()->setUserData(
                    reinterpret_cast<void *>(impl_->smallWorldPartCorners.size()));  // index + 1, never null
                objects.push_back(impl_->smallWorldPartObjects.back().get());
            }
            impl_->smallWorldParts.registerObjects(objects);
            impl_->smallWorldParts.setup();
        }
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
    if (!impl_->robotMesh)
    {
        if (impl_->spheresTouch(impl_->inflatedSpheres, pose))
            return true;
        if (containment_)
            for (const Keypoint &k : scene_->robot().keypoints())
                if (impl_->insideWorld(pose * k.position))
                    return true;
        return false;
    }
    if (impl_->meshTouches(pose) || (containment_ && impl_->meshContained(pose)))
        return true;
    if (safetyMargin_ <= 0.0)
        return false;
    // The spheres contain the mesh: where their clearance on the distance fields exceeds the margin by the
    // fields' error bound, the mesh keeps the margin too, without FCL's (ten times slower) distance query.
    if (impl_->fieldDescribesTheWorld && scene_->worldDistanceReady())
    {
        double errorBound = 0.0;
        for (const SignedDistanceFieldPtr &field : scene_->obstacleDistances())
            errorBound = std::max(errorBound, field->errorBound());
        if (scene_->keypointClearance(pose) > safetyMargin_ + errorBound)
            return false;
    }
    return impl_->meshDistance(pose) < safetyMargin_;
}

double ompl_ip::FclStateValidityChecker::poseClearance(const Eigen::Isometry3d &pose) const
{
    if (impl_->obstacles.empty())
        return std::numeric_limits<double>::infinity();
    if (impl_->robotMesh)
        return containment_ && impl_->meshContained(pose) ? 0.0 : impl_->meshDistance(pose);
    const std::vector<Keypoint> &keypoints = scene_->robot().keypoints();
    // Separated spheres get FCL's exact unsigned distance; only penetration needs its signed distance.
    const bool colliding = impl_->spheresTouch(impl_->trueSpheres, pose);
    double clearance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < keypoints.size(); ++i)
    {
        const Eigen::Vector3d centre = pose * keypoints[i].position;
        const fcl::Transform3d tf = translationOf(centre);
        for (const fcl_geometry::Obstacle &o : impl_->obstacles)
            if (std::sqrt(o.box.squaredExteriorDistance(centre)) - keypoints[i].radius < clearance)
                clearance = std::min(
                    clearance, separation(impl_->trueSpheres[i].get(), tf, o.geometry.get(), o.transform, colliding));
        if (containment_ && colliding && impl_->insideWorld(centre))
            clearance = std::min(clearance, scene_->worldDistance()->compute(centre) - keypoints[i].radius);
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
