#ifndef OMPL_IP_GEODESIC_GEODESIC_FIELD_
#define OMPL_IP_GEODESIC_GEODESIC_FIELD_

#include "ompl_ip/geodesic/GridInterpolation.h"
#include "ompl_ip/geodesic/HeatMethodDistance.h"

#include <functional>
#include <memory>
#include <vector>

namespace ompl_ip
{
    /** \brief The geodesic distance to a goal point through the free workspace, \f$ \phi_F \f$ of the paper:
        the heat method on a grid (HeatMethodDistance, Crane et al. 2013) interpolated by cubic splines
        (GridInterpolation), with the geodesic flow \f$ -\nabla\phi_F / |\nabla\phi_F| \f$ and a streamline
        follower for initial trajectories. Immutable once built. */
    class GeodesicField
    {
    public:
        /** \brief Grid spacings around the goal within which the interpolated field is not trusted (its sink is
            off by a cell or two): streamlines finish straight from there, and the geodesic goal constraint
            blends into the Euclidean one between this radius and twice it. */
        static constexpr double kStreamlineFinish = 3.0;

        /** \brief The field of \e scene towards \e goal, obstacles grown as \e settings say. */
        GeodesicField(const Scene &scene, const Eigen::Vector3d &goal,
                      const HeatMethodSettings &settings = HeatMethodSettings());

        /** \brief The field towards \e goal of an existing heat method (its factorizations are reused); throws
            ompl_ip::Interrupted when \e interrupted (if given) returns true during the solves. */
        GeodesicField(std::shared_ptr<const HeatMethodDistance> heat, const Eigen::Vector3d &goal,
                      const std::function<bool()> &interrupted = {});

        /** \brief The distance at \e p, with gradient and Hessian when not null (allocation-free). */
        double distance(const Eigen::Vector3d &p, Eigen::Vector3d *gradient = nullptr,
                        Eigen::Matrix3d *hessian = nullptr) const
        {
            return spline_->compute(p, gradient, hessian);
        }

        /** \brief The unit flow direction at \e p (towards the goal along geodesics); zero where the gradient
            vanishes. */
        Eigen::Vector3d flow(const Eigen::Vector3d &p) const;

        /** \brief Points from \e start following the flow with steps of \e step while the distance decreases,
            until within kStreamlineFinish grid spacings (or \e step) of the goal or \e maxPoints are reached; the
            last point is the goal when it was reached. */
        std::vector<Eigen::Vector3d> streamline(const Eigen::Vector3d &start, double step,
                                                std::size_t maxPoints = 10000) const;

        /** \brief The goal point. */
        const Eigen::Vector3d &goal() const { return goal_; }

        /** \brief The grid's node spacing. */
        double spacing() const { return spline_->grid().spacing; }

        /** \brief The interpolated field (a DifferentiableMap). */
        const GridInterpolation &interpolation() const { return *spline_; }

        /** \brief 1 for the nodes the heat method reached from the goal (free and connected), 0 for the others,
            whose values continue the field into obstacles (nearest reached value plus the grid distance). */
        const std::vector<std::uint8_t> &reachedNodes() const { return reached_; }

        /** \brief Grid nodes from the reached node nearest \e start, each the neighbour (26- or 8-neighbourhood,
            reached nodes only) with the smallest distance, down to the goal's node, then the goal itself: a
            path along the flow that, unlike streamline(), cannot cross a wall thinner than the spline's support
            nor stop at the spline's spurious minima. Empty when the descent stops before the goal (a local
            minimum of the node values) or no reached node is within two cells of \e start. */
        std::vector<Eigen::Vector3d> descent(const Eigen::Vector3d &start) const;

        /** \brief The distances at the grid nodes (continued through blocked and unreached nodes). */
        const Eigen::VectorXd &nodeDistances() const { return spline_->values(); }

        /** \brief The heat method that computed it (for the heat pictures). */
        const HeatMethodDistance &heatMethod() const { return *heat_; }

    private:
        /** \brief The goal. */
        Eigen::Vector3d goal_;

        /** \brief Heat method with its factorizations. */
        std::shared_ptr<const HeatMethodDistance> heat_;

        /** \brief Which nodes the heat reached (filled before spline_ is built). */
        std::vector<std::uint8_t> reached_;

        /** \brief The interpolated distance. */
        std::shared_ptr<GridInterpolation> spline_;
    };

    /** \brief Shared pointer to an immutable geodesic field. */
    using GeodesicFieldPtr = std::shared_ptr<const GeodesicField>;
}  // namespace ompl_ip

#endif
