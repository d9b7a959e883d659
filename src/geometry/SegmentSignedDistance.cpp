#include "ompl_ip/geometry/SegmentSignedDistance.h"
#include "ompl_ip/util/Exception.h"

#include <algorithm>
#include <cmath>

namespace
{
    using ompl_ip::SignedDistanceField;

    /** The field and its derivative along the segment at parameter s. */
    struct Sample
    {
        double s, value, slope;
        Eigen::Vector3d gradient;
    };

    Sample sampleAt(const SignedDistanceField &field, const Eigen::Vector3d &a, const Eigen::Vector3d &direction,
                    double s)
    {
        Sample sample{s, 0.0, 0.0, Eigen::Vector3d::Zero()};
        sample.value = field.compute(a + s * direction, &sample.gradient);
        sample.slope = sample.gradient.dot(direction);
        return sample;
    }

    /** The minimizer of the convex f on [lo, hi] where f'(lo) < 0 < f'(hi): the sign change of f' by the Illinois
        variant of regula falsi (superlinear where f' is smooth), halving the bracket whenever a step gains too
        little, to 1e-12 in s. Returns the two one-sided samples around the minimizer. */
    std::pair<Sample, Sample> bracketMinimum(const SignedDistanceField &field, const Eigen::Vector3d &a,
                                             const Eigen::Vector3d &direction, Sample lo, Sample hi)
    {
        int side = 0;
        double loSlope = lo.slope, hiSlope = hi.slope;
        for (int iteration = 0; iteration < 100 && hi.s - lo.s > 1e-12; ++iteration)
        {
            double s = lo.s - loSlope * (hi.s - lo.s) / (hiSlope - loSlope);
            const double width = hi.s - lo.s;
            if (!(s > lo.s + 0.01 * width && s < hi.s - 0.01 * width) || iteration % 8 == 7)
                s = 0.5 * (lo.s + hi.s);  // a secant stuck at one end, or a kink: bisect
            const Sample mid = sampleAt(field, a, direction, s);
            if (mid.slope == 0.0)
                return {mid, mid};
            if (mid.slope < 0.0)
            {
                lo = mid;
                loSlope = mid.slope;
                if (side == -1)
                    hiSlope *= 0.5;
                side = -1;
            }
            else
            {
                hi = mid;
                hiSlope = mid.slope;
                if (side == 1)
                    loSlope *= 0.5;
                side = 1;
            }
        }
        return {lo, hi};
    }

    /** The minimum from the samples around it: where the field's gradient jumps between them, the convex
        combination of the one-sided gradients whose slope along the segment is zero. */
    ompl_ip::SegmentSignedDistance::Minimum combine(const Sample &lo, const Sample &hi)
    {
        const Sample &best = lo.value <= hi.value ? lo : hi;
        ompl_ip::SegmentSignedDistance::Minimum minimum{best.value, best.s, best.gradient};
        if (lo.slope < 0.0 && hi.slope > 0.0)
        {
            const double mu = hi.slope / (hi.slope - lo.slope);
            minimum.gradient = mu * lo.gradient + (1.0 - mu) * hi.gradient;
            minimum.parameter = 0.5 * (lo.s + hi.s);
        }
        return minimum;
    }
}  // namespace

ompl_ip::SegmentSignedDistance::SegmentSignedDistance(SignedDistanceFieldPtr field, unsigned int dimension)
    : field_(std::move(field)), dimension_(dimension)
{
    OMPL_IP_REQUIRE(field_ != nullptr, "A segment distance needs a field");
    OMPL_IP_REQUIRE(dimension == 2 || dimension == 3, "A segment distance is in 2D or 3D");
}

ompl_ip::SegmentSignedDistance::Minimum ompl_ip::SegmentSignedDistance::compute(const SignedDistanceField &field,
                                                                                const Eigen::Vector3d &a,
                                                                                const Eigen::Vector3d &b)
{
    const Eigen::Vector3d direction = b - a;
    const Sample first = sampleAt(field, a, direction, 0.0);
    if (direction.squaredNorm() == 0.0)
        return {first.value, 0.0, first.gradient};
    if (field.isConvex())
    {
        if (first.slope >= 0.0)  // convex: increasing from a on
            return {first.value, 0.0, first.gradient};
        const Sample last = sampleAt(field, a, direction, 1.0);
        if (last.slope <= 0.0)  // decreasing up to b
            return {last.value, 1.0, last.gradient};
        const auto [lo, hi] = bracketMinimum(field, a, direction, first, last);
        return combine(lo, hi);
    }
    // Sampled every half cell; the best sample's neighbourhood searched for the minimum between samples.
    const double spacing = field.errorBound() > 0.0 ? 0.5 * field.errorBound() : direction.norm() / 16.0;
    const int count = static_cast<int>(std::clamp(std::ceil(direction.norm() / spacing), 1.0, 256.0));
    Sample previous = first, best = first, beforeBest = first, afterBest = first;
    bool bestIsLast = true;
    for (int i = 1; i <= count; ++i)
    {
        const Sample sample = sampleAt(field, a, direction, static_cast<double>(i) / count);
        if (bestIsLast)
        {
            afterBest = sample;
            bestIsLast = false;
        }
        if (sample.value < best.value)
        {
            beforeBest = previous;
            best = sample;
            bestIsLast = true;
        }
        previous = sample;
    }
    // Between the best sample and the neighbour its slope points to, where the slope changes sign.
    if (best.slope < 0.0 && !bestIsLast && afterBest.slope > 0.0)
    {
        const auto [lo, hi] = bracketMinimum(field, a, direction, best, afterBest);
        return combine(lo, hi);
    }
    if (best.slope > 0.0 && best.s > 0.0 && beforeBest.slope < 0.0)
    {
        const auto [lo, hi] = bracketMinimum(field, a, direction, beforeBest, best);
        return combine(lo, hi);
    }
    return {best.value, best.s, best.gradient};
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> ompl_ip::SegmentSignedDistance::ends(
    const Eigen::Ref<const Eigen::VectorXd> &x) const
{
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
    a.head(dimension_) = x.head(dimension_);
    b.head(dimension_) = x.segment(dimension_, dimension_);
    return {a, b};
}

void ompl_ip::SegmentSignedDistance::evaluate(const Eigen::Ref<const Eigen::VectorXd> &x,
                                              Eigen::Ref<Eigen::VectorXd> value) const
{
    const auto [a, b] = ends(x);
    value[0] = compute(*field_, a, b).value;
}

void ompl_ip::SegmentSignedDistance::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                              Eigen::Ref<Eigen::MatrixXd> jacobian) const
{
    const auto [a, b] = ends(x);
    const Minimum minimum = compute(*field_, a, b);
    const unsigned int d = dimension_;
    jacobian.block(0, 0, 1, d) = (1.0 - minimum.parameter) * minimum.gradient.head(d).transpose();
    jacobian.block(0, d, 1, d) = minimum.parameter * minimum.gradient.head(d).transpose();
}
