#pragma once
/// \file propagated_rounding.hpp
/// Rounding one integer column at a time with propagation (Fischetti & Salvagnin 2009,
/// "Feasibility pump 2.0"), the step shared by round-and-resolve (round_and_resolve.hpp) and
/// the feasibility pump's rounding (feasibility_pump.hpp):
///   x_j := its nearest integer within the current [lo_j, up_j]; propagate;
///   if a domain becomes empty: undo, and take the integer on the other side of x_j instead;
///   if that empties a domain too: undo, and report that no value propagates.
/// A failed step is undone from a copy of the bounds that is kept equal to them between steps;
/// only the columns a step changed are copied back (or forward), so a step costs its changes.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "milp/domain_propagation.hpp"

namespace discern::milp {

class PropagatedRounding {
 public:
  /// The steps tighten lo and up (held by reference: nothing else may change them between steps).
  PropagatedRounding(DomainPropagator& propagator, std::vector<double>& lo, std::vector<double>& up)
      : propagator_(propagator), lo_(lo), up_(up), lo_kept_(lo), up_kept_(up), seed_(1) {}

  /// Fixes column j as above; the value it took, or nothing (bounds as before) if neither side
  /// of x_j propagates.
  std::optional<double> fix(int j, double xj);

  /// The integer nearest to x_j within [lo, up].
  static double nearest(double xj, double lo, double up) {
    return std::clamp(std::round(xj), std::ceil(lo), std::floor(up));
  }

 private:
  DomainPropagator& propagator_;
  std::vector<double>& lo_;
  std::vector<double>& up_;
  std::vector<double> lo_kept_, up_kept_;
  std::vector<int> changed_, seed_;
};

}  // namespace discern::milp
