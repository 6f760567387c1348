#pragma once
/// \file farkas_test.hpp
/// The solver's own test of an infeasibility certificate before it reports "infeasible".
///
/// A Farkas row vector y proves that no x with l <= x <= u meets rl <= A x <= ru when
///     lower(y) = sum_i (y_i > 0 ? y_i rl_i : y_i ru_i)  >  upper(z) = sum_j max(z_j l_j, z_j u_j),
/// z = A^T y (Farkas' lemma for bounded rows and columns; the convention of lp_result.hpp).
/// The dual simplex derives y from one row of B^{-1} when its ratio test finds no entering
/// column. That conclusion rests on tolerances (pivots below pivot_tol are not candidates), so
/// on a badly scaled LP it can be wrong; the margin below, computed on the unscaled LP, catches
/// that before a wrong "infeasible" leaves the solver (the MILP engine prunes on it).
#include <vector>

#include "lp/lp_problem.hpp"

namespace discern::lp {

/// (lower(y) - upper(A^T y)) / (1 + S) with y scaled to ||y||_inf = 1 and S the sum of the
/// magnitudes of all terms; -inf when y is zero or puts weight on an infinite bound (entries of
/// y or z below `zero_tol` relative to their terms are taken as zero there). A certificate is
/// accepted when the margin exceeds a small positive tolerance (the checker's 1e-9).
double farkasMargin(const LpProblem& problem, const std::vector<double>& y, double zero_tol = 1e-9);

}  // namespace discern::lp
