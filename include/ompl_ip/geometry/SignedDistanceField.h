#ifndef OMPL_IP_GEOMETRY_SIGNED_DISTANCE_FIELD_
#define OMPL_IP_GEOMETRY_SIGNED_DISTANCE_FIELD_

#include "ompl_ip/util/DifferentiableMap.h"

#include <Eigen/Core>

#include <memory>

namespace ompl_ip
{
    /** \brief The signed distance \f$ \sigma(p) \f$ from a workspace point to one obstacle of a scene, or to a
        whole mesh world: positive outside, negative inside, with its gradient and Hessian. The optimizer's
        collision constraints and the workspace geometry map see obstacles only through this interface; the
        exact box distance (BoxSignedDistance) and the interpolated mesh distance grid (MeshDistanceGrid)
        implement it.

        Input: a point (dimension 2 or 3). Output: one value. The DifferentiableMap methods are implemented here
        through compute(). */
    class SignedDistanceField : public DifferentiableMap
    {
    public:
        /** \brief The signed distance at a world point \e p (z ignored in 2D), with its gradient (size 3, z = 0 in
            2D) and, when \e hessian is not null, its Hessian (3 x 3). The allocation-free kernel. */
        virtual double compute(const Eigen::Vector3d &p, Eigen::Vector3d *gradient = nullptr,
                               Eigen::Matrix3d *hessian = nullptr) const = 0;

        /** \brief Whether this field is the distance to many separate surfaces at once (a world mesh): the
            optimizer then gives each keypoint its own collision row, since one softmin row over the keypoints
            cannot hold a body between two opposite walls of the same field. False for a single box. */
        virtual bool coversManyObstacles() const { return false; }

        /** \brief Whether the field is a convex function of the point (the signed distance to one convex obstacle),
            so that its minimum along a segment is its only local minimum there (SegmentSignedDistance). */
        virtual bool isConvex() const { return false; }

        /** \brief A bound on the error of compute()'s value: where |value| exceeds it, its sign is certain. 0 for
            exact fields (boxes), the grid spacing for an interpolated grid. */
        virtual double errorBound() const { return 0.0; }

        unsigned int outputDimension() const override { return 1; }
        void evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> value) const override;
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> jacobian) const override;
        bool hasHessian() const override { return true; }
        void hessian(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::Ref<const Eigen::VectorXd> &weights,
                     Eigen::Ref<Eigen::MatrixXd> hessian) const override;
    };

    /** \brief Shared pointer to an immutable signed distance field. */
    using SignedDistanceFieldPtr = std::shared_ptr<const SignedDistanceField>;
}  // namespace ompl_ip

#endif
