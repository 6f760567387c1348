#pragma once
/// \file point_check.hpp
/// An independent check of a MILP answer against the original `core::Model`. It shares no code
/// with the branch and bound (in particular not with incumbent_check.hpp, the check the search
/// itself applies), so that `discern solve --verify` and the tests judge the solver from the
/// outside. For a point x it checks every constraint type of the model:
///
///   column bounds   max(l_j - x_j, x_j - u_j, 0) / (1 + |violated bound|)   <= feasibility
///   rows            max(rl_i - a_i, a_i - ru_i, 0) / (1 + |violated bound|) <= feasibility,
///                   a = A x recomputed here from the matrix
///   integrality     |x_j - round(x_j)| <= integrality for every integer column j
///   SOS-1           at most one member with |x_j| > sos_zero
///   SOS-2           at most two such members, and two only if adjacent in the order of the
///                   weights (Beale and Tomlin 1970)
///   indicators      z = v  =>  lower <= a^T x <= upper: where the binary z rounds to the active
///                   value v, the row is checked as a row above; otherwise it is not imposed
///   objective       |c^T x + c0 - reported| <= objective * max(1, |c^T x + c0|)
///   bound           a dual bound may not be better than the point's objective: for a
///                   minimisation bound - obj <= objective * max(1, |obj|) (maximisation mirrored)
///
/// \code
///   const milp::Result r = milp::solve(model, options);
///   const milp::PointCheckReport check =
///       milp::checkPoint(model, r.x, r.objective, r.bound);   // NaN: that check is skipped
///   if (!check.ok) std::puts(check.summary().c_str());        // names column/row/set/indicator
/// \endcode
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "core/model.hpp"

namespace discern::milp {

/// Every tolerance of the point check. Bound, row and indicator violations are relative:
/// violation / (1 + |violated bound|); the objective tolerance is relative to max(1, |obj|).
struct PointCheckTolerances {
  double feasibility = 1e-6;
  double integrality = 1e-6;
  double sos_zero = 1e-9;  ///< |x_j| above this counts as a nonzero SOS member
  double objective = 1e-6;
};

struct PointCheckReport {
  bool ok = true;  ///< every check passed
  double max_bound_violation = 0, max_row_violation = 0, max_integrality_violation = 0,
         max_indicator_violation = 0;
  double objective = 0;  ///< c^T x + c0 recomputed
  std::vector<std::string> failures;  ///< one readable line per failure, naming column/row/set/indicator

  // ---- what was checked (for the summary) ------------------------------------------------
  int sos_sets = 0;           ///< SOS sets of the model
  int indicators = 0;         ///< indicator constraints of the model
  int active_indicators = 0;  ///< of those, the ones whose binary takes the active value

  /// "point checked on the original model: ..." when ok, else the first failure (and the count
  /// of the others).
  std::string summary() const;
};

/// x against every constraint of the model. reported_objective / reported_bound: NaN = not
/// checked. A point of the wrong length or with a non-finite entry fails.
PointCheckReport checkPoint(const core::Model& model, std::span<const double> x,
                            double reported_objective = std::numeric_limits<double>::quiet_NaN(),
                            double reported_bound = std::numeric_limits<double>::quiet_NaN(),
                            const PointCheckTolerances& tol = {});

}  // namespace discern::milp
