#ifndef OMPL_IP_OPTIMIZATION_TRAJECTORY_EVALUATION_
#define OMPL_IP_OPTIMIZATION_TRAJECTORY_EVALUATION_

#include "ompl_ip/optimization/Trajectory.h"
#include "ompl_ip/robot/KeypointKinematics.h"
#include "ompl_ip/robot/KeypointRobot.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace ompl_ip
{
    /** \brief Everything the terms of the trajectory NLP read at one point x, computed once per point (Ipopt's
        new_x) and shared by all terms: the configurations q_0..q_T (q_0 fixed, q_1..q_T from x), the rotation
        of every step, and the world position and Jacobian of every keypoint at every step.

        Variables: \f$ x = (q_1, \ldots, q_T) \in \mathbb{R}^{T n} \f$; column \f$ (t - 1) n + j \f$ is coordinate j
        of step t. Jacobians are taken with respect to the chart coordinates (see Trajectory). All storage is
        allocated in the constructor; update() allocates nothing. */
    class TrajectoryEvaluation
    {
    public:
        /** \brief Storage for trajectories shaped like \e seed (its q_0 and references are kept) of \e robot. */
        TrajectoryEvaluation(const KeypointRobot &robot, const Trajectory &seed);

        /** \brief Evaluate everything at \e x (size T n). */
        void update(const double *x);

        /** \brief Take \e trajectory's configurations and chart centres (q_0 among them) and evaluate there:
            the terms built on this evaluation then see the new charts. \e trajectory has the shape of the seed
            (steps and dimension); nothing is allocated. */
        void reset(const Trajectory &trajectory);

        /** \brief T. */
        unsigned int steps() const { return steps_; }

        /** \brief n: 3 or 6. */
        unsigned int configurationSize() const { return n_; }

        /** \brief 2 or 3. */
        unsigned int dimension() const { return dimension_; }

        /** \brief The number of keypoints. */
        unsigned int keypointCount() const { return static_cast<unsigned int>(robot_.keypointCount()); }

        /** \brief The robot. */
        const KeypointRobot &robot() const { return robot_; }

        /** \brief The first variable column of step \e t >= 1 (steps 0 has no variables: -1). */
        int column(unsigned int t) const { return t == 0 ? -1 : static_cast<int>((t - 1) * n_); }

        /** \brief Configuration of step \e t (0..T). */
        Eigen::Ref<const Eigen::VectorXd> q(unsigned int t) const { return trajectory_.configurations().col(t); }

        /** \brief Rotation of step \e t, R^0_t Exp(omega_t) (a planar rotation about z in 2D). */
        const Eigen::Matrix3d &rotation(unsigned int t) const { return rotations_[t]; }

        /** \brief d(R_t v)/d(rotation coordinates of step t) = -R_t [v]x J_r(omega_t) for SE(3) is
            -R_t [v]x * this; for SE(2), d(R v)/dtheta = [e_z]x R v. Stored: J_r(omega_t) (identity in 2D). */
        const Eigen::Matrix3d &rightJacobian(unsigned int t) const { return rightJacobians_[t]; }

        /** \brief World position of keypoint \e k at step \e t (z = 0 in 2D). */
        const Eigen::Vector3d &keypoint(unsigned int t, unsigned int k) const
        {
            return keypoints_[t * robot_.keypointCount() + k];
        }

        /** \brief Jacobian (3 x n, last row zero in 2D) of keypoint \e k at step \e t with respect to q_t. */
        const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6> &keypointJacobian(unsigned int t, unsigned int k) const
        {
            return jacobians_[t * robot_.keypointCount() + k];
        }

        /** \brief d(R_t v)/dq_t for a body vector v (3 x n): zero translation block, rotation block. */
        Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6> rotatedVectorJacobian(unsigned int t,
                                                                                const Eigen::Vector3d &v) const;

        /** \brief How many times update() has run: terms that keep what they computed at one point (e.g. for the
            Hessian at the point of the last Jacobian) compare it. */
        std::uint64_t revision() const { return revision_; }

        /** \brief The trajectory at the last update (q_0 and the references as given to the constructor). */
        const Trajectory &trajectory() const { return trajectory_; }

    private:
        /** \brief The robot whose keypoints are evaluated. */
        KeypointRobot robot_;

        /** \brief The forward kinematics, its chart re-centred on each step's reference. */
        KeypointKinematics kinematics_;

        /** \brief 2 or 3. */
        unsigned int dimension_;

        /** \brief Configuration size. */
        unsigned int n_;

        /** \brief T. */
        unsigned int steps_;

        /** \brief The current trajectory; column 0 is the fixed start. */
        Trajectory trajectory_;

        /** \brief R_t for t = 0..T. */
        std::vector<Eigen::Matrix3d> rotations_;

        /** \brief J_r(omega_t) for t = 0..T. */
        std::vector<Eigen::Matrix3d> rightJacobians_;

        /** \brief Keypoint positions, step-major. */
        std::vector<Eigen::Vector3d> keypoints_;

        /** \brief Keypoint Jacobians, step-major. */
        std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 6>> jacobians_;

        /** \brief update() calls so far. */
        std::uint64_t revision_{0};

        /** \brief Compute rotation, right Jacobian, keypoints of step t. */
        void updateStep(unsigned int t);
    };
}  // namespace ompl_ip

#endif
