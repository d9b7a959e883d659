#ifndef OMPL_IP_PLANNERS_INTERIOR_POINT_
#define OMPL_IP_PLANNERS_INTERIOR_POINT_

#include "ompl_ip/geodesic/AlternativeRoutes.h"
#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/optimization/IpoptOptions.h"
#include "ompl_ip/optimization/MotionProblem.h"
#include "ompl_ip/optimization/Trajectory.h"
#include "ompl_ip/optimization/TrajectoryOptimizer.h"
#include "ompl_ip/optimization/TrustRegionSolver.h"
#include "ompl_ip/geometry/PathAcceptance.h"

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_ip
{
    /** \brief Interior-point trajectory optimization as an OMPL planner.

        \par Short description
        The motion planning problem is solved as one nonlinear program over a discrete trajectory
        (KOMO-style cliques, C-space acceleration objective, collision inequalities, an equality goal constraint)
        by Ipopt's primal-dual interior-point method with a sparse constraint Jacobian and a banded Gauss-Newton
        Hessian, in trust-region rounds. The collision rows are, by default, one softmin row per time step and
        obstacle over the robot's keypoint spheres, swept over the motion between steps (the paper's formulation,
        one row per step and midpoint over every pair, is a setting: setCollisionPerObstacle(false),
        setCollisionSampling("midpoints")); for a mesh robot refining a given path they can instead be the real
        mesh's distances, linearized at FCL's witnesses every round (collision_model). It starts from the straight line
       in C-space (or a path given by setInitialPath(), or with the default flow initialization the best of several
       orientations along the geodesic flow's route); when a solve fails, it restarts from the other candidates, then
       from routes through other passages, then from random perturbations, until the termination condition fires. Every
       result is checked by PathAcceptance (the SpaceInformation's own isValid() and checkMotion(), whatever checker the
       user installed, and with ompl_ip's own checker the independent PathVerifier on the true geometry): only a path
       that passes is reported as an exact solution. If the optimum clips an obstacle between time steps, the trajectory
       is refined (twice the time steps, up to max_time_steps) and solved again rather than reported. Where the
       SpaceInformation's checker rejects a path that the scene (the optimizer's model of the robot and the world) finds
       free, the model does not fit the checker's robot: the planner says so once per solve (OMPL_WARN, with the state
       or segment and the model's clearance there; at debug level with ompl_ip's own checker, which differs from the
       scene only by its safety margin) and solves again from that path with the margin raised at the rejected stretch
       (doubled, at most kMaxAdaptedMargin robot sizes), instead of repeating the same solve.

        Goals: ompl::base::GoalState (the trajectory ends exactly at the goal state), KeypointGoal (the end
        effector at a point, orientation free), and any other GoalSampleableRegion (a sampled goal state).

        The SpaceInformation must come from ompl_ip::createSpaceInformation() (its validity checker carries the
        scene), or the scene is given to the constructor; its state space must be the SE(2) or SE(3) space of the
        scene's dimension and bounds (requireSceneSpace()).

        \par External documentation
        J. Mainprice, N. Ratliff, M. Toussaint, S. Schaal, An Interior Point Method Solving Motion Planning
        Problems with Narrow Passages, IEEE RO-MAN 2020. DOI: 10.1109/RO-MAN47096.2020.9223516 */
    class InteriorPoint : public ompl::base::Planner
    {
    public:
        /** \brief The smallest margin the mesh collision model takes from an initial path's clearance, in robot
            sizes. */
        static constexpr double kSmallestMargin = 1e-5;

        /** \brief With collision_model `auto`, a spatial path to refine is optimized on the mesh model when the
            sphere cover penetrates the world at more than this fraction of its steps. */
        static constexpr double kCoverBlockedFraction = 0.02;

        /** \brief The largest margin, in robot sizes, that adapting to a disagreeing checker raises a stretch's
            margin to. */
        static constexpr double kMaxAdaptedMargin = 0.25;

        /** \brief A planner for \e si; \e scene when the space's validity checker is not ompl_ip's (then the
            scene is the optimizer's model of that checker's robot and world). Throws ompl_ip::Exception when the
            state space does not fit the scene (requireSceneSpace()). */
        explicit InteriorPoint(const ompl::base::SpaceInformationPtr &si, ScenePtr scene = nullptr);
        ~InteriorPoint() override;

        using ompl::base::Planner::solve;  // solve(double seconds) too
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief Start the first solve from \e path instead of the straight line, resampled by arc length to the
            time steps, or to more (up to the maximum) when a keypoint would move more than twice its diameter between
            steps along it (with the midpoint rows, its spheres still overlap): a long path keeps the collision
            checks of its passages. */
        void setInitialPath(const ompl::geometric::PathGeometric &path);

        /** \brief Forget the initial path: solves start from the straight line again. */
        void clearInitialPath() { initialPath_.reset(); }

        /** \brief Whether \e path is accepted (PathAcceptance: the SpaceInformation's own checks, and with
            ompl_ip's checker the independent one); \e reason says why not. Needs setup(). */
        bool pathIsValid(const ompl::geometric::PathGeometric &path, std::string &reason) const;

        /** \brief Number of time steps T (>= 2). */
        void setTimeSteps(unsigned int steps);
        /** \brief Number of time steps T. */
        unsigned int getTimeSteps() const { return timeSteps_; }
        /** \brief The largest T that refinement may reach. */
        void setMaxTimeSteps(unsigned int steps);
        /** \brief The largest T that refinement may reach. */
        unsigned int getMaxTimeSteps() const { return maxTimeSteps_; }
        /** \brief Weight of the C-space acceleration term. */
        void setAccelerationWeight(double w);
        /** \brief Weight of the C-space acceleration term. */
        double getAccelerationWeight() const { return settings_.accelerationWeight; }
        /** \brief Weight of the C-space velocity term. */
        void setVelocityWeight(double w);
        /** \brief Weight of the C-space velocity term. */
        double getVelocityWeight() const { return settings_.velocityWeight; }
        /** \brief Weight of the joint postural term: the final configuration towards the goal state (for a
            KeypointGoal: the start's orientation with the end effector on the target). */
        void setPosturalWeight(double w);
        /** \brief Weight of the joint postural term. */
        double getPosturalWeight() const { return settings_.posturalWeight; }
        /** \brief The settings the user does not tune, as a group (the planner parameter `preset`): `plane`
            (SE(2): swept rows per obstacle with the softmin's curvature, trust region 0.3, cold rounds of 8
            iterations, stall window 3), `space` (SE(3): the same without the curvature, trust region 0.2, cold rounds
            of 10, stall window 5), `paper` (the paper's formulation on top of the state space's: one row per step
            and midpoint over every pair, no trust region), or `auto` (the default: `plane` for an SE(2) space,
            `space` otherwise). It resets the settings it names (collision rows, curvature, trust region, cold rounds,
            stall window), so set it before changing any of them in C++. Throws
            ompl::Exception for another name. */
        void setPreset(const std::string &preset);

        /** \brief One parameter of the ParamSet, documented. */
        struct ParameterDoc
        {
            const char *name;          //!< the ParamSet's key
            const char *defaultValue;  //!< as params().getParam() gives it on a new planner
            const char *unit;          //!< what the value counts or measures (empty: a name or a flag)
            const char *meaning;       //!< what it sets
        };

        /** \brief Every declared parameter, in declaration order: the one place the parameters are documented
            (the README's table is parameterTable(), which a test checks against both). */
        static const std::vector<ParameterDoc> &parameterDocs();

        /** \brief parameterDocs() as a Markdown table (name, default, unit, meaning). */
        static std::string parameterTable();

        /** \brief The parameters the ParamSet no longer declares, each with the way to set it now (a C++ setter
            or the preset): PlannerRegistry refuses them with that message instead of "no parameter". */
        static const std::map<std::string, std::string> &retiredParameters();
        /** \brief The preset last applied. */
        std::string getPreset() const { return preset_; }
        /** \brief Clearance every step and midpoint keeps (>= 0), in robot sizes (lengthUnit()). */
        void setMargin(double margin);
        /** \brief Clearance every step and midpoint keeps. */
        double getMargin() const { return settings_.margin; }
        /** \brief Softmin temperature (per robot size, lengthUnit(); larger tracks the minimum more closely). */
        void setSoftminTemperature(double temperature);
        /** \brief Softmin temperature. */
        double getSoftminTemperature() const { return settings_.softminTemperature; }
        /** \brief Where collisions are constrained: "steps", "midpoints" (steps and midpoints between them) or
            "swept" (the keypoints' whole motion between steps; CollisionConstraint). */
        void setCollisionSampling(const std::string &sampling)
        {
            settings_.collisionSampling = collisionSamplingFromString(sampling);
        }
        /** \brief Where collisions are constrained. */
        std::string getCollisionSampling() const { return toString(settings_.collisionSampling); }
        /** \brief Add the softmin's curvature to the Hessian of the Lagrangian. */
        void setConstraintCurvature(bool curvature) { settings_.constraintCurvature = curvature; }
        /** \brief Whether the softmin's curvature is added. */
        bool getConstraintCurvature() const { return settings_.constraintCurvature; }
        /** \brief Largest position change per time step, in robot sizes (0: four keypoint radii; negative:
            unbounded). */
        void setMaxStep(double step) { settings_.maxStep = step; }
        /** \brief Largest position change per time step. */
        double getMaxStep() const { return settings_.maxStep; }
        /** \brief One collision row per step and obstacle (softmin over the keypoints) instead of one per step
            (softmin over every pair, the paper's): holds bodies between opposite walls. */
        void setCollisionPerObstacle(bool perObstacle) { settings_.collisionPerObstacle = perObstacle; }
        /** \brief Whether collision rows are per obstacle. */
        bool getCollisionPerObstacle() const { return settings_.collisionPerObstacle; }
        /** \brief Trust-region radius in robot sizes (lengthUnit(); > 0; 0 = off): every solve is a sequence of solves,
           each with its positions within this of the trajectory it starts from (rotations within it over the lever
           arm), re-centred on each result until one ends inside its region. It keeps Ipopt's Newton steps where the
            linearized collision constraints hold, at the price of more solves; good for refining paths. */
        void setTrustRegion(double radius);
        /** \brief Trust-region radius (0 = off). */
        double getTrustRegion() const { return trustRegion_.radius; }
        /** \brief Ipopt's barrier parameter strategy: `adaptive` (with the loqo oracle) or `monotone`. */
        void setMuStrategy(const std::string &strategy);
        /** \brief Ipopt's barrier parameter strategy. */
        std::string getMuStrategy() const { return ipopt_.muStrategy; }
        /** \brief Ipopt's convergence tolerance. */
        void setTolerance(double tolerance);
        /** \brief Ipopt's convergence tolerance. */
        double getTolerance() const { return ipopt_.tolerance; }
        /** \brief A solve (or a round) stops once it is feasible and its objective changed by less than
            stall_tolerance (relative) over this many iterations (5 in SE(3), 3 in SE(2)). */
        void setStallIterations(int iterations);
        /** \brief The stall test's window. */
        int getStallIterations() const { return ipopt_.stallIterations; }
        /** \brief The stall test's relative objective change (1e-3; 0 disables the test). */
        void setStallTolerance(double tolerance);
        /** \brief The stall test's relative objective change. */
        double getStallTolerance() const { return ipopt_.stallTolerance; }
        /** \brief Ipopt's iteration cap per solve. */
        void setMaxIterations(unsigned int iterations);
        /** \brief Ipopt's iteration cap per solve. */
        unsigned int getMaxIterations() const { return static_cast<unsigned int>(ipopt_.maxIterations); }
        /** \brief `gauss_newton` (exact Gauss-Newton Hessian, the default) or `limited_memory` (Ipopt's L-BFGS). */
        void setHessianMode(const std::string &mode);
        /** \brief The Hessian mode. */
        std::string getHessianMode() const { return ipopt_.limitedMemory ? "limited_memory" : "gauss_newton"; }
        /** \brief How many restarts after the first solve (0: none; the termination condition limits them too). */
        void setRestarts(unsigned int restarts) { restarts_ = restarts; }
        /** \brief How many restarts after the first solve. */
        unsigned int getRestarts() const { return restarts_; }
        /** \brief Whether the flow initialization ranks several orientations along the route (either end of the
            body's principal axis ahead; in space also quarter turns about it) and starts from the best; false: the
            nearer end of the axis only. */
        void setOrientationSearch(bool search) { orientationSearch_ = search; }
        /** \brief Whether the flow initialization ranks several orientations. */
        bool getOrientationSearch() const { return orientationSearch_; }
        /** \brief How many of the flow's ranked, distinct initial trajectories are solved before the restarts from
            random perturbations (at least 1: the first solve's). */
        void setInitialCandidates(unsigned int candidates);
        /** \brief How many of the flow's ranked initial trajectories are solved before random restarts. */
        unsigned int getInitialCandidates() const { return initialCandidates_; }
        /** \brief How many other routes the flow initialization tries after its candidates, before random
            perturbations: each the shortest way on the field's grid that avoids the narrowest passage of every
            route before it (another hole, the other way round an obstacle; routeAvoiding()), from its best
            orientation. */
        void setRouteAlternatives(unsigned int routes) { routeAlternatives_ = routes; }
        /** \brief How many other routes are tried before random perturbations. */
        unsigned int getRouteAlternatives() const { return routeAlternatives_; }
        /** \brief Size of restart perturbations, as a fraction of the workspace extent (positions) and of pi
            (rotations). */
        void setPerturbation(double perturbation);
        /** \brief Size of restart perturbations. */
        double getPerturbation() const { return perturbation_; }
        /** \brief Seed of the restart perturbations (0: OMPL's seed). */
        void setRandomSeed(unsigned long seed);
        /** \brief Seed of the restart perturbations. */
        unsigned long getRandomSeed() const { return randomSeed_; }
        /** \brief Keep restarting after a valid solution, keeping the cheapest (anytime). */
        void setAnytime(bool anytime) { anytime_ = anytime; }
        /** \brief Keep restarting after a valid solution. */
        bool getAnytime() const { return anytime_; }
        /** \brief The goal constraint: `euclidean`, `natural` or `geodesic` (paper, Table II). */
        void setAttractor(const std::string &attractor);
        /** \brief The goal constraint. */
        std::string getAttractor() const { return toString(settings_.attractor); }
        /** \brief Weight of the geodesic term (paper, Table I). */
        void setGeodesicWeight(double w);
        /** \brief Weight of the geodesic term. */
        double getGeodesicWeight() const { return settings_.geodesicWeight; }
        /** \brief Weight of the geodesic flow agreement term. */
        void setFlowWeight(double w);
        /** \brief Weight of the geodesic flow agreement term. */
        double getFlowWeight() const { return settings_.flowWeight; }
        /** \brief The first trajectory, and the one restarts perturb: `straight` (the straight line from start
            to goal), `stationary` (every step at the start; the goal constraint pulls the motion out, the way
            KOMO starts) or `flow` (the end effector on the geodesic flow's streamline, the principal axis
            turned along it; the straight line when the streamline misses the goal). */
        void setInitialization(const std::string &initialization);
        /** \brief The first trajectory: `straight`, `stationary` or `flow`. */
        std::string getInitialization() const;
        /** \brief Nodes of the heat-method grid along the longest side of the bounds (0: automatic; for a mesh
            robot the resolution at which a passage as narrow as the robot mesh's smallest extent keeps free nodes,
            HeatMethodDistance::passageResolution(), 100 to 400 in 2D and 64 in 3D; for a robot of keypoint
            spheres 100 in 2D and 64 in 3D). */
        void setHeatResolution(unsigned int resolution);
        /** \brief Nodes of the heat-method grid along the longest side. */
        unsigned int getHeatResolution() const { return heatResolution_; }
        /** \brief How much the heat method grows obstacles, as a fraction of the smallest keypoint radius (the
            end effector's corridor must stay wider than the grid spacing). */
        void setHeatInflation(double fraction);
        /** \brief The heat method's obstacle growth as a fraction of the smallest keypoint radius. */
        double getHeatInflation() const { return heatInflation_; }
        /** \brief Length scale rho of the workspace geometry map's potentials exp(-sigma / rho), in robot sizes. */
        void setGeometryLengthScale(double rho);
        /** \brief Length scale of the workspace geometry map. */
        double getGeometryLengthScale() const { return settings_.geometryLengthScale; }

        /** \brief What the collision rows constrain for a mesh robot: `spheres` (its sphere cover on the world's
            distance grid: cheap, smooth, conservative, but fatter than the robot), `mesh` (the robot mesh itself in
            patches, FCL's signed distance linearized at its witnesses each trust-region round,
            MeshClearanceConstraint), or `auto` (the default: `mesh` when refining a spatial path along which the
            sphere cover penetrates the world at more than kCoverBlockedFraction of the steps, i.e. where the cover
            blocks a passage the path passes; `spheres` otherwise). Robots of keypoint spheres always use their spheres.
         */
        void setCollisionModel(const std::string &model);
        /** \brief `spheres`, `mesh` or `auto`. */
        std::string getCollisionModel() const { return collisionModel_; }

        /** \brief With the mesh collision model: into how many patches the robot mesh is split, each with its own
            contact per step (MeshClearance; default 8). */
        void setMeshPatches(unsigned int patches);

        /** \brief See setMeshPatches(). */
        unsigned int getMeshPatches() const { return meshPatches_; }

        /** \brief Ipopt's print level (0: silent). */
        void setPrintLevel(int level) { ipopt_.printLevel = level; }
        /** \brief Ipopt's print level. */
        int getPrintLevel() const { return ipopt_.printLevel; }

        /** \brief The result of the last Ipopt solve. */
        const OptimizationResult &lastResult() const { return lastResult_; }

        /** \brief Seconds the last solve() call spent in Ipopt, and of those in our evaluation callbacks. */
        std::pair<double, double> optimizationTime() const { return {breakdown_.optimization, breakdown_.evaluation}; }

        /** \brief Where the last solve() call's time went, s: in Ipopt's solves (optimization), of that in our
            callbacks (evaluation) and in MUMPS (linearSolver), and outside them building the NLPs (build). */
        struct TimeBreakdown
        {
            double optimization{0.0}, evaluation{0.0}, linearSolver{0.0}, build{0.0};
            unsigned int nlpBuilds{0};  //!< NLPs built, over all the sequences
        };

        /** \brief The last solve() call's time breakdown. */
        const TimeBreakdown &timeBreakdown() const { return breakdown_; }

        /** \brief The path of the last Ipopt solve (whatever its outcome), whether it passed the validity checks
            and whether it reached the goal: what an ablation study reports for failed runs. */
        const std::optional<ompl::geometric::PathGeometric> &lastPath() const { return lastPath_; }
        /** \brief Whether lastPath() passed the independent check and OMPL's motion validator. */
        bool lastPathValid() const { return lastPathValid_; }
        /** \brief Whether lastPath() ends in the goal. */
        bool lastPathReachedGoal() const { return lastPathReached_; }

        /** \brief The trajectory the first solve of solve() starts from, for the problem definition's first start
            and its goal (set up; for a goal region, its next sample): the initial path when one was given, else
            the initialization (setInitialization()). Throws when the start or goal is missing or invalid. */
        Trajectory firstTrajectory();

        /** \brief The geodesic field last computed (by setup() for a known goal, or by solve()); null before. */
        const GeodesicFieldPtr &problemField() const { return field_; }

        /** \brief Solves run by the last solve() call. */
        unsigned int solveCount() const { return solves_; }

        /** \brief Trust-region rounds (Ipopt solves) run by the last solve() call, over all its solves. */
        unsigned int roundCount() const { return rounds_; }

        /** \brief How the trust-region rounds are driven (TrustRegionSettings: warm starts, their smallest mu_init and
            push off the bounds, the inner rounds' tolerance, the iterations of a round and of a cold round, the
            interior fraction, the iterations at a region's edge that end a round). Throws ompl::Exception naming the
            first field out of range, the settings unchanged. The preset sets the cold round's iterations and the
            radius; the radius is in robot sizes here (setTrustRegion()). */
        void setTrustRegionSettings(const TrustRegionSettings &settings);
        /** \brief How the trust-region rounds are driven. */
        const TrustRegionSettings &getTrustRegionSettings() const { return trustRegion_; }

        /** \brief The scene planned in. */
        const ScenePtr &scene() const { return scene_; }

        /** \brief The unit of the length parameters (margin, trust_region, max_step, geometry_length_scale, and the
            inverse of softmin_temperature; the cost weights are per squared unit, their residuals being lengths):
            the robot's size, the diameter of the ball about its origin that holds
            it (1 for the paper's bar of length 1). A problem scaled by any factor, as OMPL.app's are (in cm,
            inches, ...), is then solved the same way. 1 before the scene is known. */
        double lengthUnit() const;

        /** \brief The problem settings with the length parameters in the scene's units (lengthUnit()). */
        MotionProblemSettings scaledSettings() const;

        /** \brief The trust-region settings with the radius in the scene's units (lengthUnit()). */
        TrustRegionSettings scaledTrustRegion() const;

        /** \brief Takes every setting of \e other (parameters and the C++ settings alike; not its name, problem,
            initial path or results), for a second planner that solves as \e other would. The two share the robot
            mesh's clearance when they plan in the same scene (it is immutable). */
        void copyConfiguration(const InteriorPoint &other);

    private:
        /** \brief The goal of the current problem as the optimizer sees it, or a status why not. */
        std::optional<ompl::base::PlannerStatus> readGoal(const ompl::base::State *start, MotionGoal &goal,
                                                          Eigen::Isometry3d &goalPose);

        /** \brief The first trajectory as setInitialization() asks (the flow's best candidate, or the straight line
            where it is free), randomly perturbed when \e perturb; \e alternatives, when given and not perturbing,
            receives the flow's other distinct candidates, best first (flowTrajectories()), up to
            initial_candidates in all. */
        Trajectory initialTrajectory(const Eigen::Isometry3d &start, const Eigen::Isometry3d &goalPose,
                                     const MotionGoal &goal, bool perturb,
                                     std::vector<Trajectory> *alternatives = nullptr);

        /** \brief Every step at \e start, but the last at \e goalPose's orientation (its winding in SE(2)). */
        Trajectory stationaryTrajectory(const Eigen::Isometry3d &start, const Eigen::Isometry3d &goalPose) const;

        /** \brief Whether OMPL's motion validator accepts every segment of \e trajectory (the flow initialization
            keeps a collision-free straight line: nothing to find a way around). */
        bool straightLineIsFree(const Trajectory &trajectory) const;

        /** \brief Whether the attractor, a term or the initialization needs the geodesic field. */
        bool needsGeodesicField() const;

        /** \brief The end effector's target of the problem definition's goal when setup() can know it (a GoalState
            or a KeypointGoal), so that the geodesic field to it is computed there, not in solve(). */
        std::optional<Eigen::Vector3d> knownGoalTarget() const;

        /** \brief The goal-independent heat method (grid, operators, factorizations), unless it exists. */
        void buildHeatMethod();

        /** \brief The geodesic field to \e target (cached; the heat method's factorization is reused); throws
            ompl_ip::Interrupted when \e interrupted returns true before it is done. */
        GeodesicFieldPtr geodesicField(const Eigen::Vector3d &target, const std::function<bool()> &interrupted = {});

        /** \brief Trajectories whose end effector follows the geodesic flow from the start to \e goalPose's, with
            the body's principal axis along the flow in the middle of the motion: with either end of the axis ahead,
            and in space turned by quarter turns about it (setOrientationSearch(); else the nearer end only),
            ranked by length in the state space plus the depth their keypoints reach into obstacles, and
            only those whose keypoints move differently. Along the flow's route, or where the same route kept the
            body's reach across its principal axis from the obstacles (centredRoute()) scores clearly lower, along
            that one and the flow's alternately. Empty when the streamline does not reach the goal. */
        std::vector<Trajectory> flowTrajectories(const Eigen::Isometry3d &start, const Eigen::Isometry3d &goalPose);

        /** \brief The end effector's route down the geodesic flow from \e start to \e goalPose's (the streamline,
            or the descent over the grid's nodes where the streamline stops short); empty when neither reaches. */
        std::vector<Eigen::Vector3d> flowRoute(const Eigen::Isometry3d &start, const Eigen::Isometry3d &goalPose);

        /** \brief The routes tried so far after the flow's own (anotherRoute()). */
        struct RouteSearch
        {
            std::vector<ClosedPassage> closed;       //!< the passages closed so far
            std::vector<Eigen::Vector3d> lastRoute;  //!< the last route found (empty: the flow's not yet traced)
            unsigned int routes{0};                  //!< how many were asked for
        };

        /** \brief The best trajectory along the next route of \e search: the shortest way on \e field's grid that
            avoids the narrowest passage of every route before it (routeAvoiding()); none after route_alternatives
            of them, or when no passage is left to close or no way round the closed ones. */
        std::optional<Trajectory> anotherRoute(RouteSearch &search, const Eigen::Isometry3d &start,
                                               const Eigen::Isometry3d &goalPose, const GeodesicFieldPtr &field);

        /** \brief Where the solves after the first start, and how (nextStart()). */
        struct Restarts
        {
            Trajectory first{2, 1};                //!< the first solve's trajectory
            std::vector<Trajectory> alternatives;  //!< the flow's other candidates, best first
            std::size_t nextAlternative{0};        //!< the next of them to solve
            RouteSearch routes;                    //!< other routes, each avoiding the passages of those before
            unsigned int count{0};                 //!< restarts so far
            bool relaxed{false};                   //!< whether the current solve has the swept rows relaxed
        };

        /** \brief The trajectory of the next restart, counted in \e restarts, which also says whether its solve
            relaxes the swept rows to rows at the steps and midpoints. */
        Trajectory nextStart(Restarts &restarts, const Eigen::Isometry3d &startPose, const Eigen::Isometry3d &goalPose,
                             const MotionGoal &goal, const MotionProblemSettings &settings);

        /** \brief The ranked, distinct trajectories whose end effector follows \e route (flowTrajectories()). */
        std::vector<Trajectory> trajectoriesAlong(const std::vector<Eigen::Vector3d> &route,
                                                  const Eigen::Isometry3d &start, const Eigen::Isometry3d &goalPose);

        /** \brief Trajectories with their scores, best first. */
        using RankedTrajectories = std::vector<std::pair<double, Trajectory>>;

        /** \brief The trajectories whose end effector follows \e route, in every orientation
            flowTrajectories() tries, ranked by their score (the least turned first unless another is clearly
            better); \e which names the route in the debug messages. */
        RankedTrajectories rankedAlong(const std::vector<Eigen::Vector3d> &route, const Eigen::Isometry3d &start,
                                       const Eigen::Isometry3d &goalPose, const char *which) const;

        /** \brief The trajectories of \e ranked, in order, without those whose keypoints move as an earlier one's. */
        std::vector<Trajectory> distinctMotions(RankedTrajectories ranked) const;

        /** \brief Optimizes \e trajectory (replaced by the result, rebased) under \e settings: one Ipopt solve, or
            the trust-region sequence (setTrustRegion()); \e anchor re-centres the goal chart before each solve;
            \e accept tells a solution (TrustRegionSolver::solve()'s fallback to a feasible round end). */
        OptimizationResult optimizeTrajectory(Trajectory &trajectory, const MotionProblemSettings &settings,
                                              const MotionGoal &goal,
                                              const ompl::base::PlannerTerminationCondition &ptc,
                                              const TrustRegionSolver::Anchor &anchor,
                                              const TrustRegionSolver::Accept &accept);

        /** \brief The time steps for a trajectory along \e path: time_steps, or more (up to max_time_steps) so
            that no keypoint moves more than twice its diameter in one step; with \e everyVertex at least one per
            segment of the path (Trajectory::fromPath's keepVertices). */
        unsigned int stepsAlong(const ompl::geometric::PathGeometric &path, bool everyVertex = false) const;

        /** \brief The fraction of the steps of \e trajectory where the sphere cover falls short of \e margin. */
        double coverBlockedFraction(const Trajectory &trajectory, double margin) const;

        /** \brief A solve's trajectory as OMPL gets it: the path (ending exactly at a goal state), whether it
            reaches the goal and how far from it it ends, and the acceptance's verdict. */
        struct Candidate
        {
            ompl::geometric::PathGeometric path;
            bool reached{false};
            double distance{0.0};
            PathCheck acceptance;
        };

        /** \brief \e result as a Candidate for the goal of this solve. */
        Candidate examine(const Trajectory &result, const MotionGoal &goal, const Eigen::Isometry3d &goalPose) const;

        /** \brief The problem settings of a solve towards \e goal: the collision model's, the postural pose and
            the geodesic field (computed within \e ptc); a status when there is no field to be had. */
        std::optional<ompl::base::PlannerStatus> solveSettings(const ompl::base::PlannerTerminationCondition &ptc,
                                                               const MotionGoal &goal,
                                                               const Eigen::Isometry3d &goalPose,
                                                               MotionProblemSettings &settings);

        /** \brief The first trajectory of a solve: the path given, or the initialization's (\e alternatives: the
            flow's other candidates); for a mesh robot also the model (settings.meshClearance kept or dropped). */
        Trajectory firstSolveTrajectory(const Eigen::Isometry3d &start, const Eigen::Isometry3d &goalPose,
                                        const MotionGoal &goal, MotionProblemSettings &settings,
                                        std::vector<Trajectory> &alternatives);

        /** \brief The mesh model's margin for refining the path \e trajectory follows: at most half its smallest
            clearance on the real geometry (FCL's witnesses), at least kSmallestMargin robot sizes. */
        void fitMarginToPath(const Trajectory &trajectory, MotionProblemSettings &settings) const;

        /** \brief After a solve whose path reaches the goal and is rejected: the trajectory to solve again
            (more steps, or a larger margin where the checker disagreed with the model), or none. */
        std::optional<Trajectory> refinedAfterRejection(const Trajectory &result, const Candidate &candidate,
                                                        bool converged, MotionProblemSettings &settings,
                                                        bool &warned) const;

        /** \brief Adds the last solve (lastResult_) to the counts and the time breakdown. */
        void recordSolve();

        /** \brief Keeps \e candidate, the last solve's (of \e steps steps), as lastPath() and says what it was. */
        void recordCandidate(const Candidate &candidate, unsigned int steps);

        /** \brief The end of solve(): the best path as an exact solution, else \e approximate (\e approximateDistance
            from the goal), else TIMEOUT or ABORT. */
        ompl::base::PlannerStatus reportSolution(const std::optional<ompl::geometric::PathGeometric> &approximate,
                                                 double approximateDistance,
                                                 const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief When the SpaceInformation's checker rejects a state or motion of \e path (\e check) that the
            scene finds free: warns once per solve (\e warned), and doubles \e settings' margin at the steps of the
            rejected stretch (settings.stepMargins, one per step of \e path), up to kMaxAdaptedMargin robot sizes.
            False when there is nothing to adapt (the scene rejects the path too, or those margins are at the cap). */
        bool adaptToChecker(const ompl::geometric::PathGeometric &path, const PathCheck &check,
                            MotionProblemSettings &settings, bool &warned) const;

        ScenePtr scene_;
        /** \brief The rule solutions pass (built by setup()). */
        std::unique_ptr<PathAcceptance> acceptance_;
        MotionProblemSettings settings_;
        IpoptOptions ipopt_;
        TrustRegionSettings trustRegion_;
        unsigned int timeSteps_{50};
        unsigned int maxTimeSteps_{200};
        unsigned int restarts_{1000};
        bool orientationSearch_{true};
        unsigned int initialCandidates_{3};
        unsigned int routeAlternatives_{2};
        double perturbation_{0.3};
        unsigned long randomSeed_{0};
        bool anytime_{false};
        /** \brief How the first trajectory is made (setInitialization()). */
        enum class Initialization
        {
            STRAIGHT,
            STATIONARY,
            FLOW
        } initialization_{Initialization::FLOW};
        std::string preset_{"auto"};
        double heatInflation_{0.5};
        unsigned int heatResolution_{0};

        /** \brief Whether a mesh robot's collision rows are on its mesh. */
        std::string collisionModel_{"auto"};

        /** \brief Patches of the mesh collision model. */
        unsigned int meshPatches_{8};

        /** \brief The robot mesh's clearance (built by setup() when meshCollision_ and the robot has a mesh). */
        MeshClearancePtr meshClearance_;
        HeatMethodSettings heatSettings_;
        std::shared_ptr<const HeatMethodDistance> heat_;
        GeodesicFieldPtr field_;
        std::optional<ompl::geometric::PathGeometric> initialPath_;
        std::optional<ompl::geometric::PathGeometric> bestPath_;
        std::optional<ompl::geometric::PathGeometric> lastPath_;
        bool lastPathValid_{false}, lastPathReached_{false};
        OptimizationResult lastResult_;
        unsigned int solves_{0};
        TimeBreakdown breakdown_;
        std::unique_ptr<ompl::RNG> rng_;

        std::atomic<unsigned long> iterations_{0};
        std::atomic<unsigned int> rounds_{0};
        std::atomic<double> bestCost_{std::numeric_limits<double>::infinity()};
        std::atomic<double> constraintViolation_{std::numeric_limits<double>::infinity()};
    };
}  // namespace ompl_ip

#endif
