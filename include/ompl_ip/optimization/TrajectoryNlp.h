#ifndef OMPL_IP_OPTIMIZATION_TRAJECTORY_NLP_
#define OMPL_IP_OPTIMIZATION_TRAJECTORY_NLP_

#include "ompl_ip/optimization/ConstraintTerm.h"
#include "ompl_ip/optimization/CostTerm.h"
#include "ompl_ip/optimization/TrajectoryEvaluation.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ompl_ip
{
    /** \brief The motion optimization problem of the paper (KOMO-style), assembled from term blocks:
        \f[ \min_x \; \sum_i \frac{w_i}{2} \| r_i(x) \|^2 \quad \text{s.t.} \quad l \le g(x) \le u, \;
            x_l \le x \le x_u , \f]
        with \f$ x = (q_1, \ldots, q_T) \f$ (q_0 fixed).

        It knows nothing of Ipopt: it offers what any sparse interior-point solver asks for, in Ipopt's shapes.
        The constraint Jacobian is sparse with a pattern fixed at setup() (the terms' blocks stitched by row
        offsets). The Hessian of the Lagrangian is the Gauss-Newton matrix \f$ \sigma \sum_i w_i J_i^T J_i \f$
        of the objective, banded (half bandwidth 2n for acceleration cliques), lower triangle only, plus the
        curvature that constraint blocks offer (ConstraintTerm::curvature), weighted by the multipliers.
        Evaluations are cached per
        point: setVariables() is the only place a new point enters, and everything asked at that point is
        computed once. After setup(), evaluation allocates nothing. */
    class TrajectoryNlp
    {
    public:
        /** \brief A problem for \e robot starting from \e initial (its q_0 is fixed; its chart centres are
            used), with per-coordinate variable bounds \e lower and \e upper (size n, +-infinity allowed). */
        TrajectoryNlp(const KeypointRobot &robot, const Trajectory &initial, const Eigen::VectorXd &lower,
                      const Eigen::VectorXd &upper);

        /** \brief The evaluation the terms read; terms are built against it. */
        const TrajectoryEvaluation &evaluation() const { return evaluation_; }

        /** \brief Narrows the variable bounds to [\e lower, \e upper] (size variableCount(), q_1..q_T in order)
            where they are tighter; the initial point is clamped into them (before setup()). */
        void limitVariables(const Eigen::VectorXd &lower, const Eigen::VectorXd &upper);

        /** \brief Moves the problem to start from \e centre, whose configurations and chart centres (its q_0
            among them) replace the current ones, with the variables within [\e lower, \e upper] (size
            variableCount()) and the coordinate bounds of the constructor: the region of a trust-region round. The
            terms, rows and patterns stay, so a solver re-solves the problem with the structure it has analysed.
            \e centre has the shape of the initial trajectory; the initial point is \e centre clamped into the
            bounds. Before or after setup(). */
        void recentre(const Trajectory &centre, const Eigen::VectorXd &lower, const Eigen::VectorXd &upper);

        /** \brief Which rows take part (\e active: one entry per row; empty: all), after setup(). A row left out
            is free (its bounds infinite) and, until the next call, keeps the value it has at the current point,
            with no Jacobian and no curvature: it constrains nothing and adds no barrier term, and the pattern stays.
            What a trust-region round does with the collision rows of obstacles beyond its reach, which are
            satisfied there and cannot become active. */
        void setActiveRows(const std::vector<bool> &active);

        /** \brief Add an objective term (before setup()). */
        void addCost(CostTermPtr term);

        /** \brief Add a constraint block (before setup()). */
        void addConstraint(ConstraintTermPtr term);

        /** \brief Freeze the problem: patterns, offsets, storage. */
        void setup();

        /** \brief T n. */
        unsigned int variableCount() const { return static_cast<unsigned int>(initial_.size()); }

        /** \brief Total constraint rows. */
        unsigned int constraintCount() const { return constraintRows_; }

        /** \brief Nonzeros of the constraint Jacobian. */
        unsigned int jacobianNonzeroCount() const { return static_cast<unsigned int>(jacobianRows_.size()); }

        /** \brief Nonzeros of the lower triangle of the Hessian. */
        unsigned int hessianNonzeroCount() const { return static_cast<unsigned int>(hessianRows_.size()); }

        /** \brief Variable bounds. */
        void variableBounds(double *lower, double *upper) const;

        /** \brief Constraint bounds. */
        void constraintBounds(double *lower, double *upper) const;

        /** \brief The starting point (the initial trajectory). */
        void initialPoint(double *x) const;

        /** \brief Move to a new point; nothing is evaluated until asked. */
        void setVariables(const double *x);

        /** \brief The objective at the current point. */
        double objective();

        /** \brief The objective's gradient at the current point. */
        void gradient(double *g);

        /** \brief The constraint values at the current point. */
        void constraints(double *g);

        /** \brief The constraint Jacobian's (row, column) pattern. */
        void jacobianStructure(int *rows, int *columns) const;

        /** \brief The constraint Jacobian's values at the current point, in pattern order. */
        void jacobianValues(double *values);

        /** \brief The Hessian's lower-triangle pattern (row >= column). */
        void hessianStructure(int *rows, int *columns) const;

        /** \brief The Hessian of the Lagrangian: the objective's Gauss-Newton matrix scaled by
            \e objectiveFactor plus the constraint blocks' curvature weighted by \e multipliers (null: none). */
        void hessianValues(double objectiveFactor, const double *multipliers, double *values);

        /** \brief The largest bound violation of the constraints at the current point (0 when feasible). */
        double constraintViolation();

        /** \brief The trajectory at the current point. */
        const Trajectory &trajectory() const { return evaluation_.trajectory(); }

        /** \brief The value \f$ \frac{w}{2} \|r\|^2 \f$ of every cost term at the current point. */
        std::vector<std::pair<std::string, double>> costBreakdown();

        /** \brief A key per constraint row: its block's name and ConstraintTerm::rowKey() combined, so that rows
            of two NLPs built alike for trajectories of the same length match by key. */
        std::vector<std::uint64_t> rowKeys() const;

        /** \brief The constraint rows of each block: (name, first row, row count). */
        std::vector<std::tuple<std::string, unsigned int, unsigned int>> constraintBlocks() const;

        /** \brief All weighted residuals \f$ \sqrt{w_i} r_i \f$ stacked, and their Jacobian (dense, for
            tests): the objective is half their squared norm and the Gauss-Newton Hessian is J^T J. */
        void weightedResiduals(Eigen::VectorXd &residuals, Eigen::MatrixXd *jacobian);

    private:
        /** \brief A cost term with its pattern and storage. */
        struct CostBlock
        {
            CostTermPtr term;
            std::unique_ptr<TermData> data;  //!< the term's data for this NLP
            std::vector<int> rows, columns;
            Eigen::VectorXd residuals;
            std::vector<double> jacobian;
            std::vector<std::array<int, 3>> products;  //!< (entry a, entry b, Hessian index) with col a >= col b
        };

        /** \brief A constraint term with its place. */
        struct ConstraintBlock
        {
            ConstraintTermPtr term;
            std::unique_ptr<TermData> data;  //!< the term's data for this NLP
            unsigned int firstRow;
            unsigned int firstEntry;
            unsigned int entries;
            std::vector<int> curvatureIndex;  //!< Hessian index of each curvature pattern entry
        };

        /** \brief Evaluate every cost term (residuals and Jacobians) if not done at this point. */
        void evaluateCosts();

        /** \brief Evaluate every constraint (values and Jacobian) if not done at this point. */
        void evaluateConstraints();

        /** \brief Narrows the coordinate bounds to [\e lower, \e upper] and clamps the initial point into them. */
        void applyRegion(const Eigen::VectorXd &lower, const Eigen::VectorXd &upper);

        TrajectoryEvaluation evaluation_;
        Eigen::VectorXd initial_, lower_, upper_;
        Eigen::VectorXd coordinateLower_, coordinateUpper_;  //!< the constructor's bounds, for every variable
        std::vector<CostBlock> costs_;
        std::vector<ConstraintBlock> constraintBlocks_;
        std::vector<ConstraintTermPtr> constraintTerms_;
        unsigned int constraintRows_{0};
        std::vector<int> jacobianRows_, jacobianColumns_;
        std::vector<int> hessianRows_, hessianColumns_;
        Eigen::VectorXd constraintValues_, constraintLower_, constraintUpper_;
        std::vector<double> jacobianValues_;
        std::vector<double> curvatureValues_;
        std::vector<unsigned int> inactiveRows_;     //!< rows left out (setActiveRows())
        std::vector<unsigned int> inactiveEntries_;  //!< their Jacobian entries
        Eigen::VectorXd frozenValues_;               //!< their values when they were left out
        std::vector<double> activeMultipliers_;      //!< the curvature's multipliers, 0 for the rows left out
        bool setup_{false}, costsCurrent_{false}, constraintsCurrent_{false};
    };
}  // namespace ompl_ip

#endif
