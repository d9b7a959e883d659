#include "ompl_ip/geometry/MeshClearance.h"
#include "FclGeometry.h"
#include "ompl_ip/util/Exception.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    /** The penetration reported, relative to the patch's radius, where FCL finds the triangles touching without
        depth. */
    constexpr double kTouchingDepth = 1e-9;

    /** How far above the true distance FCL's may be (a fraction of it): its traversal stops where no pair of
        volumes left can be nearer by more than this. */
    constexpr double kRelativeError = 0.05;

    /** Which of \e count clusters each triangle of \e mesh falls in: Lloyd's k-means on the triangle centroids,
        started from the centroid nearest the origin and the farthest points from those chosen. */
    std::vector<unsigned int> clusterTriangles(const ompl_ip::TriangleMesh &mesh, unsigned int count)
    {
        const std::size_t n = mesh.triangles.size();
        std::vector<Eigen::Vector3d> centroids(n);
        for (std::size_t t = 0; t < n; ++t)
            centroids[t] = (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
        std::vector<Eigen::Vector3d> centres;
        std::size_t first = 0;
        for (std::size_t t = 1; t < n; ++t)
            if (centroids[t].squaredNorm() < centroids[first].squaredNorm())
                first = t;
        centres.push_back(centroids[first]);
        std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
        while (centres.size() < std::min<std::size_t>(count, n))
        {
            std::size_t farthest = 0;
            for (std::size_t t = 0; t < n; ++t)
            {
                nearest[t] = std::min(nearest[t], (centroids[t] - centres.back()).squaredNorm());
                if (nearest[t] > nearest[farthest])
                    farthest = t;
            }
            if (nearest[farthest] <= 0.0)
                break;  // fewer distinct centroids than clusters
            centres.push_back(centroids[farthest]);
        }
        std::vector<unsigned int> cluster(n, 0);
        for (int iteration = 0; iteration < 10; ++iteration)
        {
            for (std::size_t t = 0; t < n; ++t)
            {
                double best = std::numeric_limits<double>::infinity();
                for (unsigned int c = 0; c < centres.size(); ++c)
                    if ((centroids[t] - centres[c]).squaredNorm() < best)
                    {
                        best = (centroids[t] - centres[c]).squaredNorm();
                        cluster[t] = c;
                    }
            }
            std::vector<Eigen::Vector3d> sums(centres.size(), Eigen::Vector3d::Zero());
            std::vector<std::size_t> members(centres.size(), 0);
            for (std::size_t t = 0; t < n; ++t)
            {
                sums[cluster[t]] += centroids[t];
                ++members[cluster[t]];
            }
            for (unsigned int c = 0; c < centres.size(); ++c)
                if (members[c] > 0)
                    centres[c] = sums[c] / static_cast<double>(members[c]);
        }
        // Renumber the clusters that kept triangles 0, 1, ...
        std::vector<int> index(centres.size(), -1);
        unsigned int used = 0;
        for (std::size_t t = 0; t < n; ++t)
        {
            if (index[cluster[t]] < 0)
                index[cluster[t]] = static_cast<int>(used++);
            cluster[t] = static_cast<unsigned int>(index[cluster[t]]);
        }
        return cluster;
    }
}  // namespace

struct ompl_ip::MeshClearance::Impl
{
    /** One piece of the robot. */
    struct Patch
    {
        std::shared_ptr<fcl_geometry::BvhModel> model;
        Eigen::Vector3d centre{Eigen::Vector3d::Zero()};  //!< body frame
        double radius{0.0};                               //!< of a ball about centre that contains the patch
    };

    std::vector<fcl_geometry::Obstacle> obstacles;
    std::vector<Patch> patches;
};

