#include "ompl_ip/optimization/costs/CliqueCost.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace
{
    ompl_ip::CliqueCost::Clique merged(const ompl_ip::CliqueCost::Clique &clique)
    {
        std::map<unsigned int, double> sum;
        for (const auto &[step, coefficient] : clique)
            sum[step] += coefficient;
        ompl_ip::CliqueCost::Clique out;
        for (const auto &[step, coefficient] : sum)
            if (coefficient != 0.0)
                out.emplace_back(step, coefficient);
        return out;
    }
}  // namespace

ompl_ip::CliqueCost::CliqueCost(std::string name, double weight, const TrajectoryEvaluation &evaluation,
                                std::vector<Clique> cliques, double rotationScale, std::vector<Eigen::VectorXd> targets)
    : CostTerm(std::move(name), weight),
      dimension_(evaluation.dimension()),
      n_(evaluation.configurationSize()),
      features_(evaluation.dimension() == 2 ? 3 : 12),
      scale_(evaluation.dimension() == 2 ? rotationScale : rotationScale / std::sqrt(2.0)),
      targets_(std::move(targets))
{
    OMPL_IP_REQUIRE(rotationScale > 0.0, "The rotation scale must be positive");
    for (const Clique &c : cliques)
    {
        for (const auto &entry : c)
            OMPL_IP_REQUIRE(entry.first <= evaluation.steps(), "A clique refers to a step past T");
        cliques_.push_back(merged(c));
    }
    OMPL_IP_REQUIRE(targets_.empty() || targets_.size() == cliques_.size(), "One target per clique");
    for (Eigen::VectorXd &target : targets_)
        OMPL_IP_REQUIRE(target.size() == features_, "Targets have one value per feature");
}

std::shared_ptr<ompl_ip::CliqueCost> ompl_ip::CliqueCost::acceleration(double weight,
                                                                       const TrajectoryEvaluation &evaluation,
                                                                       double rotationScale)
{
    const unsigned int T = evaluation.steps();
    const double c = std::pow(static_cast<double>(T), 1.5);  // 1 / dt^2 * sqrt(dt)
    std::vector<Clique> cliques;
    for (unsigned int t = 0; t <= T; ++t)
        cliques.push_back({{t == 0 ? 0 : t - 1, c}, {t, -2.0 * c}, {std::min(t + 1, T), c}});
    return std::make_shared<CliqueCost>("acceleration", weight, evaluation, cliques, rotationScale);
}

std::shared_ptr<ompl_ip::CliqueCost> ompl_ip::CliqueCost::velocity(double weight,
                                                                   const TrajectoryEvaluation &evaluation,
                                                                   double rotationScale)
{
    const double c = std::sqrt(static_cast<double>(evaluation.steps()));  // 1 / dt * sqrt(dt)
    std::vector<Clique> cliques;
    for (unsigned int t = 1; t <= evaluation.steps(); ++t)
        cliques.push_back({{t - 1, -c}, {t, c}});
    return std::make_shared<CliqueCost>("velocity", weight, evaluation, cliques, rotationScale);
}

std::shared_ptr<ompl_ip::CliqueCost> ompl_ip::CliqueCost::postural(double weight,
                                                                   const TrajectoryEvaluation &evaluation,
                                                                   double rotationScale, const Eigen::Isometry3d &pose)
{
    return std::make_shared<CliqueCost>(
        "postural", weight, evaluation, std::vector<Clique>{{{evaluation.steps(), 1.0}}}, rotationScale,
        std::vector<Eigen::VectorXd>{features(pose, evaluation.dimension(), rotationScale)});
}

Eigen::VectorXd ompl_ip::CliqueCost::features(const Eigen::Isometry3d &pose, unsigned int dimension,
                                              double rotationScale)
{
    if (dimension == 2)
        return Eigen::Vector3d(pose.translation().x(), pose.translation().y(), rotationScale * rigid_body::yaw(pose));
    Eigen::VectorXd phi(12);
    phi.head<3>() = pose.translation();
    for (int j = 0; j < 3; ++j)
        phi.segment<3>(3 + 3 * j) = rotationScale / std::sqrt(2.0) * pose.linear().col(j);
    return phi;
}

unsigned int ompl_ip::CliqueCost::residualCount() const
{
    return static_cast<unsigned int>(cliques_.size()) * features_;
}

void ompl_ip::CliqueCost::pattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    const int d = static_cast<int>(dimension_), n = static_cast<int>(n_);
    for (std::size_t c = 0; c < cliques_.size(); ++c)
        for (unsigned int f = 0; f < features_; ++f)
        {
            const int row = static_cast<int>(c * features_ + f);
            for (const auto &[step, coefficient] : cliques_[c])
            {
                if (step == 0)
                    continue;
                const int base = static_cast<int>((step - 1) * n_);
                if (static_cast<int>(f) < d || dimension_ == 2)
                {
                    rows.push_back(row);
                    columns.push_back(base + static_cast<int>(f));
                }
                else
                    for (int j = d; j < n; ++j)
                    {
                        rows.push_back(row);
                        columns.push_back(base + j);
                    }
            }
        }
}

void ompl_ip::CliqueCost::evaluate(const TrajectoryEvaluation &evaluation, TermData & /*data*/, double *residuals,
                                   double *jacobian) const
{
    std::size_t entry = 0;
    for (std::size_t c = 0; c < cliques_.size(); ++c)
    {
        Eigen::Map<Eigen::VectorXd> r(residuals + c * features_, features_);
        if (targets_.empty())
            r.setZero();
        else
            r = -targets_[c];
        for (const auto &[step, a] : cliques_[c])
        {
            const auto q = evaluation.q(step);
            if (dimension_ == 2)
                r += a * Eigen::Vector3d(q[0], q[1], scale_ * q[2]);
            else
            {
                r.head<3>() += a * q.head<3>();
                for (int j = 0; j < 3; ++j)
                    r.segment<3>(3 + 3 * j) += a * scale_ * evaluation.rotation(step).col(j);
            }
        }
        if (!jacobian)
            continue;
        // Same loop order as pattern(): feature-major, then the clique's variable steps.
        for (unsigned int f = 0; f < features_; ++f)
            for (const auto &[step, a] : cliques_[c])
            {
                if (step == 0)
                    continue;
                if (dimension_ == 2)
                    jacobian[entry++] = a * (f == 2 ? scale_ : 1.0);
                else if (f < 3)
                    jacobian[entry++] = a;
                else
                {
                    const unsigned int column = (f - 3) / 3, component = (f - 3) % 3;
                    const auto J = evaluation.rotatedVectorJacobian(step, Eigen::Vector3d::Unit(column));
                    for (int j = 3; j < 6; ++j)
                        jacobian[entry++] = a * scale_ * J(component, j);
                }
            }
    }
}
