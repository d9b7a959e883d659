#ifndef OMPL_IP_GEOMETRY_SOFTMIN_
#define OMPL_IP_GEOMETRY_SOFTMIN_

#include "ompl_ip/util/DifferentiableMap.h"

namespace ompl_ip
{
    /** \brief The smooth minimum of n values with temperature \f$ \beta \f$:
        \f[ \mathrm{softmin}_\beta(d) = -\frac{1}{\beta} \log \sum_i e^{-\beta d_i}
            = m - \frac{1}{\beta} \log \sum_i e^{-\beta (d_i - m)}, \quad m = \min_i d_i, \f]
        evaluated in the second, shifted form so that no exponential overflows or underflows to a zero sum, for
        any values and any temperature.

        It is a lower bound of the minimum: \f$ m - \log(n)/\beta \le \mathrm{softmin} \le m \f$, so a constraint
        softmin \f$ \ge \f$ margin implies every value \f$ \ge \f$ margin.

        Gradient: the weights \f$ w_i = e^{-\beta (d_i - m)} / \sum_j e^{-\beta (d_j - m)} \f$ (they sum to one).
        Hessian: \f$ -\beta (\mathrm{diag}(w) - w w^T) \f$.

        Input: n values. Output: one value. */
    class Softmin : public DifferentiableMap
    {
    public:
        /** \brief A softmin of \e count values with temperature \e temperature (> 0; larger is closer to min). */
        Softmin(unsigned int count, double temperature);

        unsigned int inputDimension() const override { return count_; }
        unsigned int outputDimension() const override { return 1; }
        std::string name() const override { return "Softmin"; }
        void evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> value) const override;
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> jacobian) const override;
        bool hasHessian() const override { return true; }
        void hessian(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::Ref<const Eigen::VectorXd> &weights,
                     Eigen::Ref<Eigen::MatrixXd> hessian) const override;

        /** \brief The softmin of \e values at \e temperature; when \e weights is not null it receives the
            gradient (same size as \e values). Allocation-free when \e weights already has the right size. */
        static double compute(const Eigen::Ref<const Eigen::VectorXd> &values, double temperature,
                              Eigen::Ref<Eigen::VectorXd> *weights = nullptr);

        /** \brief The temperature \f$ \beta \f$. */
        double temperature() const { return temperature_; }

    private:
        /** \brief How many values are combined. */
        unsigned int count_;

        /** \brief The temperature \f$ \beta \f$. */
        double temperature_;
    };
}  // namespace ompl_ip

#endif
