#include "FiniteDifference.h"

#include <limits>
#include <sstream>

namespace
{
    ::testing::AssertionResult compare(const std::string &what, const std::string &name,
                                       const Eigen::MatrixXd &analytic, const Eigen::MatrixXd &numeric,
                                       const ompl_ip::test::Tolerance &tolerance, const Eigen::VectorXd &x)
    {
        for (Eigen::Index i = 0; i < analytic.rows(); ++i)
            for (Eigen::Index j = 0; j < analytic.cols(); ++j)
            {
                const double error = std::abs(analytic(i, j) - numeric(i, j));
                if (!(error <= tolerance.absolute + tolerance.relative * std::abs(numeric(i, j))))
                {
                    std::ostringstream out;
                    out << name << ": " << what << " entry (" << i << ", " << j << ") is " << analytic(i, j)
                        << ", finite differences give " << numeric(i, j) << " at x = [" << x.transpose() << "]\n"
                        << "analytic:\n"
                        << analytic << "\nnumeric:\n"
                        << numeric;
                    return ::testing::AssertionFailure() << out.str();
                }
            }
        return ::testing::AssertionSuccess();
    }
}  // namespace

Eigen::MatrixXd ompl_ip::test::numericJacobian(const DifferentiableMap &map, const Eigen::VectorXd &x, double step)
{
    const unsigned int n = map.inputDimension(), m = map.outputDimension();
    Eigen::MatrixXd J(m, n);
    Eigen::VectorXd plus(m), minus(m);
    for (unsigned int j = 0; j < n; ++j)
    {
        Eigen::VectorXd xp = x, xm = x;
        xp[j] += step;
        xm[j] -= step;
        map.evaluate(xp, plus);
        map.evaluate(xm, minus);
        J.col(j) = (plus - minus) / (2.0 * step);
    }
    return J;
}

::testing::AssertionResult ompl_ip::test::jacobianMatches(const DifferentiableMap &map, const Eigen::VectorXd &x,
                                                          const Tolerance &tolerance)
{
    const unsigned int n = map.inputDimension(), m = map.outputDimension();
    if (static_cast<unsigned int>(x.size()) != n)
        return ::testing::AssertionFailure()
               << map.name() << ": the point has size " << x.size() << ", the map takes " << n;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Eigen::VectorXd value = Eigen::VectorXd::Constant(m, nan);
    map.evaluate(x, value);
    if (!value.allFinite())
        return ::testing::AssertionFailure()
               << map.name() << ": evaluate() left non-finite values: " << value.transpose();
    Eigen::MatrixXd analytic = Eigen::MatrixXd::Constant(m, n, nan);
    map.jacobian(x, analytic);
    if (!analytic.allFinite())
        return ::testing::AssertionFailure() << map.name() << ": jacobian() left non-finite entries:\n" << analytic;
    return compare("Jacobian", map.name(), analytic, numericJacobian(map, x, tolerance.step), tolerance, x);
}

::testing::AssertionResult ompl_ip::test::hessianMatches(const DifferentiableMap &map, const Eigen::VectorXd &x,
                                                         const Eigen::VectorXd &weights, const Tolerance &tolerance)
{
    if (!map.hasHessian())
        return ::testing::AssertionFailure() << map.name() << " has no Hessian";
    const unsigned int n = map.inputDimension(), m = map.outputDimension();
    Eigen::MatrixXd analytic = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::quiet_NaN());
    map.hessian(x, weights, analytic);
    if (!analytic.allFinite())
        return ::testing::AssertionFailure() << map.name() << ": hessian() left non-finite entries:\n" << analytic;
    if (!analytic.isApprox(analytic.transpose(), 1e-12) && (analytic - analytic.transpose()).norm() > 1e-12)
        return ::testing::AssertionFailure() << map.name() << ": the Hessian is not symmetric:\n" << analytic;

    Eigen::MatrixXd numeric(n, n);
    Eigen::MatrixXd Jp(m, n), Jm(m, n);
    for (unsigned int j = 0; j < n; ++j)
    {
        Eigen::VectorXd xp = x, xm = x;
        xp[j] += tolerance.step;
        xm[j] -= tolerance.step;
        map.jacobian(xp, Jp);
        map.jacobian(xm, Jm);
        numeric.col(j) = ((Jp - Jm).transpose() * weights) / (2.0 * tolerance.step);
    }
    return compare("Hessian", map.name(), analytic, numeric, tolerance, x);
}
