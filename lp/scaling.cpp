#include "lp/scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace discern::lp {

namespace {

/// The power of 2 nearest to v > 0 (in the log sense): multiplying by it is exact.
/// (floor(e + 1/2) rather than round(): ties go the same way for every factor.)
double nearestPowerOfTwo(double v) { return std::exp2(std::floor(std::log2(v) + 0.5)); }

/// 1 / sqrt(lo * hi): the factor that makes the smallest and largest magnitudes of a row (or
/// column) reciprocal, i.e. centres them geometrically around 1. 1 for an empty line.
double geometricFactor(double lo, double hi) {
  if (!(hi > 0.0)) return 1.0;
  return 1.0 / (std::sqrt(lo) * std::sqrt(hi));  // not sqrt(lo * hi): that can under/overflow
}

/// Entries with |a_ij| below this take no part in the scale statistics (HiGHS drops them as
/// "tiny matrix values" altogether). Modelling round-off such as 1e-36 next to entries of order
/// 1 would otherwise set r_i = 1 / sqrt(1e-36) = 1e18, and the scaled bounds of 1e17 that follow
/// defeat every absolute tolerance of the simplex. They stay in the matrix, scaled like the rest.
constexpr double kIgnoreBelow = 1e-9;

}  // namespace

Scaling Scaling::identity(int rows, int cols) {
  Scaling s;
  s.row.assign(rows, 1.0);
  s.col.assign(cols, 1.0);
  return s;
}

Scaling Scaling::compute(const LpProblem& problem, int passes) {
  const core::SparseMatrix& a = problem.a;
  Scaling s = identity(a.rows, a.cols);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lo(a.rows), hi(a.rows);

  for (int pass = 0; pass < passes; ++pass) {
    // Rows: min and max of |a_ij c_j| over each row, gathered column by column.
    std::fill(lo.begin(), lo.end(), inf);
    std::fill(hi.begin(), hi.end(), 0.0);
    for (int j = 0; j < a.cols; ++j) {
      for (int k = a.start[j]; k < a.start[j + 1]; ++k) {
        if (std::abs(a.value[k]) < kIgnoreBelow) continue;
        const double v = std::abs(a.value[k]) * s.col[j];
        lo[a.index[k]] = std::min(lo[a.index[k]], v);
        hi[a.index[k]] = std::max(hi[a.index[k]], v);
      }
    }
    for (int i = 0; i < a.rows; ++i) s.row[i] = geometricFactor(lo[i], hi[i]);

    // Columns: min and max of |r_i a_ij| over each column.
    for (int j = 0; j < a.cols; ++j) {
      double cmin = inf, cmax = 0.0;
      for (int k = a.start[j]; k < a.start[j + 1]; ++k) {
        if (std::abs(a.value[k]) < kIgnoreBelow) continue;
        const double v = std::abs(a.value[k]) * s.row[a.index[k]];
        cmin = std::min(cmin, v);
        cmax = std::max(cmax, v);
      }
      s.col[j] = geometricFactor(cmin, cmax);
    }
  }

  // Row factors to powers of 2 first, so that the column equilibration below sees the row
  // factors actually used and only its own rounding is left: max_i |r_i a_ij c_j| in
  // [2^-1/2, 2^1/2] (exactly 1 when the column's r_i a_ij are powers of 2 times one number).
  for (double& r : s.row) r = nearestPowerOfTwo(r);

  // Equilibration of the columns: max_i |r_i a_ij c_j| = 1.
  for (int j = 0; j < a.cols; ++j) {
    double cmax = 0.0;
    for (int k = a.start[j]; k < a.start[j + 1]; ++k)
      if (std::abs(a.value[k]) >= kIgnoreBelow)
        cmax = std::max(cmax, std::abs(a.value[k]) * s.row[a.index[k]]);
    s.col[j] = cmax > 0.0 ? 1.0 / cmax : 1.0;
  }

  for (double& c : s.col) c = nearestPowerOfTwo(c);
  return s;
}

void Scaling::apply(LpProblem& p) const {
  core::SparseMatrix& a = p.a;
  for (int j = 0; j < a.cols; ++j) {
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) a.value[k] *= row[a.index[k]] * col[j];
    p.cost[j] *= col[j];
    p.col_lower[j] /= col[j];  // +-inf stays +-inf
    p.col_upper[j] /= col[j];
  }
  for (int i = 0; i < a.rows; ++i) {
    p.row_lower[i] *= row[i];
    p.row_upper[i] *= row[i];
  }
}

namespace {
std::vector<double> timesEach(const std::vector<double>& v, const std::vector<double>& f) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i] * f[i];
  return out;
}
std::vector<double> divideEach(const std::vector<double>& v, const std::vector<double>& f) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i] / f[i];
  return out;
}
}  // namespace

std::vector<double> Scaling::unscalePrimal(const std::vector<double>& x) const { return timesEach(x, col); }
std::vector<double> Scaling::unscaleRowActivity(const std::vector<double>& r) const { return divideEach(r, row); }
std::vector<double> Scaling::unscaleRowDual(const std::vector<double>& y) const { return timesEach(y, row); }
std::vector<double> Scaling::unscaleReducedCost(const std::vector<double>& d) const { return divideEach(d, col); }
std::vector<double> Scaling::unscaleFarkasRow(const std::vector<double>& y) const { return timesEach(y, row); }
std::vector<double> Scaling::unscalePrimalRay(const std::vector<double>& r) const { return timesEach(r, col); }

}  // namespace discern::lp
