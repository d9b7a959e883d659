#include "ompl_ip/robot/KeypointRobot.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <cmath>
#include <limits>

ompl_ip::KeypointRobot::KeypointRobot(unsigned int dimension, std::vector<Keypoint> keypoints, unsigned int endEffector)
    : dimension_(dimension), keypoints_(std::move(keypoints)), endEffector_(endEffector)
{
    OMPL_IP_REQUIRE(dimension == 2 || dimension == 3, "A robot is planar (2) or spatial (3)");
    OMPL_IP_REQUIRE(!keypoints_.empty(), "A robot needs at least one keypoint");
    OMPL_IP_REQUIRE(endEffector < keypoints_.size(), "The end effector must be one of the keypoints");
    for (Keypoint &k : keypoints_)
    {
        OMPL_IP_REQUIRE(k.radius > 0.0 && std::isfinite(k.radius), "Keypoint radii must be positive");
        OMPL_IP_REQUIRE(k.position.allFinite(), "Keypoint positions must be finite");
        if (dimension == 2)
            k.position.z() = 0.0;
    }
}

ompl_ip::KeypointRobot ompl_ip::KeypointRobot::bar(unsigned int dimension, double length, double thickness,
                                                   unsigned int count)
{
    OMPL_IP_REQUIRE(count >= 1 && length >= thickness && thickness > 0.0, "A bar needs length >= thickness > 0");
    std::vector<Keypoint> keypoints(count);
    const double span = length - thickness;  // distance between the first and the last centre
    for (unsigned int i = 0; i < count; ++i)
    {
        keypoints[i].position.x() = count == 1 ? 0.0 : -0.5 * span + span * i / (count - 1);
        keypoints[i].radius = 0.5 * thickness;
    }
    return KeypointRobot(dimension, std::move(keypoints), count / 2);
}

double ompl_ip::KeypointRobot::leverArm() const
{
    double arm = 0.0;
    for (const Keypoint &k : keypoints_)
        arm = std::max(arm, k.position.norm());
    return arm;
}

double ompl_ip::KeypointRobot::boundingRadius() const
{
    double radius = 0.0;
    for (const Keypoint &k : keypoints_)
        radius = std::max(radius, k.position.norm() + k.radius);
    return radius;
}

double ompl_ip::KeypointRobot::minRadius() const
{
    double radius = std::numeric_limits<double>::infinity();
    for (const Keypoint &k : keypoints_)
        radius = std::min(radius, k.radius);
    return radius;
}
