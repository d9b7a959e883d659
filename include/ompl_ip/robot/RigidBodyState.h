#ifndef OMPL_IP_ROBOT_RIGID_BODY_STATE_
#define OMPL_IP_ROBOT_RIGID_BODY_STATE_

#include <ompl/base/StateSpace.h>

#include <Eigen/Geometry>

namespace ompl_ip
{
    /** \brief Conversions between OMPL's SE(2)/SE(3) states and rigid-body poses, in one place, so that nothing
        else touches OMPL's state layout. A planar pose is a 3D isometry in the plane z = 0, turned about z. */
    namespace rigid_body
    {
        /** \brief A new SE2StateSpace (dimension 2) or SE3StateSpace (dimension 3) whose position is bounded by
            the box [\e lower, \e upper] (z ignored in 2D). */
        ompl::base::StateSpacePtr createStateSpace(unsigned int dimension, const Eigen::Vector3d &lower,
                                                   const Eigen::Vector3d &upper);

        /** \brief The pose of an SE(2) (dimension 2) or SE(3) (dimension 3) state. */
        Eigen::Isometry3d stateToPose(const ompl::base::State *state, unsigned int dimension);

        /** \brief Write \e pose into an SE(2) or SE(3) state (for SE(2), the yaw of the pose's rotation). */
        void poseToState(const Eigen::Isometry3d &pose, ompl::base::State *state, unsigned int dimension);

        /** \brief A planar pose (x, y, theta). */
        Eigen::Isometry3d planarPose(double x, double y, double theta);

        /** \brief A spatial pose from a position and a rotation given as axis (need not be unit) and angle;
            a zero axis means no rotation. */
        Eigen::Isometry3d axisAnglePose(const Eigen::Vector3d &position, const Eigen::Vector3d &axis, double angle);

        /** \brief The yaw (rotation about z) of a planar pose. */
        double yaw(const Eigen::Isometry3d &pose);

        /** \brief How far a point at distance \e leverArm from the body origin moves, at most, per unit of the
            state space's distance along OMPL's interpolation. It turns a bound on keypoint motion into a
            segment length for motion checking. SE(2): the distance is |dp| + w |dtheta| (w the SO(2) weight);
            SE(3): |dp| + w theta / 2 (OMPL's SO(3) distance is half the rotation angle). */
        double displacementPerUnitDistance(const ompl::base::StateSpace &space, unsigned int dimension,
                                           double leverArm);

        /** \brief A bound on how far any point within \e leverArm of the body origin moves along OMPL's
            interpolation from pose \e a to pose \e b (positions linearly, rotations by slerp): the origin's
            displacement plus the lever arm times the rotation angle. */
        double displacementBound(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, double leverArm);
    }  // namespace rigid_body
}  // namespace ompl_ip

#endif
