#include "ompl_ip/geometry/BoxSignedDistance.h"
#include "ompl_ip/util/Exception.h"

#include <cmath>

ompl_ip::BoxSignedDistance::BoxSignedDistance(const OrientedBox &box, double maxCurvature)
    : box_(box), half_(box.halfExtents()), maxCurvature_(maxCurvature)
{
    OMPL_IP_REQUIRE(box.dimension == 2 || box.dimension == 3, "A box must be planar (2) or spatial (3)");
    OMPL_IP_REQUIRE(half_.head(box.dimension).minCoeff() > 0.0, "Box extents must be positive");
    OMPL_IP_REQUIRE(maxCurvature > 0.0, "The curvature bound must be positive");
    if (box.dimension == 2)
        half_.z() = 0.0;
}

double ompl_ip::BoxSignedDistance::compute(const Eigen::Vector3d &p, Eigen::Vector3d *gradient,
                                           Eigen::Matrix3d *hessian) const
{
    const unsigned int dim = box_.dimension;
    Eigen::Vector3d local = box_.rotation.transpose() * (p - box_.center);
    if (dim == 2)
        local.z() = 0.0;

    Eigen::Vector3d sign, excess;
    for (unsigned int i = 0; i < 3; ++i)
    {
        sign[i] = local[i] < 0.0 ? -1.0 : 1.0;
        excess[i] = i < dim ? std::abs(local[i]) - half_[i] : -INFINITY;
    }

    Eigen::Vector3d localGradient = Eigen::Vector3d::Zero();
    Eigen::Matrix3d localHessian = Eigen::Matrix3d::Zero();
    double distance;
    if (excess.maxCoeff() > 0.0)
    {
        // Outside: distance to the nearest point of the box, found by clamping.
        const Eigen::Vector3d positive = excess.cwiseMax(0.0);
        distance = positive.norm();
        const Eigen::Vector3d normal = positive / distance;
        localGradient = sign.cwiseProduct(normal);
        if (hessian)
        {
            const double radius = std::max(distance, 1.0 / maxCurvature_);
            for (unsigned int i = 0; i < dim; ++i)
                for (unsigned int j = 0; j < dim; ++j)
                    if (positive[i] > 0.0 && positive[j] > 0.0)
                        localHessian(i, j) =
                            sign[i] * sign[j] * ((i == j ? 1.0 : 0.0) - normal[i] * normal[j]) / radius;
        }
    }
    else
    {
        // Inside: minus the distance to the nearest face.
        unsigned int face;
        distance = excess.maxCoeff(&face);
        localGradient[face] = sign[face];
    }

    if (gradient)
        *gradient = box_.rotation * localGradient;
    if (hessian)
        *hessian = box_.rotation * localHessian * box_.rotation.transpose();
    return distance;
}
