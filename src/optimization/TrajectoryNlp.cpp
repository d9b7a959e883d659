#include "ompl_ip/optimization/TrajectoryNlp.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>

ompl_ip::TrajectoryNlp::TrajectoryNlp(const KeypointRobot &robot, const Trajectory &initial,
                                      const Eigen::VectorXd &lower, const Eigen::VectorXd &upper)
    : evaluation_(robot, initial)
{
    const unsigned int n = initial.configurationSize(), T = initial.steps();
    OMPL_IP_REQUIRE(lower.size() == n && upper.size() == n, "Variable bounds have one value per coordinate");
    OMPL_IP_REQUIRE(robot.dimension() == initial.dimension(), "The robot and the trajectory differ in dimension");
    initial_ = Eigen::Map<const Eigen::VectorXd>(initial.configurations().data() + n, T * n);
    coordinateLower_ = lower.replicate(T, 1);
    coordinateUpper_ = upper.replicate(T, 1);
    lower_ = coordinateLower_;
    upper_ = coordinateUpper_;
    evaluation_.update(initial_.data());
}

void ompl_ip::TrajectoryNlp::limitVariables(const Eigen::VectorXd &lower, const Eigen::VectorXd &upper)
{
    OMPL_IP_REQUIRE(!setup_, "Variable bounds are narrowed before setup()");
    applyRegion(lower_.cwiseMax(lower), upper_.cwiseMin(upper));
}

void ompl_ip::TrajectoryNlp::recentre(const Trajectory &centre, const Eigen::VectorXd &lower,
                                      const Eigen::VectorXd &upper)
{
    OMPL_IP_REQUIRE(centre.steps() == evaluation_.steps() && centre.dimension() == evaluation_.dimension(),
                    "A problem is recentred on a trajectory of its own shape");
    evaluation_.reset(centre);
    const Eigen::Index n = evaluation_.configurationSize();
    initial_ = Eigen::Map<const Eigen::VectorXd>(centre.configurations().data() + n, initial_.size());
    applyRegion(lower, upper);
    costsCurrent_ = constraintsCurrent_ = false;
}

void ompl_ip::TrajectoryNlp::applyRegion(const Eigen::VectorXd &lower, const Eigen::VectorXd &upper)
{
    OMPL_IP_REQUIRE(lower.size() == initial_.size() && upper.size() == initial_.size(),
                    "Narrowed bounds have one value per variable");
    OMPL_IP_REQUIRE((lower.array() <= upper.array()).all(), "Narrowed bounds need lower <= upper");
    lower_ = coordinateLower_.cwiseMax(lower);
    upper_ = coordinateUpper_.cwiseMin(upper);
    OMPL_IP_REQUIRE((lower_.array() <= upper_.array()).all(), "The narrowed bounds leave no room");
    initial_ = initial_.cwiseMax(lower_).cwiseMin(upper_);
    evaluation_.update(initial_.data());
}

void ompl_ip::TrajectoryNlp::addCost(CostTermPtr term)
{
    OMPL_IP_REQUIRE(!setup_, "Terms are added before setup()");
    CostBlock block;
    block.data = term->createData();
    block.term = std::move(term);
    costs_.push_back(std::move(block));
}

void ompl_ip::TrajectoryNlp::addConstraint(ConstraintTermPtr term)
{
    OMPL_IP_REQUIRE(!setup_, "Terms are added before setup()");
    constraintTerms_.push_back(std::move(term));
}

