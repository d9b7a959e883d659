#include "ompl_ip/geometry/Softmin.h"
#include "ompl_ip/util/Exception.h"

#include <cmath>

ompl_ip::Softmin::Softmin(unsigned int count, double temperature) : count_(count), temperature_(temperature)
{
    OMPL_IP_REQUIRE(count > 0, "A softmin needs at least one value");
    OMPL_IP_REQUIRE(temperature > 0.0 && std::isfinite(temperature), "The softmin temperature must be positive");
}

double ompl_ip::Softmin::compute(const Eigen::Ref<const Eigen::VectorXd> &values, double temperature,
                                 Eigen::Ref<Eigen::VectorXd> *weights)
{
    const double minimum = values.minCoeff();
    double sum = 0.0;
    for (Eigen::Index i = 0; i < values.size(); ++i)
    {
        const double e = std::exp(-temperature * (values[i] - minimum));
        sum += e;
        if (weights)
            (*weights)[i] = e;
    }
    if (weights)
        *weights /= sum;
    return minimum - std::log(sum) / temperature;
}

void ompl_ip::Softmin::evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> value) const
{
    value[0] = compute(x, temperature_);
}

void ompl_ip::Softmin::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> jacobian) const
{
    Eigen::VectorXd w(x.size());
    Eigen::Ref<Eigen::VectorXd> ref(w);
    compute(x, temperature_, &ref);
    jacobian = w.transpose();
}

void ompl_ip::Softmin::hessian(const Eigen::Ref<const Eigen::VectorXd> &x,
                               const Eigen::Ref<const Eigen::VectorXd> &weights,
                               Eigen::Ref<Eigen::MatrixXd> hessian) const
{
    Eigen::VectorXd w(x.size());
    Eigen::Ref<Eigen::VectorXd> ref(w);
    compute(x, temperature_, &ref);
    hessian = -weights[0] * temperature_ * (Eigen::MatrixXd(w.asDiagonal()) - w * w.transpose());
}
