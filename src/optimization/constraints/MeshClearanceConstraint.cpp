#include "ompl_ip/optimization/constraints/MeshClearanceConstraint.h"
#include "ompl_ip/util/Exception.h"

ompl_ip::MeshClearanceConstraint::MeshClearanceConstraint(MeshClearancePtr clearance,
                                                          const TrajectoryEvaluation &evaluation, double margin,
                                                          double reach)
    : ConstraintTerm("mesh clearance"),
      clearance_(std::move(clearance)),
      n_(evaluation.configurationSize()),
      margin_(margin)
{
    OMPL_IP_REQUIRE(clearance_ != nullptr, "A mesh clearance constraint needs the robot's mesh clearance");
    for (unsigned int t = 1; t <= evaluation.steps(); ++t)
        if (!(reach < std::numeric_limits<double>::infinity()) ||
            clearance_->compute(pose(evaluation, t)).distance <= reach)
            steps_.push_back(t);
}

ompl_ip::MeshClearanceConstraint::MeshClearanceConstraint(MeshClearancePtr clearance,
                                                          const TrajectoryEvaluation &evaluation, double margin,
                                                          std::vector<unsigned int> steps)
    : ConstraintTerm("mesh clearance"),
      clearance_(std::move(clearance)),
      n_(evaluation.configurationSize()),
      margin_(margin),
      steps_(std::move(steps))
{
    OMPL_IP_REQUIRE(clearance_ != nullptr, "A mesh clearance constraint needs the robot's mesh clearance");
    for (unsigned int t : steps_)
        OMPL_IP_REQUIRE(t >= 1 && t <= evaluation.steps(), "Mesh clearance rows are for steps 1..T");
}

Eigen::Isometry3d ompl_ip::MeshClearanceConstraint::pose(const TrajectoryEvaluation &evaluation, unsigned int t)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = evaluation.rotation(t);
    pose.translation().head(evaluation.dimension()) = evaluation.q(t).head(evaluation.dimension());
    return pose;
}

void ompl_ip::MeshClearanceConstraint::bounds(double *lower, double *upper) const
{
    for (std::size_t r = 0; r < steps_.size(); ++r)
    {
        lower[r] = margin_;
        upper[r] = std::numeric_limits<double>::infinity();
    }
}

void ompl_ip::MeshClearanceConstraint::pattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    for (std::size_t r = 0; r < steps_.size(); ++r)
        for (unsigned int j = 0; j < n_; ++j)
        {
            rows.push_back(static_cast<int>(r));
            columns.push_back(static_cast<int>((steps_[r] - 1) * n_ + j));
        }
}

void ompl_ip::MeshClearanceConstraint::evaluate(const TrajectoryEvaluation &evaluation, double *values,
                                                double *jacobian) const
{
    const unsigned int d = evaluation.dimension();
    for (std::size_t r = 0; r < steps_.size(); ++r)
    {
        const unsigned int t = steps_[r];
        const ClearanceWitness witness = clearance_->compute(pose(evaluation, t));
        values[r] = witness.distance;
        if (!jacobian)
            continue;
        // The witness point held in the body frame: d(R b + p)/dq = [I | d(R b)/d(rotation)].
        Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6> J = evaluation.rotatedVectorJacobian(t, witness.bodyPoint);
        J.leftCols(d).setIdentity();
        const Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, 6> row = witness.normal.transpose() * J;
        for (unsigned int j = 0; j < n_; ++j)
            jacobian[r * n_ + j] = row[j];
    }
}
