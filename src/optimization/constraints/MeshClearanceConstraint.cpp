#include "ompl_ip/optimization/constraints/MeshClearanceConstraint.h"
#include "ompl_ip/robot/Rotation.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <limits>

ompl_ip::MeshClearanceConstraint::MeshClearanceConstraint(MeshClearancePtr clearance,
                                                          const TrajectoryEvaluation &evaluation, double margin,
                                                          double reach, bool halfway,
                                                          const std::vector<double> &stepMargins)
    : MeshClearanceConstraint(clearance, evaluation, witnesses(*clearance, evaluation, halfway), margin, reach, halfway,
                              stepMargins)
{
}

ompl_ip::MeshClearanceConstraint::MeshClearanceConstraint(MeshClearancePtr clearance,
                                                          const TrajectoryEvaluation &evaluation,
                                                          const std::vector<ClearanceWitness> &witnesses, double margin,
                                                          double reach, bool halfway,
                                                          const std::vector<double> &stepMargins)
    : ConstraintTerm("mesh clearance"),
      clearance_(std::move(clearance)),
      steps_(evaluation.steps()),
      n_(evaluation.configurationSize())
{
    OMPL_IP_REQUIRE(clearance_ != nullptr, "A mesh clearance constraint needs the robot's mesh clearance");
    OMPL_IP_REQUIRE(stepMargins.empty() || stepMargins.size() == steps_ + 1,
                    "Mesh clearance step margins need one entry per step 0..T");
    const unsigned int P = clearance_->patchCount(), bases = (halfway ? 2 : 1) * steps_;
    OMPL_IP_REQUIRE(witnesses.size() == static_cast<std::size_t>(bases) * P,
                    "Mesh clearance witnesses need one entry per base and patch");
    for (unsigned int base = 0; base < bases; ++base)
    {
        const Eigen::Isometry3d at = basePose(evaluation, steps_, base);
        for (unsigned int p = 0; p < P; ++p)
        {
            const ClearanceWitness &witness = witnesses[base * P + p];
            if (witness.distance > reach || witness.normal.isZero())
                continue;
            rows_.push_back({base, p, baseMargin(steps_, base, margin, stepMargins), witness.bodyPoint, witness.normal,
                             witness.distance - witness.normal.dot(at * witness.bodyPoint)});
        }
    }
}

std::vector<ompl_ip::ClearanceWitness> ompl_ip::MeshClearanceConstraint::witnesses(
    const MeshClearance &clearance, const TrajectoryEvaluation &evaluation, bool halfway)
{
    const unsigned int T = evaluation.steps();
    std::vector<ClearanceWitness> result;
    result.reserve(static_cast<std::size_t>((halfway ? 2 : 1) * T) * clearance.patchCount());
    for (unsigned int base = 0; base < (halfway ? 2 : 1) * T; ++base)
    {
        const Eigen::Isometry3d at = basePose(evaluation, T, base);
        for (unsigned int p = 0; p < clearance.patchCount(); ++p)
            result.push_back(clearance.compute(at, p));
    }
    return result;
}

std::vector<ompl_ip::ClearanceWitness> ompl_ip::MeshClearanceConstraint::witnesses(
    const MeshClearance &clearance, const TrajectoryEvaluation &evaluation, bool halfway,
    const std::vector<ClearanceWitness> &previous, const TrajectoryEvaluation &before, double cutoff)
{
    const unsigned int T = evaluation.steps(), P = clearance.patchCount(), bases = (halfway ? 2 : 1) * T;
    OMPL_IP_REQUIRE(before.steps() == T && previous.size() == static_cast<std::size_t>(bases) * P,
                    "Mesh clearance witnesses can only be updated on a trajectory of as many steps");
    std::vector<ClearanceWitness> result;
    result.reserve(previous.size());
    for (unsigned int base = 0; base < bases; ++base)
    {
        const Eigen::Isometry3d at = basePose(evaluation, T, base), was = basePose(before, T, base);
        const double shift = (at.translation() - was.translation()).norm(),
                     turn = Eigen::AngleAxisd(was.linear().transpose() * at.linear()).angle();
        for (unsigned int p = 0; p < P; ++p)
        {
            const auto [centre, radius] = clearance.patchBall(p);
            const double bound = previous[base * P + p].distance - (shift + turn * (centre.norm() + radius));
            if (bound > cutoff)
            {
                ClearanceWitness far;
                far.distance = bound;
                result.push_back(far);
            }
            else
                result.push_back(clearance.compute(at, p));
        }
    }
    return result;
}

