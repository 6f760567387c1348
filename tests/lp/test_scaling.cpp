// Tests of lp/scaling: geometric-mean + equilibration scaling with power-of-2 factors.
// Reference: the brute-force vertex enumeration of brute_force_lp.hpp.
#include "lp/scaling.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "brute_force_lp.hpp"
#include "core/mps.hpp"
#include "tests/support/test_data.hpp"

using discern::lp::LpProblem;
using discern::lp::Scaling;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A random bounded LP, feasible at a random point x0, whose entries are
/// a_ij = r_i * c_j * b_ij with b_ij in [1, 10] and r_i, c_j = 10^U(-spread, spread):
/// badly scaled in a way scaling can undo. Bounds of columns scale with 1/c_j, costs with c_j.
LpProblem badlyScaledLp(std::mt19937& rng, int m, int n, double spread) {
  std::uniform_real_distribution<double> expo(-spread, spread), mag(1.0, 10.0), unit(0.0, 1.0);
  std::vector<double> r(m), c(n);
  for (double& v : r) v = std::pow(10.0, expo(rng));
  for (double& v : c) v = std::pow(10.0, expo(rng));
  std::vector<discern::core::Triplet> t;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      if (unit(rng) < 0.8) t.push_back({i, j, (unit(rng) < 0.5 ? -1 : 1) * r[i] * c[j] * mag(rng)});
  LpProblem p;
  p.a = discern::core::SparseMatrix::fromTriplets(m, n, t);
  std::vector<double> x0(n);
  for (int j = 0; j < n; ++j) {
    p.col_lower.push_back(0.0);
    p.col_upper.push_back(unit(rng) < 0.2 ? kInf : (1.0 + 4.0 * unit(rng)) / c[j]);
    x0[j] = (std::isfinite(p.col_upper[j]) ? p.col_upper[j] : 1.0 / c[j]) * unit(rng);
    p.cost.push_back(c[j] * (4.0 * unit(rng) - 1.0));  // mostly positive: bounded below
  }
  std::vector<double> act(m, 0.0);
  p.a.multiplyAdd(x0, act);
  for (int i = 0; i < m; ++i) {
    const double slack = r[i] * unit(rng);
    const double kind = unit(rng);
    p.row_lower.push_back(kind < 0.3 ? -kInf : act[i] - slack);
    p.row_upper.push_back(kind > 0.7 ? kInf : kind < 0.45 ? act[i] + slack : act[i] + 2 * slack);
  }
  p.offset = unit(rng);
  return p;
}

/// max |a_ij| / min |a_ij| over the nonzeros.
double entryRatio(const discern::core::SparseMatrix& a) {
  double lo = kInf, hi = 0.0;
  for (double v : a.value) {
    lo = std::min(lo, std::abs(v));
    hi = std::max(hi, std::abs(v));
  }
  return hi / lo;
}

bool isPowerOfTwo(double v) {
  int e = 0;
  return v > 0.0 && std::frexp(v, &e) == 0.5;
}

}  // namespace

TEST_CASE("scaling shrinks the spread of badly scaled entries, with power-of-2 factors",
          "[scaling]") {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const int m = 2 + trial % 5, n = 2 + (trial / 5) % 5;
    LpProblem p = badlyScaledLp(rng, m, n, 3.0);  // entries about 1e-6 .. 1e7
    if (p.a.nonzeros() < 2) continue;
    const Scaling s = Scaling::compute(p);
    REQUIRE(static_cast<int>(s.row.size()) == m);
    REQUIRE(static_cast<int>(s.col.size()) == n);
    for (double f : s.row) CHECK(isPowerOfTwo(f));
    for (double f : s.col) CHECK(isPowerOfTwo(f));
    LpProblem q = p;
    s.apply(q);
    const double before = entryRatio(p.a), after = entryRatio(q.a);
    INFO("trial " << trial << " ratio before " << before << " after " << after);
    if (before > 1e3) CHECK(after < before / 100.0);
    CHECK(after <= before * 4.0);  // never much worse (power-of-2 rounding may cost 2x each side)
    // Equilibration: every column's largest entry is within a power-of-2 rounding of 1.
    for (int j = 0; j < n; ++j) {
      double cmax = 0.0;
      for (int k = q.a.start[j]; k < q.a.start[j + 1]; ++k) cmax = std::max(cmax, std::abs(q.a.value[k]));
      if (q.a.columnLength(j) > 0) CHECK((cmax >= 0.5 && cmax <= 2.0));
    }
    // Infinite bounds stay infinite, finite ones become finite.
    for (int j = 0; j < n; ++j) CHECK(std::isinf(q.col_upper[j]) == std::isinf(p.col_upper[j]));
    for (int i = 0; i < m; ++i) {
      CHECK(std::isinf(q.row_lower[i]) == std::isinf(p.row_lower[i]));
      CHECK(std::isinf(q.row_upper[i]) == std::isinf(p.row_upper[i]));
    }
  }
}

TEST_CASE("a matrix with exact row and column scales is scaled to entries of (almost) equal size",
          "[scaling]") {
  // a_ij = 2^(p_i + q_j): a rank-one magnitude pattern; geometric scaling removes it entirely.
  std::vector<discern::core::Triplet> t;
  const int pr[3] = {-20, 3, 17}, qc[4] = {10, -15, 0, 6};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) t.push_back({i, j, ((i + j) % 2 ? -1.0 : 1.0) * std::ldexp(1.0, pr[i] + qc[j])});
  LpProblem p;
  p.a = discern::core::SparseMatrix::fromTriplets(3, 4, t);
  p.cost.assign(4, 1.0);
  p.col_lower.assign(4, 0.0);
  p.col_upper.assign(4, kInf);
  p.row_lower.assign(3, -1.0);
  p.row_upper.assign(3, 1.0);
  const Scaling s = Scaling::compute(p);
  s.apply(p);
  // Up to the power-of-2 rounding of the row factors (one binary digit), all entries are equal:
  // from a spread of 2^62 down to at most 2, the largest of each column exactly 1.
  for (double v : p.a.value) CHECK((std::abs(v) == 1.0 || std::abs(v) == 0.5));
  CHECK(entryRatio(p.a) <= 2.0);
}

