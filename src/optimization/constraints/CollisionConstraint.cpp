#include "ompl_ip/optimization/constraints/CollisionConstraint.h"
#include "ompl_ip/geometry/Softmin.h"
#include "ompl_ip/util/Exception.h"

#include <limits>

ompl_ip::CollisionConstraint::CollisionConstraint(const ScenePtr &scene, const TrajectoryEvaluation &evaluation,
                                                  double margin, double temperature, bool midpoints)
    : ConstraintTerm("collision"),
      scene_(scene),
      steps_(evaluation.steps()),
      n_(evaluation.configurationSize()),
      margin_(margin),
      temperature_(temperature),
      midpoints_(midpoints)
{
    OMPL_IP_REQUIRE(!scene->obstacles().empty(), "A collision constraint needs obstacles");
    OMPL_IP_REQUIRE(temperature > 0.0, "The softmin temperature must be positive");
    const std::size_t K = scene->robot().keypointCount(), pairs = K * scene->obstacles().size();
    values_.resize(static_cast<Eigen::Index>(pairs));
    weights_.resize(static_cast<Eigen::Index>(pairs));
    pairGradients_.resize(pairs);
    points_.resize(K);
    gradients_.resize(K);
}

unsigned int ompl_ip::CollisionConstraint::rowCount() const
{
    return midpoints_ ? 2 * steps_ : steps_;
}

void ompl_ip::CollisionConstraint::bounds(double *lower, double *upper) const
{
    for (unsigned int i = 0; i < rowCount(); ++i)
    {
        lower[i] = margin_;
        upper[i] = std::numeric_limits<double>::infinity();
    }
}

void ompl_ip::CollisionConstraint::pattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    const int n = static_cast<int>(n_);
    for (unsigned int t = 1; t <= steps_; ++t)
        for (int j = 0; j < n; ++j)
        {
            rows.push_back(static_cast<int>(t - 1));
            columns.push_back(static_cast<int>(t - 1) * n + j);
        }
    if (!midpoints_)
        return;
    for (unsigned int t = 1; t <= steps_; ++t)
        for (unsigned int s = (t == 1 ? 1 : t - 1); s <= t; ++s)
            for (int j = 0; j < n; ++j)
            {
                rows.push_back(static_cast<int>(steps_ + t - 1));
                columns.push_back(static_cast<int>(s - 1) * n + j);
            }
}

double ompl_ip::CollisionConstraint::clearance(const std::vector<Eigen::Vector3d> &points,
                                               std::vector<Eigen::Vector3d> *gradients) const
{
    const auto &keypoints = scene_->robot().keypoints();
    const auto &sdfs = scene_->obstacleDistances();
    const std::size_t M = sdfs.size();
    for (std::size_t k = 0; k < points.size(); ++k)
        for (std::size_t j = 0; j < M; ++j)
            values_[static_cast<Eigen::Index>(k * M + j)] =
                sdfs[j].compute(points[k], gradients ? &pairGradients_[k * M + j] : nullptr) - keypoints[k].radius;
    if (!gradients)
        return Softmin::compute(values_, temperature_);
    Eigen::Ref<Eigen::VectorXd> w(weights_);
    const double value = Softmin::compute(values_, temperature_, &w);
    for (std::size_t k = 0; k < points.size(); ++k)
    {
        (*gradients)[k].setZero();
        for (std::size_t j = 0; j < M; ++j)
            (*gradients)[k] += weights_[static_cast<Eigen::Index>(k * M + j)] * pairGradients_[k * M + j];
    }
    return value;
}

void ompl_ip::CollisionConstraint::evaluate(const TrajectoryEvaluation &evaluation, double *values,
                                            double *jacobian) const
{
    const unsigned int K = evaluation.keypointCount();
    std::vector<Eigen::Vector3d> *gradients = jacobian ? &gradients_ : nullptr;
    std::size_t entry = 0;
    for (unsigned int t = 1; t <= steps_; ++t)
    {
        for (unsigned int k = 0; k < K; ++k)
            points_[k] = evaluation.keypoint(t, k);
        values[t - 1] = clearance(points_, gradients);
        if (!jacobian)
            continue;
        Eigen::Map<Eigen::RowVectorXd> row(jacobian + entry, n_);
        row.setZero();
        for (unsigned int k = 0; k < K; ++k)
            row += gradients_[k].transpose() * evaluation.keypointJacobian(t, k);
        entry += n_;
    }
    if (!midpoints_)
        return;
    for (unsigned int t = 1; t <= steps_; ++t)
    {
        for (unsigned int k = 0; k < K; ++k)
            points_[k] = 0.5 * (evaluation.keypoint(t - 1, k) + evaluation.keypoint(t, k));
        values[steps_ + t - 1] = clearance(points_, gradients);
        if (!jacobian)
            continue;
        for (unsigned int s = (t == 1 ? 1 : t - 1); s <= t; ++s)
        {
            Eigen::Map<Eigen::RowVectorXd> row(jacobian + entry, n_);
            row.setZero();
            for (unsigned int k = 0; k < K; ++k)
                row += 0.5 * gradients_[k].transpose() * evaluation.keypointJacobian(s, k);
            entry += n_;
        }
    }
}
