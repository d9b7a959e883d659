// InteriorPoint's initial trajectories: the straight line, the stationary start, the geodesic flow's
// streamline (or descent), the perturbed restarts, and the time steps along a given path.

#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/geodesic/AlternativeRoutes.h"
#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/robot/Rotation.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/util/Console.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** \brief How much lower (relative) another flow candidate's score must be to go before the least turned one. */
    constexpr double kInitialCandidateMargin = 0.05;

    /** \brief How much less deep into obstacles than the flow's the centred route's best candidate must reach for
        the centred route to be tried. On OMPL.app's problems: UniqueSolutionMaze (0.31 of the depth) is solved from
        it and times out from the flow's alone; Abstract (0.52) took 1133 iterations from it instead of 396, and
        Barriers (0.76) spent 8 s on one of its candidates. */
    constexpr double kCentredDepthRatio = 0.4;

    /** \brief How much lower (relative) the centred route's best score must be for it to go before the flow's own.
        Centred first, OMPL.app's Maze_planar (11 % lower) took 33 iterations instead of 113 and Apartment (23 %) 171
        instead of 1925. */
    constexpr double kCentredRouteMargin = 0.1;

    /** \brief The end effector's route down the geodesic flow: points from the start to the goal and their arc
        lengths. */
    struct FlowRoute
    {
        std::vector<Eigen::Vector3d> points;
        std::vector<double> arc;

        /** \brief The point at arc length \e s (clamped to the route). */
        Eigen::Vector3d at(double s) const
        {
            std::size_t i = 0;
            while (i + 2 < arc.size() && arc[i + 1] < s)
                ++i;
            const double length = arc[i + 1] - arc[i];
            const double a = length > 0.0 ? std::clamp((s - arc[i]) / length, 0.0, 1.0) : 0.0;
            return (1.0 - a) * points[i] + a * points[i + 1];
        }
    };

    /** \brief The robot's principal axis: the direction of the largest spread of its keypoints. */
    Eigen::Vector3d principalAxis(const ompl_ip::KeypointRobot &robot)
    {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (const ompl_ip::Keypoint &k : robot.keypoints())
            mean += k.position / robot.keypointCount();
        Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
        for (const ompl_ip::Keypoint &k : robot.keypoints())
            spread += (k.position - mean) * (k.position - mean).transpose();
        return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvectors().col(2);
    }

    /** \brief How far the robot reaches across \e axis (through its end effector): the largest distance of a
        keypoint sphere's surface from that line. What a route of the end effector, the body along it, must keep
        from the obstacles. */
    double reachAcrossAxis(const ompl_ip::KeypointRobot &robot, const Eigen::Vector3d &axis)
    {
        const Eigen::Vector3d &b = robot.keypoints()[robot.endEffector()].position;
        double across = 0.0;
        for (const ompl_ip::Keypoint &k : robot.keypoints())
        {
            const Eigen::Vector3d v = k.position - b;
            across = std::max(across, (v - v.dot(axis) * axis).norm() + k.radius);
        }
        return across;
    }

    /** \brief Whether two trajectories put every keypoint within \e tolerance of each other at every step. */
    bool sameMotion(const ompl_ip::Trajectory &a, const ompl_ip::Trajectory &b, const ompl_ip::KeypointRobot &robot,
                    double tolerance)
    {
        if (a.steps() != b.steps())
            return false;
        for (unsigned int t = 0; t <= a.steps(); ++t)
        {
            const Eigen::Isometry3d pa = a.pose(t), pb = b.pose(t);
            for (const ompl_ip::Keypoint &k : robot.keypoints())
                if ((pa * k.position - pb * k.position).norm() > tolerance)
                    return false;
        }
        return true;
    }

    /** \brief A trajectory of \e T steps whose end effector follows \e route from \e start to \e goalPose, the
        body's principal axis turned along the route in the middle of the motion (the nearer end of it ahead, or for
        \e otherEnd the farther one), turned by \e roll about the route's direction. */
    ompl_ip::Trajectory orientedAlongFlow(const ompl_ip::Scene &scene, unsigned int T, const FlowRoute &route,
                                          const Eigen::Isometry3d &start, const Eigen::Isometry3d &goalPose,
                                          bool otherEnd, double roll)
    {
        using ompl_ip::Trajectory;
        const unsigned int d = scene.dimension();
        const Eigen::Vector3d &b = scene.robot().keypoints()[scene.robot().endEffector()].position;
        // The robot's principal axis is turned along the flow in the middle of the motion, so that elongated bodies
        // enter passages lengthwise: the orientation is the slerp from the straight line's towards it, fully so in the
        // middle.
        const Eigen::Vector3d axis = principalAxis(scene.robot());
        const double total = route.arc.back();
        Trajectory trajectory = Trajectory::straightLine(start, goalPose, d, T);
        double angle = d == 2 ? trajectory.configurations()(2, 0) : 0.0;
        Eigen::Vector3d heading = Eigen::Vector3d::Zero();  // the flow direction the body axis was last turned to
        for (unsigned int t = 1; t < T; ++t)
        {
            const double s = static_cast<double>(t) / T;
            const Eigen::Vector3d ee = route.at(total * s);
            Eigen::Vector3d tangent =
                route.at(total * std::min(1.0, s + 1.0 / T)) - route.at(total * std::max(0.0, s - 1.0 / T));
            const Eigen::Quaterniond reference(trajectory.pose(t).linear());
            Eigen::Quaterniond orientation = reference;
            if (tangent.norm() > 1e-12 && axis.allFinite())
            {
                tangent.normalize();
                const Eigen::Vector3d current = reference * axis;
                // A body axis has two ends: turn the nearer one (or, for \e otherEnd, the farther one), and once chosen
                // keep turning the same one, so that the orientation does not flip by half a turn between steps where
                // the flow is across the axis.
                if (heading.isZero() ? (current.dot(tangent) < 0.0) != otherEnd : heading.dot(tangent) < 0.0)
                    tangent = -tangent;
                heading = tangent;
                const Eigen::Quaterniond aligned = Eigen::Quaterniond(Eigen::AngleAxisd(roll, tangent)) *
                                                   Eigen::Quaterniond::FromTwoVectors(current, tangent) * reference;
                orientation = reference.slerp(std::min(1.0, 2.5 * std::sin(M_PI * s)), aligned);
            }
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.linear() = orientation.toRotationMatrix();
            pose.translation() = ee - pose.linear() * b;
            trajectory.setPose(t, pose, angle);
            if (d == 2)
                angle = trajectory.configurations()(2, t);
        }
        if (d == 2)  // keep the winding continuous to the goal angle
            trajectory.configurations()(2, T) =
                angle + ompl_ip::rotation::wrapAngle(trajectory.configurations()(2, T) - angle);
        for (unsigned int t = 1; t < T; ++t)
            trajectory.configurations().col(t).head(d) = trajectory.configurations()
                                                             .col(t)
                                                             .head(d)
                                                             .cwiseMax(scene.lowerBound().head(d))
                                                             .cwiseMin(scene.upperBound().head(d));
        return trajectory;
    }

    /** \brief How deep \e trajectory's keypoint spheres reach into obstacles, summed over its steps. */
    double penetrationDepth(const ompl_ip::Scene &scene, const ompl_ip::Trajectory &trajectory)
    {
        double depth = 0.0;
        for (unsigned int t = 0; t <= trajectory.steps(); ++t)
            depth += std::max(0.0, -scene.keypointClearance(trajectory.pose(t)));
        return depth;
    }

    /** \brief How good a start \e trajectory is: its length in the state space (a turn the long way round is
        one the optimizer rarely undoes), plus the depth its keypoint spheres reach into obstacles, summed over the
        steps. The depth counts no more than a length: weighted ten times, it put first on wall_hole_L a clear
        candidate the optimizer could not finish from, ahead of the shorter, slightly penetrating one it solves. */
    double initializationScore(const ompl_ip::Scene &scene, const ob::SpaceInformationPtr &si,
                               const ompl_ip::Trajectory &trajectory)
    {
        constexpr double penetrationWeight = 1.0;
        return trajectory.toPath(si).length() + penetrationWeight * penetrationDepth(scene, trajectory);
    }
}  // namespace

