// OMPL.app's validity semantics and OMPL's default motion resolution, and the repair that makes the paths found
// that way pass the independent check.

#include "ompl_ip/geodesic/MeshDistanceGrid.h"
#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geometry/PathVerifier.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/planners/PathRepair.h"
#include "ompl_ip/robot/MeshSphereCover.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <gtest/gtest.h>

using namespace ompl_ip;

namespace
{
    /** The triangles of \e mesh with three vertices of their own each, as assimp leaves flat-shaded meshes. */
    TriangleMesh unwelded(const TriangleMesh &mesh)
    {
        TriangleMesh soup;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        {
            const int base = static_cast<int>(soup.vertices.size());
            for (int c = 0; c < 3; ++c)
                soup.vertices.push_back(mesh.corner(t, c));
            soup.triangles.emplace_back(base, base + 1, base + 2);
        }
        return soup;
    }

    /** A planar scene of two thin walls (meshes, as OMPL.app's planar worlds: extruded over z in [0, 1]) and an
        L-shaped mesh robot; the walls leave a gap at y in [-0.3, 0.3]. */
    ScenePtr wallScene()
    {
        auto world = std::make_shared<TriangleMesh>();
        world->append(TriangleMesh::box(Eigen::Vector3d(0.05, 1.6, 1.0)),
                      Eigen::Isometry3d(Eigen::Translation3d(0.0, 1.1, 0.5)));
        world->append(TriangleMesh::box(Eigen::Vector3d(0.05, 1.6, 1.0)),
                      Eigen::Isometry3d(Eigen::Translation3d(0.0, -1.1, 0.5)));
        *world = unwelded(*world);
        auto robot = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(0.4, 0.1, 0.5)));
        robot->append(TriangleMesh::box(Eigen::Vector3d(0.1, 0.3, 0.5)),
                      Eigen::Isometry3d(Eigen::Translation3d(0.15, 0.1, 0.0)));
        robot->translate(Eigen::Vector3d(0, 0, 0.5));
        SceneMeshes meshes;
        meshes.world = world;
        meshes.worldDistanceFactory = [world]
        {
            return std::make_shared<MeshDistanceGrid>(*world, 2, Eigen::Vector3d(-3, -3, 0), Eigen::Vector3d(3, 3, 0),
                                                      60, 0.5);
        };
        meshes.robot = robot;
        return std::make_shared<Scene>(2, Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 0),
                                       std::vector<OrientedBox>{}, coverMeshWithSpheres(*robot, 2, 8), meshes);
    }

    std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh(const TriangleMesh &mesh)
    {
        auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        std::vector<fcl::Vector3d> points;
        std::vector<fcl::Triangle> triangles;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        {
            for (int c = 0; c < 3; ++c)
                points.push_back(mesh.corner(t, c));
            triangles.emplace_back(3 * t, 3 * t + 1, 3 * t + 2);
        }
        model->beginModel();
        model->addSubModel(points, triangles);
        model->endModel();
        return model;
    }
}  // namespace

TEST(MotionChecking, NamesRoundTripAndTheAutomaticChoiceFollowsTheRobot)
{
    for (MotionChecking m : {MotionChecking::Automatic, MotionChecking::OmplDefault, MotionChecking::Certified,
                             MotionChecking::Continuous})
        EXPECT_EQ(parseMotionChecking(motionCheckingName(m)), m);
    EXPECT_EQ(parseMotionChecking("discrete"), MotionChecking::Certified);  // the old name
    EXPECT_THROW(parseMotionChecking("fast"), InputError);
    const ScenePtr scene = wallScene();
    EXPECT_EQ(resolveMotionChecking(*scene, MotionChecking::Automatic), MotionChecking::OmplDefault);
    const Scene spheres(2, Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 0), {}, KeypointRobot::bar(2, 1, 0.1, 5));
    EXPECT_EQ(resolveMotionChecking(spheres, MotionChecking::Automatic), MotionChecking::Certified);
}

TEST(MotionChecking, OmplDefaultIsOmplAppsResolutionWithoutMargin)
{
    const ScenePtr scene = wallScene();
    auto si = createSpaceInformation(scene);
    EXPECT_DOUBLE_EQ(si->getStateValidityCheckingResolution(), 0.01);
    const auto &checker = dynamic_cast<const FclStateValidityChecker &>(*si->getStateValidityChecker());
    EXPECT_EQ(checker.safetyMargin(), 0.0);
    EXPECT_FALSE(checker.containment());
    // Nothing but FCL's contact test: the world's distance grid is not built for it.
    ompl::base::ScopedState<> state(si);
    for (int i = 0; i < 100; ++i)
    {
        state.random();
        si->isValid(state.get());
    }
    EXPECT_FALSE(scene->worldDistanceReady());
}

