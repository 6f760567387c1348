#pragma once
/// \file simplex_state.hpp
/// The state shared by the dual and the primal simplex: the LP in computational form, the basis,
/// the factorization, and the primal and dual values of all n + m variables.
///
/// Computational form (Koberstein 2005, Sec. 2.1; the "logicals" of HiGHS and glop):
///     [A  I] (x, s) = 0,   lower_v <= v <= upper_v for every variable v,
/// where variable j < n is structural column j and variable n + i is the logical s_i = -(A x)_i of
/// row i, with bounds [-row_upper_i, -row_lower_i]. The slack basis B = I is always nonsingular.
///
/// With basis B (positions 0..m-1 hold the basic variables) and nonbasic part N:
///     x_B = -B^{-1} N x_N          (primal values, eq. 2.3 of Koberstein)
///     y   =  B^{-T} c_B,  d_N = c_N - N^T y   (duals and reduced costs; d_B = 0)
#include <cstdint>
#include <vector>

#include "core/sparse_matrix.hpp"
#include "lp/basis_factorization.hpp"
#include "lp/lp_options.hpp"
#include "lp/lp_problem.hpp"
#include "lp/lp_result.hpp"

namespace discern::lp {

/// Where a nonbasic variable sits. Basic variables have position >= 0 in `SimplexState::position`.
/// Zero: a free variable at 0, or a superbasic one: a nonbasic variable at the value 0 strictly
/// inside its bounds (the zero-cost start of lp/superbasic_push.hpp). None outlives an optimal
/// solve (the push and the primal clean-up put each at a bound or in the basis); a solve that
/// stops before (a limit, infeasible) may export one as BasisStatus::Free.
enum class NonbasicAt : std::int8_t { Lower, Upper, Zero };

class SimplexState {
 public:
  void load(const LpProblem& problem);

  int m = 0;  ///< rows
  int n = 0;  ///< structural columns
  int numVariables() const { return n + m; }

  core::SparseMatrix a;       ///< A, column-wise
  core::SparseMatrix a_rows;  ///< A, row-wise (CSC of A^T), for the row computation (PRICE)

  std::vector<double> lower, upper;  ///< working bounds of the n + m variables
  std::vector<double> cost;          ///< working costs (may hold perturbations and shifts)
  std::vector<double> original_cost; ///< costs of the problem as loaded
  double offset = 0.0;

  std::vector<int> basic;       ///< basic[k]: the variable at basis position k
  std::vector<int> position;    ///< position[v]: basis position of v, or -1 if nonbasic
  std::vector<NonbasicAt> at;   ///< for nonbasic v: which bound it sits at

  std::vector<double> x;  ///< values of all variables
  std::vector<double> d;  ///< reduced costs (0 for basic variables)

  BasisFactorization factor;
  int updates_since_refactor = 0;
  /// The factorization represents the current basis (false after load/setBasis): a warm start
  /// after bound or cost changes reuses it instead of refactorizing.
  bool factor_valid = false;
  /// Dual edge weights per basis position (steepest edge or Devex); kept across warm starts
  /// (empty: unknown).
  std::vector<double> dual_weights;
  /// The pricing the weights belong to (the dual simplex starts afresh on a change).
  DualPricing dual_weights_pricing = DualPricing::SteepestEdge;

  // ---- basis set-up ---------------------------------------------------------------------
  /// The slack basis: every logical basic, structurals at a finite bound (or 0 if free).
  void setSlackBasis();
  /// A basis given by statuses (sizes n and m); repaired to have exactly m basic variables.
  /// Its dual edge weights are taken when it lists exactly m basic variables and m weights,
  /// all positive and finite.
  void setBasis(const Basis& basis);
  /// The statuses; with `with_weights` also the dual steepest edge weights, when current.
  Basis exportBasis(bool with_weights = false) const;

  /// Time for a fresh factorization: the update count reached `interval`, the updates have
  /// cost the solves more than a factorization costs (BasisFactorization::refactorizationPays,
  /// when `on_work`), or the updates stored grew past `eta_ratio` times the size of the LU
  /// factors.
  bool refactorDue(int interval, double eta_ratio, bool on_work = true) const {
    return updates_since_refactor >= interval || (on_work && factor.refactorizationPays()) ||
           (updates_since_refactor > 0 &&
            factor.etaNonzeros() > eta_ratio * (factor.factorNonzeros() + m));
  }
  /// Factorizes B afresh; a singular basis has its dependent columns swapped for logicals.
  /// Returns the number of swaps.
  int refactorize();