std::vector<Eigen::Vector3d> ompl_ip::InteriorPoint::flowRoute(const Eigen::Isometry3d &start,
                                                               const Eigen::Isometry3d &goalPose)
{
    const Eigen::Vector3d &b = scene_->robot().keypoints()[scene_->robot().endEffector()].position;
    const GeodesicFieldPtr field = geodesicField(goalPose * b);
    std::vector<Eigen::Vector3d> points = field->streamline(start * b, 0.5 * field->spacing());
    if (points.size() < 2 || (points.back() - field->goal()).norm() > 1e-9)
        points = field->descent(start * b);  // the spline misled the streamline: down the node values instead
    if (points.size() < 2 || (points.back() - field->goal()).norm() > 1e-9)
        return {};
    return points;
}

std::vector<ompl_ip::Trajectory> ompl_ip::InteriorPoint::flowTrajectories(const Eigen::Isometry3d &start,
                                                                          const Eigen::Isometry3d &goalPose)
{
    const std::vector<Eigen::Vector3d> route = flowRoute(start, goalPose);
    if (route.size() < 2)
        return {};
    RankedTrajectories ranked = rankedAlong(route, start, goalPose, "flow's");
    // The same route kept the body's reach across its axis from the obstacles where the passage is wide enough (the
    // middle of it where not): the end effector's geodesic rounds corners at the field's inflation, and a body wider
    // than that starts across them (the thin walls of OMPL.app's planar mazes). Its candidates are used where they
    // reach much less deep into the obstacles (kCentredDepthRatio), alternating with the flow's, first where they
    // also score clearly lower (kCentredRouteMargin). Elsewhere the flow's route alone is used: its failed solves
    // cost time, and another alternative changes which restarts are relaxed.
    const KeypointRobot &robot = scene_->robot();
    const double step = 0.25 * field_->spacing();
    RankedTrajectories centred = rankedAlong(
        centredRoute(*scene_, route, reachAcrossAxis(robot, principalAxis(robot)), step), start, goalPose, "centred");
    const double flowDepth = penetrationDepth(*scene_, ranked.front().second),
                 centredDepth = penetrationDepth(*scene_, centred.front().second);
    OMPL_DEBUG("%s: the best candidates reach %g deep into obstacles on the flow's route, %g on the centred one",
               getName().c_str(), flowDepth, centredDepth);
    if (!(centredDepth <= kCentredDepthRatio * flowDepth))
        return distinctMotions(std::move(ranked));
    if (centred.front().first < (1.0 - kCentredRouteMargin) * ranked.front().first)
        std::swap(ranked, centred);
    RankedTrajectories merged;
    for (std::size_t i = 0; i < std::max(ranked.size(), centred.size()); ++i)
    {
        if (i < ranked.size())
            merged.push_back(std::move(ranked[i]));
        if (i < centred.size())
            merged.push_back(std::move(centred[i]));
    }
    return distinctMotions(std::move(merged));
}

