#ifndef OMPL_IP_GEOMETRY_WORKSPACE_GEOMETRY_MAP_
#define OMPL_IP_GEOMETRY_WORKSPACE_GEOMETRY_MAP_

#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/util/DifferentiableMap.h"

namespace ompl_ip
{
    /** \brief The workspace geometry map of the paper (eq. 1):
        \f[ \phi_{WS}(p) = \big[ \alpha\, e^{-\sigma_1(p)/\rho}; \; \ldots; \; \alpha\, e^{-\sigma_M(p)/\rho}; \; p
       \big] \f] one potential per obstacle (its exact signed distance \f$ \sigma_j \f$) stacked on the identity. Its
        pullback \f$ J^T J \f$ is the Riemannian metric whose geodesics bend around obstacles: moving towards an
        obstacle costs more the closer it is.

        Input: a point (2 or 3). Output: M + d values. Jacobian: \f$ -\tfrac{\alpha}{\rho} e^{-\sigma_j/\rho}
        \nabla\sigma_j^T \f$ rows, then the identity. */
    class WorkspaceGeometryMap : public DifferentiableMap
    {
    public:
        /** \brief The map of \e scene's obstacles with amplitude \e alpha and length scale \e rho. */
        WorkspaceGeometryMap(ScenePtr scene, double alpha = 1.0, double rho = 1.0);

        unsigned int inputDimension() const override { return scene_->dimension(); }
        unsigned int outputDimension() const override
        {
            return static_cast<unsigned int>(scene_->obstacleDistances().size()) + scene_->dimension();
        }
        std::string name() const override { return "WorkspaceGeometryMap"; }
        void evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> value) const override;
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> jacobian) const override;

        /** \brief Values at a world point \e p (size M + d) and, when \e jacobian is not null, the Jacobian with
            respect to p as a (M + d) x 3 matrix (last column zero in 2D). Allocation-free kernel. */
        void compute(const Eigen::Vector3d &p, Eigen::Ref<Eigen::VectorXd> values,
                     Eigen::Ref<Eigen::MatrixXd> *jacobian) const;

    private:
        /** \brief The scene whose obstacles make the potentials. */
        ScenePtr scene_;

        /** \brief Amplitude alpha. */
        double alpha_;

        /** \brief Length scale rho. */
        double rho_;
    };
}  // namespace ompl_ip

#endif
