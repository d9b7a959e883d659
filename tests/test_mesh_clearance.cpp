// The robot mesh's signed distance (MeshClearance) against FCL's own distance, its penetration depth, and the
// collision rows on it (MeshClearanceConstraint) against finite differences, in SE(2) and SE(3).

#include "FiniteDifference.h"
#include "NlpMaps.h"
#include "RandomPose.h"

#include "ompl_ip/geodesic/MeshDistanceGrid.h"
#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geometry/MeshClearance.h"
#include "ompl_ip/geometry/PathAcceptance.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/optimization/constraints/MeshClearanceConstraint.h"
#include "ompl_ip/planners/InteriorPointSimplifier.h"
#include "ompl_ip/robot/MeshSphereCover.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/robot/Rotation.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

#include <random>

using namespace ompl_ip;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** A wall |x| < 0.5 (a mesh, 4 x 4 across) and an L-shaped mesh robot; planar worlds are extruded over z. */
    ScenePtr wallScene(unsigned int dimension)
    {
        auto world = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(1.0, 4.0, 4.0)));
        auto robot = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(0.4, 0.1, 0.1)));
        robot->append(TriangleMesh::box(Eigen::Vector3d(0.1, 0.3, 0.1)),
                      Eigen::Isometry3d(Eigen::Translation3d(0.15, 0.1, 0.0)));
        SceneMeshes meshes;
        meshes.world = world;
        meshes.worldDistance = std::make_shared<MeshDistanceGrid>(*world, dimension, Eigen::Vector3d::Constant(-3),
                                                                  Eigen::Vector3d::Constant(3), 30);
        meshes.robot = robot;
        return std::make_shared<Scene>(dimension, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2),
                                       std::vector<OrientedBox>{}, coverMeshWithSpheres(*robot, dimension, 6), meshes);
    }

    /** A random pose with x in [\e xMin, \e xMax] and y, z in [-1, 1]. */
    Eigen::Isometry3d randomPose(std::mt19937 &random, unsigned int dimension, double xMin, double xMax)
    {
        return test::randomPose(random, dimension, Eigen::Vector3d(xMin, -1.0, -1.0), Eigen::Vector3d(xMax, 1.0, 1.0));
    }
}  // namespace

TEST(MeshClearance, DistanceIsFclsAndTheWitnessLiesOnBothSurfaces)
{
    for (unsigned int d : {2u, 3u})
    {
        const ScenePtr scene = wallScene(d);
        const MeshClearance clearance(scene);
        auto si = createSpaceInformation(scene);
        const auto &checker = dynamic_cast<const FclStateValidityChecker &>(*si->getStateValidityChecker());
        std::mt19937 random(d);
        for (int i = 0; i < 200; ++i)
        {
            const Eigen::Isometry3d pose = randomPose(random, d, 0.55, 1.5);
            const ClearanceWitness w = clearance.compute(pose);
            const double fcl = checker.poseClearance(pose);
            if (fcl <= 0.0)
                continue;
            EXPECT_NEAR(w.distance, fcl, 1e-9);
            EXPECT_NEAR(w.normal.norm(), 1.0, 1e-9);
            // The witness is on the robot, and the wall's nearest point is a distance back along the normal.
            const Eigen::Vector3d onRobot = pose * w.bodyPoint, onWall = onRobot - w.distance * w.normal;
            EXPECT_NEAR(onWall.x(), 0.5, 1e-6) << "the wall's face x = 0.5 is the nearest";
            EXPECT_LE(std::abs(w.bodyPoint.x()), 0.2 + 1e-9);
        }
    }
}

