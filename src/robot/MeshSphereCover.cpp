#include "ompl_ip/robot/MeshSphereCover.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace
{
    using Piece = std::array<Eigen::Vector3d, 3>;

    /** Split \e piece at its edge midpoints until no edge is longer than \e longest. */
    void split(const Piece &piece, double longest, std::vector<Piece> &pieces, int depth = 0)
    {
        double edge = 0.0;
        for (int c = 0; c < 3; ++c)
            edge = std::max(edge, (piece[c] - piece[(c + 1) % 3]).norm());
        if (edge <= longest || depth >= 12)
        {
            pieces.push_back(piece);
            return;
        }
        const Eigen::Vector3d ab = 0.5 * (piece[0] + piece[1]), bc = 0.5 * (piece[1] + piece[2]),
                              ca = 0.5 * (piece[2] + piece[0]);
        split({piece[0], ab, ca}, longest, pieces, depth + 1);
        split({ab, piece[1], bc}, longest, pieces, depth + 1);
        split({ca, bc, piece[2]}, longest, pieces, depth + 1);
        split({ab, bc, ca}, longest, pieces, depth + 1);
    }

    /** The square of the radius a sphere at \e centre needs to contain \e piece. */
    double squaredReach(const Eigen::Vector3d &centre, const Piece &piece)
    {
        return std::max(
            {(piece[0] - centre).squaredNorm(), (piece[1] - centre).squaredNorm(), (piece[2] - centre).squaredNorm()});
    }

    /** The triangles of \e mesh (projected in 2D) split into pieces no longer than 1 / (4 count) of its bounding box's
        diagonal, that diagonal (\e size), and the pieces' centroids. */
    std::vector<Piece> piecesOf(const ompl_ip::TriangleMesh &mesh, unsigned int dimension, unsigned int count,
                                double &size, std::vector<Eigen::Vector3d> &centroids)
    {
        // The triangles (projected in 2D), split into pieces.
        auto project = [&](const Eigen::Vector3d &v)
        { return dimension == 2 ? Eigen::Vector3d(v.x(), v.y(), 0.0) : v; };
        Eigen::AlignedBox3d box;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            for (int c = 0; c < 3; ++c)
                box.extend(project(mesh.corner(t, c)));
        size = std::max(box.diagonal().norm(), 1e-9);
        std::vector<Piece> pieces;
        const double longest = size / (4.0 * count);
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            split({project(mesh.corner(t, 0)), project(mesh.corner(t, 1)), project(mesh.corner(t, 2))}, longest,
                  pieces);
        centroids.reserve(pieces.size());
        for (const Piece &p : pieces)
            centroids.push_back((p[0] + p[1] + p[2]) / 3.0);

        return pieces;
    }

    /** \e k centres by farthest-point sampling from the centroid nearest the origin, then 20 rounds of k-means on
        the centroids; each centroid's sphere in \e owner. */
    void clusterPieces(const std::vector<Eigen::Vector3d> &centroids, std::size_t k,
                       std::vector<Eigen::Vector3d> &centres, std::vector<std::size_t> &owner)
    {
        std::vector<double> nearest(centroids.size(), std::numeric_limits<double>::infinity());
        std::size_t first = 0;
        for (std::size_t i = 1; i < centroids.size(); ++i)
            if (centroids[i].norm() < centroids[first].norm())
                first = i;
        centres.push_back(centroids[first]);
        while (centres.size() < k)
        {
            std::size_t farthest = 0;
            for (std::size_t i = 0; i < centroids.size(); ++i)
            {
                nearest[i] = std::min(nearest[i], (centroids[i] - centres.back()).squaredNorm());
                if (nearest[i] > nearest[farthest])
                    farthest = i;
            }
            centres.push_back(centroids[farthest]);
        }
        owner.assign(centroids.size(), 0);
        for (int round = 0; round < 20; ++round)
        {
            for (std::size_t i = 0; i < centroids.size(); ++i)
            {
                // From sphere 1: a piece the last round gave to another sphere does not go back to sphere 0 (the
                // covers the planner was measured with come from this rule).
                double best = (centroids[i] - centres[owner[i]]).squaredNorm();
                for (std::size_t s = 1; s < k; ++s)
                {
                    const double candidate = (centroids[i] - centres[s]).squaredNorm();
                    if (candidate < best)
                    {
                        best = candidate;
                        owner[i] = s;
                    }
                }
            }
            std::vector<Eigen::Vector3d> sum(k, Eigen::Vector3d::Zero());
            std::vector<double> members(k, 0.0);
            for (std::size_t i = 0; i < centroids.size(); ++i)
            {
                sum[owner[i]] += centroids[i];
                members[owner[i]] += 1.0;
            }
            for (std::size_t s = 0; s < k; ++s)
                if (members[s] > 0.0)
                    centres[s] = sum[s] / members[s];
        }
    }

    /** Minimax rounds: each piece to the sphere it grows least, each sphere to the centre of its corners' box; the
        best round (smallest sum of radii) kept in \e centres and \e owner; its radii. */
    std::vector<double> minimaxRadii(const std::vector<Piece> &pieces, std::size_t k,
                                     std::vector<Eigen::Vector3d> &centres, std::vector<std::size_t> &owner)
    {
        std::vector<double> radius(k, 0.0);
        auto radii = [&]
        {
            std::fill(radius.begin(), radius.end(), 0.0);
            for (std::size_t i = 0; i < pieces.size(); ++i)
                radius[owner[i]] = std::max(radius[owner[i]], squaredReach(centres[owner[i]], pieces[i]));
            for (double &r : radius)
                r = std::sqrt(r);
        };
        radii();
        // Keep the best round (smallest sum of radii): the rounds need not improve monotonically.
        auto total = [&] { return std::accumulate(radius.begin(), radius.end(), 0.0); };
        std::vector<Eigen::Vector3d> bestCentres = centres;
        std::vector<std::size_t> bestOwner = owner;
        double bestTotal = total();
        for (int round = 0; round < 10; ++round)
        {
            // Each piece to the sphere whose centre needs the smallest radius to hold it.
            for (std::size_t i = 0; i < pieces.size(); ++i)
            {
                double best = squaredReach(centres[owner[i]], pieces[i]);
                for (std::size_t s = 0; s < k; ++s)
                {
                    const double candidate = squaredReach(centres[s], pieces[i]);
                    if (candidate < best)
                    {
                        best = candidate;
                        owner[i] = s;
                    }
                }
            }
            std::vector<Eigen::AlignedBox3d> boxes(k);
            for (std::size_t i = 0; i < pieces.size(); ++i)
                for (const Eigen::Vector3d &c : pieces[i])
                    boxes[owner[i]].extend(c);
            for (std::size_t s = 0; s < k; ++s)
                if (!boxes[s].isEmpty())
                    centres[s] = boxes[s].center();
            radii();
            if (total() < bestTotal)
            {
                bestTotal = total();
                bestCentres = centres;
                bestOwner = owner;
            }
        }
        centres = bestCentres;
        owner = bestOwner;
        radii();

        return radius;
    }
}  // namespace

