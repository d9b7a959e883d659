#ifndef OMPL_IP_SRC_GEODESIC_SPARSE_SOLVERS_
#define OMPL_IP_SRC_GEODESIC_SPARSE_SOLVERS_

// Private to the library: the heat method's linear solvers (HeatMethodDistance.cpp).

#include "ompl_ip/util/Exception.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace ompl_ip::sparse_solvers
{
    using SparseMatrix = Eigen::SparseMatrix<double>;
    using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
    using Triplets = std::vector<Eigen::Triplet<double>>;

    /** Conjugate gradients preconditioned by one V-cycle of aggregation multigrid, for the 3D Poisson problem.
        Levels: the free nodes are grouped by the connected pieces of 2 x 2 x 2 blocks of the grid, coarse operators are
       Galerkin products P^T A P with piecewise-constant P (graph Laplacians again), down to a few thousand unknowns
       solved by sparse Cholesky. Smoothing: one forward Gauss-Seidel sweep before and one backward sweep after the
       coarse correction, which is scaled by 1.8 (piecewise-constant interpolation underestimates it), so the cycle is a
        symmetric positive definite preconditioner. Without multigrid (\e multigrid false in compute()), it is
        conjugate gradients with a diagonal preconditioner (the 3D heat step). */
    class MultigridCg
    {
    public:
        /** Levels for \e A whose unknowns sit at grid coordinates \e coordinates (3 per unknown). */
        void compute(const RowMatrix &A, std::vector<std::array<int, 3>> coordinates, double tolerance,
                     int maxIterations, bool multigrid)
        {
            tolerance_ = tolerance;
            maxIterations_ = maxIterations;
            levels_.clear();
            levels_.emplace_back();
            levels_.back().A = A;
            while (multigrid && levels_.back().A.rows() > 4000 && levels_.size() < 12)
            {
                Level &fine = levels_.back();
                const int n = static_cast<int>(fine.A.rows());
                // Aggregates: the connected pieces of 2 x 2 x 2 blocks of coordinates (a block that a wall cuts
                // makes one aggregate per side: one constant across the wall would be a poor coarse correction).
                std::vector<std::array<int, 3>> coarseCoordinates;
                fine.aggregate.assign(n, -1);
                std::vector<std::pair<std::array<int, 3>, int>> keys(n);
                for (int i = 0; i < n; ++i)
                    keys[i] = {{{coordinates[i][0] / 2, coordinates[i][1] / 2, coordinates[i][2] / 2}}, i};
                std::sort(keys.begin(), keys.end());
                std::vector<int> position(n), piece, id;
                for (int q = 0; q < n; ++q)
                    position[keys[q].second] = q;
                for (int begin = 0, end = 0; begin < n; begin = end)
                {
                    while (end < n && keys[end].first == keys[begin].first)
                        ++end;
                    splitBlock(fine.A, keys, position, begin, end, fine.aggregate, coarseCoordinates, piece, id);
                }
                const int nc = static_cast<int>(coarseCoordinates.size());
                if (nc == n)
                    break;
                Triplets triplets;
                triplets.reserve(fine.A.nonZeros());
                for (int r = 0; r < n; ++r)
                    for (RowMatrix::InnerIterator it(fine.A, r); it; ++it)
                        triplets.emplace_back(fine.aggregate[r], fine.aggregate[it.col()], it.value());
                Level coarse;
                coarse.A.resize(nc, nc);
                coarse.A.setFromTriplets(triplets.begin(), triplets.end());
                coarse.A.makeCompressed();
                coordinates = std::move(coarseCoordinates);
                levels_.push_back(std::move(coarse));
            }
            for (Level &level : levels_)
            {
                level.diagonal = level.A.diagonal();
                level.x.resize(level.A.rows());
                level.b.resize(level.A.rows());
                level.r.resize(level.A.rows());
            }
            multigrid_ = levels_.size() > 1;
            if (multigrid_)
            {
                coarsest_.compute(SparseMatrix(levels_.back().A));
                OMPL_IP_REQUIRE(coarsest_.info() == Eigen::Success, "HeatMethodDistance: coarse factorization failed");
            }
        }

        /** Solves A x = b from \e guess. Without \e positive, until the residual is below the tolerance relative
            to b. With \e positive (for the heat step, whose solution is positive and falls by many orders of
            magnitude), until every unknown where \e positive is nonzero is positive and has a residual below the
            tolerance relative to \f$ (|A| x)_i \f$: the componentwise backward error, which is what the far field
            needs. */
        Eigen::VectorXd solve(const Eigen::VectorXd &b, const Eigen::VectorXd &guess,
                              const std::vector<std::uint8_t> *positive = nullptr,
                              const std::function<bool()> &interrupted = {}) const
        {
            const RowMatrix &A = levels_.front().A;
            Eigen::VectorXd x = guess, r = b - A * x, z(b.size()), p(b.size()), q(b.size());
            const double threshold = tolerance_ * tolerance_ * std::max(b.squaredNorm(), 1e-300);
            const auto converged = [&]()
            {
                if (!positive)
                    return r.squaredNorm() <= threshold;
                for (Eigen::Index i = 0; i < x.size(); ++i)
                {
                    if (!(*positive)[i])
                        continue;
                    if (!(x[i] > 0.0))
                        return false;
                    double scale = 0.0, residual = b[i];
                    for (RowMatrix::InnerIterator it(A, i); it; ++it)
                    {
                        scale += std::abs(it.value()) * std::abs(x[it.col()]);
                        residual -= it.value() * x[it.col()];
                    }
                    if (std::abs(residual) > tolerance_ * scale)
                        return false;
                }
                return true;
            };
            iterations_ = 0;
            const int checkEvery = positive ? 10 : 1;
            if (converged())
                return x;
            precondition(r, z);
            p = z;
            double rz = r.dot(z);
            for (iterations_ = 1; iterations_ <= maxIterations_; ++iterations_)
            {
                if (interrupted && iterations_ % 8 == 0 && interrupted())
                    throw ompl_ip::Interrupted("HeatMethodDistance: interrupted");
                q.noalias() = A * p;
                const double pq = p.dot(q);
                if (!(pq > 0.0) || !std::isfinite(rz))
                    break;  // converged to rounding, or broken down
                const double alpha = rz / pq;
                x += alpha * p;
                r -= alpha * q;
                if ((iterations_ % checkEvery == 0 || !positive) && converged())
                    break;
                precondition(r, z);
                const double rzNew = r.dot(z);
                p = z + (rzNew / rz) * p;
                rz = rzNew;
            }
            return x;
        }

        /** Iterations of the last solve. */
        int iterations() const { return iterations_; }

    private:
        /** Aggregates of the nodes keys[begin, end) (one block): one per connected piece of the block under
            \e A's off-diagonal entries, numbered on from the size of \e coordinates, each with the block's
            coordinates (\e piece and \e id: scratch). */
        static void splitBlock(const RowMatrix &A, const std::vector<std::pair<std::array<int, 3>, int>> &keys,
                               const std::vector<int> &position, int begin, int end, std::vector<int> &aggregate,
                               std::vector<std::array<int, 3>> &coordinates, std::vector<int> &piece,
                               std::vector<int> &id)
        {
            const int size = end - begin;
            piece.resize(size);
            for (int m = 0; m < size; ++m)
                piece[m] = m;
            const auto root = [&](int m)
            {
                while (piece[m] != m)
                    m = piece[m];
                return m;
            };
            for (int m = 0; m < size; ++m)
                for (RowMatrix::InnerIterator it(A, keys[begin + m].second); it; ++it)
                {
                    const int other = position[it.col()] - begin;
                    if (other > m && other < size && it.value() != 0.0)
                        piece[root(other)] = root(m);
                }
            id.assign(size, -1);
            for (int m = 0; m < size; ++m)
            {
                int &slot = id[root(m)];
                if (slot < 0)
                {
                    slot = static_cast<int>(coordinates.size());
                    coordinates.push_back(keys[begin].first);
                }
                aggregate[keys[begin + m].second] = slot;
            }
        }

        struct Level
        {
            RowMatrix A;
            Eigen::VectorXd diagonal;
            std::vector<int> aggregate;       // fine unknown to coarse unknown (all but the coarsest)
            mutable Eigen::VectorXd x, b, r;  // scratch
        };

        static void gaussSeidel(const Level &level, bool forward)
        {
            const int n = static_cast<int>(level.A.rows());
            for (int s = 0; s < n; ++s)
            {
                const int i = forward ? s : n - 1 - s;
                double sum = level.b[i];
                for (RowMatrix::InnerIterator it(level.A, i); it; ++it)
                    if (it.col() != i)
                        sum -= it.value() * level.x[it.col()];
                level.x[i] = sum / level.diagonal[i];
            }
        }

        void vCycle(std::size_t l) const
        {
            const Level &level = levels_[l];
            if (l + 1 == levels_.size())
            {
                level.x = coarsest_.solve(level.b);
                return;
            }
            level.x.setZero();
            gaussSeidel(level, true);
            level.r.noalias() = level.b - level.A * level.x;
            const Level &coarse = levels_[l + 1];
            coarse.b.setZero();
            for (Eigen::Index i = 0; i < level.r.size(); ++i)
                coarse.b[level.aggregate[i]] += level.r[i];
            vCycle(l + 1);
            for (Eigen::Index i = 0; i < level.x.size(); ++i)
                level.x[i] += 1.8 * coarse.x[level.aggregate[i]];
            gaussSeidel(level, false);
        }

        void precondition(const Eigen::VectorXd &r, Eigen::VectorXd &z) const
        {
            if (!multigrid_)
            {
                z = r.cwiseQuotient(levels_.front().diagonal);
                return;
            }
            levels_.front().b = r;
            vCycle(0);
            z = levels_.front().x;
        }

        std::vector<Level> levels_;
        bool multigrid_{false};
        Eigen::SimplicialLDLT<SparseMatrix> coarsest_;
        double tolerance_{1e-8};
        int maxIterations_{100};
        mutable int iterations_{0};
    };

    /** A symmetric positive definite solve: sparse Cholesky (Eigen's SimplicialLDLT, AMD ordering) in 2D,
        conjugate gradients (MultigridCg) in 3D. */
    class SpdSolver
    {
    public:
        /** Factorizes \e A (2D) or builds its multigrid levels (3D: \e coordinates of the unknowns, CG
            \e tolerance on the relative residual, \e maxIterations). */
        void compute(const RowMatrix &A, unsigned int dimension, const std::vector<std::array<int, 3>> &coordinates,
                     double tolerance, int maxIterations, bool multigrid)
        {
            iterative_ = dimension == 3;
            if (iterative_)
                multigrid_.compute(A, coordinates, tolerance, maxIterations, multigrid);
            else
            {
                ldlt_.compute(SparseMatrix(A));
                OMPL_IP_REQUIRE(ldlt_.info() == Eigen::Success, "HeatMethodDistance: factorization failed");
            }
        }

        /** Solves A x = b, starting from \e guess (zero when null) in 3D; see MultigridCg::solve() for
            \e positive. */
        Eigen::VectorXd solve(const Eigen::VectorXd &b, const Eigen::VectorXd *guess = nullptr,
                              const std::vector<std::uint8_t> *positive = nullptr,
                              const std::function<bool()> &interrupted = {}) const
        {
            if (!iterative_)
                return ldlt_.solve(b);
            return multigrid_.solve(b, guess ? *guess : Eigen::VectorXd::Zero(b.size()).eval(), positive, interrupted);
        }

        /** CG iterations of the last solve (0 in 2D). */
        int iterations() const { return iterative_ ? multigrid_.iterations() : 0; }

    private:
        bool iterative_{false};
        Eigen::SimplicialLDLT<SparseMatrix> ldlt_;
        MultigridCg multigrid_;
    };
}  // namespace ompl_ip::sparse_solvers

#endif
