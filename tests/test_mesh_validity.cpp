// FCL on meshes: a world mesh and a robot mesh as BVH models agree with the same geometry as boxes and
// spheres; the continuous motion validator finds what a coarse discrete check misses.

#include "RandomPose.h"

#include "ompl_ip/geodesic/MeshDistanceGrid.h"
#include "ompl_ip/geometry/ContinuousMotionValidator.h"
#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/robot/MeshSphereCover.h"
#include "ompl_ip/robot/RigidBodyState.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

#include <random>

using namespace ompl_ip;

namespace
{
    /** Boxes of a 3D scene (a wall with a square hole) or a 2D one (a slotted wall, extruded in the mesh). */
    std::vector<OrientedBox> wallBoxes(unsigned int dimension)
    {
        if (dimension == 2)
            return {OrientedBox::planar(0.0, 1.0, 0.4, 1.7), OrientedBox::planar(0.0, -1.0, 0.4, 1.7),
                    OrientedBox::planar(1.2, 0.8, 0.5, 0.3, 0.6)};
        const double h = 0.2, outer = 2.0;
        return {
            OrientedBox::spatial(Eigen::Vector3d(0, (h + outer) / 2, 0), Eigen::Vector3d(0.3, outer - h, 2 * outer)),
            OrientedBox::spatial(Eigen::Vector3d(0, -(h + outer) / 2, 0), Eigen::Vector3d(0.3, outer - h, 2 * outer)),
            OrientedBox::spatial(Eigen::Vector3d(0, 0, (h + outer) / 2), Eigen::Vector3d(0.3, 2 * h, outer - h)),
            OrientedBox::spatial(Eigen::Vector3d(0, 0, -(h + outer) / 2), Eigen::Vector3d(0.3, 2 * h, outer - h)),
            OrientedBox::spatial(Eigen::Vector3d(1.2, 0.8, 0.3), Eigen::Vector3d(0.5, 0.3, 0.4), 0.3, 0.2, 0.6)};
    }

    /** The same boxes as one world mesh (planar ones extruded over z in [-1, 1]). */
    TriangleMesh wallMesh(unsigned int dimension)
    {
        TriangleMesh mesh;
        for (const OrientedBox &box : wallBoxes(dimension))
        {
            Eigen::Vector3d extents = box.extents;
            if (dimension == 2)
                extents.z() = 2.0;
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.linear() = box.rotation;
            pose.translation() = box.center;
            mesh.append(TriangleMesh::box(extents, pose));
        }
        return mesh;
    }

    ScenePtr meshWorldScene(unsigned int dimension, const KeypointRobot &robot, TriangleMeshPtr robotMesh = nullptr)
    {
        const Eigen::Vector3d lower = Eigen::Vector3d::Constant(-2), upper = Eigen::Vector3d::Constant(2);
        SceneMeshes meshes;
        auto world = std::make_shared<TriangleMesh>(wallMesh(dimension));
        meshes.world = world;
        meshes.worldDistance = std::make_shared<MeshDistanceGrid>(*world, dimension, lower - Eigen::Vector3d::Ones(),
                                                                  upper + Eigen::Vector3d::Ones(), 40);
        meshes.robot = std::move(robotMesh);
        return std::make_shared<Scene>(dimension, lower, upper, std::vector<OrientedBox>{}, robot, meshes);
    }

    /** Certified motion checking (a safety margin) with the containment test: the same answers as solid boxes. */
    ValiditySettings solidMeshes()
    {
        ValiditySettings settings;
        settings.motionChecking = MotionChecking::Certified;
        settings.containment = true;
        return settings;
    }

    Eigen::Isometry3d randomPose(std::mt19937 &random, unsigned int dimension)
    {
        return test::randomPose(random, dimension, Eigen::Vector3d::Constant(-1.8), Eigen::Vector3d::Constant(1.8));
    }
}  // namespace