TEST(MotionChecking, ValidityIsABareFclContactTestBetweenRobotAndWorld)
{
    // The same answer as fcl::collide between the robot's and the world's BVHs, on every sampled state.
    const ScenePtr scene = wallScene();
    auto si = createSpaceInformation(scene);
    const auto robot = bvh(*scene->meshes().robot), world = bvh(*scene->meshes().world);
    ompl::base::ScopedState<> state(si);
    int valid = 0;
    const int samples = 3000;
    for (int i = 0; i < samples; ++i)
    {
        state.random();
        const Eigen::Isometry3d pose = rigid_body::stateToPose(state.get(), 2);
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.linear() = pose.linear();
        tf.translation() = pose.translation();
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        const bool contact =
            fcl::collide(robot.get(), tf, world.get(), fcl::Transform3d::Identity(), request, result) > 0;
        EXPECT_EQ(si->isValid(state.get()), !contact) << pose.translation().transpose();
        valid += contact ? 0 : 1;
    }
    EXPECT_GT(valid, samples / 10);
    EXPECT_LT(valid, samples * 99 / 100);
}

TEST(MotionChecking, ContainmentWeldsFlatShadedMeshesByPosition)
{
    // A robot of one box whose faces share no vertex index (a flat-shaded export) is one part: moved wholly
    // inside a thick wall, its one corner tells; outside, no face of it counts as a separate part inside.
    auto wall = std::make_shared<TriangleMesh>(unwelded(TriangleMesh::box(Eigen::Vector3d(1.0, 4.0, 4.0))));
    auto robot = std::make_shared<TriangleMesh>(unwelded(TriangleMesh::box(Eigen::Vector3d(0.2, 0.2, 0.2))));
    SceneMeshes meshes;
    meshes.world = wall;
    meshes.worldDistance =
        std::make_shared<MeshDistanceGrid>(*wall, 3, Eigen::Vector3d::Constant(-3), Eigen::Vector3d::Constant(3), 40);
    meshes.robot = robot;
    auto scene = std::make_shared<Scene>(3, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2),
                                         std::vector<OrientedBox>{}, coverMeshWithSpheres(*robot, 3, 4), meshes);
    ValiditySettings settings;
    settings.containment = true;
    auto si = createSpaceInformation(scene, settings);
    const auto &checker = dynamic_cast<const FclStateValidityChecker &>(*si->getStateValidityChecker());
    EXPECT_TRUE(checker.inCollision(Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.5, 0.0))));
    EXPECT_FALSE(checker.inCollision(Eigen::Isometry3d(Eigen::Translation3d(1.0, 0.5, 0.0))));
    // Without it, OMPL.app's answer.
    const auto plainSi = createSpaceInformation(scene);
    const auto &plain = dynamic_cast<const FclStateValidityChecker &>(*plainSi->getStateValidityChecker());
    EXPECT_FALSE(plain.inCollision(Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.5, 0.0))));
}

TEST(PathRepair, ReplacesTheClippedStretchOfASegmentAndKeepsTheRest)
{
    const ScenePtr scene = wallScene();
    auto si = createSpaceInformation(scene);
    ompl::RNG::setSeed(5);
    // Through the gap on a line that clips the upper wall's end: the vertices are valid, the motion is not.
    ompl::base::ScopedState<> a(si), b(si), c(si);
    rigid_body::poseToState(rigid_body::planarPose(-1.5, 0.0, 0.0), a.get(), 2);
    rigid_body::poseToState(rigid_body::planarPose(1.5, 0.54, 0.0), b.get(), 2);
    rigid_body::poseToState(rigid_body::planarPose(1.5, 1.5, 0.0), c.get(), 2);
    ompl::geometric::PathGeometric path(si);
    for (const auto *s : {&a, &b, &c})
        path.append(s->get());
    ASSERT_TRUE(si->isValid(a.get()) && si->isValid(b.get()) && si->isValid(c.get()));
    const PathRepair repair(si, scene);
    ASSERT_FALSE(repair.verifier().verify(path).valid);
    EXPECT_EQ(repair.verifier().verify(path, 1).valid, true) << "the second segment alone is free";

    const RepairResult result = repair.repair(path, ompl::base::timedPlannerTerminationCondition(5.0));
    EXPECT_TRUE(result.valid) << result.reason;
    EXPECT_TRUE(result.verification.valid);
    EXPECT_EQ(result.repairedSegments, 1u);
    EXPECT_TRUE(repair.verifier().verify(path).valid);
    EXPECT_GT(path.getStateCount(), 3u);
    // The ends and the untouched second segment are kept.
    EXPECT_EQ(si->distance(path.getState(0), a.get()), 0.0);
    EXPECT_EQ(si->distance(path.getState(path.getStateCount() - 2), b.get()), 0.0);
    EXPECT_EQ(si->distance(path.getState(path.getStateCount() - 1), c.get()), 0.0);
}

