#include "ompl_ip/geometry/Softmin.h"
#include "ompl_ip/util/Exception.h"

#include <gtest/gtest.h>

#include <random>

using namespace ompl_ip;

TEST(Softmin, IsALowerBoundWithinLogNOverTemperature)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (double temperature : {1.0, 10.0, 100.0, 1e4})
        for (int trial = 0; trial < 100; ++trial)
        {
            Eigen::VectorXd d(8);
            for (Eigen::Index i = 0; i < d.size(); ++i)
                d[i] = uniform(rng);
            const double s = Softmin::compute(d, temperature);
            EXPECT_LE(s, d.minCoeff() + 1e-15);
            EXPECT_GE(s, d.minCoeff() - std::log(8.0) / temperature - 1e-15);
        }
}

TEST(Softmin, IsStableForExtremeValuesAndTemperatures)
{
    // Without the shift, exp(-1e6 * 1e3) underflows to 0 and the log of the sum is -inf.
    Eigen::VectorXd d(3);
    d << 1e3, 1e3 + 1.0, 2e3;
    EXPECT_NEAR(Softmin::compute(d, 1e6), 1e3, 1e-9);
    // And exp(+1e6 * 1e3) would overflow for negative values.
    d << -1e3, 5.0, 7.0;
    Eigen::VectorXd w(3);
    Eigen::Ref<Eigen::VectorXd> ref(w);
    EXPECT_NEAR(Softmin::compute(d, 1e6, &ref), -1e3, 1e-9);
    EXPECT_TRUE(w.allFinite());
    EXPECT_NEAR(w[0], 1.0, 1e-12);
    EXPECT_NEAR(w.sum(), 1.0, 1e-12);
}

TEST(Softmin, EqualValuesShareTheGradient)
{
    Eigen::VectorXd d = Eigen::VectorXd::Constant(4, 0.25);
    Eigen::VectorXd w(4);
    Eigen::Ref<Eigen::VectorXd> ref(w);
    EXPECT_NEAR(Softmin::compute(d, 10.0, &ref), 0.25 - std::log(4.0) / 10.0, 1e-15);
    EXPECT_TRUE(w.isApprox(Eigen::VectorXd::Constant(4, 0.25)));
}

TEST(Softmin, RejectsBadTemperature)
{
    EXPECT_THROW(Softmin(3, 0.0), ompl::Exception);
    EXPECT_THROW(Softmin(3, std::nan("")), ompl::Exception);
    EXPECT_THROW(Softmin(0, 1.0), ompl::Exception);
}