TEST(MeshValidity, WorldMeshAgreesWithTheSameBoxes)
{
    for (unsigned int dimension : {2u, 3u})
    {
        const KeypointRobot robot = KeypointRobot::bar(dimension, 0.8, 0.1, 8);
        auto boxScene = std::make_shared<Scene>(dimension, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2),
                                                wallBoxes(dimension), robot);
        auto meshScene = meshWorldScene(dimension, robot);
        auto boxSi = createSpaceInformation(boxScene), meshSi = createSpaceInformation(meshScene, solidMeshes());
        const auto *boxChecker = dynamic_cast<const FclStateValidityChecker *>(boxSi->getStateValidityChecker().get());
        const auto *meshChecker =
            dynamic_cast<const FclStateValidityChecker *>(meshSi->getStateValidityChecker().get());
        std::mt19937 random(dimension);
        int disagreements = 0, collisions = 0;
        const int samples = 3000;
        for (int i = 0; i < samples; ++i)
        {
            const Eigen::Isometry3d pose = randomPose(random, dimension);
            const bool boxHit = boxChecker->inCollision(pose), meshHit = meshChecker->inCollision(pose);
            collisions += boxHit ? 1 : 0;
            // Only states within rounding of touching may differ.
            if (boxHit != meshHit && std::abs(boxChecker->poseClearance(pose) - boxChecker->safetyMargin()) > 1e-6)
                ++disagreements;
            if (!boxHit && !meshHit)
            {
                EXPECT_NEAR(meshChecker->poseClearance(pose), boxChecker->poseClearance(pose), 1e-6);
            }
        }
        EXPECT_EQ(disagreements, 0) << dimension << "D";
        EXPECT_GT(collisions, samples / 10) << "the samples must test both answers";
        EXPECT_LT(collisions, samples * 9 / 10);
    }
}

TEST(MeshValidity, RobotMeshAgreesWithItsBoxAndIsInsideItsSphereCover)
{
    // A 0.8 x 0.1 x 0.1 bar as a mesh robot, against the world boxes; reference: FCL's box primitive as an
    // obstacle-free check of the mesh itself: the bar as a box obstacle checked against a sphere robot is not the
    // same question, so the reference is the analytic overlap of the bar's box with the world boxes by sampling.
    for (unsigned int dimension : {2u, 3u})
    {
        auto bar = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(0.8, 0.1, 0.1)));
        const KeypointRobot cover = coverMeshWithSpheres(*bar, dimension, 10);
        auto scene = meshWorldScene(dimension, cover, bar);
        auto si = createSpaceInformation(scene, solidMeshes());
        const auto *checker = dynamic_cast<const FclStateValidityChecker *>(si->getStateValidityChecker().get());
        const double margin = checker->safetyMargin();
        std::mt19937 random(10 + dimension);
        int wrong = 0, collisions = 0, coverHits = 0;
        for (int i = 0; i < 1500; ++i)
        {
            const Eigen::Isometry3d pose = randomPose(random, dimension);
            const bool hit = checker->inCollision(pose);
            collisions += hit ? 1 : 0;
            // The mesh robot's clearance is at least the sphere cover's (the cover contains the mesh).
            const double coverClearance = scene->keypointClearance(pose);
            coverHits += coverClearance < margin ? 1 : 0;
            if (hit && coverClearance > margin + 0.05)
                ++wrong;  // the mesh collides where its cover is clear by far: impossible
            // Sampled points of the bar's surface inside an obstacle imply a collision.
            bool sampledHit = false;
            for (int s = 0; s < 200 && !sampledHit; ++s)
            {
                std::uniform_real_distribution<double> ux(-0.4, 0.4), uyz(-0.05, 0.05);
                const Eigen::Vector3d p = pose * Eigen::Vector3d(ux(random), uyz(random), uyz(random));
                sampledHit = scene->signedDistance(p) < -0.02;  // well inside (the grid is approximate)
            }
            if (sampledHit && !hit)
                ++wrong;
        }
        EXPECT_EQ(wrong, 0) << dimension << "D";
        EXPECT_GT(collisions, 100);
        EXPECT_GE(coverHits, collisions) << "the conservative cover collides at least as often";
    }
}

