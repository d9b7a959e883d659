#include "ompl_ip/optimization/constraints/CollisionConstraint.h"
#include "ompl_ip/geometry/SegmentSignedDistance.h"
#include "ompl_ip/geometry/Softmin.h"
#include "ompl_ip/robot/Rotation.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <limits>

namespace
{
    /** phi^2 = |log(R_{t-1}^T R_t)|^2, the squared angle OMPL's interpolation turns the body by between steps t - 1
        and t, and its gradients with respect to q_{t-1} and q_t (zero on the positions). */
    double squaredTurn(const ompl_ip::TrajectoryEvaluation &evaluation, unsigned int t, Eigen::VectorXd &previous,
                       Eigen::VectorXd &next)
    {
        const unsigned int n = evaluation.configurationSize(), d = evaluation.dimension();
        const Eigen::Vector3d v =
            ompl_ip::rotation::log(evaluation.rotation(t - 1).transpose() * evaluation.rotation(t));
        previous.setZero(n);
        next.setZero(n);
        if (d == 2)
        {
            next[2] = 2.0 * v.z();
            previous[2] = -2.0 * v.z();
        }
        else
        {
            next.tail<3>() = 2.0 * evaluation.rightJacobian(t).transpose() * v;
            previous.tail<3>() = -2.0 * evaluation.rightJacobian(t - 1).transpose() * v;
        }
        return v.squaredNorm();
    }
}  // namespace

const char *ompl_ip::toString(CollisionSampling sampling)
{
    switch (sampling)
    {
        case CollisionSampling::STEPS:
            return "steps";
        case CollisionSampling::MIDPOINTS:
            return "midpoints";
        case CollisionSampling::SWEPT:
        default:
            return "swept";
    }
}

ompl_ip::CollisionSampling ompl_ip::collisionSamplingFromString(const std::string &name)
{
    for (CollisionSampling sampling :
         {CollisionSampling::STEPS, CollisionSampling::MIDPOINTS, CollisionSampling::SWEPT})
        if (name == toString(sampling))
            return sampling;
    OMPL_IP_THROW("collision sampling is steps, midpoints or swept, not " + name);
}

ompl_ip::CollisionConstraint::CollisionConstraint(const ScenePtr &scene, const TrajectoryEvaluation &evaluation,
                                                  double margin, double temperature, CollisionSampling sampling,
                                                  bool curvature, bool perObstacle, double reach,
                                                  const std::vector<bool> &skippedSteps,
                                                  const std::vector<double> &stepMargins)
    : ConstraintTerm("collision"),
      scene_(scene),
      steps_(evaluation.steps()),
      n_(evaluation.configurationSize()),
      temperature_(temperature),
      sampling_(sampling),
      between_(sampling != CollisionSampling::STEPS),
      curvature_(curvature)
{
    OMPL_IP_REQUIRE(!!scene->hasObstacles(), "A collision constraint needs obstacles");
    OMPL_IP_REQUIRE(temperature > 0.0, "The softmin temperature must be positive");
    OMPL_IP_REQUIRE(stepMargins.empty() || stepMargins.size() == steps_ + 1,
                    "Step margins are needed for every step 0..T");
    auto stepMargin = [&](unsigned int t) { return stepMargins.empty() ? margin : stepMargins[t]; };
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
    pairs_ = pairs;
    std::vector<Eigen::Vector3d> points(K);

    const auto &keypoints = scene->robot().keypoints();
    for (const Keypoint &keypoint : keypoints)
        sagitta_.push_back(keypoint.position.norm() / 8.0);
    auto skipped = [&](unsigned int t) { return t < skippedSteps.size() && skippedSteps[t]; };
    const bool swept = sampling_ == CollisionSampling::SWEPT;
    for (unsigned int base = swept ? steps_ : 0; base < (between_ ? 2 * steps_ : steps_); ++base)
    {
        if (base < steps_ ? skipped(base + 1) : (skipped(base - steps_) || skipped(base - steps_ + 1)))
            continue;
        basePoints(evaluation, base, points);
        const unsigned int t = base - steps_ + 1;  // the interval (t - 1, t) of a swept row
        for (std::size_t g = 0; g < groups_.size(); ++g)
        {
            bool near = !(reach < std::numeric_limits<double>::infinity());
            for (std::size_t a = 0; a < groups_[g].keypoints.size() && !near; ++a)
                for (std::size_t j : groups_[g].obstacles)
                {
                    const unsigned int k = groups_[g].keypoints[a];
                    const double distance =
                        swept ? SegmentSignedDistance::compute(*sdfs[j], evaluation.keypoint(t - 1, k),
                                                               evaluation.keypoint(t, k))
                                    .value
                              : sdfs[j]->compute(points[k]);
                    if (distance - keypoints[k].radius <= reach)
                    {
                        near = true;
                        break;
                    }
                }
            if (near)
            {
                rows_.push_back({base, g});
                rowMargins_.push_back(base < steps_
                                          ? stepMargin(base + 1)
                                          : std::max(stepMargin(base - steps_), stepMargin(base - steps_ + 1)));
            }
        }
    }
}

