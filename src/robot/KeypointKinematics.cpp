#include "ompl_ip/robot/KeypointKinematics.h"
#include "ompl_ip/robot/Rotation.h"

#include <cmath>

ompl_ip::KeypointKinematics::KeypointKinematics(const KeypointRobot &robot, const Eigen::Matrix3d &reference)
    : robot_(robot), reference_(reference)
{
}

Eigen::Vector3d ompl_ip::KeypointKinematics::keypoint(const Eigen::Ref<const Eigen::VectorXd> &q, unsigned int k,
                                                      Eigen::Ref<Eigen::MatrixXd> *jacobian) const
{
    const Eigen::Vector3d &b = robot_.keypoints()[k].position;
    if (robot_.dimension() == 2)
    {
        const double c = std::cos(q[2]), s = std::sin(q[2]);
        const Eigen::Vector3d rotated(c * b.x() - s * b.y(), s * b.x() + c * b.y(), 0.0);
        if (jacobian)
        {
            jacobian->setZero();
            (*jacobian)(0, 0) = 1.0;
            (*jacobian)(1, 1) = 1.0;
            (*jacobian)(0, 2) = -rotated.y();
            (*jacobian)(1, 2) = rotated.x();
        }
        return Eigen::Vector3d(q[0], q[1], 0.0) + rotated;
    }

    const Eigen::Vector3d omega = q.segment<3>(3);
    const Eigen::Matrix3d R = reference_ * rotation::exp(omega);
    if (jacobian)
    {
        jacobian->leftCols<3>().setIdentity();
        jacobian->rightCols<3>() = -R * rotation::skew(b) * rotation::rightJacobian(omega);
    }
    return q.head<3>() + R * b;
}

void ompl_ip::KeypointKinematics::evaluate(const Eigen::Ref<const Eigen::VectorXd> &q,
                                           Eigen::Ref<Eigen::VectorXd> value) const
{
    const unsigned int d = robot_.dimension();
    for (unsigned int k = 0; k < robot_.keypointCount(); ++k)
        value.segment(d * k, d) = keypoint(q, k).head(d);
}

void ompl_ip::KeypointKinematics::jacobian(const Eigen::Ref<const Eigen::VectorXd> &q,
                                           Eigen::Ref<Eigen::MatrixXd> jacobian) const
{
    const unsigned int d = robot_.dimension();
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6> block(3, inputDimension());
    Eigen::Ref<Eigen::MatrixXd> ref(block);
    for (unsigned int k = 0; k < robot_.keypointCount(); ++k)
    {
        keypoint(q, k, &ref);
        jacobian.middleRows(d * k, d) = block.topRows(d);
    }
}

void ompl_ip::KeypointKinematics::hessian(const Eigen::Ref<const Eigen::VectorXd> &q,
                                          const Eigen::Ref<const Eigen::VectorXd> &weights,
                                          Eigen::Ref<Eigen::MatrixXd> hessian) const
{
    if (robot_.dimension() != 2)
    {
        DifferentiableMap::hessian(q, weights, hessian);
        return;
    }
    // d^2/dtheta^2 of R(theta) b is -R(theta) b; every other second derivative vanishes.
    hessian.setZero();
    const double c = std::cos(q[2]), s = std::sin(q[2]);
    for (unsigned int k = 0; k < robot_.keypointCount(); ++k)
    {
        const Eigen::Vector3d &b = robot_.keypoints()[k].position;
        hessian(2, 2) -= weights[2 * k] * (c * b.x() - s * b.y()) + weights[2 * k + 1] * (s * b.x() + c * b.y());
    }
}
