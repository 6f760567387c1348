#pragma once
/// \file mir_cuts.hpp
/// Mixed-integer rounding (MIR) cuts on aggregated rows (Nemhauser & Wolsey 1988, Sec. II.1.7;
/// Marchand & Wolsey 2001, "Aggregation and mixed integer rounding to solve MIPs", the c-MIR
/// separator).
///
/// An aggregation takes multipliers lambda_i of LP rows rl_i <= a_i x <= ru_i. With the row
/// activity written through a slack t_i >= 0 at one finite side,
///     a_i x = ru_i - t_i   (upper side)   or   a_i x = rl_i + t_i   (lower side),
/// the sum of lambda_i (a_i x - s_i) = 0 is the valid base equation
///     sum_j alpha_j x_j + sum_i gamma_i t_i = beta,
///     alpha = sum_i lambda_i a_i,  gamma_i = +lambda_i (upper) / -lambda_i (lower),
///     beta = sum_i lambda_i ru_i (upper) / lambda_i rl_i (lower),
/// for every choice of multipliers (an equality row has t_i = 0). Hence every cut derived below
/// is valid whatever lambda is, exact or not: the LP basis only steers its strength.
///
/// The MIR step (the c-MIR procedure of Marchand & Wolsey, Sec. 3): divide by delta > 0; move
/// every column to a bound, y_j = x_j - l_j or y_j = u_j - x_j >= 0 (integer columns at the
/// bound chosen by the caller, continuous ones at the closest bound); the slacks are y's
/// already (integer when the row and the bound are integral). With f = beta - floor(beta) and
/// f_j = a_j - floor(a_j), the base  sum_I a_j y_j + sum_C c_j y_j <= beta  (y >= 0, y_I
/// integer) gives the MIR inequality
///     sum_I (floor(a_j) + max(0, f_j - f) / (1 - f)) y_j + sum_{C, c_j < 0} c_j / (1 - f) y_j
///         <= floor(beta),
/// which is then written back in the columns x (slacks t_i replaced by ru_i - a_i x or
/// a_i x - rl_i). Tiny coefficients are removed by relaxing the right-hand side over the column
/// bounds, and the right-hand side gets a small safety margin, so that floating-point error
/// cannot make the cut invalid.
#include <optional>
#include <vector>

#include "milp/cut.hpp"
#include "milp/cut_rows.hpp"
#include "milp/milp_options.hpp"

namespace discern::milp {


/// One slack term gamma t of an aggregation: row i through its upper or lower side.
struct SlackTerm {
  int row;
  bool upper_side;
  double gamma;
};

/// sum_j alpha_j x_j + sum gamma t = beta, alpha dense over the columns.
struct Aggregation {
  std::vector<double> alpha;   ///< size n
  std::vector<int> support;    ///< columns where alpha may be nonzero (no repeats)
  std::vector<SlackTerm> slacks;
  double beta = 0.0;

  explicit Aggregation(int n = 0) : alpha(n, 0.0), mark_(n, 0) {}
  /// Adds lambda times row i through the given side (lambda may be any sign). False if that
  /// side is infinite.
  bool addRow(const CutRows& rows, int i, double lambda, bool upper_side);
  void clear();

 private:
  std::vector<char> mark_;
};

/// The point and the local box the cut is separated for.
struct MirPoint {
  const std::vector<double>& x;
  const std::vector<double>& lo;
  const std::vector<double>& up;
};

/// The MIR cut of the aggregation divided by delta; `complement_upper[j]` asks for integer
/// column j at its upper bound. Returns a cut only if it is numerically safe and its efficacy
/// at x exceeds the minimum.
std::optional<Cut> mirCut(const Aggregation& agg, const CutRows& rows, const MirPoint& point,
                          double delta, const std::vector<char>& complement_upper,
                          const MirOptions& options);

/// The c-MIR separator: from each model row with a fractional integer column (at most
/// max_starts), aggregate up to max_aggregations further tight rows to eliminate the continuous
/// column farthest from its bounds; at each stage try the divisors delta among the integer
/// coefficients of columns strictly inside their bounds (then delta/2, /4, /8 of the best);
/// the most efficacious cut of each start is appended.
void separateCmir(const CutRows& rows, const MirPoint& point, double integrality_tol,
                  const MirOptions& options, std::vector<Cut>& out);

}  // namespace discern::milp