TEST(MeshClearance, PenetrationIsANegativeDepthWithAnOutwardNormal)
{
    for (unsigned int d : {2u, 3u})
    {
        const MeshClearance clearance(wallScene(d));
        // The robot's long bar reaches 0.2 to the left of its origin: at x = 0.65 it is 0.05 into the wall.
        for (double depth : {0.02, 0.05, 0.1})
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translation() = Eigen::Vector3d(0.7 - depth, 0.3, 0.0);
            const ClearanceWitness w = clearance.compute(pose);
            EXPECT_NEAR(w.distance, -depth, 1e-6) << d << "D";
            EXPECT_GT(w.normal.x(), 0.99) << "moving the robot along +x gets it out";
        }
    }
}

TEST(MeshClearance, PatchesSplitTheRobotAndTheClosestIsTheWholeRobots)
{
    for (unsigned int d : {2u, 3u})
    {
        const ScenePtr scene = wallScene(d);
        const MeshClearance whole(scene), patched(scene, 5);
        EXPECT_EQ(whole.patchCount(), 1u);
        EXPECT_EQ(patched.patchCount(), 5u);
        EXPECT_EQ(MeshClearance(scene, 1000).patchCount(), scene->meshes().robot->triangles.size())
            << "at most one patch per triangle";
        // Every robot vertex is in the ball of some patch.
        for (const Eigen::Vector3d &v : scene->meshes().robot->vertices)
        {
            bool inside = false;
            for (unsigned int p = 0; p < patched.patchCount(); ++p)
                inside |= (v - patched.patchBall(p).first).norm() <= patched.patchBall(p).second + 1e-12;
            EXPECT_TRUE(inside);
        }
        std::mt19937 random(20 + d);
        int apart = 0;
        for (int i = 0; i < 100; ++i)
        {
            const Eigen::Isometry3d pose = randomPose(random, d, 0.55, 1.5);
            const double distance = whole.compute(pose).distance;
            double closest = std::numeric_limits<double>::infinity();
            for (unsigned int p = 0; p < patched.patchCount(); ++p)
                closest = std::min(closest, patched.compute(pose, p).distance);
            if (distance <= 0.0)
            {
                EXPECT_LT(closest, 0.0) << "a patch of a colliding robot collides";
                continue;
            }
            ++apart;
            EXPECT_NEAR(closest, distance, 1e-9);
            EXPECT_NEAR(patched.compute(pose).distance, distance, 1e-9);
        }
        EXPECT_GT(apart, 50);
    }
}

TEST(MeshClearance, TouchingCountsAsPenetrating)
{
    const MeshClearance clearance(wallScene(3));
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.7, 0.3, 0.0);  // the long bar's left end exactly on the wall's face
    EXPECT_LT(clearance.compute(pose).distance, 0.0);
    pose.translation().x() += 1e-6;
    EXPECT_NEAR(clearance.compute(pose).distance, 1e-6, 1e-9);
}

namespace
{
    /** A trajectory of \e T steps beside the wall, random charts in 3D. */
    Trajectory besideTheWall(std::mt19937 &random, unsigned int d, unsigned int T)
    {
        Trajectory trajectory =
            Trajectory::straightLine(randomPose(random, d, 0.7, 1.2), randomPose(random, d, 0.7, 1.2), d, T);
        for (unsigned int t = 1; t <= T; ++t)
            if (d == 3)
                trajectory.references()[t] = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
        trajectory.rebase();
        return trajectory;
    }
}  // namespace