std::unique_ptr<ompl_ip::CollisionConstraint::Data> ompl_ip::CollisionConstraint::makeData(bool cache) const
{
    auto data = std::make_unique<Data>();
    const std::size_t K = scene_->robot().keypointCount();
    const Eigen::Index pairs = static_cast<Eigen::Index>(pairs_), n = static_cast<Eigen::Index>(n_);
    data->values.resize(pairs);
    data->weights.resize(pairs);
    data->pairGradients.resize(pairs_);
    data->points.resize(K);
    data->gradients.resize(K);
    data->pairQ.resize(2 * n, pairs);
    data->turnPrevious.resize(n);
    data->turnNext.resize(n);
    data->block.resize(2 * n, 2 * n);
    data->mean.resize(2 * n);
    data->deviation.resize(2 * n);
    if (cache)
    {
        data->cachedPairQ.resize(2 * n, pairs * static_cast<Eigen::Index>(rows_.size()));
        data->cachedWeights.resize(pairs, static_cast<Eigen::Index>(rows_.size()));
    }
    return data;
}

std::unique_ptr<ompl_ip::TermData> ompl_ip::CollisionConstraint::createData() const
{
    return makeData(curvature_ && sampling_ == CollisionSampling::SWEPT);
}

void ompl_ip::CollisionConstraint::basePoints(const TrajectoryEvaluation &evaluation, unsigned int base,
                                              std::vector<Eigen::Vector3d> &points) const
{
    const unsigned int K = evaluation.keypointCount();
    if (base < steps_)
        for (unsigned int k = 0; k < K; ++k)
            points[k] = evaluation.keypoint(base + 1, k);
    else
    {
        const unsigned int t = base - steps_ + 1;
        for (unsigned int k = 0; k < K; ++k)
            points[k] = 0.5 * (evaluation.keypoint(t - 1, k) + evaluation.keypoint(t, k));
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
                                                Data &data) const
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
    if (sampling_ == CollisionSampling::SWEPT)
        sweptPairs(evaluation, row, data);
    else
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
                data.values[p] = sdfs[group[j]]->compute(point, &gradient) - keypoints[k].radius;
                auto column = data.pairQ.col(p).head(width);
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
    Eigen::Ref<Eigen::VectorXd> w(data.weights.head(pairs));
    Softmin::compute(data.values.head(pairs), temperature_, &w);
    softminCurvature(data.pairQ.topLeftCorner(width, pairs), data.weights.head(pairs), width, data);
}

void ompl_ip::CollisionConstraint::softminCurvature(const Eigen::Ref<const Eigen::MatrixXd> &pairQ,
                                                    const Eigen::Ref<const Eigen::VectorXd> &weights,
                                                    Eigen::Index width, Data &data) const
{
    auto mean = data.mean.head(width), deviation = data.deviation.head(width);
    mean.noalias() = pairQ.topRows(width) * weights;
    auto corner = data.block.topLeftCorner(width, width);
    corner.setZero();
    for (Eigen::Index p = 0; p < weights.size(); ++p)
        if (weights[p] > 1e-12)
        {
            deviation = pairQ.col(p).head(width) - mean;
            corner.noalias() += weights[p] * deviation * deviation.transpose();
        }
    corner *= -temperature_;
}

