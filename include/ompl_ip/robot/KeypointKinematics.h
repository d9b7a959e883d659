#ifndef OMPL_IP_ROBOT_KEYPOINT_KINEMATICS_
#define OMPL_IP_ROBOT_KEYPOINT_KINEMATICS_

#include "ompl_ip/robot/KeypointRobot.h"
#include "ompl_ip/util/DifferentiableMap.h"

#include <vector>

namespace ompl_ip
{
    /** \brief Forward kinematics of a free-flying keypoint robot: configuration to the world positions of all
        keypoints, stacked.

        Planar (SE(2)): \f$ q = (x, y, \theta) \in \mathbb{R}^3 \f$, \f$ x_k(q) = (x, y) + R(\theta) b_k \f$,
        output \f$ 2K \f$. The angle is a plain real number (no wrapping), so a trajectory never jumps at pi.

        Spatial (SE(3)): \f$ q = (p, \omega) \in \mathbb{R}^6 \f$, a chart around a reference orientation
        \f$ R_0 \f$: \f$ R(q) = R_0 \mathrm{Exp}(\omega) \f$ and \f$ x_k(q) = p + R_0 \mathrm{Exp}(\omega) b_k \f$,
        output \f$ 3K \f$. Derivatives are exact for any \f$ \omega \f$ (through the right Jacobian of SO(3)),
        and there is no singularity at any orientation, because \f$ R_0 \f$ is re-centred by the caller.

        Jacobian block of keypoint k: \f$ [I, \; \partial R b_k / \partial \theta] \f$ in 2D and
        \f$ [I, \; -R_0 \mathrm{Exp}(\omega) [b_k]_\times J_r(\omega)] \f$ in 3D. */
    class KeypointKinematics : public DifferentiableMap
    {
    public:
        /** \brief Kinematics of \e robot; for spatial robots the chart is centred on \e reference. */
        explicit KeypointKinematics(const KeypointRobot &robot,
                                    const Eigen::Matrix3d &reference = Eigen::Matrix3d::Identity());

        unsigned int inputDimension() const override { return robot_.dimension() == 2 ? 3 : 6; }
        unsigned int outputDimension() const override { return robot_.dimension() * robot_.keypointCount(); }
        std::string name() const override
        {
            return robot_.dimension() == 2 ? "KeypointKinematicsSE2" : "KeypointKinematicsSE3";
        }
        void evaluate(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::Ref<Eigen::VectorXd> value) const override;
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::Ref<Eigen::MatrixXd> jacobian) const override;

        /** \brief Planar robots have an analytic Hessian (only the theta-theta entry is nonzero). */
        bool hasHessian() const override { return robot_.dimension() == 2; }
        void hessian(const Eigen::Ref<const Eigen::VectorXd> &q, const Eigen::Ref<const Eigen::VectorXd> &weights,
                     Eigen::Ref<Eigen::MatrixXd> hessian) const override;

        /** \brief What all keypoints of one configuration share, computed once per configuration by frame(). */
        struct Frame
        {
            Eigen::Vector3d origin;         //!< the body's origin (z = 0 in 2D)
            Eigen::Matrix3d rotation;       //!< R (about z in 2D; R_0 Exp(omega) in 3D)
            Eigen::Matrix3d rightJacobian;  //!< J_r(omega) in 3D, the identity in 2D
        };

        /** \brief The frame of configuration \e q. */
        Frame frame(const Eigen::Ref<const Eigen::VectorXd> &q) const;

        /** \brief The world position of keypoint \e k (z = 0 in 2D) and, when \e jacobian is not null, its
            Jacobian (3 x inputDimension(), last row zero in 2D). Allocation-free kernel. */
        Eigen::Vector3d keypoint(const Eigen::Ref<const Eigen::VectorXd> &q, unsigned int k,
                                 Eigen::Ref<Eigen::MatrixXd> *jacobian = nullptr) const;

        /** \brief keypoint() at a frame already computed (the kernel every keypoint of a configuration shares). */
        Eigen::Vector3d keypoint(const Frame &frame, unsigned int k,
                                 Eigen::Ref<Eigen::MatrixXd> *jacobian = nullptr) const;

        /** \brief d(R v)/dq of a body vector \e v at \e frame into \e jacobian (3 x inputDimension()): zero
            translation block; \f$ [e_z]_\times R v \f$ in 2D, \f$ -R [v]_\times J_r(\omega) \f$ in 3D. */
        void rotatedVectorJacobian(const Frame &frame, const Eigen::Vector3d &v,
                                   Eigen::Ref<Eigen::MatrixXd> jacobian) const;

        /** \brief The chart's reference orientation R_0 (identity for planar robots). */
        const Eigen::Matrix3d &reference() const { return reference_; }

        /** \brief Re-centre the chart of a spatial robot. */
        void setReference(const Eigen::Matrix3d &reference) { reference_ = reference; }

        /** \brief The robot. */
        const KeypointRobot &robot() const { return robot_; }

    private:
        /** \brief The robot whose keypoints are mapped. */
        KeypointRobot robot_;

        /** \brief The chart centre R_0 of a spatial robot. */
        Eigen::Matrix3d reference_;
    };
}  // namespace ompl_ip

#endif
