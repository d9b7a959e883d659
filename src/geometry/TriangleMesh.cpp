#include "ompl_ip/geometry/TriangleMesh.h"

#include <algorithm>
#include <cmath>

Eigen::AlignedBox3d ompl_ip::TriangleMesh::bounds() const
{
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3i &t : triangles)
        for (int c = 0; c < 3; ++c)
            box.extend(vertices[t[c]]);
    return box;
}

void ompl_ip::TriangleMesh::translate(const Eigen::Vector3d &offset)
{
    for (Eigen::Vector3d &v : vertices)
        v += offset;
}

void ompl_ip::TriangleMesh::append(const TriangleMesh &other, const Eigen::Isometry3d &transform)
{
    const int base = static_cast<int>(vertices.size());
    for (const Eigen::Vector3d &v : other.vertices)
        vertices.push_back(transform * v);
    for (const Eigen::Vector3i &t : other.triangles)
        triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

ompl_ip::TriangleMesh ompl_ip::TriangleMesh::box(const Eigen::Vector3d &extents, const Eigen::Isometry3d &pose)
{
    TriangleMesh mesh;
    const Eigen::Vector3d half = 0.5 * extents;
    for (int i = 0; i < 8; ++i)
        mesh.vertices.push_back(pose * Eigen::Vector3d((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                                       (i & 4) ? half.z() : -half.z()));
    // Two triangles per face, counter-clockwise seen from outside.
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto &f : faces)
    {
        mesh.triangles.emplace_back(f[0], f[1], f[2]);
        mesh.triangles.emplace_back(f[0], f[2], f[3]);
    }
    return mesh;
}

Eigen::Vector3d ompl_ip::closestPointOnTriangle(const Eigen::Vector3d &p, const Eigen::Vector3d &a,
                                                const Eigen::Vector3d &b, const Eigen::Vector3d &c)
{
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    // Degenerate (coincident or collinear corners, or a sliver): the nearest point of the three edges.
    if (ab.cross(ac).squaredNorm() <= 1e-10 * ab.squaredNorm() * ac.squaredNorm())
    {
        auto onSegment = [&](const Eigen::Vector3d &s, const Eigen::Vector3d &e)
        {
            const Eigen::Vector3d d = e - s;
            const double l2 = d.squaredNorm();
            const double u = l2 > 0.0 ? std::clamp((p - s).dot(d) / l2, 0.0, 1.0) : 0.0;
            return Eigen::Vector3d(s + u * d);
        };
        Eigen::Vector3d best = onSegment(a, b);
        for (const Eigen::Vector3d &q : {onSegment(b, c), onSegment(c, a)})
            if ((q - p).squaredNorm() < (best - p).squaredNorm())
                best = q;
        return best;
    }
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0)
        return a;
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3)
        return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
        return a + (d1 / (d1 - d3)) * ab;
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6)
        return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
        return a + (d2 / (d2 - d6)) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    const double sum = va + vb + vc;
    const double v = vb / sum, w = vc / sum;
    return a + v * ab + w * ac;
}

double ompl_ip::windingNumber(const TriangleMesh &mesh, const Eigen::Vector3d &p)
{
    double sum = 0.0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    {
        const Eigen::Vector3d a = mesh.corner(t, 0) - p, b = mesh.corner(t, 1) - p, c = mesh.corner(t, 2) - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double numerator = a.dot(b.cross(c));
        const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        sum += 2.0 * std::atan2(numerator, denominator);
    }
    return sum / (4.0 * M_PI);
}