void ompl_ip::TrajectoryNlp::setup()
{
    OMPL_IP_REQUIRE(!setup_, "setup() runs once");
    const int N = static_cast<int>(variableCount());
    auto checkPattern = [N](const std::string &name, const std::vector<int> &rows, const std::vector<int> &columns,
                            unsigned int rowCount)
    {
        std::set<std::pair<int, int>> seen;
        for (std::size_t e = 0; e < rows.size(); ++e)
        {
            OMPL_IP_REQUIRE(rows[e] >= 0 && rows[e] < static_cast<int>(rowCount) && columns[e] >= 0 && columns[e] < N,
                            "Term " + name + " declares an entry out of range");
            OMPL_IP_REQUIRE(seen.insert({rows[e], columns[e]}).second, "Term " + name + " declares an entry twice");
        }
    };

    // Constraint blocks, stitched by row offsets.
    for (const ConstraintTermPtr &term : constraintTerms_)
    {
        std::vector<int> rows, columns;
        term->pattern(rows, columns);
        checkPattern(term->name(), rows, columns, term->rowCount());
        ConstraintBlock block{term,
                              term->createData(),
                              constraintRows_,
                              static_cast<unsigned int>(jacobianRows_.size()),
                              static_cast<unsigned int>(rows.size()),
                              {}};
        for (std::size_t e = 0; e < rows.size(); ++e)
        {
            jacobianRows_.push_back(rows[e] + static_cast<int>(constraintRows_));
            jacobianColumns_.push_back(columns[e]);
        }
        constraintRows_ += term->rowCount();
        constraintBlocks_.push_back(std::move(block));
    }
    constraintValues_.resize(constraintRows_);
    constraintLower_.resize(constraintRows_);
    constraintUpper_.resize(constraintRows_);
    jacobianValues_.resize(jacobianRows_.size());
    for (const ConstraintBlock &block : constraintBlocks_)
        block.term->bounds(constraintLower_.data() + block.firstRow, constraintUpper_.data() + block.firstRow);

    // Cost blocks, and the Gauss-Newton products J_a J_b of entries in the same residual row.
    std::map<std::pair<int, int>, int> hessianIndex;
    for (CostBlock &block : costs_)
    {
        block.term->pattern(block.rows, block.columns);
        checkPattern(block.term->name(), block.rows, block.columns, block.term->residualCount());
        block.residuals.resize(block.term->residualCount());
        block.jacobian.resize(block.rows.size());
        std::map<int, std::vector<int>> entriesOfRow;
        for (std::size_t e = 0; e < block.rows.size(); ++e)
            entriesOfRow[block.rows[e]].push_back(static_cast<int>(e));
        for (const auto &row : entriesOfRow)
            for (int a : row.second)
                for (int b : row.second)
                {
                    if (block.columns[a] < block.columns[b])
                        continue;
                    const std::pair<int, int> key(block.columns[a], block.columns[b]);
                    auto it = hessianIndex.find(key);
                    if (it == hessianIndex.end())
                        it = hessianIndex.emplace(key, static_cast<int>(hessianIndex.size())).first;
                    block.products.push_back({a, b, it->second});
                }
    }
    // Constraint curvature entries join the same lower-triangle pattern.
    std::size_t curvatureEntries = 0;
    for (ConstraintBlock &block : constraintBlocks_)
    {
        if (!block.term->hasCurvature())
            continue;
        std::vector<int> rows, columns;
        block.term->curvaturePattern(rows, columns);
        for (std::size_t e = 0; e < rows.size(); ++e)
        {
            OMPL_IP_REQUIRE(rows[e] >= columns[e] && rows[e] < N && columns[e] >= 0,
                            "Term " + block.term->name() + " declares curvature outside the lower triangle");
            const std::pair<int, int> key(rows[e], columns[e]);
            auto it = hessianIndex.find(key);
            if (it == hessianIndex.end())
                it = hessianIndex.emplace(key, static_cast<int>(hessianIndex.size())).first;
            block.curvatureIndex.push_back(it->second);
        }
        curvatureEntries = std::max(curvatureEntries, rows.size());
    }
    curvatureValues_.resize(curvatureEntries);
    hessianRows_.resize(hessianIndex.size());
    hessianColumns_.resize(hessianIndex.size());
    for (const auto &[key, index] : hessianIndex)
    {
        hessianRows_[index] = key.first;
        hessianColumns_[index] = key.second;
    }
    frozenValues_.setZero(constraintRows_);
    activeMultipliers_.assign(constraintRows_, 0.0);
    setup_ = true;
    costsCurrent_ = constraintsCurrent_ = false;
}

