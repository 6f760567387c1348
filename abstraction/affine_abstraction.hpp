#pragma once
/// \file affine_abstraction.hpp
/// One pair of affine bounds and the LP of Lemma 1 that finds it.
///
/// Lemma 1, problem (4) with (17), inf-norm abstraction error: over variables E_up, F_up, E_lo,
/// F_lo, theta,
///     min theta
///     s.t. E_up q + F_up >= f_up_D(q),  E_lo q + F_lo <= f_lo_D(q)       q in the new points (17a)
///          E_up v + F_up >= E_up' v + F_up',  E_lo v + F_lo <= E_lo' v + F_lo'   v in V_{k-1} (17b)
///          (E_up - E_lo) v + F_up - F_lo <= theta                        v in Ver(Conv(C'_k)) (17c)
/// (E', F': the planes of the previous increment). The 1-norm variant replaces the objective by
/// the mean gap (E_up - E_lo) q + F_up - F_lo over the constrained points (footnote 1: a
/// linear program as well).
///
/// The LP engine meets constraints up to its feasibility tolerance; `repairPlanes` then shifts
/// F_up up and F_lo down by the largest violation at the given points, so the guarantee holds
/// exactly (in floating point) at every grid point, not just up to 1e-7.
#include <optional>
#include <vector>

#include "core/status.hpp"
#include "lp/lp_options.hpp"

namespace discern::abstraction {

/// f_lo(q) = E_lo q + F_lo,  f_up(q) = E_up q + F_up.
struct AffinePair {
  std::vector<double> E_lo, E_up;
  double F_lo = 0.0, F_up = 0.0;

  int dim() const { return static_cast<int>(E_up.size()); }
  double lower(const double* q) const;
  double upper(const double* q) const;
  double gap(const double* q) const { return upper(q) - lower(q); }
};

enum class ErrorNorm { Inf, One };

struct LemmaOneProblem {
  int dim = 0;
  std::vector<double> points;  ///< row-major: the new sample points of (17a)
  std::vector<double> f_up, f_lo;  ///< f_up_D, f_lo_D at those points
  std::optional<AffinePair> previous;  ///< F_{k-1} (absent at k = 1)
  std::vector<double> previous_vertices;  ///< V_{k-1}, row-major (17b)
  std::vector<double> hull_vertices;  ///< Ver(Conv(C'_k)), row-major (17c)
  ErrorNorm error = ErrorNorm::Inf;
};

struct LemmaOneSolution {
  core::Status status = core::Status::NotSolved;
  AffinePair planes;
  double theta = 0.0;  ///< the LP's theta (inf-norm) or the largest gap at the hull vertices
  long iterations = 0;
};

/// Builds the LP as a core::Model and solves it with lp::Solver.
LemmaOneSolution solveLemmaOne(const LemmaOneProblem& problem, const lp::Options& options = {});

/// Shifts F_up up / F_lo down until upper >= f_up and lower <= f_lo at every given point (exact
/// in floating point). Returns the largest shift applied.
double repairPlanes(AffinePair& planes, const std::vector<double>& points, const std::vector<double>& f_up,
                    const std::vector<double>& f_lo);

/// Prop. 2: sigma = sqrt(n / (2(n+1))) * L_2 * delta for a mesh element of diameter delta, with a
/// 2-norm Lipschitz constant L_2 (docs/paper-reading.md, Prop. 2). `BoxCentre` is the bound
/// L_2 * delta / 2 that holds for a box cell (q = sum lambda_v v over the corners:
/// f(q) - sum lambda_v f(v) <= L_2 sum lambda_v ||q - v|| <= L_2 (sum lambda_v ||q - v||^2)^(1/2)
/// <= L_2 max_v ||v - c|| = L_2 delta/2, c the centre): smaller for n >= 2.
enum class SigmaRule { Proposition2, BoxCentre };
double sigmaBound(SigmaRule rule, int n, double lipschitz_2norm, double diameter);

}  // namespace discern::abstraction