std::vector<ompl_ip::Trajectory> ompl_ip::InteriorPoint::trajectoriesAlong(const std::vector<Eigen::Vector3d> &points,
                                                                           const Eigen::Isometry3d &start,
                                                                           const Eigen::Isometry3d &goalPose)
{
    if (points.size() < 2)
        return {};
    return distinctMotions(rankedAlong(points, start, goalPose, "other"));
}

ompl_ip::InteriorPoint::RankedTrajectories ompl_ip::InteriorPoint::rankedAlong(
    const std::vector<Eigen::Vector3d> &points, const Eigen::Isometry3d &start, const Eigen::Isometry3d &goalPose,
    const char *which) const
{
    FlowRoute route;
    route.points = points;
    route.arc.assign(1, 0.0);
    for (std::size_t i = 1; i < route.points.size(); ++i)
        route.arc.push_back(route.arc.back() + (route.points[i] - route.points[i - 1]).norm());

    // The candidate orientations along the route: either end of the body axis ahead, and in space a quarter turn
    // about it at a time (an L or a plate fits a passage one way round), ranked by their score.
    RankedTrajectories ranked;
    const unsigned int ends = orientationSearch_ ? 2 : 1,
                       rolls = orientationSearch_ && scene_->dimension() == 3 ? 4 : 1;
    for (unsigned int end = 0; end < ends; ++end)
        for (unsigned int r = 0; r < rolls; ++r)
        {
            Trajectory candidate =
                orientedAlongFlow(*scene_, timeSteps_, route, start, goalPose, end == 1, 0.5 * M_PI * r);
            const double score = initializationScore(*scene_, si_, candidate);
            OMPL_DEBUG("%s: candidate on the %s route with the %s end ahead, turned by %u quarter turns: score %.3f",
                       getName().c_str(), which, end == 1 ? "farther" : "nearer", r, score);
            ranked.emplace_back(score, std::move(candidate));
        }
    // The least turned alignment (the nearer end ahead, no turn about the axis: ranked[0]) stays first unless
    // another candidate scores clearly better, by kInitialCandidateMargin: a few percent is within what the optimizer
    // changes anyway, and on OMPL.app's cubicles and Abstract such a choice cost 1.3-1.7 times the iterations, where a
    // turn the long way round (random_slot_4: 27 % longer) is what the ranking is for.
    const double leastTurned = ranked.front().first;
    for (auto &entry : ranked)
        if (&entry != &ranked.front() && entry.first > (1.0 - kInitialCandidateMargin) * leastTurned)
            entry.first = std::max(entry.first, leastTurned);
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
    return ranked;
}

