#include "ompl_ip/optimization/costs/GeodesicTermCost.h"

#include <cmath>

ompl_ip::GeodesicTermCost::GeodesicTermCost(double weight, std::shared_ptr<const WorkspaceGeometryMap> map,
                                            const TrajectoryEvaluation &evaluation)
    : CostTerm("geodesic", weight),
      map_(std::move(map)),
      steps_(evaluation.steps()),
      keypoints_(evaluation.keypointCount()),
      n_(evaluation.configurationSize()),
      outputs_(map_->outputDimension()),
      previous_(outputs_),
      current_(outputs_),
      previousJacobian_(outputs_, 3),
      currentJacobian_(outputs_, 3)
{
}

unsigned int ompl_ip::GeodesicTermCost::residualCount() const
{
    return steps_ * keypoints_ * outputs_;
}

void ompl_ip::GeodesicTermCost::pattern(std::vector<int> &rows, std::vector<int> &columns) const
{
    for (unsigned int t = 1; t <= steps_; ++t)
        for (unsigned int k = 0; k < keypoints_; ++k)
            for (unsigned int o = 0; o < outputs_; ++o)
            {
                const int row = static_cast<int>(((t - 1) * keypoints_ + k) * outputs_ + o);
                for (unsigned int s = (t == 1 ? 1 : t - 1); s <= t; ++s)
                    for (unsigned int j = 0; j < n_; ++j)
                    {
                        rows.push_back(row);
                        columns.push_back(static_cast<int>((s - 1) * n_ + j));
                    }
            }
}

void ompl_ip::GeodesicTermCost::evaluate(const TrajectoryEvaluation &evaluation, double *residuals,
                                         double *jacobian) const
{
    const double scale = std::sqrt(static_cast<double>(steps_));  // 1 / sqrt(dt)
    Eigen::Ref<Eigen::MatrixXd> previousJ(previousJacobian_), currentJ(currentJacobian_);
    std::size_t entry = 0;
    for (unsigned int t = 1; t <= steps_; ++t)
        for (unsigned int k = 0; k < keypoints_; ++k)
        {
            map_->compute(evaluation.keypoint(t - 1, k), previous_, jacobian ? &previousJ : nullptr);
            map_->compute(evaluation.keypoint(t, k), current_, jacobian ? &currentJ : nullptr);
            Eigen::Map<Eigen::VectorXd>(residuals + ((t - 1) * keypoints_ + k) * outputs_, outputs_) =
                scale * (current_ - previous_);
            if (!jacobian)
                continue;
            for (unsigned int o = 0; o < outputs_; ++o)
                for (unsigned int s = (t == 1 ? 1 : t - 1); s <= t; ++s)
                {
                    const auto &J = evaluation.keypointJacobian(s, k);
                    const double sign = s == t ? scale : -scale;
                    const Eigen::MatrixXd &mapJ = s == t ? currentJacobian_ : previousJacobian_;
                    for (unsigned int j = 0; j < n_; ++j)
                        jacobian[entry++] = sign * mapJ.row(o).dot(J.col(j));
                }
        }
}
