#include "ompl_ip/optimization/costs/FlowAgreementCost.h"
#include "ompl_ip/util/Exception.h"

#include <cmath>

ompl_ip::FlowAgreementCost::FlowAgreementCost(double weight, GeodesicFieldPtr field,
                                              const TrajectoryEvaluation &evaluation, unsigned int keypoint)
    : CostTerm("flow", weight),
      field_(std::move(field)),
      keypoint_(keypoint),
      steps_(evaluation.steps()),
      dimension_(evaluation.dimension()),
      n_(evaluation.configurationSize()),
      delta_(1e-4)
{
    OMPL_IP_REQUIRE(field_ != nullptr, "The flow term needs a geodesic field");
    OMPL_IP_REQUIRE(keypoint < evaluation.keypointCount(), "No such keypoint");
}

unsigned int ompl_ip::FlowAgreementCost::residualCount() const
{
    return steps_ * dimension_;
}

void ompl_ip::FlowAgreementCost::pattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    for (unsigned int t = 1; t <= steps_; ++t)
        for (unsigned int a = 0; a < dimension_; ++a)
            for (unsigned int s = (t == 1 ? 1 : t - 1); s <= t; ++s)
                for (unsigned int j = 0; j < n_; ++j)
                {
                    rows.push_back(static_cast<int>((t - 1) * dimension_ + a));
                    columns.push_back(static_cast<int>((s - 1) * n_ + j));
                }
}

void ompl_ip::FlowAgreementCost::evaluate(const TrajectoryEvaluation &evaluation, TermData & /*data*/,
                                          double *residuals, double *jacobian) const
{
    const double scale = std::sqrt(static_cast<double>(steps_));
    const unsigned int d = dimension_;
    std::size_t entry = 0;
    for (unsigned int t = 1; t <= steps_; ++t)
    {
        const Eigen::Vector3d x = evaluation.keypoint(t, keypoint_);
        const Eigen::Vector3d v = x - evaluation.keypoint(t - 1, keypoint_);
        const double root = std::sqrt(v.squaredNorm() + delta_ * delta_);
        const double speed = root - delta_;
        Eigen::Vector3d gradient;
        Eigen::Matrix3d hessian;
        field_->distance(x, &gradient, jacobian ? &hessian : nullptr);
        const double norm = gradient.norm();
        // Where the field is flat (unreachable plateaus) there is no flow to agree with.
        const bool flowing = norm > 1e-6;
        const Eigen::Vector3d f = flowing ? Eigen::Vector3d(-gradient / norm) : Eigen::Vector3d::Zero();
        const Eigen::Vector3d r = scale * (v - speed * f);
        for (unsigned int a = 0; a < d; ++a)
            residuals[(t - 1) * d + a] = r[a];
        if (!jacobian)
            continue;
        // dr/dv = I - f v^T / root; dr/dx (through f) = -speed df/dx, df/dx = -(I - f f^T) H / |grad|.
        Eigen::Matrix3d drdv = Eigen::Matrix3d::Identity() - f * v.transpose() / root;
        Eigen::Matrix3d dfdx = Eigen::Matrix3d::Zero();
        if (flowing)
            dfdx = -(Eigen::Matrix3d::Identity() - f * f.transpose()) * hessian / norm;
        const Eigen::Matrix3d drdx = scale * (drdv - speed * dfdx);
        const Eigen::Matrix3d drdxPrevious = -scale * drdv;
        for (unsigned int a = 0; a < d; ++a)
            for (unsigned int s = (t == 1 ? 1 : t - 1); s <= t; ++s)
            {
                const auto &J = evaluation.keypointJacobian(s, keypoint_);
                const Eigen::Matrix3d &D = s == t ? drdx : drdxPrevious;
                for (unsigned int j = 0; j < n_; ++j)
                    jacobian[entry++] = D.row(a).dot(J.col(j));
            }
    }
}
