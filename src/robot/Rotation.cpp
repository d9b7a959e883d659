#include "ompl_ip/robot/Rotation.h"

#include <cmath>

Eigen::Matrix3d ompl_ip::rotation::skew(const Eigen::Vector3d &v)
{
    Eigen::Matrix3d s;
    s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return s;
}

Eigen::Matrix3d ompl_ip::rotation::exp(const Eigen::Vector3d &omega)
{
    const double theta2 = omega.squaredNorm();
    const double theta = std::sqrt(theta2);
    double a, b;  // R = I + a [w] + b [w]^2
    if (theta < 1e-4)
    {
        a = 1.0 - theta2 / 6.0;
        b = 0.5 - theta2 / 24.0;
    }
    else
    {
        a = std::sin(theta) / theta;
        b = (1.0 - std::cos(theta)) / theta2;
    }
    const Eigen::Matrix3d w = skew(omega);
    return Eigen::Matrix3d::Identity() + a * w + b * w * w;
}

Eigen::Vector3d ompl_ip::rotation::log(const Eigen::Matrix3d &R)
{
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

Eigen::Matrix3d ompl_ip::rotation::rightJacobian(const Eigen::Vector3d &omega)
{
    const double theta2 = omega.squaredNorm();
    const double theta = std::sqrt(theta2);
    double a, b;  // Jr = I - a [w] + b [w]^2
    if (theta < 1e-4)
    {
        a = 0.5 - theta2 / 24.0;
        b = 1.0 / 6.0 - theta2 / 120.0;
    }
    else
    {
        a = (1.0 - std::cos(theta)) / theta2;
        b = (theta - std::sin(theta)) / (theta2 * theta);
    }
    const Eigen::Matrix3d w = skew(omega);
    return Eigen::Matrix3d::Identity() - a * w + b * w * w;
}

double ompl_ip::rotation::wrapAngle(double angle)
{
    const double twoPi = 2.0 * M_PI;
    double wrapped = std::fmod(angle + M_PI, twoPi);
    if (wrapped < 0.0)
        wrapped += twoPi;
    return wrapped - M_PI;
}
