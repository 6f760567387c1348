#pragma once
/// \file lp_result.hpp
/// What an LP solve returns: status, primal and dual values, basis, certificates.
///
/// Sign conventions (in the model's own objective sense): the duals satisfy
///     c = A^T y + d          (y: row duals, d: reduced costs)
/// For minimisation at an optimum, d_j >= 0 where x_j is at its lower bound, d_j <= 0 at its
/// upper bound, d_j = 0 where x_j lies strictly between; y_i >= 0 where row i is at its lower
/// activity bound, y_i <= 0 at its upper bound. For maximisation every sign flips.
#include <cstdint>
#include <vector>

#include "core/status.hpp"

namespace discern::lp {

/// Status of a variable (a column, or the logical of a row) in a simplex basis.
enum class BasisStatus : std::int8_t {
  Basic,
  AtLower,  ///< nonbasic at its lower bound (for a row: activity at its lower bound)
  AtUpper,  ///< nonbasic at its upper bound
  Free,     ///< nonbasic free variable at zero
};

struct Basis {
  std::vector<BasisStatus> columns;
  std::vector<BasisStatus> rows;
  /// The dual steepest edge weights ||e_r^T B^{-1}||^2 the solver held for this basis (of its
  /// scaled LP), one per basic variable in increasing variable order (columns, then rows), or
  /// empty. They depend on the basis alone, not on the bounds, so a warm start from this basis
  /// (a branch-and-bound child, a strong-branching LP) prices with them instead of restarting
  /// from unit weights. A set of another size, or with a weight that is not a positive finite
  /// number, is ignored; weights from another LP only make a worse start for the pricing.
  std::vector<double> dual_edge_weights;
  bool empty() const { return columns.empty() && rows.empty(); }
};

struct Result {
  core::Status status = core::Status::NotSolved;
  double objective = 0.0;           ///< c^T x + c0 in the model's sense
  std::vector<double> x;            ///< column values
  std::vector<double> row_activity; ///< A x
  std::vector<double> row_dual;     ///< y
  std::vector<double> reduced_cost; ///< d = c - A^T y
  Basis basis;

  /// For Infeasible: row multipliers y proving infeasibility (Farkas): with z = A^T y,
  ///   sum_i (y_i > 0 ? y_i * row_lower_i : y_i * row_upper_i)
  ///     > sum_j max(z_j * col_lower_j, z_j * col_upper_j),
  /// which no x within its bounds can meet, since y^T (A x) = z^T x.
  std::vector<double> farkas_row;
  /// For Unbounded (with a primal feasible x) and DualInfeasible: a direction r with c^T r < 0
  /// (min; > 0 for max) along which every feasible x stays feasible, x + t r for all t >= 0:
  ///   r_j > 0 only if col_upper_j = +inf,   r_j < 0 only if col_lower_j = -inf,
  ///   (A r)_i > 0 only if row_upper_i = +inf,   (A r)_i < 0 only if row_lower_i = -inf
  /// (r in the recession cone of the column bounds, A r in that of the row bounds).
  /// lp/certificate_checker.hpp checks both certificates.
  std::vector<double> primal_ray;

  std::int64_t iterations = 0;
  double seconds = 0.0;
};

}  // namespace discern::lp
