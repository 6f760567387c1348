#pragma once
/// \file scaling.hpp
/// Row and column scaling of an LpProblem: A' = R A C with R, C positive diagonal matrices whose
/// entries are powers of 2 (so scaling and unscaling are exact in binary floating point).
///
/// The scaled problem, in the variables x' = C^{-1} x, is
///     min (C c)^T x' + offset   s.t.  R rl <= (R A C) x' <= R ru,   l / C <= x' <= u / C.
/// Infinite bounds stay infinite (the factors are positive and finite).
/// Its duals y', d' (c' = A'^T y' + d') give the original's through
///     C c = C A^T R y' + d'   =>   c = A^T (R y') + d' / C,   so  y = R y',  d = d' / C.
///
/// \code
///   discern::lp::Scaling s = discern::lp::Scaling::compute(problem);
///   discern::lp::LpProblem scaled = problem;
///   s.apply(scaled);
///   // ... solve `scaled`, then
///   std::vector<double> x = s.unscalePrimal(x_scaled);
///   std::vector<double> y = s.unscaleRowDual(y_scaled);
/// \endcode
#include <vector>

#include "lp/lp_problem.hpp"

namespace discern::lp {

struct Scaling {
  std::vector<double> row;  ///< R: one factor per row
  std::vector<double> col;  ///< C: one factor per column

  /// Geometric-mean scaling (Curtis & Reid 1972 in the simplified form of Tomlin 1975):
  /// `passes` rounds, each first setting r_i = 1 / sqrt(min_j |a_ij c_j| * max_j |a_ij c_j|)
  /// for every row, then c_j = 1 / sqrt(min_i |r_i a_ij| * max_i |r_i a_ij|) for every column;
  /// then the row factors are rounded to the nearest power of 2, the columns equilibrated with
  /// them (c_j such that max_i |r_i a_ij c_j| = 1) and rounded too. Empty lines get factor 1.
  static Scaling compute(const LpProblem& problem, int passes = 4);

  /// The identity scaling (all factors 1) for a problem of this size.
  static Scaling identity(int rows, int cols);

  /// Scales the problem in place (see the file comment for the formulas).
  void apply(LpProblem& problem) const;

  // ---- from the scaled problem back to the original (all exact: factors are powers of 2) ----
  std::vector<double> unscalePrimal(const std::vector<double>& x_scaled) const;         ///< x = C x'
  std::vector<double> unscaleRowActivity(const std::vector<double>& act_scaled) const;  ///< Ax = (A'x')/R
  std::vector<double> unscaleRowDual(const std::vector<double>& y_scaled) const;        ///< y = R y'
  std::vector<double> unscaleReducedCost(const std::vector<double>& d_scaled) const;    ///< d = d'/C
  /// A Farkas row vector of the scaled problem is one of the original after y = R y': the
  /// bound sums are invariant, since y^T A = y'^T R A = (y'^T A') C^{-1} and x = C x'.
  std::vector<double> unscaleFarkasRow(const std::vector<double>& y_scaled) const;
  /// A primal ray r' of the scaled problem gives r = C r' (c^T r = c'^T r', A r = R^{-1} A' r').
  std::vector<double> unscalePrimalRay(const std::vector<double>& ray_scaled) const;
};

}  // namespace discern::lp
