#ifndef OMPL_IP_TESTS_FINITE_DIFFERENCE_
#define OMPL_IP_TESTS_FINITE_DIFFERENCE_

#include "ompl_ip/util/DifferentiableMap.h"

#include <gtest/gtest.h>

namespace ompl_ip
{
    namespace test
    {
        /** \brief Tolerances of a derivative check: an entry passes when |analytic - numeric| <= absolute +
            relative * |numeric|. */
        struct Tolerance
        {
            double absolute{1e-6};
            double relative{1e-6};
            double step{1e-6};  //!< central-difference step
        };

        /** \brief The Jacobian of \e map at \e x by central differences. */
        Eigen::MatrixXd numericJacobian(const DifferentiableMap &map, const Eigen::VectorXd &x, double step);

        /** \brief The analytic Jacobian of \e map at \e x agrees with central differences, every entry.
            Also checks sizes and that evaluate() and jacobian() fill NaN-initialised storage with finite
            values. */
        ::testing::AssertionResult jacobianMatches(const DifferentiableMap &map, const Eigen::VectorXd &x,
                                                   const Tolerance &tolerance = Tolerance());

        /** \brief The analytic weighted Hessian sum_i w_i H_i agrees with central differences of the weighted
            Jacobian w^T J, and is symmetric. */
        ::testing::AssertionResult hessianMatches(const DifferentiableMap &map, const Eigen::VectorXd &x,
                                                  const Eigen::VectorXd &weights,
                                                  const Tolerance &tolerance = Tolerance());
    }  // namespace test
}  // namespace ompl_ip

#endif