void ompl_ip::TrajectoryNlp::setActiveRows(const std::vector<bool> &active)
{
    OMPL_IP_REQUIRE(setup_, "Rows are left out after setup()");
    OMPL_IP_REQUIRE(active.empty() || active.size() == constraintRows_, "Active rows have one entry per row");
    if (inactiveRows_.empty() && std::find(active.begin(), active.end(), false) == active.end())
        return;  // all rows took part and still do
    inactiveRows_.clear();
    inactiveEntries_.clear();
    constraintsCurrent_ = false;
    evaluateConstraints();  // the values at the current point, all rows taking part
    for (unsigned int row = 0; row < active.size(); ++row)
        if (!active[row])
        {
            inactiveRows_.push_back(row);
            frozenValues_[row] = constraintValues_[row];
        }
    if (inactiveRows_.empty())
        return;
    for (std::size_t e = 0; e < jacobianRows_.size(); ++e)
        if (!active[static_cast<std::size_t>(jacobianRows_[e])])
            inactiveEntries_.push_back(static_cast<unsigned int>(e));
    constraintsCurrent_ = false;
}

void ompl_ip::TrajectoryNlp::variableBounds(double *lower, double *upper) const
{
    Eigen::Map<Eigen::VectorXd>(lower, lower_.size()) = lower_;
    Eigen::Map<Eigen::VectorXd>(upper, upper_.size()) = upper_;
}

void ompl_ip::TrajectoryNlp::constraintBounds(double *lower, double *upper) const
{
    Eigen::Map<Eigen::VectorXd>(lower, constraintLower_.size()) = constraintLower_;
    Eigen::Map<Eigen::VectorXd>(upper, constraintUpper_.size()) = constraintUpper_;
    const double inf = std::numeric_limits<double>::infinity();
    for (const unsigned int row : inactiveRows_)
    {
        lower[row] = -inf;
        upper[row] = inf;
    }
}

void ompl_ip::TrajectoryNlp::initialPoint(double *x) const
{
    Eigen::Map<Eigen::VectorXd>(x, initial_.size()) = initial_;
}

void ompl_ip::TrajectoryNlp::setVariables(const double *x)
{
    evaluation_.update(x);
    costsCurrent_ = constraintsCurrent_ = false;
}

void ompl_ip::TrajectoryNlp::evaluateCosts()
{
    OMPL_IP_REQUIRE(setup_, "TrajectoryNlp::setup() must run before evaluation");
    if (costsCurrent_)
        return;
    for (CostBlock &block : costs_)
        block.term->evaluate(evaluation_, *block.data, block.residuals.data(), block.jacobian.data());
    costsCurrent_ = true;
}

void ompl_ip::TrajectoryNlp::evaluateConstraints()
{
    OMPL_IP_REQUIRE(setup_, "TrajectoryNlp::setup() must run before evaluation");
    if (constraintsCurrent_)
        return;
    for (ConstraintBlock &block : constraintBlocks_)
        block.term->evaluate(evaluation_, *block.data, constraintValues_.data() + block.firstRow,
                             jacobianValues_.data() + block.firstEntry);
    for (const unsigned int row : inactiveRows_)
        constraintValues_[row] = frozenValues_[row];
    for (const unsigned int e : inactiveEntries_)
        jacobianValues_[e] = 0.0;
    constraintsCurrent_ = true;
}

double ompl_ip::TrajectoryNlp::objective()
{
    evaluateCosts();
    double value = 0.0;
    for (const CostBlock &block : costs_)
        value += 0.5 * block.term->weight() * block.residuals.squaredNorm();
    return value;
}

void ompl_ip::TrajectoryNlp::gradient(double *g)
{
    evaluateCosts();
    Eigen::Map<Eigen::VectorXd>(g, variableCount()).setZero();
    for (const CostBlock &block : costs_)
    {
        const double w = block.term->weight();
        for (std::size_t e = 0; e < block.rows.size(); ++e)
            g[block.columns[e]] += w * block.jacobian[e] * block.residuals[block.rows[e]];
    }
}

void ompl_ip::TrajectoryNlp::constraints(double *g)
{
    evaluateConstraints();
    Eigen::Map<Eigen::VectorXd>(g, constraintRows_) = constraintValues_;
}

void ompl_ip::TrajectoryNlp::jacobianStructure(int *rows, int *columns) const
{
    std::copy(jacobianRows_.begin(), jacobianRows_.end(), rows);
    std::copy(jacobianColumns_.begin(), jacobianColumns_.end(), columns);
}

