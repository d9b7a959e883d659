#include "ompl_ip/optimization/constraints/GeodesicGoalConstraint.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>

ompl_ip::GeodesicGoalConstraint::GeodesicGoalConstraint(const TrajectoryEvaluation &evaluation, GeodesicFieldPtr field,
                                                        unsigned int keypoint, double r0, double r1)
    : ConstraintTerm("geodesic goal"),
      field_(std::move(field)),
      keypoint_(keypoint),
      dimension_(evaluation.dimension()),
      n_(evaluation.configurationSize()),
      steps_(evaluation.steps()),
      r0_(r0),
      r1_(r1)
{
    OMPL_IP_REQUIRE(field_ != nullptr, "The geodesic goal needs a geodesic field");
    OMPL_IP_REQUIRE(keypoint < evaluation.keypointCount(), "No such keypoint");
    OMPL_IP_REQUIRE(0.0 <= r0 && r0 < r1, "The blend radii need 0 <= r0 < r1");
}

unsigned int ompl_ip::GeodesicGoalConstraint::rowCount() const
{
    return dimension_;
}

void ompl_ip::GeodesicGoalConstraint::bounds(double *lower, double *upper) const
{
    for (unsigned int i = 0; i < dimension_; ++i)
        lower[i] = upper[i] = 0.0;
}

void ompl_ip::GeodesicGoalConstraint::pattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    const int base = static_cast<int>((steps_ - 1) * n_);
    for (int i = 0; i < static_cast<int>(dimension_); ++i)
        for (int j = 0; j < static_cast<int>(n_); ++j)
        {
            rows.push_back(i);
            columns.push_back(base + j);
        }
}

Eigen::Vector3d ompl_ip::GeodesicGoalConstraint::displacement(const Eigen::Vector3d &x, Eigen::Matrix3d *jacobian) const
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

void ompl_ip::GeodesicGoalConstraint::evaluate(const TrajectoryEvaluation &evaluation, double *values,
                                               double *jacobian) const
{
    Eigen::Matrix3d dcdx;
    const Eigen::Vector3d c = displacement(evaluation.keypoint(steps_, keypoint_), jacobian ? &dcdx : nullptr);
    const auto &J = evaluation.keypointJacobian(steps_, keypoint_);
    for (unsigned int i = 0; i < dimension_; ++i)
    {
        values[i] = c[i];
        if (jacobian)
            for (unsigned int j = 0; j < n_; ++j)
                jacobian[i * n_ + j] = dcdx.row(i).dot(J.col(j));
    }
}
