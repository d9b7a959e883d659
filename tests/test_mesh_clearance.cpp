// The robot mesh's signed distance (MeshClearance) against FCL's own distance, its penetration depth, and the
// collision rows on it (MeshClearanceConstraint) against finite differences, in SE(2) and SE(3).

#include "FiniteDifference.h"
#include "NlpMaps.h"
#include "RandomPose.h"

#include "ompl_ip/geodesic/MeshDistanceGrid.h"
#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geometry/MeshClearance.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/optimization/constraints/MeshClearanceConstraint.h"
#include "ompl_ip/robot/MeshSphereCover.h"
#include "ompl_ip/robot/Rotation.h"

#include <gtest/gtest.h>

#include <random>

using namespace ompl_ip;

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

TEST(MeshClearanceConstraint, JacobianMatchesFiniteDifferences)
{
    for (unsigned int d : {2u, 3u})
    {
        const ScenePtr scene = wallScene(d);
        const auto clearance = std::make_shared<const MeshClearance>(scene);
        std::mt19937 random(10 + d);
        test::Tolerance tolerance;
        tolerance.absolute = 1e-5;
        tolerance.relative = 1e-5;
        int checked = 0;
        for (int trial = 0; trial < 20 && checked < 5; ++trial)
        {
            // A trajectory of four steps beside the wall, every step apart from it.
            const unsigned int T = 4;
            Trajectory trajectory =
                Trajectory::straightLine(randomPose(random, d, 0.7, 1.2), randomPose(random, d, 0.7, 1.2), d, T);
            for (unsigned int t = 1; t <= T; ++t)
                if (d == 3)
                    trajectory.references()[t] = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
            trajectory.rebase();
            const double inf = std::numeric_limits<double>::infinity();
            const unsigned int n = trajectory.configurationSize();
            TrajectoryNlp nlp(scene->robot(), trajectory, Eigen::VectorXd::Constant(n, -inf),
                              Eigen::VectorXd::Constant(n, inf));
            nlp.addConstraint(std::make_shared<MeshClearanceConstraint>(clearance, nlp.evaluation(), 0.01));
            nlp.setup();
            Eigen::VectorXd x(nlp.variableCount());
            nlp.initialPoint(x.data());
            std::normal_distribution<double> small(0.0, 0.05);
            for (Eigen::Index i = 0; i < x.size(); ++i)
                x[i] += small(random);
            test::NlpConstraintMap map(nlp);
            Eigen::VectorXd g(map.outputDimension());
            map.evaluate(x, g);
            ASSERT_EQ(g.size(), static_cast<Eigen::Index>(T));
            if ((g.array() <= 0.01).any())
                continue;  // touching: the witness switches to the deepest contact
            EXPECT_TRUE(test::jacobianMatches(map, x, tolerance)) << d << "D trial " << trial;
            ++checked;
        }
        EXPECT_EQ(checked, 5) << "enough trajectories apart from the wall";
    }
}

TEST(MeshClearanceConstraint, ReachLeavesOutStepsFarFromObstacles)
{
    const ScenePtr scene = wallScene(2);
    const auto clearance = std::make_shared<const MeshClearance>(scene);
    Trajectory trajectory = Trajectory::straightLine(Eigen::Isometry3d(Eigen::Translation3d(0.8, 0.0, 0.0)),
                                                     Eigen::Isometry3d(Eigen::Translation3d(1.8, 0.0, 0.0)), 2, 10);
    const TrajectoryEvaluation evaluation(scene->robot(), trajectory);
    const MeshClearanceConstraint all(clearance, evaluation, 0.01);
    const MeshClearanceConstraint near(clearance, evaluation, 0.01, 0.55);
    EXPECT_EQ(all.rowCount(), 10u);
    // Step t is at x = 0.8 + 0.1 t, its bar's left end 0.1 + 0.1 t from the wall: within 0.55 for t <= 4.
    EXPECT_EQ(near.rowCount(), 4u);
    std::vector<double> lower(4), upper(4);
    near.bounds(lower.data(), upper.data());
    EXPECT_EQ(lower[0], 0.01);
    EXPECT_TRUE(std::isinf(upper[0]));
}
