#include "ompl_ip/optimization/constraints/CollisionConstraint.h"
#include "ompl_ip/geometry/Softmin.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <limits>

ompl_ip::CollisionConstraint::CollisionConstraint(const ScenePtr &scene, const TrajectoryEvaluation &evaluation,
                                                  double margin, double temperature, bool midpoints, bool curvature,
                                                  bool perObstacle, double reach, const std::vector<bool> &skippedSteps)
    : ConstraintTerm("collision"),
      scene_(scene),
      steps_(evaluation.steps()),
      n_(evaluation.configurationSize()),
      margin_(margin),
      temperature_(temperature),
      midpoints_(midpoints),
      curvature_(curvature)
{
    OMPL_IP_REQUIRE(!!scene->hasObstacles(), "A collision constraint needs obstacles");
    OMPL_IP_REQUIRE(temperature > 0.0, "The softmin temperature must be positive");
    const auto &sdfs = scene->obstacleDistances();
    const std::size_t K = scene->robot().keypointCount(), M = sdfs.size(), pairs = K * M;
    std::vector<unsigned int> everyKeypoint(K);
    for (unsigned int k = 0; k < K; ++k)
        everyKeypoint[k] = k;
    if (perObstacle)
    {
        for (std::size_t j = 0; j < M; ++j)
            if (sdfs[j]->coversManyObstacles())
                for (unsigned int k = 0; k < K; ++k)
                    groups_.push_back({{j}, {k}});
            else
                groups_.push_back({{j}, everyKeypoint});
    }
    else
    {
        groups_.push_back({{}, everyKeypoint});
        for (std::size_t j = 0; j < M; ++j)
            groups_.back().obstacles.push_back(j);
    }
    values_.resize(static_cast<Eigen::Index>(pairs));
    weights_.resize(static_cast<Eigen::Index>(pairs));
    pairGradients_.resize(pairs);
    points_.resize(K);
    gradients_.resize(K);
    pairQ_.resize(2 * n_, static_cast<Eigen::Index>(pairs));
    block_.resize(2 * n_, 2 * n_);

    const auto &keypoints = scene->robot().keypoints();
    auto skipped = [&](unsigned int t) { return t < skippedSteps.size() && skippedSteps[t]; };
    for (unsigned int base = 0; base < (midpoints_ ? 2 * steps_ : steps_); ++base)
    {
        if (base < steps_ ? skipped(base + 1) : (skipped(base - steps_) || skipped(base - steps_ + 1)))
            continue;
        basePoints(evaluation, base);
        for (std::size_t g = 0; g < groups_.size(); ++g)
        {
            bool near = !(reach < std::numeric_limits<double>::infinity());
            for (std::size_t a = 0; a < groups_[g].keypoints.size() && !near; ++a)
                for (std::size_t j : groups_[g].obstacles)
                {
                    const unsigned int k = groups_[g].keypoints[a];
                    if (sdfs[j]->compute(points_[k]) - keypoints[k].radius <= reach)
                    {
                        near = true;
                        break;
                    }
                }
            if (near)
                rows_.push_back({base, g});
        }
    }
}

void ompl_ip::CollisionConstraint::basePoints(const TrajectoryEvaluation &evaluation, unsigned int base) const
{
    const unsigned int K = evaluation.keypointCount();
    if (base < steps_)
        for (unsigned int k = 0; k < K; ++k)
            points_[k] = evaluation.keypoint(base + 1, k);
    else
    {
        const unsigned int t = base - steps_ + 1;
        for (unsigned int k = 0; k < K; ++k)
            points_[k] = 0.5 * (evaluation.keypoint(t - 1, k) + evaluation.keypoint(t, k));
    }
}

std::pair<unsigned int, unsigned int> ompl_ip::CollisionConstraint::rowSteps(unsigned int row) const
{
    const unsigned int base = rows_[row].base;
    if (base < steps_)
        return {base + 1, base + 1};
    const unsigned int t = base - steps_ + 1;  // midpoint of (t - 1, t)
    return {t == 1 ? 1 : t - 1, t};
}

void ompl_ip::CollisionConstraint::curvaturePattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    for (unsigned int row = 0; row < rowCount(); ++row)
    {
        const auto [first, last] = rowSteps(row);
        const int begin = static_cast<int>((first - 1) * n_), end = static_cast<int>(last * n_);
        for (int a = begin; a < end; ++a)
            for (int b = begin; b <= a; ++b)
            {
                rows.push_back(a);
                columns.push_back(b);
            }
    }
}

