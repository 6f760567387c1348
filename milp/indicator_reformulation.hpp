#pragma once
/// \file indicator_reformulation.hpp
/// Indicator constraints  z = v  =>  lo <= a x <= up  (core::IndicatorConstraint) as the
/// branch-and-bound sees them: a model without indicators, the original columns first.
///
/// Native form (default; Belotti et al. 2016, "Handling indicator constraints"; the SOS-1 form
/// of CPLEX/SCIP): one slack column s per indicator and the row
///     lo <= a x - s <= up,      s in [0, inf) if lo = -inf,  (-inf, 0] if up = +inf,  free else,
/// with the SOS-1 set {s, l}, where the literal l is z (v = 1) or a new binary w = 1 - z
/// (v = 0, row z + w = 1, shared by all indicators of z). l = 1 forces s = 0: the row holds;
/// l = 0 leaves s free: the row is void. No bound on x is needed. Propagation then carries the
/// implications both ways: l fixed to 1 fixes s to 0 and tightens x through the row; a row that
/// cannot hold with s = 0 (activity bounds) moves s off zero, which fixes l to 0 (SOS fixing).
///
/// Big-M form (optional, only where finite column bounds give M): with the "inactiveness"
/// d = 1 - z (v = 1) or d = z (v = 0) and the activity bounds minact <= a x <= maxact,
///     a x <= up + (maxact - up) d,      a x >= lo - (lo - minact) d.
/// An indicator whose M is infinite or above max_big_m keeps the native form.
#include "core/model.hpp"

namespace discern::milp {

struct IndicatorReformulation {
  core::Model model;      ///< without indicators; columns 0..original_columns-1 are the original
  int original_columns = 0;
  int native = 0;         ///< indicators written as SOS-1 pairs with a slack
  int big_m = 0;          ///< indicators written with big-M rows
};

IndicatorReformulation reformulateIndicators(const core::Model& model, bool use_big_m,
                                             double max_big_m);

}  // namespace discern::milp
