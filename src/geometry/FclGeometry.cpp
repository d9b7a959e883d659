#include "FclGeometry.h"

#include <fcl/geometry/shape/box.h>

std::shared_ptr<ompl_ip::fcl_geometry::BvhModel> ompl_ip::fcl_geometry::bvhModel(const TriangleMesh &mesh)
{
    auto model = std::make_shared<BvhModel>();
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

std::vector<ompl_ip::fcl_geometry::Obstacle> ompl_ip::fcl_geometry::obstacles(const Scene &scene)
{
    std::vector<Obstacle> result;
    const double extrusion =
        2.0 * ((scene.upperBound() - scene.lowerBound()).norm() + scene.robot().boundingRadius() + 1.0);
    for (const OrientedBox &box : scene.obstacles())
    {
        Eigen::Vector3d sides = box.extents;
        if (box.dimension == 2)
            sides.z() = extrusion;
        Obstacle o{std::make_shared<fcl::Boxd>(sides), fcl::Transform3d::Identity(), {}};
        o.transform.linear() = box.rotation;
        o.transform.translation() = box.center;
        const Eigen::Vector3d half = 0.5 * (box.rotation.cwiseAbs() * sides);
        o.box = Eigen::AlignedBox3d(box.center - half, box.center + half);
        result.push_back(std::move(o));
    }
    if (const TriangleMeshPtr &world = scene.meshes().world)
        result.push_back({bvhModel(*world), fcl::Transform3d::Identity(), world->bounds()});
    return result;
}

fcl::Transform3d ompl_ip::fcl_geometry::transformOf(const Eigen::Isometry3d &pose)
{
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = pose.linear();
    tf.translation() = pose.translation();
    return tf;
}

fcl::Transform3d ompl_ip::fcl_geometry::translationOf(const Eigen::Vector3d &p)
{
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = p;
    return tf;
}
