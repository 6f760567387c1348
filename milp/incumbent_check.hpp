#pragma once
/// \file incumbent_check.hpp
/// The check every point passes before it becomes the incumbent: it is evaluated against the
/// ORIGINAL core::Model (not the node LP), with explicit tolerances:
///   bounds        max(l_j - x_j, x_j - u_j, 0) / (1 + |violated bound|)   <= feasibility
///   rows          max(rl_i - a_i, a_i - ru_i, 0) / (1 + |violated bound|) <= feasibility,
///                 a = A x recomputed here
///   integrality   |x_j - round(x_j)| <= integrality, j integer
///   SOS-1         at most one member with |x_j| > sos_zero
///   SOS-2         at most two such members, adjacent in the order of the weights
///   indicators    where |z - active value| <= integrality, the row as above.
#include <span>
#include <string>
#include <vector>

#include "core/model.hpp"

namespace discern::milp {

struct IncumbentTolerances {
  double feasibility = 1e-6;
  double integrality = 1e-6;
  double sos_zero = 1e-9;
};

struct IncumbentCheck {
  bool ok = true;
  double max_bound_violation = 0.0;
  double max_row_violation = 0.0;
  double max_integrality_violation = 0.0;
  int worst_column = -1;   ///< worst bound / integrality offender
  int worst_row = -1;
  int violated_sos = -1;   ///< first violated SOS set, or -1
  double max_indicator_violation = 0.0;  ///< relative, over the active indicators
  int violated_indicator = -1;  ///< first violated indicator constraint, or -1
  std::string message;     ///< empty when ok
};

/// Checks x against every constraint of the model.
IncumbentCheck checkIncumbent(const core::Model& model, std::span<const double> x,
                              const IncumbentTolerances& tol = {});

/// Members of SOS set `s` in the order of increasing weight.
std::vector<int> sosOrder(const core::SosSet& s);

/// True if the values x (indexed by column) satisfy the SOS set (members in weight order).
bool sosSatisfied(core::SosType type, std::span<const int> ordered_columns,
                  std::span<const double> x, double zero_tol);

/// A copy of x with integer columns rounded to the nearest integer and tiny SOS members set
/// to zero: the exact point reported (then checked again).
std::vector<double> polishPoint(const core::Model& model, std::span<const double> x,
                                double sos_zero);

}  // namespace discern::milp
