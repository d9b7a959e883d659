#ifndef OMPL_IP_OPTIMIZATION_MOTION_PROBLEM_
#define OMPL_IP_OPTIMIZATION_MOTION_PROBLEM_

#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/geometry/MeshClearance.h"
#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/optimization/TrajectoryNlp.h"
#include "ompl_ip/optimization/constraints/CollisionConstraint.h"

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace ompl_ip
{
    /** \brief Where the trajectory must end. */
    struct MotionGoal
    {
        /** \brief The kind of goal constraint. */
        enum class Type
        {
            POSE,     //!< the full goal state (OMPL's GoalState): GoalPoseConstraint
            KEYPOINT  //!< the end effector at a point, orientation free (KeypointGoal): KeypointPositionConstraint
        };

        Type type{Type::POSE};                                  //!< which constraint
        Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  //!< POSE: the goal pose
        double angle{0.0};                                      //!< POSE in 2D: the goal angle, unwrapped
        Eigen::Vector3d point{Eigen::Vector3d::Zero()};         //!< KEYPOINT: the end effector's target
    };

    /** \brief How the end effector is pulled to its goal (paper, Table II). */
    enum class Attractor
    {
        EUCLIDEAN,  //!< x(q_T) - x* = 0 (KeypointPositionConstraint; the full pose for POSE goals)
        NATURAL,    //!< through the workspace geometry map (NaturalGoalConstraint)
        GEODESIC    //!< through the heat-method geodesic distance (GeodesicGoalConstraint)
    };

    /** \brief The attractor named \e name (`euclidean`, `natural`, `geodesic`); throws on another name. */
    Attractor attractorFromString(const std::string &name);

    /** \brief The name of an attractor. */
    std::string toString(Attractor attractor);

    /** \brief The terms and their weights: every knob of the motion optimization problem. */
    struct MotionProblemSettings
    {
        Attractor attractor{Attractor::EUCLIDEAN};  //!< the goal constraint
        double geodesicWeight{0.0};                 //!< weight of the geodesic term (GeodesicTermCost)
        double flowWeight{0.0};                     //!< weight of the flow agreement term (FlowAgreementCost)
        double geometryLengthScale{1.0};            //!< rho of the workspace geometry map exp(-sigma / rho)
        GeodesicFieldPtr field;                     //!< the geodesic field to the goal (GEODESIC attractor, flow term)
        double accelerationWeight{1.0};             //!< C-space acceleration (CliqueCost::acceleration)
        double velocityWeight{0.0};                 //!< C-space velocity
        double posturalWeight{0.0};                 //!< final configuration towards posturalPose
        Eigen::Isometry3d posturalPose{Eigen::Isometry3d::Identity()};  //!< q_default of the postural term
        double rotationScale{0.0};  //!< L of the C-space metric; 0: the robot's lever arm
        double margin{0.01};        //!< collision constraint lower bound m (clearance kept at every step)
        std::vector<double>
            stepMargins;  //!< when not empty, T + 1 entries: the margin at each step (CollisionConstraint)
        double softminTemperature{1000};                                    //!< softmin temperature beta (1/length)
        CollisionSampling collisionSampling{CollisionSampling::MIDPOINTS};  //!< where collisions are constrained
        bool constraintCurvature{false};   //!< add the softmin's curvature to the Hessian (CollisionConstraint)
        bool collisionPerObstacle{false};  //!< one collision row per step and obstacle instead of per step
        double maxStep{-1.0};  //!< largest position change per step (StepBoundConstraint); 0: 4 r_min; < 0: none
        double collisionReach{std::numeric_limits<double>::infinity()};  //!< collision rows only for obstacles
                                                                         //!< a keypoint reaches moving this far
        MeshClearancePtr
            meshClearance;  //!< set: collision rows on the robot's mesh (MeshClearanceConstraint), not its spheres
        std::shared_ptr<const std::vector<ClearanceWitness>>
            meshWitnesses;  //!< with meshClearance: FCL's witnesses at the initial trajectory, when known already
    };

    /** \brief The keys (ConstraintTerm::rowKey()) of the collision rows buildMotionProblem() gives \e initial under
        \e settings: problems whose keys agree have the same collision rows. */
    std::vector<std::uint64_t> collisionRowKeys(const ScenePtr &scene, const Trajectory &initial,
                                                const MotionProblemSettings &settings);

    /** \brief The motion optimization problem (paper, Tables I and II) for \e scene from \e initial (whose q_0
        is the start; in 3D with a POSE goal its last chart must be centred on the goal orientation): objective
        terms with nonzero weight, the collision constraint when there are obstacles, the goal constraint
        (for a POSE goal with a natural or geodesic attractor: the attractor on the end effector's position at
        the goal pose plus the goal orientation); variables bounded by the scene's bounds. Set up, ready to
        solve. */
    std::unique_ptr<TrajectoryNlp> buildMotionProblem(const ScenePtr &scene, const Trajectory &initial,
                                                      const MotionProblemSettings &settings, const MotionGoal &goal);
}  // namespace ompl_ip

#endif
