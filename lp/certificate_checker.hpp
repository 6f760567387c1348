#pragma once
/// \file certificate_checker.hpp
/// An independent checker of LP results: it re-derives every claim of an `lp::Result` from the
/// ORIGINAL `core::Model` (min or max, ranged / free / equality rows, infinite bounds, objective
/// constant), trusting nothing the solver computed except the certificate vectors themselves.
/// It shares no code with the simplex (it includes only core/* and lp/lp_result.hpp).
///
/// \code
///   using namespace discern;
///   lp::Result r = lp::solve(model);
///   lp::CheckReport rep = lp::checkResult(model, r);      // default CheckTolerances
///   if (!rep.ok) std::cerr << rep.summary() << '\n';      // names each failed check, by how much
///   if (rep.failed(lp::Check::DualityGap)) { ... }        // ask for one check
///   REQUIRE(rep.ok);                                      // how the LP tests use it
/// \endcode
///
/// What is checked, by status (sign conventions of lp_result.hpp; sigma = +1 for min, -1 max):
///
/// * Optimal.  With x = r.x, y = r.row_dual, recomputed a = A x and d = c - A^T y:
///   - primal feasibility: l <= x <= u and rl <= a <= ru;
///   - dual feasibility (min form, i.e. for sigma*y and sigma*d):
///       y_i > 0 needs rl_i finite, y_i < 0 needs ru_i finite,
///       d_j > 0 needs l_j finite,  d_j < 0 needs u_j finite;
///   - weak duality: the dual objective
///       D = sum_i (y_i > 0 ? y_i rl_i : y_i ru_i) + sum_j (d_j > 0 ? d_j l_j : d_j u_j) + c0
///     (the signs tested on sigma*y, sigma*d) satisfies D <= P = c^T x + c0 (min; >= for max)
///     for any primal feasible x, because  P - D = sum_i [y_i a_i - y_i b_i] + sum_j [d_j x_j -
///     d_j bnd_j]  is a sum of complementarity terms, each >= 0 (min form).  So P == D proves
///     optimality, and the relative gap |P - D| / (1 + |P|) measures the complementary slackness;
///   - the reported objective equals c^T x + c0;
///   - if given, r.row_activity equals A x and r.reduced_cost equals c - A^T y.
/// * Infeasible.  Farkas: with y = r.farkas_row (scaled to ||y||_inf = 1) and z = A^T y,
///     for every x with l <= x <= u and rl <= A x <= ru:
///       lower(y) := sum_i (y_i > 0 ? y_i rl_i : y_i ru_i) <= y^T A x = z^T x
///                 <= sum_j max(z_j l_j, z_j u_j) =: upper(z),
///   so lower(y) > upper(z) proves that no such x exists. Needs lower(y) and upper(z) finite.
/// * Unbounded.  r.x primal feasible, and the ray r = r.primal_ray (scaled to ||r||_inf = 1) a
///   recession direction: x + t r stays feasible for all t >= 0 iff
///       r_j > 0 => u_j = +inf,   r_j < 0 => l_j = -inf,
///       (A r)_i > 0 => ru_i = +inf,   (A r)_i < 0 => rl_i = -inf,
///   and improving: c^T r < 0 (min; > 0 for max); then c^T (x + t r) is unbounded.
/// * DualInfeasible.  Only the ray (recession direction, improving); no x needed.
/// * Feasible.  r.x primal feasible and r.objective = c^T x + c0.
/// * Any other status (limits, not solved, numerical trouble): no claim, nothing to check, ok.
///
/// Integrality and SOS sets are not checked: this is an LP checker (pass the LP relaxation).
///
/// Measures (all relative, so that large data are not failed for their rounding error and the
/// units of the objective do not matter; each is compared with the tolerance in brackets):
///   - bound violation of x_j or of a_i:  max(lower - v, v - upper, 0) / (1 + |violated bound|)
///     [primal];
///   - wrong-signed reduced cost d_j:  |d_j| / (1 + max(|c_j|, max_i |A_ij y_i|))   [dual]
///     (the denominator is the size of the terms cancelling in c_j - sum_i A_ij y_i);
///   - wrong-signed row dual y_i:  |y_i| * max_j |A_ij| / (1 + ||c||_inf)   [dual]
///     (the change in d that setting y_i = 0 would cause, relative to the cost scale);
///   - duality gap: |P - D| / (1 + |P|)   [gap];  objective: |obj - P| / (1 + |P|)  [objective];
///   - reported vs recomputed A x or d: difference / (1 + sum of the magnitudes of the terms)
///     [consistency];
///   - Farkas: entries with |y_i| <= dual (after scaling) on a row whose needed bound is infinite
///     are set to zero (any y may be tested, so this is exact); an entry |z_j| <= dual * sum_i
///     |A_ij y_i| (rounding level) on an infinite needed bound is treated as zero (reported as
///     `farkas_dropped`), on a finite bound it is simply counted in upper(z). The margin
///     lower(y) - upper(z) must exceed farkas_margin * (1 + S), S = sum_i |y_i b_i| +
///     sum_j (sum_i |A_ij y_i|) |bnd_j| (a bound on the size of the rounding error);
///   - ray: components (after scaling) |r_j| and |(A r)_i| / (1 + max_j |A_ij r_j|) are compared
///     with [primal]; the improvement must satisfy sigma c^T r < -dual * sum_j |c_j r_j|.
#include <string>
#include <string_view>
#include <vector>