std::vector<ompl_ip::Trajectory> ompl_ip::InteriorPoint::distinctMotions(RankedTrajectories ranked) const
{
    // Only motions that differ: a bar turned about its own axis moves its keypoints nowhere else.
    std::vector<Trajectory> distinct;
    const double tolerance = 0.05 * lengthUnit();
    for (auto &[score, candidate] : ranked)
        if (std::none_of(distinct.begin(), distinct.end(),
                         [&](const Trajectory &kept)
                         { return sameMotion(kept, candidate, scene_->robot(), tolerance); }))
            distinct.push_back(std::move(candidate));
    return distinct;
}

ompl_ip::Trajectory ompl_ip::InteriorPoint::stationaryTrajectory(const Eigen::Isometry3d &start,
                                                                 const Eigen::Isometry3d &goalPose) const
{
    const unsigned int d = scene_->dimension(), T = timeSteps_;
    Trajectory trajectory = Trajectory::straightLine(start, goalPose, d, T);
    const double startAngle = d == 2 ? trajectory.configurations()(2, 0) : 0.0;
    for (unsigned int t = 1; t < T; ++t)
        trajectory.setPose(t, start, startAngle);
    Eigen::Isometry3d last = goalPose;
    last.translation() = start.translation();
    trajectory.setPose(T, last, d == 2 ? trajectory.configurations()(2, T) : 0.0);
    return trajectory;
}

ompl_ip::Trajectory ompl_ip::InteriorPoint::initialTrajectory(const Eigen::Isometry3d &start,
                                                              const Eigen::Isometry3d &goalPose, const MotionGoal &goal,
                                                              bool perturb, std::vector<Trajectory> *alternatives)
{
    const unsigned int d = scene_->dimension(), T = timeSteps_;
    Trajectory trajectory = Trajectory::straightLine(start, goalPose, d, T);
    if (alternatives)
        alternatives->clear();
    if (initialization_ == Initialization::STATIONARY)
        trajectory = stationaryTrajectory(start, goalPose);
    else if (initialization_ == Initialization::FLOW && !(perturb == false && straightLineIsFree(trajectory)))
    {
        std::vector<Trajectory> candidates = flowTrajectories(start, goalPose);
        if (!candidates.empty())
        {
            trajectory = candidates.front();
            const std::size_t kept = std::min<std::size_t>(candidates.size(), initialCandidates_);
            if (alternatives && !perturb)
                alternatives->assign(std::make_move_iterator(candidates.begin() + 1),
                                     std::make_move_iterator(candidates.begin() + kept));
        }
        else if (!perturb)
            OMPL_WARN("%s: the geodesic flow does not reach the goal; starting from the straight line",
                      getName().c_str());
    }
    if (!perturb || perturbation_ <= 0.0)
        return trajectory;
    // A smooth random bump, zero at both ends: positions by a fraction of the workspace, rotations of pi.
    const double extent = (scene_->upperBound() - scene_->lowerBound()).head(d).norm();
    Eigen::VectorXd amplitude(trajectory.configurationSize());
    for (unsigned int i = 0; i < trajectory.configurationSize(); ++i)
        amplitude[i] = rng_->gaussian(0.0, perturbation_ * (i < d ? extent : M_PI));
    // In the plane, also wind the other way round (or once more) now and then: another homotopy class.
    double winding = 0.0;
    if (d == 2 && goal.type == MotionGoal::Type::POSE)
    {
        const int draw = rng_->uniformInt(0, 3);  // half the time as it is, a quarter each way round
        winding = draw == 1 ? 2.0 * M_PI : draw == 2 ? -2.0 * M_PI : 0.0;
    }
    for (unsigned int t = 1; t <= T; ++t)
    {
        if (t < T)
            trajectory.configurations().col(t) += std::sin(M_PI * t / T) * amplitude;
        if (d == 2)
            trajectory.configurations()(2, t) += winding * t / T;
    }
    if (goal.type == MotionGoal::Type::KEYPOINT)  // the free final pose may move too
        trajectory.configurations().col(T).tail(trajectory.configurationSize() - d) +=
            0.5 * amplitude.tail(trajectory.configurationSize() - d);
    for (unsigned int t = 1; t <= T; ++t)
        trajectory.configurations().col(t).head(d) = trajectory.configurations()
                                                         .col(t)
                                                         .head(d)
                                                         .cwiseMax(scene_->lowerBound().head(d))
                                                         .cwiseMin(scene_->upperBound().head(d));
    trajectory.rebase();
    return trajectory;
}