  // ---- values ---------------------------------------------------------------------------
  /// Puts every nonbasic variable at the value of its bound (`at`); a superbasic one keeps the
  /// value 0 when `keep_superbasic` and 0 is still inside its bounds, else goes to a bound.
  void placeNonbasicAtBounds(bool keep_superbasic = false);
  /// Nonbasic at 0 strictly inside finite or infinite bounds that are not both infinite.
  bool isSuperbasic(int v) const { return position[v] < 0 && at[v] == NonbasicAt::Zero && !isFree(v); }
  /// Chooses the bound of each boxed nonbasic variable that makes its reduced cost dual feasible.
  void flipBoxedToDualFeasible(double tol);
  /// x_B = -B^{-1} N x_N.
  void computePrimal();
  /// y = B^{-T} c_B, d = c - [A I]^T y (d_B = 0).
  void computeDuals();
  /// Row duals y (size m) of the current basis for the working costs.
  std::vector<double> rowDuals() const;

  bool isBoxed(int v) const;
  bool isFree(int v) const;
  bool isFixed(int v) const { return lower[v] == upper[v]; }
  double boundValue(int v) const;  ///< value of nonbasic v at its `at` bound

  /// Largest primal infeasibility of the basic variables, and their sum.
  double maxPrimalInfeasibility(double* sum = nullptr) const;
  /// Largest dual infeasibility of the nonbasic variables (boxed ones count as feasible when
  /// `boxed_ok`, since a bound flip repairs them).
  double maxDualInfeasibility(bool boxed_ok) const;
  double dualInfeasibility(int v) const;

  /// Objective c^T x + offset with the given costs.
  double objective(const std::vector<double>& c) const;

  /// Column v of [A I] added to a dense vector: out += scale * a_v.
  void addColumn(int v, double scale, std::vector<double>& out) const;
  /// The same for a scattered vector built by clear() and add() (lp/scattered_vector.hpp).
  void addColumn(int v, double scale, ScatteredVector& out) const;
  /// A cheap test of the factors with their updates (HiGHS' factorSolveError): B x = b for a
  /// known x with at most 50 nonzeros (b formed from the basic columns), solved by FTRAN;
  /// returns max |x - x_solved|.
  double factorSolveError() const;
  /// Entry of row i in the row computation: alpha_v = rho^T a_v for one variable.
  double columnDot(int v, const std::vector<double>& rho) const;

  /// The pivot row of a dual or primal iteration: alpha(v) = rho^T a_v, kept sparse.
  struct PivotRow {
    std::vector<double> value;  ///< size n + m; zero outside `index`
    std::vector<int> index;     ///< variables with a (possibly) nonzero entry
    std::vector<char> mark;     ///< mark[v]: v is in `index`
    void resize(int size);
    void clear();
  };
  /// BTRAN and PRICE for basis position r: rho = B^{-T} e_r (size m) and the pivot row
  /// alpha(v) = rho^T a_v (basic entries are not meaningful), computed row-wise as
  /// sum_i rho_i (row i of A), touching only rows with |rho_i| > zero_tol.
  void pivotRow(int r, std::vector<double>& rho, PivotRow& alpha, double zero_tol) const;
  /// The same with rho as a scattered vector: the hyper-sparse BTRAN of e_r, and PRICE and the
  /// logicals' entries over the listed rows of rho only.
  void pivotRow(int r, ScatteredVector& rho, PivotRow& alpha, double zero_tol) const;
  /// BTRAN and PRICE of any scattered right-hand side: rhs := B^{-T} rhs and
  /// alpha(v) = rhs^T a_v, as pivotRow does for e_r.
  void priceVector(ScatteredVector& rhs, PivotRow& alpha, double zero_tol) const;

 private:
  /// PRICE: alpha = rho^T [A I] over the nonbasic variables, given the rows `rows` that hold
  /// every entry of rho (row-wise over them when few, column-wise otherwise).
  void priceRow(const std::vector<double>& rho, const std::vector<int>& rows, PivotRow& alpha,
                double zero_tol) const;
};

}  // namespace discern::lp
