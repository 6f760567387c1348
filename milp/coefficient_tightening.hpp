#pragma once
/// \file coefficient_tightening.hpp
/// Coefficient tightening (Savelsbergh 1994, "Preprocessing and probing techniques for MIP";
/// Achterberg 2007, Sec. 10.1) on rows with one finite side, read as  sum_j a_j x_j <= b
/// (a >= row is negated). With maxact = sum_j max(a_j l_j, a_j u_j) finite, for a binary x_j:
///   a_j > 0 and d = b - (maxact - a_j) > 0  (the row is redundant when x_j = 0):
///       a_j <- a_j - d,  b <- b - d;
///   a_j < 0 and d = b - (maxact + a_j) > 0  (the row is redundant when x_j = 1):
///       a_j <- a_j + d.
/// Both keep every point with x_j in {0, 1} feasible or infeasible as before, and shrink the LP
/// relaxation. The result is a new model with the same columns, rows and sets; the original
/// model stays the one every incumbent is checked against.
#include "core/model.hpp"

namespace discern::milp {

/// Returns the tightened copy; `changed` counts modified coefficients.
core::Model tightenCoefficients(const core::Model& model, int& changed);

}  // namespace discern::milp
