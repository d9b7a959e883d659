#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <chrono>
#include <limits>

ompl_ip::Scene::Scene(unsigned int dimension, const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                      std::vector<OrientedBox> obstacles, KeypointRobot robot, SceneMeshes meshes)
    : dimension_(dimension),
      lower_(lower),
      upper_(upper),
      obstacles_(std::move(obstacles)),
      robot_(std::move(robot)),
      meshes_(std::move(meshes))
{
    OMPL_IP_REQUIRE(dimension == 2 || dimension == 3, "A scene is planar (2) or spatial (3)");
    OMPL_IP_REQUIRE(robot_.dimension() == dimension, "The robot's dimension differs from the scene's");
    if (dimension == 2)
    {
        lower_.z() = 0.0;
        upper_.z() = 0.0;
    }
    for (unsigned int i = 0; i < dimension; ++i)
        OMPL_IP_REQUIRE(lower_[i] < upper_[i], "Scene bounds must satisfy lower < upper on every axis");
    distances_.reserve(obstacles_.size());
    for (const OrientedBox &box : obstacles_)
    {
        OMPL_IP_REQUIRE(box.dimension == dimension, "An obstacle's dimension differs from the scene's");
        distances_.push_back(std::make_shared<BoxSignedDistance>(box));
    }
    if (meshes_.world)
    {
        OMPL_IP_REQUIRE(!meshes_.world->empty(), "The world mesh has no triangles");
        OMPL_IP_REQUIRE(meshes_.worldDistance != nullptr || meshes_.worldDistanceFactory,
                        "A world mesh needs its signed distance field or a factory of it");
        if (meshes_.worldDistance)
        {
            OMPL_IP_REQUIRE(meshes_.worldDistance->inputDimension() == dimension,
                            "The world mesh's distance field has another dimension than the scene");
            distances_.push_back(meshes_.worldDistance);
        }
    }
    OMPL_IP_REQUIRE(!meshes_.robot || !meshes_.robot->empty(), "The robot mesh has no triangles");
}

const std::vector<ompl_ip::SignedDistanceFieldPtr> &ompl_ip::Scene::obstacleDistances() const
{
    if (meshes_.world && !meshes_.worldDistance)
        std::call_once(worldDistanceOnce_,
                       [this]
                       {
                           const auto begin = std::chrono::steady_clock::now();
                           SignedDistanceFieldPtr field = meshes_.worldDistanceFactory();
                           OMPL_IP_REQUIRE(field && field->inputDimension() == dimension_,
                                           "The world mesh's distance field factory gave no field of the scene's "
                                           "dimension");
                           distances_.push_back(std::move(field));
                           worldDistanceSeconds_ =
                               std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
                           worldDistanceReady_ = true;
                       });
    return distances_;
}

ompl_ip::SignedDistanceFieldPtr ompl_ip::Scene::worldDistance() const
{
    return meshes_.world ? obstacleDistances().back() : nullptr;
}

bool ompl_ip::Scene::worldDistanceReady() const
{
    return !meshes_.world || meshes_.worldDistance != nullptr || worldDistanceReady_;
}

double ompl_ip::Scene::worldDistanceSeconds() const
{
    return worldDistanceSeconds_;
}

double ompl_ip::Scene::signedDistance(const Eigen::Vector3d &p, Eigen::Vector3d *gradient) const
{
    double distance = std::numeric_limits<double>::infinity();
    if (gradient)
        gradient->setZero();
    Eigen::Vector3d g;
    for (const SignedDistanceFieldPtr &sdf : obstacleDistances())
        if (const double value = sdf->compute(p, gradient ? &g : nullptr); value < distance)
        {
            distance = value;
            if (gradient)
                *gradient = g;
        }
    return distance;
}

double ompl_ip::Scene::keypointClearance(const Eigen::Isometry3d &pose) const
{
    double clearance = std::numeric_limits<double>::infinity();
    for (const Keypoint &k : robot_.keypoints())
        clearance = std::min(clearance, signedDistance(pose * k.position) - k.radius);
    return clearance;
}

double ompl_ip::Scene::checkedLeverArm() const
{
    if (!meshes_.robot)
        return robot_.leverArm();
    double lever = 0.0;
    for (const Eigen::Vector3d &v : meshes_.robot->vertices)
        lever = std::max(lever, dimension_ == 2 ? v.head<2>().norm() : v.norm());
    return lever;
}
