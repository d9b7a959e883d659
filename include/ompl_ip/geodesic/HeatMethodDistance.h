#ifndef OMPL_IP_GEODESIC_HEAT_METHOD_DISTANCE_
#define OMPL_IP_GEODESIC_HEAT_METHOD_DISTANCE_

#include "ompl_ip/geodesic/GridRasterization.h"
#include "ompl_ip/geodesic/RegularGrid.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace ompl_ip
{
    class Scene;

    /** \brief Settings of the heat method. */
    struct HeatMethodSettings
    {
        int resolution{100};     //!< grid nodes along the longest side of the bounds (at least 2)
        double timeFactor{1.0};  //!< the heat flows for t = timeFactor * h^2 (h: the node spacing)
        double inflation{-1.0};  //!< obstacles grown by this much (< 0: the robot's smallest keypoint radius)
        double margin{0.0};      //!< the grid covers the scene bounds widened by this much on every side
        GridRasterization rasterization{GridRasterization::NODE_MARGIN};  //!< how obstacles are put on the grid
    };

    /** \brief The geodesic distance through the free workspace from a source point to every node of a regular 2D
        or 3D grid, by the heat method: the distance field \f$ \phi_F \f$ of Mainprice et al. 2020.

        Short description: heat diffuses from the source for a short time \f$ t \f$,
        \f$ (I - t\Delta) u = \delta_s \f$; the normalized flow \f$ X = -\nabla u / |\nabla u| \f$ points along
        increasing distance; the distance solves the Poisson problem \f$ \Delta\phi = \nabla\cdot X \f$ and is shifted
        so that \f$ \phi(s) = 0 \f$.

        Discretisation (the grid's nodes; blocked nodes, i.e. obstacle nodes, are removed, and so are the links
        between free neighbours that an obstacle cuts, GridRasterization):
        - \f$ \Delta \f$ is the 5-point (2D) / 7-point (3D) stencil over linked free neighbours only: zero flux
          (Neumann) across obstacle faces and the grid's border, for the heat step and the Poisson step alike. Crane et
       al. (their §3.3) suggest averaging the Neumann and Dirichlet heat; on our cases (test_heat_method) the mean was
          no better than Neumann alone (wall 1.58 % against 1.52 %, maze 3.16 % against 3.29 %, planar_narrow 0.38 %
          against 0.36 %; Dirichlet alone 1.79 %, 3.04 %, 0.72 %), so Neumann alone it is: one operator, one
          solve. The error left is the heat's: at t = h^2 it rounds every obstacle corner a path wraps, adding about
          3 h behind it (given the exact flow, the Poisson step alone is within 0.05 h).
        - \f$ \nabla \f$ is the central difference on each axis, one-sided where a neighbour is blocked, unlinked or
       outside the grid, zero on an axis with no free neighbour.
        - \f$ \nabla\cdot \f$ is minus the adjoint of that gradient, so the right-hand side of the Poisson problem
          sums to zero over every connected component of the free nodes and the (singular) Neumann Poisson problem
          is consistent. It is made definite by pinning one node per component (a unit diagonal term added at the
          component's first node), which changes the solution only by a constant per component.
        - The constant: X is undefined at the source node, which leaves the solution there about h/2 above the
          rest of the field, so the shift is not psi(source) but the median of psi - r over the nodes 2.5 to 4.5
          cells from the source that see it in a straight line (r: their straight distance); the source node is
          then set to 0.
        - Solvers: in 2D sparse Cholesky (Eigen's SimplicialLDLT, AMD ordering) of both operators. In 3D, conjugate
          gradients: for the Poisson problem preconditioned by an aggregation multigrid V-cycle (the connected pieces of
       2 x 2 x 2 blocks, Galerkin coarse operators, Gauss-Seidel smoothing; about 12 iterations to 1e-8 on 64^3),
       warm-started from the straight distance; for the heat step with a diagonal preconditioner, until every reachable
       node is positive with a componentwise relative residual below 1e-6 (the heat falls by tens of orders of magnitude
       across the grid, and a normwise test would stop long before the far field converged; a global preconditioner
       mixes rounding noise of the peak into it). The constructor builds every operator and factorization or hierarchy;
       distance() only solves.

        Blocked nodes and free nodes in components the source cannot reach get the largest reachable distance
        plus blockedOffset() (10 h), so that the field rises into obstacles.

        External documentation: K. Crane, C. Weischedel, M. Wardetzky, "Geodesics in Heat: A New Approach to
        Computing Distance Based on Heat Flow", ACM Transactions on Graphics 32(5), 2013, DOI 10.1145/2516971.2516977;
        J. Mainprice, N. Ratliff, M. Toussaint, S. Schaal, "An Interior Point Method Solving Motion Planning Problems
        with Narrow Passages", IEEE RO-MAN 2020.

        Thread safety: one object may serve several threads (GeodesicFieldCache shares it between planners); its
        solves (distance(), heat()) run one at a time, since the solvers keep their scratch. */
    class HeatMethodDistance
    {
    public:
        /** \brief A grid over \e scene's bounds widened by \e settings.margin, with \e settings.resolution nodes along
            the longest side, its nodes and links rasterized as \e settings.rasterization says (GridRasterization:
            no wall thinner than a cell lets the heat through between linked free nodes either way). Builds and
            factorizes the operators. Throws ompl_ip::Exception on bad settings. */
        HeatMethodDistance(const Scene &scene, const HeatMethodSettings &settings = HeatMethodSettings());

        /** \brief The same on an explicit \e grid and free mask \e free (one entry per node, 1 = free, 0 = blocked),
            heat time t = \e timeFactor h^2. Throws ompl_ip::Exception when \e free has the wrong size. */
        HeatMethodDistance(const RegularGrid &grid, std::vector<std::uint8_t> free, double timeFactor = 1.0);

        /** \brief The same with the links of \e occupancy (GridOccupancy::links; empty: every two free neighbours
            are linked). Throws ompl_ip::Exception when its masks have the wrong size. */
        HeatMethodDistance(const RegularGrid &grid, GridOccupancy occupancy, double timeFactor = 1.0);

        /** \brief Releases the factorizations. */
        ~HeatMethodDistance();

        HeatMethodDistance(const HeatMethodDistance &) = delete;
        HeatMethodDistance &operator=(const HeatMethodDistance &) = delete;

        /** \brief The grid resolution (nodes along the longest side of \e scene's bounds) at which a passage just
            wide enough for a mesh robot (its mesh's smallest bounding-box side in the motion's plane or space) keeps
            a line of free nodes through it, given the conservative blocking of the constructor with \e inflation: a
            spacing of half that width minus the inflation and the distance fields' error bound; clamped to
            [\e minimum, \e maximum]. \e minimum for a robot of keypoint spheres (the project's scenes keep the grid
            they were tuned with) and without obstacles. */
        static int passageResolution(const Scene &scene, double inflation, int minimum, int maximum);

        /** \brief The free mask of \e grid for \e scene: 1 where the signed distance to the nearest obstacle is
            greater than \e inflation. */
        static std::vector<std::uint8_t> freeMask(const RegularGrid &grid, const Scene &scene, double inflation);

        /** \brief The grid. */
        const RegularGrid &grid() const { return grid_; }

        /** \brief One entry per node: 1 = free, 0 = blocked. */
        const std::vector<std::uint8_t> &freeNodes() const { return free_; }

        /** \brief One entry per node and axis: 1 when the node and its neighbour along +axis are linked
            (GridOccupancy::links); empty when every two free neighbours are. */
        const std::vector<std::uint8_t> &links() const { return links_; }

        /** \brief The heat time t used by distance(). */
        double time() const { return timeFactor_ * grid_.spacing * grid_.spacing; }

        /** \brief What blocked and unreachable nodes get on top of the largest reachable distance: 10 h. */
        double blockedOffset() const { return 10.0 * grid_.spacing; }

        /** \brief The node \e source snaps to: the free node nearest to it, within 2 h. Throws ompl_ip::Exception
            when there is none (the source is inside an obstacle or outside the grid). */
        std::size_t sourceNode(const Eigen::Vector3d &source) const;

        /** \brief The geodesic distance from \e source (snapped to sourceNode()) to every node (grid order, size
            grid().size()): 0 at the source node; blocked nodes and nodes the source cannot reach get the largest
            reachable value plus blockedOffset(). Throws ompl_ip::Exception as sourceNode() does. */
        Eigen::VectorXd distance(const Eigen::Vector3d &source) const;

        /** \brief distance(), polling \e interrupted during the iterative (3D) solves; throws
            ompl_ip::Interrupted as soon as it returns true. */
        Eigen::VectorXd distance(const Eigen::Vector3d &source, const std::function<bool()> &interrupted) const;

        /** \brief The heat u after the unit source at \e source (snapped) diffused for time \e t (> 0): the solution
            of (I - t L) u = delta (one implicit step, with the boundary treatment of distance()), zero at blocked
            nodes. For pictures (Fig. 2 of the paper); it factorizes a fresh operator on every call. */
        Eigen::VectorXd heat(const Eigen::Vector3d &source, double t) const;

    private:
        /** \brief Sparse operators and their factorizations (kept out of the header). */
        struct Operators;

        /** \brief Builds the topology and factorizes the operators. */
        void setup();

        /** \brief Solves the heat step for \e t on the free nodes (compact order) with unit source at compact
            index \e s, using the stored factorizations when \e fresh is false. */
        Eigen::VectorXd solveHeat(int s, double t, bool fresh, const std::function<bool()> &interrupted = {}) const;

        /** \brief The constant to subtract from the Poisson solution \e psi (in cells) so that it matches the straight
            distance on the nodes 2.5 to 4.5 cells from the source node \e s (compact index) that see it (the
            median of their differences); psi(s) when there are none. */
        double calibrationShift(const Eigen::VectorXd &psi, int s) const;

        /** \brief The grid. */
        RegularGrid grid_;

        /** \brief Free mask, one entry per node. */
        std::vector<std::uint8_t> free_;

        /** \brief Links per node and axis (empty: all free neighbours). */
        std::vector<std::uint8_t> links_;

        /** \brief t / h^2. */
        double timeFactor_;

        /** \brief Topology, operators and factorizations. */
        std::unique_ptr<Operators> ops_;
    };
}  // namespace ompl_ip

#endif