#include "core/model.hpp"
#include "lp/lp_result.hpp"

namespace discern::lp {

/// Tolerances of the checker; every one is relative (see the file comment for the measures).
struct CheckTolerances {
  double primal = 1e-6;         ///< bound violations of x, A x; ray components
  double dual = 1e-6;           ///< wrong-signed duals; zero level of Farkas entries; ray descent
  double gap = 1e-7;            ///< |P - D| / (1 + |P|)
  double objective = 1e-7;      ///< |reported objective - (c^T x + c0)| / (1 + |c^T x + c0|)
  double consistency = 1e-7;    ///< reported row_activity / reduced_cost vs recomputed
  double farkas_margin = 1e-9;  ///< lower(y) - upper(z) > farkas_margin * (1 + S)
};

/// The individual checks; each failure names one of them.
enum class Check {
  Sizes,              ///< a vector of the result has the wrong length (or is missing)
  NotFinite,          ///< NaN or infinity in x, y, a certificate, or the objective
  ColumnBound,        ///< l <= x <= u
  RowBound,           ///< rl <= A x <= ru
  RowActivity,        ///< reported row_activity vs recomputed A x
  ReducedCost,        ///< reported reduced_cost vs recomputed c - A^T y
  DualSignRow,        ///< sign of y_i against the finiteness of the row bounds
  DualSignColumn,     ///< sign of d_j against the finiteness of the column bounds
  Objective,          ///< reported objective vs c^T x + c0
  DualityGap,         ///< |P - D| / (1 + |P|)
  FarkasEmpty,        ///< the Farkas vector is zero
  FarkasRowBound,     ///< y_i > 0 on rl_i = -inf, or y_i < 0 on ru_i = +inf
  FarkasColumnBound,  ///< z_j != 0 towards an infinite column bound
  FarkasMargin,       ///< lower(y) - upper(z) not positive enough
  RayEmpty,           ///< the ray is zero
  RayColumnBound,     ///< r leaves a finite column bound
  RayRowBound,        ///< A r leaves a finite row bound
  RayDirection,       ///< c^T r not improving
};

/// Short stable name of a check, e.g. "primal_row_bound"; every failure message starts with it.
std::string_view toString(Check check);

/// One failed check: the worst offender, how much, against which tolerance.
struct Failure {
  Check check;
  double amount = 0.0;     ///< the relative measure that exceeded the tolerance
                           ///< (Sizes: the length found; NotFinite: the value)
  double tolerance = 0.0;  ///< the tolerance it was compared with (Sizes: the length expected)
  int index = -1;          ///< worst row / column, or -1
  int count = 0;           ///< how many rows / columns failed this check
  std::string message;     ///< "<name>: <details>"
};

struct CheckReport {
  bool ok = true;
  core::Status status = core::Status::NotSolved;  ///< the status that was checked
  std::vector<std::string> failures;  ///< one message per failed check (= details[k].message)
  std::vector<Failure> details;       ///< the same failures, structured
  std::vector<std::string> notes;     ///< things worth knowing that are not failures

  // Measures (0 where the status does not call for them).
  double primal_violation = 0.0;  ///< max relative bound violation of x and A x
  double dual_violation = 0.0;    ///< max relative dual sign violation
  double relative_gap = 0.0;      ///< |P - D| / (1 + |P|)
  double objective_error = 0.0;   ///< |reported - P| / (1 + |P|)
  double primal_objective = 0.0;  ///< P = c^T x + c0, recomputed
  double dual_objective = 0.0;    ///< D, recomputed
  double farkas_margin = 0.0;     ///< (lower(y) - upper(z)) / (1 + S), with ||y||_inf = 1
  double farkas_dropped = 0.0;    ///< largest relative |z_j| treated as zero on an infinite bound
  double ray_descent = 0.0;       ///< sigma c^T r / max(sum_j |c_j r_j|, tiny), ||r||_inf = 1

  bool failed(Check check) const;
  /// One line: "optimal: certified (primal viol ..., dual viol ..., gap ...)" or
  /// "optimal: FAILED 2 checks: <message>; <message>".
  std::string summary() const;
};

/// Checks the claim of `result` (by its status) against `model`. Never throws on a bad result;
/// everything wrong goes into the report.
CheckReport checkResult(const core::Model& model, const Result& result,
                        const CheckTolerances& tolerances = {});

}  // namespace discern::lp