TEST(PathRepair, LeavesAPathWithAnInvalidStateAlone)
{
    const ScenePtr scene = wallScene();
    auto si = createSpaceInformation(scene);
    ompl::base::ScopedState<> a(si), b(si);
    rigid_body::poseToState(rigid_body::planarPose(-1.5, 0.0, 0.0), a.get(), 2);
    rigid_body::poseToState(rigid_body::planarPose(0.0, 1.1, 0.0), b.get(), 2);  // inside the upper wall
    ASSERT_FALSE(si->isValid(b.get()));
    ompl::geometric::PathGeometric path(si, a.get(), b.get());
    const RepairResult result = PathRepair(si, scene).repair(path, ompl::base::timedPlannerTerminationCondition(1.0));
    EXPECT_FALSE(result.valid);
    EXPECT_EQ(result.repairedSegments, 0u);
    EXPECT_FALSE(result.reason.empty());
    EXPECT_EQ(path.getStateCount(), 2u);
}

TEST(PathRepair, KeepsThePlannersOwnPathWhereItsSimplificationCannotBeRepaired)
{
    const ScenePtr scene = wallScene();
    auto si = createSpaceInformation(scene);
    // The planner's path through the gap, in free motions; a "simplification" of it that cuts through the upper
    // wall with a state inside it (not repairable: PathRepair leaves invalid states alone).
    ompl::base::ScopedState<> a(si), gapBefore(si), gapAfter(si), c(si), inWall(si);
    rigid_body::poseToState(rigid_body::planarPose(-1.5, 0.0, 0.0), a.get(), 2);
    rigid_body::poseToState(rigid_body::planarPose(-0.5, 0.0, 0.0), gapBefore.get(), 2);
    rigid_body::poseToState(rigid_body::planarPose(0.5, 0.0, 0.0), gapAfter.get(), 2);
    rigid_body::poseToState(rigid_body::planarPose(1.5, 1.5, 0.0), c.get(), 2);
    rigid_body::poseToState(rigid_body::planarPose(0.0, 1.1, 0.0), inWall.get(), 2);
    ompl::geometric::PathGeometric original(si), simplified(si);
    for (const auto *s : {&a, &gapBefore, &gapAfter, &c})
        original.append(s->get());
    for (const auto *s : {&a, &inWall, &c})
        simplified.append(s->get());
    const PathRepair repair(si, scene);
    ASSERT_TRUE(repair.verifier().verify(original).valid);
    ASSERT_FALSE(si->isValid(inWall.get()));

    const auto budget = [] { return ompl::base::timedPlannerTerminationCondition(2.0); };
    ompl::geometric::PathGeometric path = simplified;
    const RepairResult result = repair.repairSimplified(path, original, budget);
    EXPECT_TRUE(result.valid) << result.reason;
    EXPECT_TRUE(result.reverted);
    ASSERT_EQ(path.getStateCount(), original.getStateCount());
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        EXPECT_EQ(si->distance(path.getState(i), original.getState(i)), 0.0);

    // Under a planner's condition that has ended there is no time for the fallback.
    ompl::geometric::PathGeometric late = simplified;
    const RepairResult ended =
        repair.repairSimplified(late, original, [] { return ompl::base::plannerAlwaysTerminatingCondition(); });
    EXPECT_FALSE(ended.valid);
    EXPECT_FALSE(ended.reverted);
    EXPECT_EQ(late.getStateCount(), 3u);

    // A repairable simplification is kept (not reverted); without an original there is nothing to fall back to.
    ompl::geometric::PathGeometric direct(si, a.get(), gapAfter.get());
    direct.append(c.get());
    const RepairResult kept = repair.repairSimplified(direct, original, budget);
    EXPECT_TRUE(kept.valid) << kept.reason;
    EXPECT_FALSE(kept.reverted);
    EXPECT_EQ(direct.getStateCount(), 3u);
    ompl::geometric::PathGeometric alone = simplified;
    const RepairResult none = repair.repairSimplified(alone, ompl::geometric::PathGeometric(si), budget);
    EXPECT_FALSE(none.valid);
    EXPECT_FALSE(none.reverted);
    EXPECT_EQ(alone.getStateCount(), 3u);
}