void ompl_ip::CollisionConstraint::rowCurvature(const TrajectoryEvaluation &evaluation, unsigned int row,
                                                Eigen::MatrixXd &block) const
{
    const auto &keypoints = scene_->robot().keypoints();
    const auto &sdfs = scene_->obstacleDistances();
    const std::vector<std::size_t> &group = groups_[rows_[row].group].obstacles;
    const std::vector<unsigned int> &members = groups_[rows_[row].group].keypoints;
    const std::size_t K = members.size(), M = group.size();
    const unsigned int base = rows_[row].base;
    const bool midpoint = base >= steps_;
    const unsigned int t = midpoint ? base - steps_ + 1 : base + 1;
    const auto [first, last] = rowSteps(row);
    const Eigen::Index width = static_cast<Eigen::Index>((last - first + 1) * n_);

    // Pair distances and their gradients with respect to the row's variables.
    for (std::size_t a = 0; a < K; ++a)
    {
        const unsigned int k = members[a];
        const Eigen::Vector3d point =
            midpoint ? Eigen::Vector3d(0.5 * (evaluation.keypoint(t - 1, k) + evaluation.keypoint(t, k)))
                     : evaluation.keypoint(t, k);
        for (std::size_t j = 0; j < M; ++j)
        {
            const Eigen::Index p = static_cast<Eigen::Index>(a * M + j);
            Eigen::Vector3d gradient;
            values_[p] = sdfs[group[j]]->compute(point, &gradient) - keypoints[k].radius;
            auto column = pairQ_.col(p).head(width);
            if (!midpoint)
                column = evaluation.keypointJacobian(t, k).transpose() * gradient;
            else
            {
                Eigen::Index offset = 0;
                for (unsigned int s = first; s <= last; ++s, offset += n_)
                    column.segment(offset, n_) = 0.5 * evaluation.keypointJacobian(s, k).transpose() * gradient;
            }
        }
    }
    const Eigen::Index pairs = static_cast<Eigen::Index>(K * M);
    Eigen::Ref<Eigen::VectorXd> w(weights_.head(pairs));
    Softmin::compute(values_.head(pairs), temperature_, &w);
    const Eigen::VectorXd mean = pairQ_.topLeftCorner(width, pairs) * weights_.head(pairs);
    block.topLeftCorner(width, width).setZero();
    for (Eigen::Index p = 0; p < pairs; ++p)
        if (weights_[p] > 1e-12)
        {
            const Eigen::VectorXd deviation = pairQ_.col(p).head(width) - mean;
            block.topLeftCorner(width, width).noalias() += weights_[p] * deviation * deviation.transpose();
        }
    block.topLeftCorner(width, width) *= -temperature_;
}

void ompl_ip::CollisionConstraint::curvature(const TrajectoryEvaluation &evaluation, const double *multipliers,
                                             double *values) const
{
    std::size_t entry = 0;
    for (unsigned int row = 0; row < rowCount(); ++row)
    {
        const auto [first, last] = rowSteps(row);
        const Eigen::Index width = static_cast<Eigen::Index>((last - first + 1) * n_);
        const double lambda = std::min(multipliers[row], 0.0);
        if (lambda == 0.0)
            block_.topLeftCorner(width, width).setZero();
        else
            rowCurvature(evaluation, row, block_);
        for (Eigen::Index a = 0; a < width; ++a)
            for (Eigen::Index b = 0; b <= a; ++b)
                values[entry++] = lambda * block_(a, b);
    }
}

unsigned int ompl_ip::CollisionConstraint::rowCount() const
{
    return static_cast<unsigned int>(rows_.size());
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
    for (unsigned int row = 0; row < rowCount(); ++row)
    {
        const auto [first, last] = rowSteps(row);
        for (unsigned int s = first; s <= last; ++s)
            for (int j = 0; j < n; ++j)
            {
                rows.push_back(static_cast<int>(row));
                columns.push_back(static_cast<int>(s - 1) * n + j);
            }
    }
}

double ompl_ip::CollisionConstraint::clearance(const std::vector<Eigen::Vector3d> &points,
                                               std::vector<Eigen::Vector3d> *gradients, std::size_t groupIndex) const
{
    const auto &keypoints = scene_->robot().keypoints();
    const auto &sdfs = scene_->obstacleDistances();
    OMPL_IP_REQUIRE(groupIndex < groups_.size(), "No such obstacle group");
    const std::vector<std::size_t> &group = groups_[groupIndex].obstacles;
    const std::vector<unsigned int> &members = groups_[groupIndex].keypoints;
    const std::size_t M = group.size(), K = members.size();
    const Eigen::Index pairs = static_cast<Eigen::Index>(K * M);
    for (std::size_t a = 0; a < K; ++a)
        for (std::size_t j = 0; j < M; ++j)
            values_[static_cast<Eigen::Index>(a * M + j)] =
                sdfs[group[j]]->compute(points[members[a]], gradients ? &pairGradients_[a * M + j] : nullptr) -
                keypoints[members[a]].radius;
    if (!gradients)
        return Softmin::compute(values_.head(pairs), temperature_);
    Eigen::Ref<Eigen::VectorXd> w(weights_.head(pairs));
    const double value = Softmin::compute(values_.head(pairs), temperature_, &w);
    for (Eigen::Vector3d &g : *gradients)
        g.setZero();
    for (std::size_t a = 0; a < K; ++a)
        for (std::size_t j = 0; j < M; ++j)
            (*gradients)[members[a]] += weights_[static_cast<Eigen::Index>(a * M + j)] * pairGradients_[a * M + j];
    return value;
}

void ompl_ip::CollisionConstraint::evaluate(const TrajectoryEvaluation &evaluation, double *values,
                                            double *jacobian) const
{
    std::vector<Eigen::Vector3d> *gradients = jacobian ? &gradients_ : nullptr;
    std::size_t entry = 0;
    unsigned int current = std::numeric_limits<unsigned int>::max();
    for (std::size_t row = 0; row < rows_.size(); ++row)
    {
        if (rows_[row].base != current)
        {
            current = rows_[row].base;
            basePoints(evaluation, current);
        }
        values[row] = clearance(points_, gradients, rows_[row].group);
        if (!jacobian)
            continue;
        const auto [first, last] = rowSteps(static_cast<unsigned int>(row));
        const double factor = current < steps_ ? 1.0 : 0.5;  // a midpoint moves half with each end
        for (unsigned int s = first; s <= last; ++s)
        {
            Eigen::Map<Eigen::RowVectorXd> jacobianRow(jacobian + entry, n_);
            jacobianRow.setZero();
            for (unsigned int k : groups_[rows_[row].group].keypoints)
                jacobianRow += factor * gradients_[k].transpose() * evaluation.keypointJacobian(s, k);
            entry += n_;
        }
    }
}