TEST(MeshClearanceConstraint, JacobianMatchesFiniteDifferences)
{
    for (unsigned int d : {2u, 3u})
    {
        const ScenePtr scene = wallScene(d);
        const auto clearance = std::make_shared<const MeshClearance>(scene, 3);
        std::mt19937 random(10 + d);
        test::Tolerance tolerance;
        tolerance.absolute = 1e-6;
        tolerance.relative = 1e-6;
        for (int trial = 0; trial < 5; ++trial)
        {
            // The rows are linearized at the trajectory's witnesses (step and halfway rows); evaluated away from
            // it, in any pose, colliding or not, they are smooth.
            const unsigned int T = 4;
            const Trajectory trajectory = besideTheWall(random, d, T);
            const double inf = std::numeric_limits<double>::infinity();
            const unsigned int n = trajectory.configurationSize();
            TrajectoryNlp nlp(scene->robot(), trajectory, Eigen::VectorXd::Constant(n, -inf),
                              Eigen::VectorXd::Constant(n, inf));
            nlp.addConstraint(std::make_shared<MeshClearanceConstraint>(clearance, nlp.evaluation(), 0.01));
            nlp.setup();
            Eigen::VectorXd x(nlp.variableCount());
            nlp.initialPoint(x.data());
            std::normal_distribution<double> small(0.0, 0.3);
            for (Eigen::Index i = 0; i < x.size(); ++i)
                x[i] += small(random);
            test::NlpConstraintMap map(nlp);
            Eigen::VectorXd g(map.outputDimension());
            map.evaluate(x, g);
            ASSERT_EQ(g.size(), static_cast<Eigen::Index>(2 * T * 3)) << "every step and halfway pose, every patch";
            EXPECT_TRUE(test::jacobianMatches(map, x, tolerance)) << d << "D trial " << trial;
        }
    }
}

TEST(MeshClearanceConstraint, RowsAreFclsDistancesAtTheirTrajectory)
{
    for (unsigned int d : {2u, 3u})
    {
        const ScenePtr scene = wallScene(d);
        const auto clearance = std::make_shared<const MeshClearance>(scene, 3);
        std::mt19937 random(30 + d);
        const unsigned int T = 5;
        const Trajectory trajectory = besideTheWall(random, d, T);
        const TrajectoryEvaluation evaluation(scene->robot(), trajectory);
        const MeshClearanceConstraint rows(clearance, evaluation, 0.01);
        ASSERT_EQ(rows.rowCount(), 2 * T * 3);
        Eigen::VectorXd g(rows.rowCount());
        rows.evaluateOnce(evaluation, g.data(), nullptr);
        for (unsigned int t = 1; t <= T; ++t)
            for (unsigned int p = 0; p < 3; ++p)
            {
                EXPECT_NEAR(g[(t - 1) * 3 + p],
                            clearance->compute(MeshClearanceConstraint::pose(evaluation, t), p).distance, 1e-9);
                EXPECT_NEAR(g[(T + t - 1) * 3 + p],
                            clearance->compute(MeshClearanceConstraint::halfwayPose(evaluation, t), p).distance, 1e-9);
            }
        const std::vector<ClearanceWitness> witnesses =
            MeshClearanceConstraint::witnesses(*clearance, evaluation, true);
        EXPECT_NEAR(MeshClearanceConstraint::meshViolation(witnesses, T, 3, 10.0), 10.0 - g.minCoeff(), 1e-9);
        EXPECT_EQ(MeshClearanceConstraint::meshViolation(witnesses, T, 3, g.minCoeff() - 1e-6), 0.0);
    }
}

TEST(MeshClearanceConstraint, HalfwayPoseIsOmplsInterpolation)
{
    for (unsigned int d : {2u, 3u})
    {
        const ScenePtr scene = wallScene(d);
        auto si = createSpaceInformation(scene);
        std::mt19937 random(40 + d);
        const Trajectory trajectory = besideTheWall(random, d, 3);
        const TrajectoryEvaluation evaluation(scene->robot(), trajectory);
        const og::PathGeometric path = trajectory.toPath(si);
        for (unsigned int t = 1; t <= 3; ++t)
        {
            ob::ScopedState<> halfway(si);
            si->getStateSpace()->interpolate(path.getState(t - 1), path.getState(t), 0.5, halfway.get());
            const Eigen::Isometry3d expected = rigid_body::stateToPose(halfway.get(), d);
            const Eigen::Isometry3d pose = MeshClearanceConstraint::halfwayPose(evaluation, t);
            EXPECT_LT((pose.translation() - expected.translation()).norm(), 1e-9);
            EXPECT_LT((pose.linear() - expected.linear()).norm(), 1e-9) << d << "D step " << t;
        }
    }
}

