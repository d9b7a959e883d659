#include "ompl_ip/robot/KeypointKinematics.h"
#include "ompl_ip/robot/Rotation.h"

#include <cmath>

ompl_ip::KeypointKinematics::KeypointKinematics(const KeypointRobot &robot, const Eigen::Matrix3d &reference)
    : robot_(robot), reference_(reference)
{
}

ompl_ip::KeypointKinematics::Frame ompl_ip::KeypointKinematics::frame(const Eigen::Ref<const Eigen::VectorXd> &q) const
{
    Frame frame;
    if (robot_.dimension() == 2)
    {
        frame.origin = Eigen::Vector3d(q[0], q[1], 0.0);
        frame.rotation = Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
        frame.rightJacobian.setIdentity();
    }
    else
    {
        const Eigen::Vector3d omega = q.segment<3>(3);
        frame.origin = q.head<3>();
        frame.rotation = reference_ * rotation::exp(omega);
        frame.rightJacobian = rotation::rightJacobian(omega);
    }
    return frame;
}

Eigen::Vector3d ompl_ip::KeypointKinematics::keypoint(const Eigen::Ref<const Eigen::VectorXd> &q, unsigned int k,
                                                      Eigen::Ref<Eigen::MatrixXd> *jacobian) const
{
    return keypoint(frame(q), k, jacobian);
}

Eigen::Vector3d ompl_ip::KeypointKinematics::keypoint(const Frame &frame, unsigned int k,
                                                      Eigen::Ref<Eigen::MatrixXd> *jacobian) const
{
    const Eigen::Vector3d &b = robot_.keypoints()[k].position;
    if (jacobian)
    {
        rotatedVectorJacobian(frame, b, *jacobian);
        jacobian->leftCols(robot_.dimension()).setIdentity();
    }
    return frame.origin + frame.rotation * b;
}

void ompl_ip::KeypointKinematics::rotatedVectorJacobian(const Frame &frame, const Eigen::Vector3d &v,
                                                        Eigen::Ref<Eigen::MatrixXd> jacobian) const
{
    const unsigned int d = robot_.dimension();
    jacobian.leftCols(d).setZero();
    if (d == 2)
    {
        const Eigen::Vector3d rotated = frame.rotation * v;
        jacobian.col(2) = Eigen::Vector3d(-rotated.y(), rotated.x(), 0.0);
    }
    else
        jacobian.rightCols<3>() = -frame.rotation * rotation::skew(v) * frame.rightJacobian;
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
