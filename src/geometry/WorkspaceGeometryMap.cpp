#include "ompl_ip/geometry/WorkspaceGeometryMap.h"
#include "ompl_ip/util/Exception.h"

#include <cmath>

ompl_ip::WorkspaceGeometryMap::WorkspaceGeometryMap(ScenePtr scene, double alpha, double rho)
    : scene_(std::move(scene)), alpha_(alpha), rho_(rho)
{
    OMPL_IP_REQUIRE(scene_ != nullptr, "The workspace geometry map needs a scene");
    OMPL_IP_REQUIRE(alpha > 0.0 && rho > 0.0 && std::isfinite(alpha) && std::isfinite(rho),
                    "The workspace geometry map needs a positive amplitude and length scale");
}

void ompl_ip::WorkspaceGeometryMap::compute(const Eigen::Vector3d &p, Eigen::Ref<Eigen::VectorXd> values,
                                            Eigen::Ref<Eigen::MatrixXd> *jacobian) const
{
    const auto &sdfs = scene_->obstacleDistances();
    const Eigen::Index M = static_cast<Eigen::Index>(sdfs.size());
    const unsigned int d = scene_->dimension();
    Eigen::Vector3d gradient;
    for (Eigen::Index j = 0; j < M; ++j)
    {
        const double sigma = sdfs[j]->compute(p, jacobian ? &gradient : nullptr);
        const double potential = alpha_ * std::exp(-sigma / rho_);
        values[j] = potential;
        if (jacobian)
            jacobian->row(j) = (-potential / rho_) * gradient.transpose();
    }
    values.tail(d) = p.head(d);
    if (jacobian)
    {
        jacobian->bottomRows(d).setZero();
        for (unsigned int a = 0; a < d; ++a)
            (*jacobian)(M + a, a) = 1.0;
    }
}

void ompl_ip::WorkspaceGeometryMap::evaluate(const Eigen::Ref<const Eigen::VectorXd> &x,
                                             Eigen::Ref<Eigen::VectorXd> value) const
{
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    p.head(x.size()) = x;
    compute(p, value, nullptr);
}

void ompl_ip::WorkspaceGeometryMap::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                             Eigen::Ref<Eigen::MatrixXd> jacobian) const
{
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    p.head(x.size()) = x;
    Eigen::VectorXd values(outputDimension());
    Eigen::MatrixXd full(outputDimension(), 3);
    Eigen::Ref<Eigen::MatrixXd> ref(full);
    compute(p, values, &ref);
    jacobian = full.leftCols(x.size());
}
