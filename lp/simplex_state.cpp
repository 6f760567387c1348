#include "lp/simplex_state.hpp"

#include <algorithm>
#include <cmath>

namespace discern::lp {

namespace {
/// PRICE by rows costs one scatter per entry of the rows where rho is nonzero, by columns one
/// multiply-add per entry of the nonbasic columns: it runs by rows while those rows hold fewer
/// than this share of A's entries.
constexpr double kRowPriceShare = 0.6;
}  // namespace

void SimplexState::load(const LpProblem& p) {
  m = p.numRows();
  n = p.numCols();
  a = p.a;
  a_rows = a.transposed();
  const int nv = n + m;
  lower.resize(nv);
  upper.resize(nv);
  cost.assign(nv, 0.0);
  for (int j = 0; j < n; ++j) {
    lower[j] = p.col_lower[j];
    upper[j] = p.col_upper[j];
    cost[j] = p.cost[j];
  }
  // The logical s_i = -(A x)_i: row_lower <= (A x)_i <= row_upper  <=>  -row_upper <= s_i <= -row_lower.
  for (int i = 0; i < m; ++i) {
    lower[n + i] = -p.row_upper[i];
    upper[n + i] = -p.row_lower[i];
  }
  original_cost = cost;
  offset = p.offset;
  x.assign(nv, 0.0);
  d.assign(nv, 0.0);
  factor.setMatrix(a);
  setSlackBasis();
}

bool SimplexState::isBoxed(int v) const {
  return std::isfinite(lower[v]) && std::isfinite(upper[v]);
}
bool SimplexState::isFree(int v) const {
  return !std::isfinite(lower[v]) && !std::isfinite(upper[v]);
}

double SimplexState::boundValue(int v) const {
  switch (at[v]) {
    case NonbasicAt::Lower: return lower[v];
    case NonbasicAt::Upper: return upper[v];
    case NonbasicAt::Zero: return 0.0;
  }
  return 0.0;
}

namespace {
/// The natural bound of a nonbasic variable: a finite lower one, else a finite upper one, else 0.
NonbasicAt naturalBound(double lo, double up) {
  if (std::isfinite(lo)) return NonbasicAt::Lower;
  if (std::isfinite(up)) return NonbasicAt::Upper;
  return NonbasicAt::Zero;
}
}  // namespace

void SimplexState::setSlackBasis() {
  const int nv = n + m;
  basic.resize(m);
  position.assign(nv, -1);
  at.assign(nv, NonbasicAt::Lower);
  for (int j = 0; j < n; ++j) at[j] = naturalBound(lower[j], upper[j]);
  for (int i = 0; i < m; ++i) {
    basic[i] = n + i;
    position[n + i] = i;
  }
  updates_since_refactor = 0;
  factor_valid = false;
  dual_weights.assign(m, 1.0);  // exact for B = I
}

void SimplexState::setBasis(const Basis& b) {
  const int nv = n + m;
  position.assign(nv, -1);
  at.assign(nv, NonbasicAt::Lower);
  basic.clear();
  auto place = [&](int v, BasisStatus s) {
    if (s == BasisStatus::Basic && static_cast<int>(basic.size()) < m) {
      position[v] = static_cast<int>(basic.size());
      basic.push_back(v);
      return;
    }
    NonbasicAt where = naturalBound(lower[v], upper[v]);
    if (s == BasisStatus::AtUpper && std::isfinite(upper[v])) where = NonbasicAt::Upper;
    if (s == BasisStatus::AtLower && std::isfinite(lower[v])) where = NonbasicAt::Lower;
    at[v] = where;
  };
  // Logicals first among the basic ones is irrelevant; keep the model order.
  for (int j = 0; j < n; ++j) place(j, j < static_cast<int>(b.columns.size()) ? b.columns[j] : BasisStatus::AtLower);
  // Row statuses speak of the activity; the logical s_i = -activity sits at the opposite bound.
  for (int i = 0; i < m; ++i) {
    BasisStatus st = i < static_cast<int>(b.rows.size()) ? b.rows[i] : BasisStatus::Basic;
    if (st == BasisStatus::AtLower) st = BasisStatus::AtUpper;
    else if (st == BasisStatus::AtUpper) st = BasisStatus::AtLower;
    place(n + i, st);
  }
  // The weights follow the basic variables in the order just placed (increasing index); a set
  // of another size, or with a weight that is not a positive number, is not taken.
  const bool weights_fit =
      static_cast<int>(basic.size()) == m && static_cast<int>(b.dual_edge_weights.size()) == m &&
      std::all_of(b.dual_edge_weights.begin(), b.dual_edge_weights.end(),
                  [](double w) { return std::isfinite(w) && w > 0.0; });
  // Too few basic variables: fill with logicals of rows (the factorization repairs dependence).
  for (int i = 0; i < m && static_cast<int>(basic.size()) < m; ++i) {
    if (position[n + i] >= 0) continue;
    position[n + i] = static_cast<int>(basic.size());
    basic.push_back(n + i);
  }
  updates_since_refactor = 0;
  factor_valid = false;
  if (weights_fit) dual_weights = b.dual_edge_weights;
  else dual_weights.clear();
}

Basis SimplexState::exportBasis(bool with_weights) const {
  Basis b;
  b.columns.resize(n);
  b.rows.resize(m);
  auto status = [&](int v) {
    if (position[v] >= 0) return BasisStatus::Basic;
    switch (at[v]) {
      case NonbasicAt::Lower: return BasisStatus::AtLower;
      case NonbasicAt::Upper: return BasisStatus::AtUpper;
      case NonbasicAt::Zero: return BasisStatus::Free;
    }
    return BasisStatus::AtLower;
  };
  for (int j = 0; j < n; ++j) b.columns[j] = status(j);
  // Row status in terms of the row activity: the logical at its upper bound -row_lower means
  // the activity sits at row_lower.
  for (int i = 0; i < m; ++i) {
    BasisStatus s = status(n + i);
    if (s == BasisStatus::AtLower) s = BasisStatus::AtUpper;
    else if (s == BasisStatus::AtUpper) s = BasisStatus::AtLower;
    b.rows[i] = s;
  }
  if (with_weights && static_cast<int>(dual_weights.size()) == m) {
    b.dual_edge_weights.reserve(m);
    for (int v = 0; v < n + m; ++v)
      if (position[v] >= 0) b.dual_edge_weights.push_back(dual_weights[position[v]]);
  }
  return b;
}

double SimplexState::factorSolveError() const {
  if (m == 0) return 0.0;
  const int count = std::min(m, 50);
  ScatteredVector b;
  b.resize(m);
  std::vector<double> known(m, 0.0);
  for (int t = 0; t < count; ++t) {
    const int k = static_cast<int>(static_cast<long>(t) * m / count);  // spread over the positions
    known[k] = 1.0 + (t % 7) / 7.0;
    addColumn(basic[k], known[k], b);
  }
  factor.ftran(b);
  double error = 0.0;
  for (int k = 0; k < m; ++k) error = std::max(error, std::abs(b.value[k] - known[k]));
  return error;
}

int SimplexState::refactorize() {
  std::vector<int> before = basic;
  const int swaps = factor.factorize(basic);
  if (swaps > 0) {
    // Variables that left the basis become nonbasic at their natural bound.
    for (int k = 0; k < m; ++k) {
      if (basic[k] == before[k]) continue;
      const int out = before[k];
      position[out] = -1;
      at[out] = naturalBound(lower[out], upper[out]);
      x[out] = boundValue(out);
    }
    for (int k = 0; k < m; ++k) position[basic[k]] = k;
    dual_weights.clear();
  }
  updates_since_refactor = 0;
  factor_valid = true;
  return swaps;
}

void SimplexState::placeNonbasicAtBounds(bool keep_superbasic) {
  for (int v = 0; v < n + m; ++v) {
    if (position[v] >= 0) continue;
    // A bound may have become infinite (bound changes between solves): fall back.
    if (at[v] == NonbasicAt::Lower && !std::isfinite(lower[v])) at[v] = naturalBound(lower[v], upper[v]);
    if (at[v] == NonbasicAt::Upper && !std::isfinite(upper[v])) at[v] = naturalBound(lower[v], upper[v]);
    if (at[v] == NonbasicAt::Zero && !isFree(v) &&
        !(keep_superbasic && lower[v] < 0.0 && upper[v] > 0.0))
      at[v] = naturalBound(lower[v], upper[v]);
    x[v] = boundValue(v);
  }
}

void SimplexState::flipBoxedToDualFeasible(double tol) {
  for (int v = 0; v < n + m; ++v) {
    if (position[v] >= 0) continue;
    if (at[v] == NonbasicAt::Zero && !isFree(v)) {  // superbasic: to the bound d asks for
      if (d[v] > tol && std::isfinite(lower[v])) at[v] = NonbasicAt::Lower;
      else if (d[v] < -tol && std::isfinite(upper[v])) at[v] = NonbasicAt::Upper;
      x[v] = boundValue(v);
      continue;
    }
    if (!isBoxed(v)) continue;
    if (at[v] == NonbasicAt::Lower && d[v] < -tol) at[v] = NonbasicAt::Upper;
    else if (at[v] == NonbasicAt::Upper && d[v] > tol) at[v] = NonbasicAt::Lower;
    x[v] = boundValue(v);
  }
}

// x_B = -B^{-1} N x_N, with one step of iterative refinement (Wilkinson; see Koberstein 2005,
// Sec. 7.4): the residual r = -N x_N - B x_B is solved for a correction. On badly conditioned
// bases (grow15, pilot87) this keeps [A I] x = 0 accurate to near machine precision.
//
// The residual is accumulated in extended precision (mixed-precision refinement, Moler 1967;
// Higham 2002, Sec. 12.1): with huge finite bounds (1e12) the terms of N x_N are of order 1e12
// while a basic value may be O(1), and a residual summed in double carries their rounding error
// (ulp(1e12) ~ 1e-4) into x_B. The dual simplex then sees bound violations of 1e-4 that are pure
// rounding, pivots on them without progress and cycles. Summed in long double the rounding of
// the terms is 2^-64 relative, and x_B comes out accurate to cond(B) times that.
void SimplexState::computePrimal() {
  std::vector<double> xb(m, 0.0);
  for (int v = 0; v < n + m; ++v) {
    if (position[v] >= 0 || x[v] == 0.0) continue;
    addColumn(v, -x[v], xb);
  }
  factor.ftran(xb);
  std::vector<long double> exact(m, 0.0L);
  auto accumulate = [&](int v, double scale) {
    if (v >= n) {
      exact[v - n] += static_cast<long double>(scale);
      return;
    }
    for (int k = a.start[v]; k < a.start[v + 1]; ++k)
      exact[a.index[k]] += static_cast<long double>(scale) * a.value[k];
  };
  for (int v = 0; v < n + m; ++v)
    if (position[v] < 0 && x[v] != 0.0) accumulate(v, -x[v]);
  for (int k = 0; k < m; ++k) accumulate(basic[k], -xb[k]);
  std::vector<double> residual(exact.begin(), exact.end());
  factor.ftran(residual);
  for (int k = 0; k < m; ++k) x[basic[k]] = xb[k] + residual[k];
}

// y = B^{-T} c_B with one step of iterative refinement, as for x_B: the residual
// r = c_B - B^T y (entry k: c_k - a_k^T y for the basic variable at position k) is solved for a
// correction. On ill-conditioned bases a single solve leaves basic reduced costs c_k - a_k^T y
// that are visibly nonzero relative to the costs.
std::vector<double> SimplexState::rowDuals() const {
  std::vector<double> y(m);
  for (int k = 0; k < m; ++k) y[k] = cost[basic[k]];
  factor.btran(y);
  std::vector<double> residual(m);
  for (int k = 0; k < m; ++k) residual[k] = cost[basic[k]] - columnDot(basic[k], y);
  factor.btran(residual);
  for (int i = 0; i < m; ++i) y[i] += residual[i];
  return y;
}

void SimplexState::computeDuals() {
  const std::vector<double> y = rowDuals();
  for (int j = 0; j < n; ++j) d[j] = position[j] >= 0 ? 0.0 : cost[j] - a.columnDot(j, y);
  for (int i = 0; i < m; ++i) d[n + i] = position[n + i] >= 0 ? 0.0 : cost[n + i] - y[i];
}

double SimplexState::maxPrimalInfeasibility(double* sum) const {
  double worst = 0.0, total = 0.0;
  for (int k = 0; k < m; ++k) {
    const int v = basic[k];
    const double inf = std::max(lower[v] - x[v], x[v] - upper[v]);
    if (inf > 0) {
      worst = std::max(worst, inf);
      total += inf;
    }
  }
  if (sum) *sum = total;
  return worst;
}

double SimplexState::dualInfeasibility(int v) const {
  if (position[v] >= 0 || isFixed(v)) return 0.0;
  if (isFree(v)) return std::abs(d[v]);
  if (at[v] == NonbasicAt::Lower) return std::max(0.0, -d[v]);
  if (at[v] == NonbasicAt::Upper) return std::max(0.0, d[v]);
  return std::abs(d[v]);
}

double SimplexState::maxDualInfeasibility(bool boxed_ok) const {
  double worst = 0.0;
  for (int v = 0; v < n + m; ++v) {
    if (boxed_ok && isBoxed(v)) continue;
    worst = std::max(worst, dualInfeasibility(v));
  }
  return worst;
}

double SimplexState::objective(const std::vector<double>& c) const {
  double obj = offset;
  for (int j = 0; j < n; ++j) obj += c[j] * x[j];
  return obj;
}

void SimplexState::addColumn(int v, double scale, std::vector<double>& out) const {
  if (v >= n) {
    out[v - n] += scale;
    return;
  }
  for (int k = a.start[v]; k < a.start[v + 1]; ++k) out[a.index[k]] += scale * a.value[k];
}

double SimplexState::columnDot(int v, const std::vector<double>& rho) const {
  return v >= n ? rho[v - n] : a.columnDot(v, rho);
}

void SimplexState::PivotRow::resize(int size) {
  value.assign(size, 0.0);
  mark.assign(size, 0);
  index.clear();
}

void SimplexState::PivotRow::clear() {
  for (int v : index) {
    value[v] = 0.0;
    mark[v] = 0;
  }
  index.clear();
}

void SimplexState::addColumn(int v, double scale, ScatteredVector& out) const {
  if (v >= n) {
    out.add(v - n, scale);
    return;
  }
  for (int k = a.start[v]; k < a.start[v + 1]; ++k) out.add(a.index[k], scale * a.value[k]);
}

void SimplexState::pivotRow(int r, std::vector<double>& rho, PivotRow& alpha,
                            double zero_tol) const {
  std::fill(rho.begin(), rho.end(), 0.0);
  rho[r] = 1.0;
  factor.btran(rho);
  std::vector<int> rows;
  for (int i = 0; i < m; ++i)
    if (rho[i] != 0.0) rows.push_back(i);
  priceRow(rho, rows, alpha, zero_tol);
}

void SimplexState::pivotRow(int r, ScatteredVector& rho, PivotRow& alpha,
                            double zero_tol) const {
  rho.setUnit(r);
  priceVector(rho, alpha, zero_tol);
}

void SimplexState::priceVector(ScatteredVector& rhs, PivotRow& alpha, double zero_tol) const {
  factor.btran(rhs);
  priceRow(rhs.value, rhs.index, alpha, zero_tol);
}

void SimplexState::priceRow(const std::vector<double>& rho, const std::vector<int>& rows,
                            PivotRow& alpha, double zero_tol) const {
  alpha.clear();
  long row_entries = 0;
  for (int i : rows)
    if (std::abs(rho[i]) > zero_tol) row_entries += a_rows.start[i + 1] - a_rows.start[i];
  if (static_cast<double>(row_entries) > kRowPriceShare * a.nonzeros()) {
    // Dense rho: column-wise dot products over the nonbasic structurals, in memory order.
    for (int j = 0; j < n; ++j) {
      if (position[j] >= 0) continue;
      const double v = a.columnDot(j, rho);
      if (v == 0.0) continue;
      alpha.value[j] = v;
      alpha.mark[j] = 1;
      alpha.index.push_back(j);
    }
  } else {
    // Sparse rho: row-wise, alpha = sum_i rho_i (row i of A) (HiGHS' "price by row").
    for (int i : rows) {
      const double ri = rho[i];
      if (std::abs(ri) <= zero_tol) continue;
      for (int k = a_rows.start[i]; k < a_rows.start[i + 1]; ++k) {
        const int j = a_rows.index[k];
        if (!alpha.mark[j]) {
          alpha.mark[j] = 1;
          alpha.index.push_back(j);
        }
        alpha.value[j] += ri * a_rows.value[k];
      }
    }
  }
  for (int i : rows) {
    if (std::abs(rho[i]) <= zero_tol) continue;
    alpha.mark[n + i] = 1;
    alpha.index.push_back(n + i);
    alpha.value[n + i] = rho[i];
  }
}

}  // namespace discern::lp