TEST(MeshClearanceConstraint, ReachLeavesOutStepsFarFromObstacles)
{
    const ScenePtr scene = wallScene(2);
    const auto clearance = std::make_shared<const MeshClearance>(scene);
    Trajectory trajectory = Trajectory::straightLine(Eigen::Isometry3d(Eigen::Translation3d(0.8, 0.0, 0.0)),
                                                     Eigen::Isometry3d(Eigen::Translation3d(1.8, 0.0, 0.0)), 2, 10);
    const TrajectoryEvaluation evaluation(scene->robot(), trajectory);
    const double inf = std::numeric_limits<double>::infinity();
    const MeshClearanceConstraint all(clearance, evaluation, 0.01, inf, false);
    const MeshClearanceConstraint near(clearance, evaluation, 0.01, 0.55, false);
    const MeshClearanceConstraint nearAndHalfway(clearance, evaluation, 0.01, 0.55, true);
    EXPECT_EQ(all.rowCount(), 10u);
    // Step t is at x = 0.8 + 0.1 t, its bar's left end 0.1 + 0.1 t from the wall: within 0.55 for t <= 4; halfway
    // poses at 0.05 + 0.1 t for t <= 5.
    EXPECT_EQ(near.rowCount(), 4u);
    EXPECT_EQ(nearAndHalfway.rowCount(), 9u);
    std::vector<double> lower(4), upper(4);
    near.bounds(lower.data(), upper.data());
    EXPECT_EQ(lower[0], 0.01);
    EXPECT_TRUE(std::isinf(upper[0]));
    // Per-step margins: a halfway row keeps the larger of its steps'.
    std::vector<double> margins(11, 0.01);
    margins[2] = 0.05;
    const MeshClearanceConstraint raised(clearance, evaluation, 0.01, 0.55, true, margins);
    std::vector<double> lowerRaised(9), upperRaised(9);
    raised.bounds(lowerRaised.data(), upperRaised.data());
    EXPECT_EQ(lowerRaised[1], 0.05);      // step 2
    EXPECT_EQ(lowerRaised[4 + 1], 0.05);  // halfway between steps 1 and 2
    EXPECT_EQ(lowerRaised[4 + 2], 0.05);  // halfway between steps 2 and 3
    EXPECT_EQ(lowerRaised[4 + 3], 0.01);
}

TEST(Trajectory, FromPathKeepsEveryVertexAsAStepWhenAsked)
{
    for (unsigned int d : {2u, 3u})
    {
        const ScenePtr scene = wallScene(d);
        auto si = createSpaceInformation(scene);
        og::PathGeometric path(si);
        ob::ScopedState<> state(si);
        const std::vector<Eigen::Vector3d> corners{{1.0, -1.5, 0.0}, {1.0, -1.0, 0.0}, {1.5, 1.0, 0.0}};
        for (std::size_t i = 0; i < corners.size(); ++i)
        {
            Eigen::Isometry3d pose(Eigen::Translation3d(corners[i]));
            pose.linear() = Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            rigid_body::poseToState(pose, state.get(), d);
            path.append(state.get());
        }
        const unsigned int T = 10;
        const Trajectory kept = Trajectory::fromPath(path, d, T, true);
        ASSERT_EQ(kept.steps(), T);
        const TrajectoryEvaluation evaluation(scene->robot(), kept);
        // Segments of lengths about 0.8 and 2.5 (with the rotation): steps in proportion, each vertex a step.
        for (const Eigen::Vector3d &corner : corners)
        {
            double nearest = std::numeric_limits<double>::infinity();
            for (unsigned int t = 0; t <= T; ++t)
                nearest =
                    std::min(nearest, (MeshClearanceConstraint::pose(evaluation, t).translation() - corner).norm());
            EXPECT_LT(nearest, 1e-9) << d << "D corner " << corner.transpose();
        }
        // Evenly spaced: the default loses the middle vertex.
        const Trajectory even = Trajectory::fromPath(path, d, T);
        const TrajectoryEvaluation evenEvaluation(scene->robot(), even);
        double nearest = std::numeric_limits<double>::infinity();
        for (unsigned int t = 0; t <= T; ++t)
            nearest =
                std::min(nearest, (MeshClearanceConstraint::pose(evenEvaluation, t).translation() - corners[1]).norm());
        EXPECT_GT(nearest, 1e-3);
        // Fewer steps than segments: evenly spaced as without.
        const Trajectory few = Trajectory::fromPath(path, d, 1, true);
        EXPECT_EQ(few.steps(), 1u);
    }
}