Eigen::Index ompl_ip::CollisionConstraint::sweptPairs(const TrajectoryEvaluation &evaluation, unsigned int row,
                                                      Data &data) const
{
    const auto &keypoints = scene_->robot().keypoints();
    const auto &sdfs = scene_->obstacleDistances();
    const std::vector<std::size_t> &group = groups_[rows_[row].group].obstacles;
    const std::vector<unsigned int> &members = groups_[rows_[row].group].keypoints;
    const std::size_t K = members.size(), M = group.size();
    const unsigned int t = rows_[row].base - steps_ + 1;  // the interval (t - 1, t)
    const double turn = squaredTurn(evaluation, t, data.turnPrevious, data.turnNext);
    const Eigen::Index n = static_cast<Eigen::Index>(n_);
    for (std::size_t a = 0; a < K; ++a)
    {
        const unsigned int k = members[a];
        for (std::size_t j = 0; j < M; ++j)
        {
            const Eigen::Index p = static_cast<Eigen::Index>(a * M + j);
            const SegmentSignedDistance::Minimum minimum = SegmentSignedDistance::compute(
                *sdfs[group[j]], evaluation.keypoint(t - 1, k), evaluation.keypoint(t, k));
            data.values[p] = minimum.value - keypoints[k].radius - sagitta_[k] * turn;
            // Step t - 1's block first (absent for t = 1: q_0 is fixed), then step t's.
            auto column = data.pairQ.col(p);
            Eigen::Index offset = 0;
            if (t > 1)
            {
                column.head(n) =
                    (1.0 - minimum.parameter) * evaluation.keypointJacobian(t - 1, k).transpose() * minimum.gradient -
                    sagitta_[k] * data.turnPrevious;
                offset = n;
            }
            column.segment(offset, n) =
                minimum.parameter * evaluation.keypointJacobian(t, k).transpose() * minimum.gradient -
                sagitta_[k] * data.turnNext;
        }
    }
    return static_cast<Eigen::Index>(K * M);
}

