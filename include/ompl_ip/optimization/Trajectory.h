#ifndef OMPL_IP_OPTIMIZATION_TRAJECTORY_
#define OMPL_IP_OPTIMIZATION_TRAJECTORY_

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Geometry>

#include <vector>

namespace ompl_ip
{
    /** \brief A discrete trajectory q_0 ... q_T of a free-flying rigid body, in the coordinates the optimizer
        works in.

        Planar (SE(2)): \f$ q_t = (x, y, \theta) \f$ with \f$ \theta \f$ unwrapped (consecutive angles never
        jump by 2 pi, so nothing is discontinuous at +-pi).

        Spatial (SE(3)): \f$ q_t = (p, \omega) \f$, a chart around a reference orientation \f$ R^0_t \f$ per time
        step: \f$ R_t = R^0_t \mathrm{Exp}(\omega_t) \f$. rebase() folds the increments into the references
        (\f$ \omega = 0 \f$ afterwards), so charts are re-centred between solves and the increments stay small: no
        gimbal lock anywhere. OMPL's quaternions appear only in fromPath() and toPath(). */
    class Trajectory
    {
    public:
        /** \brief A trajectory of \e steps + 1 configurations for a robot of \e dimension 2 or 3, all zero. */
        Trajectory(unsigned int dimension, unsigned int steps);

        /** \brief Resample an OMPL path to \e steps + 1 configurations evenly spaced along its length (OMPL's
            interpolation between its states), keeping its first and last states exactly. With \e keepVertices
            (and at least as many steps as segments) every state of the path is a step too, each segment getting
            steps in proportion to its length: every step and every motion between steps then lies on the path, and
            is free wherever the path is. */
        static Trajectory fromPath(const ompl::geometric::PathGeometric &path, unsigned int dimension,
                                   unsigned int steps, bool keepVertices = false);

        /** \brief The straight line in C-space from \e start to \e goal (linear position, shortest rotation). */
        static Trajectory straightLine(const Eigen::Isometry3d &start, const Eigen::Isometry3d &goal,
                                       unsigned int dimension, unsigned int steps);

        /** \brief The same trajectory with \e steps time steps (piecewise geodesic resampling by time). */
        Trajectory resampled(unsigned int steps) const;

        /** \brief The OMPL path of the T + 1 poses. */
        ompl::geometric::PathGeometric toPath(const ompl::base::SpaceInformationPtr &si) const;

        /** \brief 2 or 3. */
        unsigned int dimension() const { return dimension_; }

        /** \brief T, the number of time steps (there are T + 1 configurations). */
        unsigned int steps() const { return static_cast<unsigned int>(q_.cols()) - 1; }

        /** \brief Configuration size n: 3 (SE(2)) or 6 (SE(3)). */
        unsigned int configurationSize() const { return dimension_ == 2 ? 3 : 6; }

        /** \brief The configurations, one column per time step (n x (T + 1)). */
        Eigen::MatrixXd &configurations() { return q_; }

        /** \brief The configurations, one column per time step (n x (T + 1)). */
        const Eigen::MatrixXd &configurations() const { return q_; }

        /** \brief The chart centres R^0_t (identity for planar robots). */
        std::vector<Eigen::Matrix3d> &references() { return references_; }

        /** \brief The chart centres R^0_t (identity for planar robots). */
        const std::vector<Eigen::Matrix3d> &references() const { return references_; }

        /** \brief The pose at step \e t. */
        Eigen::Isometry3d pose(unsigned int t) const;

        /** \brief Set step \e t to \e pose: position, and for SE(3) the reference R^0_t = rotation, omega = 0; for
            SE(2) the angle unwrapped to within pi of \e nearAngle. */
        void setPose(unsigned int t, const Eigen::Isometry3d &pose, double nearAngle = 0.0);

        /** \brief Fold the SE(3) increments into the references (omega = 0); nothing for SE(2). */
        void rebase();

    private:
        /** \brief 2 or 3. */
        unsigned int dimension_;

        /** \brief Configurations, n x (T + 1). */
        Eigen::MatrixXd q_;

        /** \brief One chart centre per configuration. */
        std::vector<Eigen::Matrix3d> references_;
    };
}  // namespace ompl_ip

#endif
