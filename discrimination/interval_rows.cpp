#include "discrimination/interval_rows.hpp"

#include <cmath>
#include <limits>

namespace discern::discrimination {

namespace {

/// min over [lo, hi] of a * x.
double minTerm(double a, double lo, double hi) { return a > 0 ? a * lo : a * hi; }
}  // namespace

double minActivity(const Eigen::Ref<const Vector>& a, const Box& box) {
  double s = 0.0;
  for (int k = 0; k < a.size(); ++k)
    if (a[k] != 0.0) s += minTerm(a[k], box.lo[k], box.hi[k]);
  return s;
}

double maxActivity(const Eigen::Ref<const Vector>& a, const Box& box) {
  double s = 0.0;
  for (int k = 0; k < a.size(); ++k)
    if (a[k] != 0.0) s += a[k] > 0 ? a[k] * box.hi[k] : a[k] * box.lo[k];
  return s;
}

// One row a x <= b: with the finite part m_fin of the minimum activity and the number of
// infinite terms n_inf, the residual minimum without term k is m_fin - term_k if n_inf = 0, or
// m_fin if the only infinite term is k's; otherwise nothing can be derived for k.
static bool tightenRow(const Eigen::Ref<const Vector>& a, double b, Box& box, double tol) {
  double finite = 0.0;
  int infinite = 0;
  for (int k = 0; k < a.size(); ++k) {
    if (a[k] == 0.0) continue;
    const double term = minTerm(a[k], box.lo[k], box.hi[k]);
    if (std::isinf(term)) ++infinite; else finite += term;
  }
  const double slack_tol = tol * (1.0 + std::abs(b));
  if (infinite == 0 && finite > b + slack_tol) return false;
  if (infinite > 1) return true;
  for (int k = 0; k < a.size(); ++k) {
    if (a[k] == 0.0) continue;
    const double term = minTerm(a[k], box.lo[k], box.hi[k]);
    double rest;
    if (std::isinf(term)) rest = finite;               // the one infinite term is k's
    else if (infinite == 0) rest = finite - term;
    else continue;                                     // another term is infinite
    // Relaxed outward by tol (relative) so that rounding never cuts off a point of the set.
    double bound = (b - rest) / a[k];
    bound += (a[k] > 0 ? 1.0 : -1.0) * tol * (1.0 + std::abs(bound));
    if (a[k] > 0) {
      if (bound < box.hi[k]) box.hi[k] = bound;
    } else {
      if (bound > box.lo[k]) box.lo[k] = bound;
    }
    if (box.lo[k] > box.hi[k]) {
      // Within tolerance the row touches the box: keep a degenerate interval, else empty.
      const double scale = 1.0 + std::max(std::abs(box.lo[k]), std::abs(box.hi[k]));
      if (box.lo[k] - box.hi[k] > tol * scale + slack_tol / std::abs(a[k])) return false;
      const double mid = 0.5 * (box.lo[k] + box.hi[k]);
      box.lo[k] = box.hi[k] = mid;
    }
  }
  return true;
}

bool tightenByRows(const RowSet& rows, Box& box, int rounds, double tol) {
  for (int round = 0; round < rounds; ++round) {
    for (int r = 0; r < rows.A.rows(); ++r)
      if (!tightenRow(rows.A.row(r).transpose(), rows.b[r], box, tol)) return false;
  }
  return true;
}

}  // namespace discern::discrimination