double ompl_ip::MeshClearanceConstraint::baseMargin(unsigned int steps, unsigned int base, double margin,
                                                    const std::vector<double> &stepMargins)
{
    if (stepMargins.empty())
        return margin;
    const unsigned int t = base % steps + 1;
    return base < steps ? stepMargins[t] : std::max(stepMargins[t - 1], stepMargins[t]);
}

double ompl_ip::MeshClearanceConstraint::meshViolation(const std::vector<ClearanceWitness> &witnesses,
                                                       unsigned int steps, unsigned int patches, double margin,
                                                       const std::vector<double> &stepMargins)
{
    double violation = 0.0;
    for (std::size_t i = 0; i < witnesses.size(); ++i)
        violation = std::max(violation, baseMargin(steps, static_cast<unsigned int>(i / patches), margin, stepMargins) -
                                            witnesses[i].distance);
    return violation;
}

Eigen::Isometry3d ompl_ip::MeshClearanceConstraint::pose(const TrajectoryEvaluation &evaluation, unsigned int t)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = evaluation.rotation(t);
    pose.translation().head(evaluation.dimension()) = evaluation.q(t).head(evaluation.dimension());
    return pose;
}

Eigen::Isometry3d ompl_ip::MeshClearanceConstraint::halfwayPose(const TrajectoryEvaluation &evaluation, unsigned int t)
{
    const unsigned int d = evaluation.dimension();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation().head(d) = 0.5 * (evaluation.q(t - 1).head(d) + evaluation.q(t).head(d));
    if (d == 2)
        pose.linear() = Eigen::AngleAxisd(0.5 * (evaluation.q(t - 1)[2] + evaluation.q(t)[2]), Eigen::Vector3d::UnitZ())
                            .toRotationMatrix();
    else
    {
        const Eigen::Matrix3d &previous = evaluation.rotation(t - 1);
        pose.linear() = previous * rotation::exp(0.5 * rotation::log(previous.transpose() * evaluation.rotation(t)));
    }
    return pose;
}

Eigen::Isometry3d ompl_ip::MeshClearanceConstraint::basePose(const TrajectoryEvaluation &evaluation, unsigned int steps,
                                                             unsigned int base)
{
    return base < steps ? pose(evaluation, base + 1) : halfwayPose(evaluation, base - steps + 1);
}

std::pair<unsigned int, unsigned int> ompl_ip::MeshClearanceConstraint::rowSteps(const Row &row) const
{
    if (row.base < steps_)
        return {row.base + 1, row.base + 1};
    const unsigned int t = row.base - steps_ + 1;
    return {std::max(1u, t - 1), t};
}

void ompl_ip::MeshClearanceConstraint::bounds(double *lower, double *upper) const
{
    for (std::size_t r = 0; r < rows_.size(); ++r)
    {
        lower[r] = rows_[r].margin;
        upper[r] = std::numeric_limits<double>::infinity();
    }
}

void ompl_ip::MeshClearanceConstraint::pattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    for (std::size_t r = 0; r < rows_.size(); ++r)
    {
        const auto [first, last] = rowSteps(rows_[r]);
        for (unsigned int t = first; t <= last; ++t)
            for (unsigned int j = 0; j < n_; ++j)
            {
                rows.push_back(static_cast<int>(r));
                columns.push_back(static_cast<int>((t - 1) * n_ + j));
            }
    }
}