void ompl_ip::TrajectoryNlp::jacobianValues(double *values)
{
    evaluateConstraints();
    std::copy(jacobianValues_.begin(), jacobianValues_.end(), values);
}

void ompl_ip::TrajectoryNlp::hessianStructure(int *rows, int *columns) const
{
    std::copy(hessianRows_.begin(), hessianRows_.end(), rows);
    std::copy(hessianColumns_.begin(), hessianColumns_.end(), columns);
}

void ompl_ip::TrajectoryNlp::hessianValues(double objectiveFactor, const double *multipliers, double *values)
{
    evaluateCosts();
    std::fill(values, values + hessianRows_.size(), 0.0);
    for (const CostBlock &block : costs_)
    {
        const double w = objectiveFactor * block.term->weight();
        for (const auto &[a, b, index] : block.products)
            values[index] += w * block.jacobian[a] * block.jacobian[b];
    }
    if (!multipliers)
        return;
    evaluateConstraints();
    if (!inactiveRows_.empty())
    {
        std::copy(multipliers, multipliers + constraintRows_, activeMultipliers_.begin());
        for (const unsigned int row : inactiveRows_)
            activeMultipliers_[row] = 0.0;
        multipliers = activeMultipliers_.data();
    }
    for (const ConstraintBlock &block : constraintBlocks_)
    {
        if (block.curvatureIndex.empty())
            continue;
        block.term->curvature(evaluation_, *block.data, multipliers + block.firstRow, curvatureValues_.data());
        for (std::size_t e = 0; e < block.curvatureIndex.size(); ++e)
            values[block.curvatureIndex[e]] += curvatureValues_[e];
    }
}

double ompl_ip::TrajectoryNlp::constraintViolation()
{
    evaluateConstraints();
    double violation = 0.0;
    for (unsigned int i = 0; i < constraintRows_; ++i)
        violation = std::max(
            {violation, constraintLower_[i] - constraintValues_[i], constraintValues_[i] - constraintUpper_[i]});
    return violation;
}

std::vector<std::pair<std::string, double>> ompl_ip::TrajectoryNlp::costBreakdown()
{
    evaluateCosts();
    std::vector<std::pair<std::string, double>> breakdown;
    for (const CostBlock &block : costs_)
        breakdown.emplace_back(block.term->name(), 0.5 * block.term->weight() * block.residuals.squaredNorm());
    return breakdown;
}

std::vector<std::uint64_t> ompl_ip::TrajectoryNlp::rowKeys() const
{
    std::vector<std::uint64_t> keys;
    keys.reserve(constraintRows_);
    for (const ConstraintBlock &block : constraintBlocks_)
    {
        // The block's name in the high bits: keys of different blocks never meet (rows per block < 2^40).
        const std::uint64_t name = static_cast<std::uint64_t>(std::hash<std::string>()(block.term->name())) << 40;
        for (unsigned int r = 0; r < block.term->rowCount(); ++r)
            keys.push_back(name ^ block.term->rowKey(r));
    }
    return keys;
}

std::vector<std::tuple<std::string, unsigned int, unsigned int>> ompl_ip::TrajectoryNlp::constraintBlocks() const
{
    std::vector<std::tuple<std::string, unsigned int, unsigned int>> blocks;
    for (const ConstraintBlock &block : constraintBlocks_)
        blocks.emplace_back(block.term->name(), block.firstRow, block.term->rowCount());
    return blocks;
}

void ompl_ip::TrajectoryNlp::weightedResiduals(Eigen::VectorXd &residuals, Eigen::MatrixXd *jacobian)
{
    evaluateCosts();
    Eigen::Index total = 0;
    for (const CostBlock &block : costs_)
        total += block.residuals.size();
    residuals.resize(total);
    if (jacobian)
        jacobian->setZero(total, variableCount());
    Eigen::Index offset = 0;
    for (const CostBlock &block : costs_)
    {
        const double s = std::sqrt(block.term->weight());
        residuals.segment(offset, block.residuals.size()) = s * block.residuals;
        if (jacobian)
            for (std::size_t e = 0; e < block.rows.size(); ++e)
                (*jacobian)(offset + block.rows[e], block.columns[e]) = s * block.jacobian[e];
        offset += block.residuals.size();
    }
}
