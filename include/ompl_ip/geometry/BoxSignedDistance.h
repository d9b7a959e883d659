#ifndef OMPL_IP_GEOMETRY_BOX_SIGNED_DISTANCE_
#define OMPL_IP_GEOMETRY_BOX_SIGNED_DISTANCE_

#include "ompl_ip/geometry/OrientedBox.h"
#include "ompl_ip/geometry/SignedDistanceField.h"

namespace ompl_ip
{
    /** \brief The exact signed distance \f$ \sigma(p) \f$ from a point to an oriented box, in 2D or 3D:
        positive outside (the Euclidean distance to the box), negative inside (minus the distance to the nearest
        face), zero on the surface.

        In the box frame, with \f$ l = R^T (p - c) \f$ and half extents \f$ h \f$, let \f$ d = |l| - h \f$. Outside
        (some \f$ d_i > 0 \f$), \f$ \sigma = \| \max(d, 0) \| \f$; inside, \f$ \sigma = \max_i d_i \f$.

        The gradient is the unit vector from the nearest surface point (outside) or the outward normal of the
        nearest face (inside). The Hessian is zero in face regions and inside; in edge and corner regions it is
        \f$ (I - n n^T) / \sigma \f$ on the active axes, which grows without bound as \f$ \sigma \to 0 \f$: it is
        bounded by using \f$ \max(\sigma, 1/\kappa_{max}) \f$, with \f$ \kappa_{max} \f$ = maxCurvature().

        Input: a point (dimension 2 or 3, the box's). Output: one value. */
    class BoxSignedDistance : public SignedDistanceField
    {
    public:
        /** \brief The signed distance to \e box; \e maxCurvature bounds the Hessian near edges and corners. */
        explicit BoxSignedDistance(const OrientedBox &box, double maxCurvature = 100.0);

        unsigned int inputDimension() const override { return box_.dimension; }
        std::string name() const override { return "BoxSignedDistance"; }

        /** \brief The signed distance at a world point \e p (z ignored in 2D), with its gradient (world frame,
            size 3, z = 0 in 2D) and, when \e hessian is not null, the bounded Hessian (3 x 3). This is the
            allocation-free kernel the other methods call. */
        double compute(const Eigen::Vector3d &p, Eigen::Vector3d *gradient = nullptr,
                       Eigen::Matrix3d *hessian = nullptr) const override;

        /** \brief True: the signed distance to a box is convex (outside, the distance to a convex set; inside, the
            largest of the faces' signed distances, a maximum of linear functions). */
        bool isConvex() const override { return true; }

        /** \brief The box. */
        const OrientedBox &box() const { return box_; }

        /** \brief The bound on the Hessian's norm near edges and corners. */
        double maxCurvature() const { return maxCurvature_; }

    private:
        /** \brief The box this is the distance to. */
        OrientedBox box_;

        /** \brief Half extents, cached. */
        Eigen::Vector3d half_;

        /** \brief Bound on the curvature (1 / the smallest radius used in the Hessian). */
        double maxCurvature_;
    };
}  // namespace ompl_ip

#endif