namespace
{
    /** A wall |x| < 0.1 with a slot |y| < 0.1 through it (meshes over |z| < 2), and a bar robot 0.6 x 0.1 x 0.1
        along x: through the slot the bar keeps 0.05 either side, which its sphere cover does not. */
    ScenePtr slotScene(unsigned int dimension)
    {
        auto world = std::make_shared<TriangleMesh>(
            TriangleMesh::box(Eigen::Vector3d(0.2, 1.9, 4.0), Eigen::Isometry3d(Eigen::Translation3d(0.0, 1.05, 0.0))));
        world->append(TriangleMesh::box(Eigen::Vector3d(0.2, 1.9, 4.0)),
                      Eigen::Isometry3d(Eigen::Translation3d(0.0, -1.05, 0.0)));
        auto robot = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(0.6, 0.1, 0.1)));
        SceneMeshes meshes;
        meshes.world = world;
        meshes.worldDistance = std::make_shared<MeshDistanceGrid>(*world, dimension, Eigen::Vector3d::Constant(-3),
                                                                  Eigen::Vector3d::Constant(3), 60);
        meshes.robot = robot;
        return std::make_shared<Scene>(dimension, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2),
                                       std::vector<OrientedBox>{}, coverMeshWithSpheres(*robot, dimension, 3), meshes);
    }
}  // namespace

TEST(MeshCollisionModel, RefinesAPathThroughASlotTheSphereCoverBlocks)
{
    for (unsigned int d : {2u, 3u})
    {
        const ScenePtr scene = slotScene(d);
        auto si = createSpaceInformation(scene);
        og::PathGeometric path(si);
        ob::ScopedState<> state(si);
        for (const Eigen::Vector2d &p :
             {Eigen::Vector2d(-1.5, 0.0), Eigen::Vector2d(-1.0, 0.8), Eigen::Vector2d(-0.6, 0.0),
              Eigen::Vector2d(0.6, 0.0), Eigen::Vector2d(1.0, -0.8), Eigen::Vector2d(1.5, 0.0)})
        {
            rigid_body::poseToState(Eigen::Isometry3d(Eigen::Translation3d(p.x(), p.y(), 0.0)), state.get(), d);
            path.append(state.get());
        }
        const PathAcceptance acceptance(si, scene);
        ASSERT_TRUE(acceptance.check(path).accepted);
        // Through the slot the cover cannot keep its margin: the sphere model has no feasible start there.
        EXPECT_LT(scene->keypointClearance(Eigen::Isometry3d::Identity()), 0.0);

        InteriorPointSimplifier refiner(si);
        // In 3D, auto: the cover and the mesh model at once, in two threads (tools/run_sanitizers.sh tsan runs this).
        refiner.optimizer().setCollisionModel(d == 3 ? "auto" : "mesh");
        refiner.optimizer().setRandomSeed(1);
        og::PathGeometric refined = path;
        ASSERT_TRUE(refiner.refine(refined, 30.0)) << refiner.lastResult().reason;
        EXPECT_TRUE(refiner.lastResult().optimized) << d << "D: " << refiner.lastResult().reason;
        EXPECT_TRUE(acceptance.check(refined).accepted) << d << "D";
        EXPECT_LT(refined.length(), path.length()) << d << "D";
    }
}