TEST(MeshValidity, ContinuousMotionValidatorCatchesATunnellingMotion)
{
    // A thin plate at x = 0; the motion jumps across it between two valid states.
    for (unsigned int dimension : {2u, 3u})
        for (bool meshRobot : {false, true})
        {
            const Eigen::Vector3d lower = Eigen::Vector3d::Constant(-2), upper = Eigen::Vector3d::Constant(2);
            SceneMeshes meshes;
            auto plate = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(0.02, 1.0, 2.0)));
            meshes.world = plate;
            meshes.worldDistance = std::make_shared<MeshDistanceGrid>(*plate, dimension, lower, upper, 20);
            auto bar = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(0.3, 0.1, 0.1)));
            if (meshRobot)
                meshes.robot = bar;
            auto scene = std::make_shared<Scene>(dimension, lower, upper, std::vector<OrientedBox>{},
                                                 coverMeshWithSpheres(*bar, dimension, 4), meshes);
            auto si = createSpaceInformation(scene, 0.0, MotionChecking::Continuous);
            ASSERT_NE(dynamic_cast<ContinuousMotionValidator *>(si->getMotionValidator().get()), nullptr);
            ompl::base::ScopedState<> a(si), b(si), c(si);
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translation() = Eigen::Vector3d(-1.0, 0.0, 0.0);
            rigid_body::poseToState(pose, a.get(), dimension);
            pose.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
            rigid_body::poseToState(pose, b.get(), dimension);
            pose.translation() = Eigen::Vector3d(-1.0, 1.5, 0.0);
            rigid_body::poseToState(pose, c.get(), dimension);
            ASSERT_TRUE(si->isValid(a.get()) && si->isValid(b.get()) && si->isValid(c.get()));
            EXPECT_FALSE(si->checkMotion(a.get(), b.get())) << dimension << "D mesh " << meshRobot;
            std::pair<ompl::base::State *, double> last(si->allocState(), 0.0);
            EXPECT_FALSE(si->checkMotion(a.get(), b.get(), last));
            // The robot's front (the mesh's 0.15 ahead of its origin, or the cover's) keeps the safety margin from
            // the plate (x = -0.01) until t = (1 - front - 0.01 - margin) / 2.
            double front = 0.15;
            if (!meshRobot)
                for (const Keypoint &k : scene->robot().keypoints())
                    front = std::max(front, k.position.x() + k.radius);
            const double margin =
                dynamic_cast<const FclStateValidityChecker *>(si->getStateValidityChecker().get())->safetyMargin();
            EXPECT_NEAR(last.second, (1.0 - front - 0.01 - margin) / 2.0, 1e-3) << dimension << "D mesh " << meshRobot;
            EXPECT_TRUE(si->isValid(last.first));
            si->freeState(last.first);
            EXPECT_TRUE(si->checkMotion(a.get(), c.get()));
            // Random motions near the plate, turning as they go: the continuous answer agrees with a dense
            // discrete check of OMPL's interpolation (2000 states), except where that passes within 1e-3.
            const auto *checker = dynamic_cast<const FclStateValidityChecker *>(si->getStateValidityChecker().get());
            std::mt19937 random(dimension * 2 + meshRobot);
            std::uniform_real_distribution<double> ux(-0.6, 0.6), uy(-0.3, 0.3);
            ompl::base::ScopedState<> s(si);
            int disagreements = 0, collisions = 0;
            for (int i = 0; i < 60; ++i)
            {
                Eigen::Isometry3d from = randomPose(random, dimension), to = randomPose(random, dimension);
                from.translation() = Eigen::Vector3d(ux(random), uy(random), dimension == 3 ? uy(random) : 0.0);
                to.translation() = Eigen::Vector3d(ux(random), uy(random), dimension == 3 ? uy(random) : 0.0);
                rigid_body::poseToState(from, a.get(), dimension);
                rigid_body::poseToState(to, b.get(), dimension);
                double lowest = std::numeric_limits<double>::infinity();
                for (int k = 0; k <= 2000; ++k)
                {
                    si->getStateSpace()->interpolate(a.get(), b.get(), k / 2000.0, s.get());
                    lowest = std::min(lowest, checker->poseClearance(rigid_body::stateToPose(s.get(), dimension)));
                }
                const bool contact = checker->firstContact(from, to) >= 0.0;
                collisions += contact ? 1 : 0;
                if (contact != (lowest <= 0.0) && std::abs(lowest) > 1e-3)
                    ++disagreements;
            }
            EXPECT_EQ(disagreements, 0) << dimension << "D mesh " << meshRobot;
            EXPECT_GT(collisions, 5);
            EXPECT_LT(collisions, 55);
        }
}