bool ompl_ip::InteriorPoint::straightLineIsFree(const Trajectory &trajectory) const
{
    const og::PathGeometric path = trajectory.toPath(si_);
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        if (!si_->checkMotion(path.getState(i), path.getState(i + 1)))
            return false;
    return true;
}

unsigned int ompl_ip::InteriorPoint::stepsAlong(const og::PathGeometric &path, bool everyVertex) const
{
    const KeypointRobot &robot = scene_->robot();
    double travel = 0.0;  // how far the keypoints move along the path, at most
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        travel += rigid_body::displacementBound(rigid_body::stateToPose(path.getState(i), scene_->dimension()),
                                                rigid_body::stateToPose(path.getState(i + 1), scene_->dimension()),
                                                robot.leverArm());
    const double steps = std::ceil(travel / (4.0 * robot.minRadius()));
    const auto clamped = static_cast<unsigned int>(
        std::clamp(steps, static_cast<double>(timeSteps_), static_cast<double>(std::max(timeSteps_, maxTimeSteps_))));
    return everyVertex ? std::max(clamped, static_cast<unsigned int>(path.getStateCount() - 1)) : clamped;
}

ompl_ip::Trajectory ompl_ip::InteriorPoint::firstTrajectory()
{
    checkValidity();
    OMPL_IP_REQUIRE(pdef_->getStartStateCount() > 0 && si_->isValid(pdef_->getStartState(0)),
                    getName() + ": no valid start state");
    const ob::State *start = pdef_->getStartState(0);
    MotionGoal goal;
    Eigen::Isometry3d goalPose;
    OMPL_IP_REQUIRE(!readGoal(start, goal, goalPose), getName() + ": no usable goal");
    const unsigned int d = scene_->dimension();
    if (initialPath_)
        return Trajectory::fromPath(*initialPath_, d, stepsAlong(*initialPath_));
    if (!rng_)
        rng_ = randomSeed_ ? std::make_unique<ompl::RNG>(randomSeed_) : std::make_unique<ompl::RNG>();
    return initialTrajectory(rigid_body::stateToPose(start, d), goalPose, goal, false);
}

std::optional<ompl_ip::Trajectory> ompl_ip::InteriorPoint::anotherRoute(RouteSearch &search,
                                                                        const Eigen::Isometry3d &start,
                                                                        const Eigen::Isometry3d &goalPose,
                                                                        const GeodesicFieldPtr &field)
{
    if (search.routes >= routeAlternatives_ || initialPath_ || initialization_ != Initialization::FLOW || !field)
        return std::nullopt;
    ++search.routes;
    if (search.lastRoute.empty())
        search.lastRoute = flowRoute(start, goalPose);
    const std::optional<ClosedPassage> passage = narrowestPassage(*scene_, *field, search.lastRoute);
    std::vector<Trajectory> candidates;
    if (passage)
    {
        search.closed.push_back(*passage);
        const Eigen::Vector3d &b = scene_->robot().keypoints()[scene_->robot().endEffector()].position;
        search.lastRoute = routeAvoiding(*field, search.closed, start * b);
        candidates = trajectoriesAlong(search.lastRoute, start, goalPose);
        OMPL_DEBUG("%s: route %u avoiding the passage at (%g, %g, %g), radius %g: %s", getName().c_str(), search.routes,
                   passage->centre.x(), passage->centre.y(), passage->centre.z(), passage->radius,
                   candidates.empty() ? "none" : "found");
    }
    if (candidates.empty())  // no passage to close, or no way round the closed ones: no other route either
    {
        search.routes = routeAlternatives_;
        return std::nullopt;
    }
    return std::move(candidates.front());
}