void ompl_ip::CollisionConstraint::curvature(const TrajectoryEvaluation &evaluation, TermData &termData,
                                             const double *multipliers, double *values) const
{
    Data &data = static_cast<Data &>(termData);
    const bool cached = data.cached && data.cachedRevision == evaluation.revision();
    std::size_t entry = 0;
    for (unsigned int row = 0; row < rowCount(); ++row)
    {
        const auto [first, last] = rowSteps(row);
        const Eigen::Index width = static_cast<Eigen::Index>((last - first + 1) * n_);
        const double lambda = std::min(multipliers[row], 0.0);
        if (lambda == 0.0)
            data.block.topLeftCorner(width, width).setZero();
        else if (cached)
        {
            const Eigen::Index pairs = static_cast<Eigen::Index>(groups_[rows_[row].group].keypoints.size() *
                                                                 groups_[rows_[row].group].obstacles.size());
            softminCurvature(data.cachedPairQ.block(0, row * data.cachedWeights.rows(), width, pairs),
                             data.cachedWeights.col(row).head(pairs), width, data);
        }
        else
            rowCurvature(evaluation, row, data);
        for (Eigen::Index a = 0; a < width; ++a)
            for (Eigen::Index b = 0; b <= a; ++b)
                values[entry++] = lambda * data.block(a, b);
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
        lower[i] = rowMargins_[i];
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
                                               std::vector<Eigen::Vector3d> *gradients, TermData &termData,
                                               std::size_t groupIndex) const
{
    Data &data = static_cast<Data &>(termData);
    const auto &keypoints = scene_->robot().keypoints();
    const auto &sdfs = scene_->obstacleDistances();
    OMPL_IP_REQUIRE(groupIndex < groups_.size(), "No such obstacle group");
    const std::vector<std::size_t> &group = groups_[groupIndex].obstacles;
    const std::vector<unsigned int> &members = groups_[groupIndex].keypoints;
    const std::size_t M = group.size(), K = members.size();
    const Eigen::Index pairs = static_cast<Eigen::Index>(K * M);
    for (std::size_t a = 0; a < K; ++a)
        for (std::size_t j = 0; j < M; ++j)
            data.values[static_cast<Eigen::Index>(a * M + j)] =
                sdfs[group[j]]->compute(points[members[a]], gradients ? &data.pairGradients[a * M + j] : nullptr) -
                keypoints[members[a]].radius;
    if (!gradients)
        return Softmin::compute(data.values.head(pairs), temperature_);
    Eigen::Ref<Eigen::VectorXd> w(data.weights.head(pairs));
    const double value = Softmin::compute(data.values.head(pairs), temperature_, &w);
    for (Eigen::Vector3d &g : *gradients)
        g.setZero();
    for (std::size_t a = 0; a < K; ++a)
        for (std::size_t j = 0; j < M; ++j)
            (*gradients)[members[a]] +=
                data.weights[static_cast<Eigen::Index>(a * M + j)] * data.pairGradients[a * M + j];
    return value;
}

void ompl_ip::CollisionConstraint::evaluate(const TrajectoryEvaluation &evaluation, TermData &termData, double *values,
                                            double *jacobian) const
{
    Data &data = static_cast<Data &>(termData);
    std::vector<Eigen::Vector3d> *gradients = jacobian ? &data.gradients : nullptr;
    std::size_t entry = 0;
    unsigned int current = std::numeric_limits<unsigned int>::max();
    for (std::size_t row = 0; row < rows_.size(); ++row)
    {
        if (sampling_ == CollisionSampling::SWEPT)
        {
            const Eigen::Index pairs = sweptPairs(evaluation, static_cast<unsigned int>(row), data);
            Eigen::Ref<Eigen::VectorXd> w(data.weights.head(pairs));
            values[row] = Softmin::compute(data.values.head(pairs), temperature_, jacobian ? &w : nullptr);
            if (!jacobian)
                continue;
            const auto [first, last] = rowSteps(static_cast<unsigned int>(row));
            const Eigen::Index width = static_cast<Eigen::Index>((last - first + 1) * n_);
            Eigen::Map<Eigen::VectorXd>(jacobian + entry, width).noalias() =
                data.pairQ.topLeftCorner(width, pairs) * data.weights.head(pairs);
            entry += static_cast<std::size_t>(width);
            if (data.cachedPairQ.size() > 0)
            {
                data.cachedPairQ.block(0, static_cast<Eigen::Index>(row) * data.cachedWeights.rows(), width, pairs) =
                    data.pairQ.topLeftCorner(width, pairs);
                data.cachedWeights.col(static_cast<Eigen::Index>(row)).head(pairs) = data.weights.head(pairs);
            }
            continue;
        }
        if (rows_[row].base != current)
        {
            current = rows_[row].base;
            basePoints(evaluation, current, data.points);
        }
        values[row] = clearance(data.points, gradients, data, rows_[row].group);
        if (!jacobian)
            continue;
        const auto [first, last] = rowSteps(static_cast<unsigned int>(row));
        const double factor = current < steps_ ? 1.0 : 0.5;  // a midpoint moves half with each end
        for (unsigned int s = first; s <= last; ++s)
        {
            Eigen::Map<Eigen::RowVectorXd> jacobianRow(jacobian + entry, n_);
            jacobianRow.setZero();
            for (unsigned int k : groups_[rows_[row].group].keypoints)
                jacobianRow += factor * data.gradients[k].transpose() * evaluation.keypointJacobian(s, k);
            entry += n_;
        }
    }
    if (jacobian && data.cachedPairQ.size() > 0)
    {
        data.cached = true;
        data.cachedRevision = evaluation.revision();
    }
}