TEST(MeshValidity, ContainmentWithoutSurfaceContactIsACollision)
{
    // A world of one thick wall and one small block; the robot is two separate boxes, or a big hollow-free box.
    const Eigen::Vector3d lower = Eigen::Vector3d::Constant(-3), upper = Eigen::Vector3d::Constant(3);
    auto world = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(1.0, 4.0, 4.0)));
    world->append(TriangleMesh::box(Eigen::Vector3d(0.1, 0.1, 0.1)),
                  Eigen::Isometry3d(Eigen::Translation3d(2.0, 0, 0)));
    SceneMeshes meshes;
    meshes.world = world;
    meshes.worldDistance = std::make_shared<MeshDistanceGrid>(*world, 3, lower, upper, 40);
    auto twoParts = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(0.2, 0.2, 0.2)));
    twoParts->append(TriangleMesh::box(Eigen::Vector3d(0.2, 0.2, 0.2)),
                     Eigen::Isometry3d(Eigen::Translation3d(1.2, 0, 0)));
    twoParts->translate(Eigen::Vector3d(-0.6, 0, 0));
    meshes.robot = twoParts;
    auto scene = std::make_shared<Scene>(3, lower, upper, std::vector<OrientedBox>{},
                                         coverMeshWithSpheres(*twoParts, 3, 8), meshes);
    auto si = createSpaceInformation(scene, solidMeshes());
    // Without the containment test, OMPL.app's answer: no contact, no collision.
    auto plainSi = createSpaceInformation(scene);
    const auto *checker = dynamic_cast<const FclStateValidityChecker *>(si->getStateValidityChecker().get());
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    // The second part (at +0.6) wholly inside the wall (|x| < 0.5), the first (at -0.6) outside it, no contact.
    pose.translation() = Eigen::Vector3d(-0.35, 0, 0);  // parts at -0.95 and +0.25
    EXPECT_TRUE(checker->inCollision(pose));
    EXPECT_FALSE(dynamic_cast<const FclStateValidityChecker &>(*plainSi->getStateValidityChecker()).inCollision(pose));
    EXPECT_EQ(checker->poseClearance(pose), 0.0);
    pose.translation() = Eigen::Vector3d(-1.5, 0, 0);  // both outside
    EXPECT_FALSE(checker->inCollision(pose));

    // The small block wholly inside a big box robot.
    auto big = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(0.8, 0.8, 0.8)));
    meshes.robot = big;
    auto bigScene =
        std::make_shared<Scene>(3, lower, upper, std::vector<OrientedBox>{}, coverMeshWithSpheres(*big, 3, 8), meshes);
    auto bigSi = createSpaceInformation(bigScene, solidMeshes());
    const auto *bigChecker = dynamic_cast<const FclStateValidityChecker *>(bigSi->getStateValidityChecker().get());
    pose.translation() = Eigen::Vector3d(2.1, 0.1, 0.0);
    EXPECT_TRUE(bigChecker->inCollision(pose));
    pose.translation() = Eigen::Vector3d(1.2, -1.5, 0.0);
    EXPECT_FALSE(bigChecker->inCollision(pose));
}

TEST(MeshValidity, ContinuousLastValidStateIsValidWhenTheEndLeavesTheBounds)
{
    const Eigen::Vector3d lower = Eigen::Vector3d::Constant(-2), upper = Eigen::Vector3d::Constant(2);
    auto plate = std::make_shared<TriangleMesh>(TriangleMesh::box(Eigen::Vector3d(0.1, 0.5, 0.5)));
    SceneMeshes meshes;
    meshes.world = plate;
    meshes.worldDistance = std::make_shared<MeshDistanceGrid>(*plate, 2, lower, upper, 20);
    auto scene = std::make_shared<Scene>(2, lower, upper, std::vector<OrientedBox>{},
                                         KeypointRobot::bar(2, 0.3, 0.1, 3), meshes);
    auto si = createSpaceInformation(scene, 0.0, MotionChecking::Continuous);
    ompl::base::ScopedState<> a(si), b(si);
    rigid_body::poseToState(rigid_body::planarPose(1.0, 1.0, 0.0), a.get(), 2);
    rigid_body::poseToState(rigid_body::planarPose(1.9, 1.0, 0.0), b.get(), 2);
    b[0] = 2.5;  // x beyond the bounds
    ASSERT_FALSE(si->satisfiesBounds(b.get()));
    std::pair<ompl::base::State *, double> last(si->allocState(), 0.0);
    EXPECT_FALSE(si->checkMotion(a.get(), b.get(), last));
    EXPECT_TRUE(si->isValid(last.first));
    EXPECT_GT(last.second, 0.5);  // x = 2 is reached at t = 2/3
    EXPECT_LT(last.second, 2.0 / 3.0 + 1e-9);
    si->freeState(last.first);
}
