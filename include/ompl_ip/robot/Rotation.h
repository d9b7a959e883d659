#ifndef OMPL_IP_ROBOT_ROTATION_
#define OMPL_IP_ROBOT_ROTATION_

#include <Eigen/Geometry>

namespace ompl_ip
{
    namespace rotation
    {
        /** \brief The skew-symmetric matrix \f$ [v]_\times \f$ with \f$ [v]_\times u = v \times u \f$. */
        Eigen::Matrix3d skew(const Eigen::Vector3d &v);

        /** \brief The exponential map of SO(3): the rotation by angle \f$ |\omega| \f$ about \f$ \omega \f$
            (Rodrigues' formula, with Taylor series near zero). */
        Eigen::Matrix3d exp(const Eigen::Vector3d &omega);

        /** \brief The logarithm of SO(3): the rotation vector of \e R, angle in [0, pi]. */
        Eigen::Vector3d log(const Eigen::Matrix3d &R);

        /** \brief The right Jacobian of SO(3): \f$ \mathrm{Exp}(\omega + \delta) \approx \mathrm{Exp}(\omega)
            \mathrm{Exp}(J_r(\omega) \delta) \f$. */
        Eigen::Matrix3d rightJacobian(const Eigen::Vector3d &omega);

        /** \brief The angle wrapped into [-pi, pi). */
        double wrapAngle(double angle);
    }  // namespace rotation
}  // namespace ompl_ip

#endif
