#ifndef OMPL_IP_GEODESIC_GRID_INTERPOLATION_
#define OMPL_IP_GEODESIC_GRID_INTERPOLATION_

#include "ompl_ip/geodesic/RegularGrid.h"
#include "ompl_ip/util/DifferentiableMap.h"

#include <vector>

namespace ompl_ip
{
    /** \brief C2 interpolation of a scalar field sampled on a RegularGrid: the interpolating tensor-product cubic
        B-spline (bicubic in 2D, tricubic in 3D) with not-a-knot end conditions, never periodic. It interpolates
        the heat-method geodesic distance (Crane et al. 2013) for the optimizer, which uses its value, gradient
        and Hessian.

        <b>Scheme.</b> With \f$ u_a = (p_a - o_a) / h \f$ the grid coordinate along axis a and
        \f$ \beta(t) \f$ the uniform cubic B-spline,
        \f[ f(p) = \sum_{i,j,k} c_{ijk}\, \beta(u_x - i)\, \beta(u_y - j)\, \beta(u_z - k), \f]
        a sum over the \f$ 4^d \f$ coefficients around p (in 2D the z factor is absent). On the cell
        \f$ [i, i+1] \f$ with \f$ t = u - i \f$ the four weights of \f$ c_{i-1}, \dots, c_{i+2} \f$ are
        \f$ (1-t)^3/6,\ (3t^3 - 6t^2 + 4)/6,\ (-3t^3 + 3t^2 + 3t + 1)/6,\ t^3/6 \f$; the gradient and Hessian
        differentiate them (\f$ \partial_a = h^{-1} \partial_{u_a} \f$). The coefficients, one more layer than the
        nodes on each side of each axis, are prefiltered once in the constructor, axis by axis, so that \e f
        interpolates the values at every node, \f$ (c_{i-1} + 4 c_i + c_{i+1}) / 6 = f_i \f$, with the not-a-knot
        conditions at each end of each axis (the third derivative is continuous across the second and the
        second-to-last node: the fourth difference of the first five, and of the last five, coefficients is 0).

        <b>Why a C2 B-spline rather than Catmull-Rom.</b> The evaluation costs the same (\f$ 4^d \f$ coefficients),
        but the Hessian is continuous inside the grid, so the constraint and flow Jacobians the optimizer builds
        from it do not jump across cell faces (an interior-point Newton step sees a C2 Lagrangian), and the error
        is \f$ O(h^4) \f$ instead of \f$ O(h^3) \f$. The price: a global prefilter (linear in the grid size, in the
        constructor), and the ringing near a kink of the data (the cut locus of a distance field) is not local:
        it decays by a factor \f$ 2 - \sqrt 3 \approx 0.27 \f$ per node away from the kink.

        <b>Exactness.</b> Along an axis with at least 4 nodes the spline reproduces cubic polynomials exactly on
        the whole axis, border cells included; with 3 nodes quadratics (the end conditions become: third
        difference of the coefficients is 0), with 2 nodes linear functions (second difference 0). The tensor
        product is exact for products of such polynomials (e.g. \f$ x^3 y^2 z^3 \f$ on 4-node axes). Values at
        the nodes are reproduced up to rounding of the prefilter.

        <b>Outside the grid.</b> Each axis is extended linearly: where \f$ u_a < 0 \f$ (or \f$ u_a > n_a - 1 \f$)
        the four weights of that axis are their value plus their derivative at the border times the offset
        \f$ u_a \f$ (or \f$ u_a - (n_a - 1) \f$), so for a point outside across one face
        \f[ f(p) = f(q) + \partial_a f(q)\, (p_a - q_a), \quad q = \text{p clamped to the grid box}, \f]
        the value at the clamped point plus the normal derivative there times the offset (linear extrapolation);
        across an edge or a corner the extension is the tensor product of these (bilinear or trilinear in the
        offsets). The field stays defined and finite everywhere, and the gradient and Hessian returned are the
        exact derivatives of the value returned: the gradient is \f$ \nabla f(q) \f$ plus the cross terms
        \f$ \partial_a \partial_b f(q) (p_a - q_a) \f$ along the face, and the second derivative along the
        normal is 0. The value and the gradient are continuous across the border (C1); the Hessian jumps there.
        Nothing wraps around: a node only influences coefficients of its own grid.

        Input: the point (d = 2 or 3 coordinates). Output: one value. */
    class GridInterpolation : public DifferentiableMap
    {
    public:
        /** \brief The interpolation of \e values (one per node, stored as \e grid stores them, x-fastest) on
            \e grid. Throws ompl::Exception unless values.size() == grid.size(), every value is finite, the grid
            is 2D or 3D with a positive spacing, and every axis of it has at least 2 nodes (nz = 1 in 2D). */
        GridInterpolation(const RegularGrid &grid, Eigen::VectorXd values);

        /** \brief The grid dimension d (2 or 3). */
        unsigned int inputDimension() const override { return grid_.dimension; }

        /** \brief 1: the interpolated value. */
        unsigned int outputDimension() const override { return 1; }

        /** \brief "GridInterpolation 2D" or "GridInterpolation 3D". */
        std::string name() const override;

        /** \brief \f$ f(x) \f$ (1 value) at the point \e x (d coordinates). */
        void evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> value) const override;

        /** \brief The gradient \f$ \nabla f(x)^T \f$ (1 x d). */
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> jacobian) const override;

        /** \brief True: the Hessian is analytic. */
        bool hasHessian() const override { return true; }

        /** \brief \f$ w_0 \nabla^2 f(x) \f$ (d x d). */
        void hessian(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::Ref<const Eigen::VectorXd> &weights,
                     Eigen::Ref<Eigen::MatrixXd> hessian) const override;

        /** \brief The allocation-free kernel: the value at \e p (z ignored in 2D); when not null, \e gradient
            receives \f$ \nabla f(p) \f$ (z = 0 in 2D) and \e hessian receives \f$ \nabla^2 f(p) \f$ (3 x 3, the z
            row and column 0 in 2D). Work is skipped for the outputs not requested. */
        double compute(const Eigen::Vector3d &p, Eigen::Vector3d *gradient = nullptr,
                       Eigen::Matrix3d *hessian = nullptr) const;

        /** \brief The grid the values are sampled on. */
        const RegularGrid &grid() const { return grid_; }

        /** \brief The values at the nodes, as given to the constructor. */
        const Eigen::VectorXd &values() const { return values_; }

        /** \brief The bytes the node values and the spline's coefficients take. */
        std::size_t memoryBytes() const { return sizeof(double) * (values_.size() + coefficients_.size()); }

    private:
        /** \brief The kernel for dimension \e D (2 or 3), with derivatives up to \e Order (0, 1 or 2): the
            gradient is written when Order >= 1, the Hessian when Order == 2. */
        template <int D, int Order>
        double computeKernel(const Eigen::Vector3d &p, Eigen::Vector3d *gradient, Eigen::Matrix3d *hessian) const;

        /** \brief The grid the values are sampled on. */
        RegularGrid grid_;

        /** \brief The values at the nodes. */
        Eigen::VectorXd values_;

        /** \brief The B-spline coefficients, (nx + 2) (ny + 2) (nz + 2) in 3D and (nx + 2) (ny + 2) in 2D,
            x-fastest; coefficient \f$ c_{ijk} \f$ sits at (i + 1, j + 1, k + 1). */
        std::vector<double> coefficients_;

        /** \brief The strides of the coefficient array along y and z. */
        std::size_t strideY_{0}, strideZ_{0};

        /** \brief 1 / h. */
        double inverseSpacing_{1.0};
    };
}  // namespace ompl_ip

#endif
