#ifndef OMPL_IP_UTIL_DIFFERENTIABLE_MAP_
#define OMPL_IP_UTIL_DIFFERENTIABLE_MAP_

#include <Eigen/Core>

#include <memory>
#include <string>

namespace ompl_ip
{
    /** \brief A smooth (or piecewise smooth) map \f$ f : \mathbb{R}^n \to \mathbb{R}^m \f$ with an analytic
        Jacobian and, optionally, an analytic Hessian.

        This is the one interface every differentiable quantity of the project implements: signed distances,
        the softmin, keypoint kinematics, and later the optimizer's residuals, the geodesic field and its
        splines. Because they share it, one finite-difference checker (tests/common/FiniteDifference.h) verifies
        all of them.

        The input \f$ x \f$ is a point of \f$ \mathbb{R}^n \f$: where a map is defined on a manifold (SE(3)), the
        map's input is a chart around a reference point (rotation increments), so that plain vector
        perturbations are the retraction the derivatives refer to.

        The virtual methods are the uniform interface (tests, composition); classes used in the optimizer's inner
        loop also offer an allocation-free kernel with fixed-size types, which these methods call. */
    class DifferentiableMap
    {
    public:
        virtual ~DifferentiableMap() = default;

        /** \brief The input dimension n. */
        virtual unsigned int inputDimension() const = 0;

        /** \brief The output dimension m. */
        virtual unsigned int outputDimension() const = 0;

        /** \brief A short name for messages and test reports. */
        virtual std::string name() const = 0;

        /** \brief Write \f$ f(x) \f$ (size m) into \e value. */
        virtual void evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> value) const = 0;

        /** \brief Write the Jacobian \f$ \partial f / \partial x \f$ (m x n) into \e jacobian. */
        virtual void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x,
                              Eigen::Ref<Eigen::MatrixXd> jacobian) const = 0;

        /** \brief Whether hessian() is implemented. */
        virtual bool hasHessian() const { return false; }

        /** \brief Write the weighted sum of the output Hessians \f$ \sum_i w_i \nabla^2 f_i(x) \f$ (n x n) into
            \e hessian. For a scalar map (m = 1) with \e weights = [1] this is the Hessian itself; for the
            optimizer it is the constraint curvature of the Lagrangian. The default throws. */
        virtual void hessian(const Eigen::Ref<const Eigen::VectorXd> &x,
                             const Eigen::Ref<const Eigen::VectorXd> &weights,
                             Eigen::Ref<Eigen::MatrixXd> hessian) const;
    };

    /** \brief Shared pointer to a DifferentiableMap. */
    using DifferentiableMapPtr = std::shared_ptr<DifferentiableMap>;
}  // namespace ompl_ip

#endif
