#include "ompl_ip/optimization/costs/GeodesicTermCost.h"

#include <cmath>

ompl_ip::GeodesicTermCost::GeodesicTermCost(double weight, std::shared_ptr<const WorkspaceGeometryMap> map,
                                            const TrajectoryEvaluation &evaluation)
    : CostTerm("geodesic", weight),
      map_(std::move(map)),
      steps_(evaluation.steps()),
      keypoints_(evaluation.keypointCount()),
      n_(evaluation.configurationSize()),
      outputs_(map_->outputDimension())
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

std::unique_ptr<ompl_ip::TermData> ompl_ip::GeodesicTermCost::createData() const
{
    auto data = std::make_unique<Data>();
    data->values.resize(outputs_, (steps_ + 1) * keypoints_);
    data->mapJacobian.resize(outputs_, 3);
    data->blocks.resize(outputs_, (steps_ + 1) * keypoints_ * n_);
    return data;
}

void ompl_ip::GeodesicTermCost::evaluate(const TrajectoryEvaluation &evaluation, TermData &termData, double *residuals,
                                         double *jacobian) const
{
    Data &d = static_cast<Data &>(termData);
    const double scale = std::sqrt(static_cast<double>(steps_));  // 1 / sqrt(dt)
    // phi_WS and its derivative at every keypoint of every step, once: each serves two residuals.
    Eigen::Ref<Eigen::MatrixXd> mapJ(d.mapJacobian);
    for (unsigned int t = 0; t <= steps_; ++t)
        for (unsigned int k = 0; k < keypoints_; ++k)
        {
            const unsigned int column = t * keypoints_ + k;
            auto value = d.values.col(column);
            Eigen::Ref<Eigen::VectorXd> valueRef(value);
            map_->compute(evaluation.keypoint(t, k), valueRef, jacobian && t > 0 ? &mapJ : nullptr);
            if (jacobian && t > 0)
                d.blocks.middleCols(column * n_, n_).noalias() = d.mapJacobian * evaluation.keypointJacobian(t, k);
        }
    std::size_t entry = 0;
    for (unsigned int t = 1; t <= steps_; ++t)
        for (unsigned int k = 0; k < keypoints_; ++k)
        {
            const unsigned int current = t * keypoints_ + k, previous = (t - 1) * keypoints_ + k;
            Eigen::Map<Eigen::VectorXd>(residuals + ((t - 1) * keypoints_ + k) * outputs_, outputs_) =
                scale * (d.values.col(current) - d.values.col(previous));
            if (!jacobian)
                continue;
            for (unsigned int o = 0; o < outputs_; ++o)
                for (unsigned int s = (t == 1 ? 1 : t - 1); s <= t; ++s)
                {
                    const double sign = s == t ? scale : -scale;
                    const unsigned int column = (s == t ? current : previous) * n_;
                    for (unsigned int j = 0; j < n_; ++j)
                        jacobian[entry++] = sign * d.blocks(o, column + j);
                }
        }
}