ompl_ip::KeypointRobot ompl_ip::coverMeshWithSpheres(const TriangleMesh &mesh, unsigned int dimension,
                                                     unsigned int count)
{
    OMPL_IP_REQUIRE(!mesh.empty(), "Cannot cover an empty robot mesh with spheres");
    OMPL_IP_REQUIRE(count > 0, "A sphere cover needs at least one sphere");
    OMPL_IP_REQUIRE(dimension == 2 || dimension == 3, "A sphere cover is planar (2) or spatial (3)");

    double size = 0.0;
    std::vector<Eigen::Vector3d> centroids;
    const std::vector<Piece> pieces = piecesOf(mesh, dimension, count, size, centroids);
    const std::size_t k = std::min<std::size_t>(count, pieces.size());
    std::vector<Eigen::Vector3d> centres;
    std::vector<std::size_t> owner;
    clusterPieces(centroids, k, centres, owner);
    const std::vector<double> radius = minimaxRadii(pieces, k, centres, owner);

    std::vector<bool> owns(k, false);
    for (std::size_t s : owner)
        owns[s] = true;
    std::vector<Keypoint> keypoints;
    unsigned int endEffector = 0;
    for (std::size_t s = 0; s < k; ++s)
    {
        if (!owns[s])
            continue;
        Keypoint keypoint;
        keypoint.position = centres[s];
        keypoint.radius = radius[s] * (1.0 + 1e-9) + 1e-9 * size;
        if (keypoints.empty() || centres[s].norm() < keypoints[endEffector].position.norm())
            endEffector = static_cast<unsigned int>(keypoints.size());
        keypoints.push_back(keypoint);
    }
    return KeypointRobot(dimension, keypoints, endEffector);
}