ompl_ip::MeshClearanceConstraint::HalfwayFrame ompl_ip::MeshClearanceConstraint::halfwayFrame(
    const TrajectoryEvaluation &evaluation, unsigned int t)
{
    HalfwayFrame frame{halfwayPose(evaluation, t), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};
    if (evaluation.dimension() == 2)
        return frame;
    const Eigen::Vector3d v = rotation::log(evaluation.rotation(t - 1).transpose() * evaluation.rotation(t));
    const Eigen::Matrix3d half = rotation::rightJacobian(0.5 * v);
    const Eigen::Matrix3d leftInverse = rotation::rightJacobian(-v).inverse();  // J_l(v) = J_r(-v)
    const Eigen::Matrix3d rightInverse = rotation::rightJacobian(v).inverse();
    frame.previous = (rotation::exp(0.5 * v).transpose() - 0.5 * half * leftInverse) * evaluation.rightJacobian(t - 1);
    frame.next = (0.5 * half * rightInverse) * evaluation.rightJacobian(t);
    return frame;
}

Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 12> ompl_ip::MeshClearanceConstraint::halfwayJacobian(
    const HalfwayFrame &frame, unsigned int dimension, const Eigen::Vector3d &b) const
{
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 12> J = Eigen::MatrixXd::Zero(3, 2 * n_);
    J.block(0, 0, dimension, dimension).diagonal().setConstant(0.5);
    J.block(0, n_, dimension, dimension).diagonal().setConstant(0.5);
    const Eigen::Vector3d arm = frame.pose.linear() * b;
    if (dimension == 2)
    {
        // d(Rz(theta) b)/dtheta = e_z x (Rz b); the halfway yaw is the mean.
        const Eigen::Vector3d turn(-arm.y(), arm.x(), 0.0);
        J.col(2) = 0.5 * turn;
        J.col(n_ + 2) = 0.5 * turn;
        return J;
    }
    const Eigen::Matrix3d arms = -frame.pose.linear() * rotation::skew(b);
    J.block<3, 3>(0, 3) = arms * frame.previous;
    J.block<3, 3>(0, n_ + 3) = arms * frame.next;
    return J;
}

void ompl_ip::MeshClearanceConstraint::evaluate(const TrajectoryEvaluation &evaluation, TermData & /*data*/,
                                                double *values, double *jacobian) const
{
    const unsigned int d = evaluation.dimension();
    std::size_t entry = 0;
    // Rows come base by base (one per patch): a halfway pose's frame is computed once for all its rows.
    unsigned int framed = std::numeric_limits<unsigned int>::max();
    HalfwayFrame frame{Eigen::Isometry3d::Identity(), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};
    for (std::size_t r = 0; r < rows_.size(); ++r)
    {
        const Row &row = rows_[r];
        if (row.base < steps_)
        {
            values[r] = row.offset + row.normal.dot(pose(evaluation, row.base + 1) * row.bodyPoint);
            if (!jacobian)
                continue;
            // The witness point held in the body frame: d(R b + p)/dq = [I | d(R b)/d(rotation)].
            Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6> J =
                evaluation.rotatedVectorJacobian(row.base + 1, row.bodyPoint);
            J.leftCols(d).setIdentity();
            for (unsigned int j = 0; j < n_; ++j)
                jacobian[entry++] = row.normal.dot(J.col(j));
            continue;
        }
        const unsigned int t = row.base - steps_ + 1;
        if (row.base != framed)
        {
            frame = halfwayFrame(evaluation, t);
            framed = row.base;
        }
        values[r] = row.offset + row.normal.dot(frame.pose * row.bodyPoint);
        if (!jacobian)
            continue;
        const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 12> J = halfwayJacobian(frame, d, row.bodyPoint);
        for (unsigned int j = (t == 1 ? n_ : 0); j < 2 * n_; ++j)
            jacobian[entry++] = row.normal.dot(J.col(j));
    }
}
