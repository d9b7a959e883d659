#include "ompl_ip/optimization/constraints/GeodesicGoalConstraint.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>

ompl_ip::GeodesicGoalConstraint::GeodesicGoalConstraint(const TrajectoryEvaluation &evaluation, GeodesicFieldPtr field,
                                                        unsigned int keypoint, double r0, double r1)
    : EndEffectorGoalConstraint("geodesic goal", evaluation, keypoint), field_(std::move(field)), r0_(r0), r1_(r1)
{
    OMPL_IP_REQUIRE(field_ != nullptr, "The geodesic goal needs a geodesic field");
    OMPL_IP_REQUIRE(0.0 <= r0 && r0 < r1, "The blend radii need 0 <= r0 < r1");
}

Eigen::Vector3d ompl_ip::GeodesicGoalConstraint::residual(const Eigen::Vector3d &x, TermData & /*data*/,
                                                          Eigen::Matrix3d *jacobian) const
{
    const Eigen::Vector3d e = x - field_->goal();
    const double rho = e.norm();
    // Smoothstep from 1 (rho <= r0) to 0 (rho >= r1).
    const double u = std::clamp((rho - r0_) / (r1_ - r0_), 0.0, 1.0);
    const double s = 1.0 - u * u * (3.0 - 2.0 * u);
    const double ds = (u > 0.0 && u < 1.0) ? -6.0 * u * (1.0 - u) / (r1_ - r0_) : 0.0;  // d s / d rho
    Eigen::Vector3d value = e;
    if (jacobian)
        *jacobian = Eigen::Matrix3d::Identity();
    if (s >= 1.0)
        return value;

    Eigen::Vector3d gradient;
    Eigen::Matrix3d hessian;
    const double phi = field_->distance(x, &gradient, jacobian ? &hessian : nullptr);
    if (dimension_ == 2)
        gradient.z() = 0.0;
    const double norm = std::max(gradient.norm(), 1e-9);
    const Eigen::Vector3d n = gradient / norm;
    const Eigen::Vector3d geodesic = phi * n;
    value = s * e + (1.0 - s) * geodesic;
    if (jacobian)
    {
        const Eigen::Matrix3d dn = (Eigen::Matrix3d::Identity() - n * n.transpose()) * hessian / norm;
        const Eigen::Matrix3d dgeodesic = n * gradient.transpose() + phi * dn;
        *jacobian = s * Eigen::Matrix3d::Identity() + (1.0 - s) * dgeodesic;
        if (ds != 0.0 && rho > 0.0)
            *jacobian += (e - geodesic) * (ds / rho) * e.transpose();
    }
    return value;
}