TEST_CASE("the scaled LP has the original's optimum, and its duals unscale to the original's",
          "[scaling]") {
  std::mt19937 rng(5);
  int solved = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int m = 1 + trial % 4, n = 1 + (trial / 4) % 4;
    const LpProblem p = badlyScaledLp(rng, m, n, 1.5);
    const auto ref = discern::test::bruteForceSolve(p);
    const Scaling s = Scaling::compute(p);
    LpProblem q = p;
    s.apply(q);
    const auto scaled = discern::test::bruteForceSolve(q);
    INFO("trial " << trial);
    REQUIRE(ref.optimal == scaled.optimal);
    if (!ref.optimal) continue;
    ++solved;
    CHECK(scaled.objective == Approx(ref.objective).epsilon(1e-8).margin(1e-8));
    const std::vector<double> x = s.unscalePrimal(scaled.x);
    const std::vector<double> y = s.unscaleRowDual(scaled.y);
    const std::vector<double> d = s.unscaleReducedCost(scaled.d);
    discern::test::checkOptimal(p, x, y, d, ref.objective, 1e-7);
    // Row activities: A x = R^{-1} (A' x').
    const std::vector<double> act = s.unscaleRowActivity(scaled.row_activity);
    std::vector<double> ax(m, 0.0);
    p.a.multiplyAdd(x, ax);
    for (int i = 0; i < m; ++i) CHECK(act[i] == Approx(ax[i]).epsilon(1e-9).margin(1e-9));
    // The scaled optimal basis is an optimal basis of the original (scaling keeps the basis).
    discern::test::checkBasis(p, scaled.basis, x, y, d, 1e-7);
  }
  CHECK(solved > 100);
}

TEST_CASE("Farkas rows and primal rays unscale to certificates of the original", "[scaling]") {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const int m = 3, n = 4;
    const LpProblem p = badlyScaledLp(rng, m, n, 2.0);
    const Scaling s = Scaling::compute(p);
    LpProblem q = p;
    s.apply(q);
    // Farkas: both sides of  sum_i (y_i > 0 ? y_i rl_i : y_i ru_i) > sum_j max(z_j l_j, z_j u_j)
    // are the same numbers for (scaled, y') and (original, y = R y').
    std::vector<double> ys(m);
    for (double& v : ys) v = u(rng);
    const std::vector<double> y = s.unscaleFarkasRow(ys);
    auto sides = [](const LpProblem& lp, const std::vector<double>& yy) {
      double lhs = 0.0, rhs = 0.0;
      for (int i = 0; i < lp.numRows(); ++i) {
        const double b = yy[i] > 0 ? lp.row_lower[i] : lp.row_upper[i];
        if (yy[i] != 0.0) lhs += yy[i] * b;
      }
      std::vector<double> z(lp.numCols(), 0.0);
      lp.a.transposeMultiplyAdd(yy, z);
      for (int j = 0; j < lp.numCols(); ++j) {
        if (z[j] != 0.0) rhs += std::max(z[j] * lp.col_lower[j], z[j] * lp.col_upper[j]);
      }
      return std::pair{lhs, rhs};
    };
    const auto [ls, rs] = sides(q, ys);
    const auto [lo, ro] = sides(p, y);
    if (std::isfinite(ls)) CHECK(lo == Approx(ls).epsilon(1e-12));
    else CHECK(lo == ls);
    if (std::isfinite(rs)) CHECK(ro == Approx(rs).epsilon(1e-12));
    else CHECK(ro == rs);
    // Ray: c^T r = c'^T r' and A r = R^{-1} A' r'.
    std::vector<double> rsc(n);
    for (double& v : rsc) v = u(rng);
    const std::vector<double> r = s.unscalePrimalRay(rsc);
    double cr = 0.0, crs = 0.0;
    for (int j = 0; j < n; ++j) {
      cr += p.cost[j] * r[j];
      crs += q.cost[j] * rsc[j];
    }
    CHECK(cr == Approx(crs).epsilon(1e-12).margin(1e-14));
    std::vector<double> ar(m, 0.0), ars(m, 0.0);
    p.a.multiplyAdd(r, ar);
    q.a.multiplyAdd(rsc, ars);
    const std::vector<double> back = s.unscaleRowActivity(ars);
    for (int i = 0; i < m; ++i) CHECK(ar[i] == Approx(back[i]).epsilon(1e-12).margin(1e-14));
  }
}

TEST_CASE("scaling narrows the entry range of the small Netlib LPs",
          "[scaling][netlib][netlib-data]") {
  constexpr std::uintmax_t kMaxBytes = 60000;  // the small ones (gzip size), to stay quick
  int problems = 0, narrowed = 0;
  for (const std::string& path : discern::test::dataFiles("netlib", ".mps.gz", kMaxBytes)) {
    const LpProblem p = LpProblem::fromModel(discern::core::readMps(path));
    LpProblem q = p;
    Scaling::compute(p).apply(q);
    const double before = entryRatio(p.a), after = entryRatio(q.a);
    INFO(path << ": max/min |a_ij| " << before << " -> " << after);
    CHECK(after <= before * 4.0);  // at worst the power-of-2 rounding on both sides
    narrowed += after < before;
    ++problems;
  }
  CHECK(problems > 10);
  CHECK(narrowed > problems / 2);
}
