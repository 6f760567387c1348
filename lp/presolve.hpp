#pragma once
/// \file presolve.hpp
/// LP presolve: removes rows and columns whose values follow from simple rules, and postsolve:
/// turns an optimal solution and basis of the reduced LP into one of the original.
///
/// Reductions (Andersen & Andersen 1995, "Presolving in linear programming"; Gondzio 1997,
/// "Presolve analysis of linear programs prior to applying an interior point method"; the
/// reductions of HiGHS' presolve), each in a function of its own, applied again and again
/// until none applies:
///   - empty row     0 in [rl, ru]: drop it (else the LP is infeasible);
///   - free row      rl = -inf, ru = +inf: drop it;
///   - singleton row rl <= a_ik x_k <= ru: tighten x_k's bounds, drop the row;
///   - forcing row   the row's least activity L (from the column bounds) is ru (or its largest
///                   U is rl): every column of the row is fixed at the bound that gives L (U),
///                   the row goes (sect. 3.2); L > ru or U < rl: infeasible;
///   - redundant row [L, U] inside [rl, ru]: the row can never bind, it goes; a side that can
///                   never bind (L >= rl, or U <= ru) becomes infinite;
///   - doubleton equation a_ij x_j + a_ik x_k = b: x_j = (b - a_ik x_k) / a_ij goes into the
///                   other rows of x_j (with |a_ij| >= |a_ik|, so no entry grows), x_j's
///                   bounds become bounds of x_k, the row and x_j go;
///   - free column substitution  x_j implied free by an equality row i (its bounds follow from
///                   the row and the other columns' bounds): x_j = (b - sum a_ik x_k) / a_ij
///                   goes into x_j's other rows when that adds no entries on balance;
///   - fixed column  l_j = u_j: substitute x_j into the rows' bounds and the offset;
///   - empty column  x_j at the bound its cost prefers (unbounded if that bound is infinite);
///   - free column singleton  x_j free (or with bounds the row implies), only in row i: x_j and
///                   row i go, the row's activity is set to the bound that c_j / a_ij prefers and
///                   the row's other costs shift by it (sect. 3.4);
///   - dominated column  the reduced cost d_j = c_j - a_j^T y has one sign for every dual
///                   feasible y: with the bounds on y that the row sides give (a row without a
///                   lower bound has y_i <= 0, without an upper bound y_i >= 0) and those the
///                   column singletons give (d_k >= 0 for a column without an upper bound),
///                   d_j > 0 fixes x_j at its lower bound, d_j < 0 at its upper bound
///                   (sect. 3.3; an infinite bound there: unbounded or infeasible);
///   - weakly dominated column (dual fixing)  c_j >= 0 and every entry of x_j in a row without
///                   the matching bound (a_ij > 0 only where rl = -inf, a_ij < 0 only where
///                   ru = +inf): lowering x_j never violates a row, x_j goes to its lower bound
///                   (and the mirror case to its upper bound);
///   - parallel rows  a_k = lambda a_i over the present columns: row k's bounds divided by
///                   lambda join row i's, row k goes (sect. 3.5; found by hashing as Bixby &
///                   Wagner 1987).
/// The postsolve rule of each is in lp/postsolve_stack.hpp.
///
/// Used on cold solves only. Infeasible / Unbounded answers of presolve itself are not
/// certified: the caller solves the original again without presolve to get a certificate. A
/// Farkas row of the reduced LP maps back to the original (postsolveFarkas).
///
/// \code
///   discern::lp::Presolve pre;
///   if (pre.run(problem, 1e-9) == discern::lp::Presolve::Outcome::Reduced) {
///     const discern::lp::LpProblem& small = pre.reduced();
///     discern::lp::Presolve::Solution s = ...;   // optimal x, y, d, basis of `small`
///     discern::lp::Presolve::Solution full = pre.postsolve(s);
///   }
/// \endcode
#include <vector>

#include "lp/lp_problem.hpp"
#include "lp/postsolve_stack.hpp"
#include "lp/solve_budget.hpp"

namespace discern::lp {

class Presolve {
 public:
  /// Stopped: the budget's time limit or interrupt flag (checked between passes).
  enum class Outcome { Reduced, Infeasible, Unbounded, Stopped };
  using Solution = LpSolution;

  /// How many reductions of each kind the last run() made.
  struct Statistics {
    int empty_rows = 0;
    int free_rows = 0;
    int singleton_rows = 0;
    int forcing_rows = 0;
    int redundant_rows = 0;
    int doubleton_equations = 0;
    int free_column_substitutions = 0;
    int fixed_columns = 0;
    int empty_columns = 0;
    int free_column_singletons = 0;
    int implied_free_column_singletons = 0;
    int dominated_columns = 0;
    int weakly_dominated_columns = 0;
    int parallel_rows = 0;
  };

  /// Reduces `original` (copied). The reduced costs may differ from the original ones (free
  /// column singletons move a row's price onto its other columns, doubleton equations a
  /// column's cost onto the other column). `tol`: how far bounds may cross (l > u, 0 outside an
  /// empty row's bounds) before the LP is declared infeasible, how close a row's extreme
  /// activity must come to its bound to force it, and how small a cost or reduced cost counts
  /// as 0. "Reduced" is also returned when nothing could be removed. `budget` (or null) is
  /// checked between passes.
  Outcome run(const LpProblem& original, double tol, const SolveBudget* budget = nullptr);

  const LpProblem& reduced() const { return reduced_; }
  /// Reduced row r is original row rowMap()[r]; reduced column j is original column colMap()[j].
  const std::vector<int>& rowMap() const { return row_map_; }
  const std::vector<int>& colMap() const { return col_map_; }
  const Statistics& statistics() const { return stats_; }

  /// A solution of the reduced LP (x, y, d and basis sized for it; row_activity is not read)
  /// -> one of the original: x, row_activity = A x, y, d = c - A^T y, and a basis with m basic
  /// variables. Optimal and basic in, optimal and basic out.
  Solution postsolve(const Solution& reduced_solution) const;
  /// A Farkas row of the reduced LP (lp/farkas_check.hpp) -> one of the original, by
  /// PostsolveStack::undoFarkas. Not guaranteed to prove anything (the caller tests it).
  std::vector<double> postsolveFarkas(const std::vector<double>& reduced_farkas_row) const;

 private:
  LpProblem original_;
  LpProblem reduced_;
  std::vector<int> row_map_, col_map_;
  PostsolveStack stack_;
  Statistics stats_;
};

}  // namespace discern::lp
