#include "ompl_ip/geometry/SignedDistanceField.h"

namespace
{
    Eigen::Vector3d toPoint(const Eigen::Ref<const Eigen::VectorXd> &x)
    {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        p.head(x.size()) = x;
        return p;
    }
}  // namespace

void ompl_ip::SignedDistanceField::evaluate(const Eigen::Ref<const Eigen::VectorXd> &x,
                                            Eigen::Ref<Eigen::VectorXd> value) const
{
    value[0] = compute(toPoint(x));
}

void ompl_ip::SignedDistanceField::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                            Eigen::Ref<Eigen::MatrixXd> jacobian) const
{
    Eigen::Vector3d gradient;
    compute(toPoint(x), &gradient);
    jacobian = gradient.head(inputDimension()).transpose();
}

void ompl_ip::SignedDistanceField::hessian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                           const Eigen::Ref<const Eigen::VectorXd> &weights,
                                           Eigen::Ref<Eigen::MatrixXd> hessian) const
{
    Eigen::Vector3d gradient;
    Eigen::Matrix3d h;
    compute(toPoint(x), &gradient, &h);
    const unsigned int d = inputDimension();
    hessian = weights[0] * h.topLeftCorner(d, d);
}