ompl_ip::MeshClearance::MeshClearance(ScenePtr scene, unsigned int patches)
    : scene_(std::move(scene)), impl_(std::make_unique<Impl>())
{
    OMPL_IP_REQUIRE(scene_ && scene_->meshes().robot, "MeshClearance needs a scene with a robot mesh");
    OMPL_IP_REQUIRE(patches >= 1, "MeshClearance needs at least one patch");
    const TriangleMesh &robot = *scene_->meshes().robot;
    OMPL_IP_REQUIRE(!robot.empty(), "MeshClearance needs a robot mesh with triangles");
    impl_->obstacles = fcl_geometry::obstacles(*scene_);
    const std::vector<unsigned int> cluster = clusterTriangles(robot, patches);
    const unsigned int count = *std::max_element(cluster.begin(), cluster.end()) + 1;
    std::vector<TriangleMesh> pieces(count);
    for (std::size_t t = 0; t < robot.triangles.size(); ++t)
    {
        TriangleMesh &piece = pieces[cluster[t]];
        const auto first = static_cast<int>(piece.vertices.size());
        for (int c = 0; c < 3; ++c)
            piece.vertices.push_back(robot.corner(t, c));
        piece.triangles.emplace_back(first, first + 1, first + 2);
    }
    for (const TriangleMesh &piece : pieces)
    {
        Impl::Patch patch;
        patch.model = fcl_geometry::bvhModel(piece);
        const Eigen::AlignedBox3d box = piece.bounds();
        patch.centre = box.center();
        for (const Eigen::Vector3d &v : piece.vertices)
            patch.radius = std::max(patch.radius, (v - patch.centre).norm());
        impl_->patches.push_back(std::move(patch));
    }
}

ompl_ip::MeshClearance::~MeshClearance() = default;

unsigned int ompl_ip::MeshClearance::patchCount() const
{
    return static_cast<unsigned int>(impl_->patches.size());
}

std::pair<Eigen::Vector3d, double> ompl_ip::MeshClearance::patchBall(unsigned int patch) const
{
    OMPL_IP_REQUIRE(patch < patchCount(), "MeshClearance: no patch " + std::to_string(patch));
    return {impl_->patches[patch].centre, impl_->patches[patch].radius};
}

ompl_ip::ClearanceWitness ompl_ip::MeshClearance::compute(const Eigen::Isometry3d &pose) const
{
    ClearanceWitness best;
    best.distance = std::numeric_limits<double>::infinity();
    for (unsigned int p = 0; p < patchCount(); ++p)
    {
        ClearanceWitness witness = compute(pose, p);
        if (witness.distance < best.distance || p == 0)
            best = witness;
    }
    return best;
}

ompl_ip::ClearanceWitness ompl_ip::MeshClearance::compute(const Eigen::Isometry3d &pose, unsigned int patch) const
{
    const Impl::Patch &piece = impl_->patches[patch];
    ClearanceWitness witness;
    witness.distance = std::numeric_limits<double>::infinity();
    const fcl::Transform3d tf = fcl_geometry::transformOf(pose);
    const Eigen::Isometry3d toBody = pose.inverse();
    const Eigen::Vector3d centre = pose * piece.centre;
    const fcl_geometry::Obstacle *touching = nullptr;
    for (const fcl_geometry::Obstacle &o : impl_->obstacles)
    {
        // An obstacle whose box is farther than the best gap plus the patch's radius cannot be nearer.
        if (std::sqrt(o.box.squaredExteriorDistance(centre)) - piece.radius >= witness.distance)
            continue;
        // With the nearest points (world frame), to within kRelativeError of the distance: exact enough near
        // contact, where it matters, and far cheaper than exact for the patches far from everything.
        fcl::DistanceRequestd request(true, false, kRelativeError, std::numeric_limits<double>::max());
        fcl::DistanceResultd result;
        fcl::distance(piece.model.get(), tf, o.geometry.get(), o.transform, request, result);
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
        if (!o.reachedBy(centre, piece.radius))
            continue;
        result.clear();
        fcl::collide(piece.model.get(), tf, o.geometry.get(), o.transform, request, result);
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
    // Touching counts as penetrating: FCL's contacts of triangles that only touch have no depth.
    witness.distance = std::min(witness.distance, -kTouchingDepth * piece.radius);
    return witness;
}
