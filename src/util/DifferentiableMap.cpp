#include "ompl_ip/util/DifferentiableMap.h"
#include "ompl_ip/util/Exception.h"

void ompl_ip::DifferentiableMap::hessian(const Eigen::Ref<const Eigen::VectorXd> & /*x*/,
                                         const Eigen::Ref<const Eigen::VectorXd> & /*weights*/,
                                         Eigen::Ref<Eigen::MatrixXd> /*hessian*/) const
{
    OMPL_IP_THROW("The map '" + name() + "' has no Hessian");
}
