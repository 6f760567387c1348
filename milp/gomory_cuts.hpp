#pragma once
/// \file gomory_cuts.hpp
/// Gomory mixed-integer (GMI) cuts from the optimal simplex tableau (Gomory 1960; Balas,
/// Ceria, Cornuejols & Natraj 1996, "Gomory cuts revisited"). With the LP rows written as
/// A x - s = 0 (s: row activities, rl <= s <= ru) and the optimal basis B (columns of A for
/// basic columns, -e_i for basic activities), the tableau row of a basic integer column x_k is
///     u^T (A x - s) = 0,   u^T = e_r^T B^{-1}   (B^T u = e_r, r the position of x_k in B),
/// i.e. the aggregation of the LP rows with multipliers u (mir_cuts.hpp), in which x_k has
/// coefficient 1 and every other basic variable 0. For a fractional x*_k the MIR inequality of
/// this row, with every nonbasic variable moved to the bound it sits at, is the GMI cut, and it
/// cuts x* off. B is factorized once per round (Eigen's sparse LU); u only steers which
/// aggregation is taken, so an inexact u can never make the cut invalid.
#include <vector>

#include "lp/lp_result.hpp"
#include "milp/cut_rows.hpp"
#include "milp/mir_cuts.hpp"

namespace discern::milp {

/// Appends GMI cuts for at most `max_rows` fractional basic integer columns (those closest to
/// 1/2 first). `basis` is the LP basis over all rows of `rows` (model rows and cuts).
void separateGomory(const CutRows& rows, const lp::Basis& basis, const MirPoint& point,
                    double integrality_tol, int max_rows, const MirOptions& options,
                    std::vector<Cut>& out);

}  // namespace discern::milp
