#ifndef OMPL_IP_GEOMETRY_SEGMENT_SIGNED_DISTANCE_
#define OMPL_IP_GEOMETRY_SEGMENT_SIGNED_DISTANCE_

#include "ompl_ip/geometry/SignedDistanceField.h"

namespace ompl_ip
{
    /** \brief The smallest signed distance of a field along a segment, the clearance a point keeps while it
        sweeps from \e a to \e b:
        \f[ D(a, b) = \min_{s \in [0, 1]} \sigma(a + s (b - a)) . \f]

        <b>Convex fields</b> (SignedDistanceField::isConvex(): the signed distance to one convex obstacle, a box, is
        a convex function of the point) make \f$ f(s) = \sigma(a + s (b - a)) \f$ convex on [0, 1], so its minimum
        is where the directional derivative \f$ f'(s) = \nabla\sigma \cdot (b - a) \f$ changes sign (or an end,
        where it does not): found by a safeguarded secant on \f$ f' \f$ to \f$ 10^{-12} \f$ in s. This is the exact
        swept clearance of a point (a capsule of radius r keeps \f$ D - r \f$).

        <b>Other fields</b> (a mesh world's interpolated grid) are sampled every half errorBound() (the grid spacing)
        along the segment, and the best sample's neighbourhood is searched the same way: exact for every feature
        wider than half a cell, which is what the grid resolves at all.

        <b>Derivatives</b> (Danskin): at the minimizer \f$ s^* \f$ with \f$ p^* = a + s^*(b - a) \f$,
        \f$ \partial D / \partial a = (1 - s^*) g \f$ and \f$ \partial D / \partial b = s^* g \f$, where \e g is the
        field's gradient at \f$ p^* \f$; where the field's gradient jumps there (a box's interior, between the
        faces), \e g is the convex combination of the one-sided gradients whose derivative along the segment
        vanishes, so D stays differentiable across such kinks. No Hessian: the optimizer's collision curvature
        uses first derivatives only.

        Input: (a, b), 2 d values (d = 2 or 3, the field's dimension). Output: one value. */
    class SegmentSignedDistance : public DifferentiableMap
    {
    public:
        /** \brief The result of one evaluation. */
        struct Minimum
        {
            double value;              //!< D(a, b)
            double parameter;          //!< s* in [0, 1]
            Eigen::Vector3d gradient;  //!< g: dD/da = (1 - s*) g, dD/db = s* g
        };

        /** \brief The swept distance of \e field (of dimension \e dimension). */
        SegmentSignedDistance(SignedDistanceFieldPtr field, unsigned int dimension);

        /** \brief D along the segment from \e a to \e b (z ignored in 2D). The allocation-free kernel. */
        static Minimum compute(const SignedDistanceField &field, const Eigen::Vector3d &a, const Eigen::Vector3d &b);

        unsigned int inputDimension() const override { return 2 * dimension_; }
        unsigned int outputDimension() const override { return 1; }
        std::string name() const override { return "SegmentSignedDistance"; }
        void evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> value) const override;
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> jacobian) const override;

    private:
        /** \brief The field. */
        SignedDistanceFieldPtr field_;

        /** \brief 2 or 3. */
        unsigned int dimension_;

        /** \brief The ends a and b of input \e x. */
        std::pair<Eigen::Vector3d, Eigen::Vector3d> ends(const Eigen::Ref<const Eigen::VectorXd> &x) const;
    };
}  // namespace ompl_ip

#endif
