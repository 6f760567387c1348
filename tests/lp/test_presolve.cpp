// Tests of lp/presolve + lp/postsolve_stack. Reference: the brute-force vertex enumeration of
// brute_force_lp.hpp, run on the original LP and on the reduced one; the postsolved solution
// must be an optimal basic solution of the original (KKT + a valid, nonsingular basis).
#include "lp/presolve.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <algorithm>
#include <limits>
#include <random>

#include "brute_force_lp.hpp"
#include "core/mps.hpp"
#include "lp/farkas_check.hpp"
#include "lp/solver.hpp"
#include "tests/support/test_data.hpp"

using discern::lp::BasisStatus;
using discern::lp::LpProblem;
using discern::lp::Presolve;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPresolveTol = 1e-9;
constexpr double kCheckTol = 1e-7;
constexpr double kBigBox = 1e6;  ///< |x_j| <= kBigBox stands in for an infinite bound

/// The brute-force answer as a solution of the reduced problem, the way a solver would hand it on.
Presolve::Solution asSolution(const discern::test::BruteForceResult& r) {
  return {r.x, r.row_activity, r.y, r.d, r.basis};
}

LpProblem makeLp(int m, int n, const std::vector<discern::core::Triplet>& t, std::vector<double> c,
                 std::vector<double> cl, std::vector<double> cu, std::vector<double> rl,
                 std::vector<double> ru) {
  LpProblem p;
  p.a = discern::core::SparseMatrix::fromTriplets(m, n, t);
  p.cost = std::move(c);
  p.col_lower = std::move(cl);
  p.col_upper = std::move(cu);
  p.row_lower = std::move(rl);
  p.row_upper = std::move(ru);
  return p;
}

/// A random small LP with the structures presolve looks for: fixed columns (l = u), empty rows
/// and columns, singleton rows (inequalities and equalities), free rows, columns with one or no
/// finite bound, column singletons that are free or have wide (often implied) bounds. Row bounds are placed around the activity of a random point x0 inside the
/// column bounds, so most instances are feasible; a few get shifted bounds and may not be.
LpProblem structuredLp(std::mt19937& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<int> small(-3, 3), rows_d(1, 6), cols_d(1, 5);
  const int m = rows_d(rng), n = cols_d(rng);
  LpProblem p;
  std::vector<double> x0(n);
  for (int j = 0; j < n; ++j) {
    const double l = small(rng), w = 1 + small(rng) + 3;  // width 1..7
    const double kind = u01(rng);
    double lo = l, hi = l + w;
    if (kind < 0.15) hi = lo;              // fixed
    else if (kind < 0.27) hi = kInf;       // lower only
    else if (kind < 0.33) lo = -kInf;      // upper only
    else if (kind < 0.36) lo = -kInf, hi = kInf;  // free
    p.col_lower.push_back(lo);
    p.col_upper.push_back(hi);
    const double base = std::isfinite(lo) ? lo : std::isfinite(hi) ? hi - 4 : -2;
    x0[j] = std::isfinite(hi) && std::isfinite(lo) ? lo + (hi - lo) * u01(rng) : base + 4 * u01(rng);
    p.cost.push_back(small(rng));
  }
  // Entries: dense-ish, then some rows cut to a single entry or emptied, some columns emptied.
  std::vector<std::vector<double>> a(m, std::vector<double>(n, 0.0));
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      if (u01(rng) < 0.55) a[i][j] = small(rng) + (u01(rng) < 0.3 ? 0.5 : 0.0);
  for (int i = 0; i < m; ++i) {
    const double kind = u01(rng);
    if (kind < 0.3) {  // singleton row
      const int keep = std::uniform_int_distribution<int>(0, n - 1)(rng);
      for (int j = 0; j < n; ++j)
        if (j != keep) a[i][j] = 0.0;
      if (a[i][keep] == 0.0) a[i][keep] = u01(rng) < 0.5 ? -2.0 : 1.5;
    } else if (kind < 0.38) {  // empty row
      for (int j = 0; j < n; ++j) a[i][j] = 0.0;
    }
  }
  for (int j = 0; j < n; ++j) {
    const double kind = u01(rng);
    if (kind < 0.1) {  // empty column
      for (int i = 0; i < m; ++i) a[i][j] = 0.0;
    } else if (kind < 0.22) {  // free column singleton
      const int keep = std::uniform_int_distribution<int>(0, m - 1)(rng);
      for (int i = 0; i < m; ++i)
        if (i != keep) a[i][j] = 0.0;
      if (a[keep][j] == 0.0) a[keep][j] = u01(rng) < 0.5 ? 1.0 : -0.5;
      const bool loose = u01(rng) < 0.5;  // wide bounds: often implied by the row, not always
      p.col_lower[j] = loose ? -20.0 : -kInf;
      p.col_upper[j] = loose ? 20.0 : kInf;
      x0[j] = 4 * u01(rng) - 2;
    }
  }
  std::vector<discern::core::Triplet> t;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      if (a[i][j] != 0.0) t.push_back({i, j, a[i][j]});
  p.a = discern::core::SparseMatrix::fromTriplets(m, n, t);

  std::vector<double> act(m, 0.0);
  p.a.multiplyAdd(x0, act);
  for (int i = 0; i < m; ++i) {
    const double kind = u01(rng);
    const double below = std::floor(3 * u01(rng)), above = std::floor(3 * u01(rng));
    double lo = act[i] - below, hi = act[i] + above;
    if (kind < 0.2) lo = hi = act[i];       // equality
    else if (kind < 0.35) lo = -kInf;       // <=
    else if (kind < 0.5) hi = kInf;         // >=
    else if (kind < 0.55) lo = -kInf, hi = kInf;  // free row
    if (u01(rng) < 0.06) {                  // shifted: maybe infeasible
      const double shift = 2 + 4 * u01(rng);
      lo += shift;
      hi += shift;
    }
    p.row_lower.push_back(lo);
    p.row_upper.push_back(hi);
  }
  p.offset = small(rng);
  return p;
}

/// Runs presolve, the reference on both problems, postsolve, and every check. Returns the outcome.
Presolve::Outcome checkRoundTrip(const LpProblem& p, Presolve& pre) {
  const auto ref = discern::test::bruteForceSolve(p);
  const Presolve::Outcome outcome = pre.run(p, kPresolveTol);
  if (outcome != Presolve::Outcome::Reduced) {
    // Infeasible or unbounded (or, for unbounded, possibly infeasible): no optimum to find.
    CHECK_FALSE(ref.optimal);
    // In a big box every feasible LP has an optimal vertex: so "infeasible" must leave the boxed
    // LP without one, and "unbounded" must give it (if feasible) an optimum far below any vertex.
    LpProblem boxed = p;
    for (int j = 0; j < p.numCols(); ++j) {
      boxed.col_lower[j] = std::max(boxed.col_lower[j], -kBigBox);
      boxed.col_upper[j] = std::min(boxed.col_upper[j], kBigBox);
    }
    const auto in_box = discern::test::bruteForceSolve(boxed);
    if (outcome == Presolve::Outcome::Infeasible) CHECK_FALSE(in_box.optimal);
    if (outcome == Presolve::Outcome::Unbounded && in_box.optimal)
      CHECK(in_box.objective < -kBigBox / 100);  // bounded optima here are in the hundreds
    return outcome;
  }
  const LpProblem& q = pre.reduced();
  REQUIRE(q.numRows() == static_cast<int>(pre.rowMap().size()));
  REQUIRE(q.numCols() == static_cast<int>(pre.colMap().size()));
  CHECK(q.numRows() <= p.numRows());
  CHECK(q.numCols() <= p.numCols());
  const auto red = discern::test::bruteForceSolve(q);
  if (ref.optimal) REQUIRE(red.optimal);
  if (!red.optimal) return outcome;
  // The reduced LP's optimum is the original's (when the original has a vertex to compare with;
  // without one, e.g. a free empty column, the postsolved vertex below is still checked).
  if (ref.optimal) CHECK(red.objective == Approx(ref.objective).epsilon(1e-9).margin(1e-9));

  const Presolve::Solution s = pre.postsolve(asSolution(red));
  discern::test::checkOptimal(p, s.x, s.y, s.d, red.objective, kCheckTol);
  discern::test::checkBasis(p, s.basis, s.x, s.y, s.d, kCheckTol);
  std::vector<double> ax(p.numRows(), 0.0);
  p.a.multiplyAdd(s.x, ax);
  REQUIRE(static_cast<int>(s.row_activity.size()) == p.numRows());
  for (int i = 0; i < p.numRows(); ++i) CHECK(s.row_activity[i] == Approx(ax[i]).margin(1e-12));
  return outcome;
}

}  // namespace

TEST_CASE("presolve + postsolve on seeded random LPs with singletons, fixed and empty parts",
          "[presolve]") {
  std::mt19937 rng(2026);
  int reduced = 0, infeasible = 0, unbounded = 0, optimal = 0;
  Presolve::Statistics total;
  for (int trial = 0; trial < 3000; ++trial) {
    const LpProblem p = structuredLp(rng);
    INFO("trial " << trial << ": " << p.numRows() << " rows, " << p.numCols() << " columns");
    Presolve pre;
    const Presolve::Outcome o = checkRoundTrip(p, pre);
    if (o == Presolve::Outcome::Reduced) {
      ++reduced;
      if (discern::test::bruteForceSolve(pre.reduced()).optimal) ++optimal;
      const auto& st = pre.statistics();
      total.empty_rows += st.empty_rows;
      total.free_rows += st.free_rows;
      total.singleton_rows += st.singleton_rows;
      total.fixed_columns += st.fixed_columns;
      total.empty_columns += st.empty_columns;
      total.free_column_singletons += st.free_column_singletons;
      total.implied_free_column_singletons += st.implied_free_column_singletons;
      total.forcing_rows += st.forcing_rows;
      total.redundant_rows += st.redundant_rows;
      total.doubleton_equations += st.doubleton_equations;
      total.free_column_substitutions += st.free_column_substitutions;
      total.dominated_columns += st.dominated_columns;
      total.weakly_dominated_columns += st.weakly_dominated_columns;
    }
    infeasible += o == Presolve::Outcome::Infeasible;
    unbounded += o == Presolve::Outcome::Unbounded;
  }
  // The instances must actually exercise every reduction and every outcome.
  WARN("reduced " << reduced << " (optimal " << optimal << "), infeasible " << infeasible
                  << ", unbounded " << unbounded << "; empty rows " << total.empty_rows
                  << ", free rows " << total.free_rows << ", singleton rows "
                  << total.singleton_rows << ", fixed columns " << total.fixed_columns
                  << ", empty columns " << total.empty_columns << ", free column singletons "
                  << total.free_column_singletons << ", implied free "
                  << total.implied_free_column_singletons << ", forcing rows "
                  << total.forcing_rows << ", redundant rows " << total.redundant_rows
                  << ", doubleton equations " << total.doubleton_equations
                  << ", free column substitutions " << total.free_column_substitutions
                  << ", dominated columns " << total.dominated_columns << ", weakly dominated "
                  << total.weakly_dominated_columns);
  CHECK(optimal > 1500);
  CHECK(infeasible > 30);
  CHECK(unbounded > 30);
  CHECK(total.empty_rows > 250);
  CHECK(total.free_rows > 100);
  CHECK(total.singleton_rows > 1000);
  CHECK(total.fixed_columns > 500);
  CHECK(total.empty_columns > 500);
  CHECK(total.free_column_singletons > 100);
  CHECK(total.implied_free_column_singletons > 100);
}

/// A random small LP with the structures of the reductions that look at more than one line:
/// doubleton equations (two entries, rl = ru, around a point x0 inside the bounds), forcing rows
/// (ru equal to the least activity over the column bounds, or rl to the largest), rows with one
/// infinite side and columns whose cost has the sign that makes them dominated, plus the
/// plain rows of structuredLp. Most columns are boxed (forcing needs finite bounds), some have
/// one infinite bound (dominance then decides unbounded or fixes them).
LpProblem plantedLp(std::mt19937& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<int> small(-3, 3), rows_d(1, 6), cols_d(2, 6);
  const int m = rows_d(rng), n = cols_d(rng);
  LpProblem p;
  std::vector<double> x0(n);
  for (int j = 0; j < n; ++j) {
    double lo = small(rng), hi = lo + 1 + std::floor(4 * u01(rng));
    const double kind = u01(rng);
    if (kind < 0.15) hi = kInf;
    else if (kind < 0.25) lo = -kInf;
    else if (kind < 0.5) lo = -20.0, hi = 20.0;  // wide: often implied by an equality row
    p.col_lower.push_back(lo);
    p.col_upper.push_back(hi);
    x0[j] = std::isfinite(lo) && std::isfinite(hi) ? lo + (hi - lo) * u01(rng)
                                                   : (std::isfinite(lo) ? lo : hi) + small(rng) / 2.0;
    if (lo == -20.0) x0[j] = small(rng) / 2.0;
    p.cost.push_back(small(rng));
  }
  std::vector<discern::core::Triplet> t;
  auto coef = [&] { return (u01(rng) < 0.5 ? -1.0 : 1.0) * (1 + std::floor(3 * u01(rng))) / (u01(rng) < 0.3 ? 2.0 : 1.0); };
  for (int i = 0; i < m; ++i) {
    const double kind = u01(rng);
    std::vector<std::pair<int, double>> row;
    if (kind < 0.35) {  // doubleton (or tripleton) equation
      const int j = static_cast<int>(u01(rng) * n) % n;
      const int k = (j + 1 + static_cast<int>(u01(rng) * (n - 1)) % (n - 1)) % n;
      row = {{j, coef()}, {k, coef()}};
      const int l = static_cast<int>(u01(rng) * n) % n;
      if (u01(rng) < 0.7 && l != j && l != k) row.push_back({l, coef()});
    } else {
      for (int j = 0; j < n; ++j)
        if (u01(rng) < 0.5) row.push_back({j, coef()});
      if (row.empty()) row.push_back({static_cast<int>(u01(rng) * n) % n, coef()});
    }
    double act = 0.0, least = 0.0, largest = 0.0;
    for (const auto& [j, v] : row) {
      t.push_back({i, j, v});
      act += v * x0[j];
      least += v * (v > 0 ? p.col_lower[j] : p.col_upper[j]);
      largest += v * (v > 0 ? p.col_upper[j] : p.col_lower[j]);
    }
    double lo = act - std::floor(3 * u01(rng)), hi = act + std::floor(3 * u01(rng));
    if (kind < 0.35) lo = hi = act;
    else if (kind < 0.5 && std::isfinite(least)) lo = -kInf, hi = least;  // forcing at L
    else if (kind < 0.6 && std::isfinite(largest)) lo = largest, hi = kInf;  // forcing at U
    else if (kind < 0.8) lo = -kInf;                                     // one infinite side
    else if (kind < 0.9) hi = kInf;
    if (u01(rng) < 0.04) lo += 2, hi += 2;  // maybe infeasible
    p.row_lower.push_back(lo);
    p.row_upper.push_back(hi);
  }
  p.a = discern::core::SparseMatrix::fromTriplets(m, n, t);
  p.offset = small(rng);
  return p;
}

/// p with 1-3 rows appended that are lambda times an existing row with 2+ entries (lambda in
/// {-2, -0.5, 0.5, 1, 3}), their bounds lambda times the original's, each end moved in or out by
/// 0-2 units (and sometimes made infinite or equal): the joined bounds are tighter, looser,
/// an equality or crossed (infeasible) by turns.
LpProblem withParallelRows(const LpProblem& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const discern::core::SparseMatrix rows = p.a.transposed();
  std::vector<int> candidates;
  for (int i = 0; i < p.numRows(); ++i)
    if (rows.columnLength(i) >= 2) candidates.push_back(i);
  if (candidates.empty()) return p;
  std::vector<discern::core::Triplet> t;
  for (int j = 0; j < p.numCols(); ++j)
    for (int k = p.a.start[j]; k < p.a.start[j + 1]; ++k) t.push_back({p.a.index[k], j, p.a.value[k]});
  LpProblem q = p;
  const double lambdas[] = {-2.0, -0.5, 0.5, 1.0, 3.0};
  const int extra = 1 + static_cast<int>(3 * u01(rng)) % 3;
  int m = p.numRows();
  for (int e = 0; e < extra; ++e, ++m) {
    const int i = candidates[static_cast<int>(u01(rng) * candidates.size()) % candidates.size()];
    const double lambda = lambdas[static_cast<int>(u01(rng) * 5) % 5];
    for (int k = rows.start[i]; k < rows.start[i + 1]; ++k) t.push_back({m, rows.index[k], lambda * rows.value[k]});
    // Bounds of a_i x first (finite stand-ins for infinite ones), moved, then times lambda.
    double lo = std::isfinite(p.row_lower[i]) ? p.row_lower[i] : p.row_upper[i] - 3.0;
    double hi = std::isfinite(p.row_upper[i]) ? p.row_upper[i] : p.row_lower[i] + 3.0;
    if (!std::isfinite(lo) || !std::isfinite(hi)) lo = -2.0, hi = 2.0;  // a free row
    lo += std::floor(5 * u01(rng)) - 2.0;
    hi += std::floor(5 * u01(rng)) - 2.0;
    const double kind = u01(rng);
    if (kind < 0.2) lo = -kInf;
    else if (kind < 0.4) hi = kInf;
    else if (kind < 0.5) hi = lo;
    const double a = lambda > 0 ? lambda * lo : lambda * hi, b = lambda > 0 ? lambda * hi : lambda * lo;
    q.row_lower.push_back(std::isnan(a) ? -kInf : a);
    q.row_upper.push_back(std::isnan(b) ? kInf : b);
  }
  q.a = discern::core::SparseMatrix::fromTriplets(m, p.numCols(), t);
  return q;
}

TEST_CASE("presolve + postsolve with parallel rows on seeded random LPs", "[presolve]") {
  std::mt19937 rng(1995);
  int parallel = 0, optimal = 0, infeasible = 0, active_removed = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const LpProblem base = structuredLp(rng);
    const LpProblem p = withParallelRows(base, rng);
    INFO("trial " << trial << ": " << p.numRows() << " rows, " << p.numCols() << " columns");
    Presolve pre;
    const Presolve::Outcome o = checkRoundTrip(p, pre);
    infeasible += o == Presolve::Outcome::Infeasible;
    if (o != Presolve::Outcome::Reduced) continue;
    parallel += pre.statistics().parallel_rows;
    const auto red = discern::test::bruteForceSolve(pre.reduced());
    if (!red.optimal) continue;
    ++optimal;
    // Count the appended rows (a parallel one is always the removed row of its pair) that are
    // active after postsolve: they exercise the move of the price onto the removed row.
    if (pre.statistics().parallel_rows == 0) continue;
    const Presolve::Solution s = pre.postsolve(asSolution(red));
    for (int i = base.numRows(); i < p.numRows(); ++i)
      if (s.basis.rows[i] != BasisStatus::Basic && std::abs(s.y[i]) > 1e-9) ++active_removed;
  }
  WARN("parallel rows " << parallel << ", optimal " << optimal << ", infeasible " << infeasible
                        << ", removed rows active after postsolve " << active_removed);
  CHECK(parallel > 250);
  CHECK(optimal > 700);
  CHECK(infeasible > 50);
  CHECK(active_removed > 50);
}

TEST_CASE("presolve + postsolve with doubleton equations, forcing rows and dominated columns",
          "[presolve]") {
  // Every reduction's postsolve against the brute-force optimum of the original: the
  // postsolved point, duals and basis must be an optimal basic solution (checkRoundTrip).
  std::mt19937 rng(1987);
  Presolve::Statistics total;
  int optimal = 0, infeasible = 0, unbounded = 0;
  for (int trial = 0; trial < 1200; ++trial) {
    const LpProblem p = plantedLp(rng);
    INFO("trial " << trial << ": " << p.numRows() << " rows, " << p.numCols() << " columns");
    Presolve pre;
    const Presolve::Outcome o = checkRoundTrip(p, pre);
    infeasible += o == Presolve::Outcome::Infeasible;
    unbounded += o == Presolve::Outcome::Unbounded;
    if (o != Presolve::Outcome::Reduced) continue;
    optimal += discern::test::bruteForceSolve(pre.reduced()).optimal;
    const auto& st = pre.statistics();
    total.forcing_rows += st.forcing_rows;
    total.redundant_rows += st.redundant_rows;
    total.doubleton_equations += st.doubleton_equations;
    total.free_column_substitutions += st.free_column_substitutions;
    total.dominated_columns += st.dominated_columns;
    total.weakly_dominated_columns += st.weakly_dominated_columns;
  }
  WARN("optimal " << optimal << ", infeasible " << infeasible << ", unbounded " << unbounded
                  << "; forcing rows " << total.forcing_rows << ", redundant rows "
                  << total.redundant_rows << ", doubleton equations " << total.doubleton_equations
                  << ", free column substitutions " << total.free_column_substitutions
                  << ", dominated columns " << total.dominated_columns << ", weakly dominated "
                  << total.weakly_dominated_columns);
  CHECK(optimal > 320);
  CHECK(infeasible > 300);
  CHECK(unbounded > 50);
  CHECK(total.forcing_rows > 55);
  CHECK(total.redundant_rows > 35);
  CHECK(total.doubleton_equations > 250);
  CHECK(total.free_column_substitutions > 20);
  CHECK(total.dominated_columns > 100);
  CHECK(total.weakly_dominated_columns > 27);
}

/// An LP with an implied free column: x_0 in [-50, 50] is tied by the equality row 0 to two or
/// three boxed columns (so row 0 implies tighter bounds) and has entries in one or two more rows;
/// the other rows are random inequalities over all columns.
LpProblem impliedFreeLp(std::mt19937& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<int> small(-3, 3);
  const int n = 4 + static_cast<int>(3 * u01(rng)), m = 2 + static_cast<int>(3 * u01(rng));
  LpProblem p;
  std::vector<double> x0(n);
  for (int j = 0; j < n; ++j) {
    const double lo = j == 0 ? -50.0 : small(rng), hi = j == 0 ? 50.0 : lo + 1 + std::floor(3 * u01(rng));
    p.col_lower.push_back(lo);
    p.col_upper.push_back(hi);
    x0[j] = lo + (hi - lo) * u01(rng);
    p.cost.push_back(small(rng));
  }
  std::vector<discern::core::Triplet> t;
  std::vector<double> act(m, 0.0);
  auto put = [&](int i, int j, double v) {
    t.push_back({i, j, v});
    act[i] += v * x0[j];
  };
  const int tied = 2 + static_cast<int>(2 * u01(rng));
  put(0, 0, 1.0 + std::floor(2 * u01(rng)));
  for (int e = 1; e <= tied; ++e) put(0, e, small(rng) + 0.5);
  for (int i = 1; i < m; ++i) {
    if (i <= 2) put(i, 0, small(rng) + 0.5);
    for (int j = 1; j < n; ++j)
      if (u01(rng) < 0.5) put(i, j, small(rng) + 0.5);
  }
  x0[0] = 0.0;
  std::fill(act.begin(), act.end(), 0.0);
  for (const auto& e : t) act[e.row] += e.value * x0[e.col];
  // x_0's value follows from row 0 at the point (kept inside [-50, 50] by the boxed columns).
  double rest = 0.0, a0 = 0.0;
  for (const auto& e : t)
    if (e.row == 0 && e.col != 0) rest += e.value * x0[e.col];
    else if (e.row == 0) a0 = e.value;
  p.row_lower.push_back(rest + a0 * 0.5);
  p.row_upper.push_back(rest + a0 * 0.5);
  for (int i = 1; i < m; ++i) {
    const double kind = u01(rng);
    p.row_lower.push_back(kind < 0.5 ? -kInf : act[i] - 2.0);
    p.row_upper.push_back(kind < 0.5 ? act[i] + 1.0 : (kind < 0.8 ? kInf : act[i] + 2.0));
  }
  p.a = discern::core::SparseMatrix::fromTriplets(m, n, t);
  return p;
}

TEST_CASE("presolve + postsolve of implied free columns substituted from an equality row",
          "[presolve]") {
  std::mt19937 rng(1994);
  int substituted = 0, optimal = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const LpProblem p = impliedFreeLp(rng);
    INFO("trial " << trial);
    Presolve pre;
    if (checkRoundTrip(p, pre) != Presolve::Outcome::Reduced) continue;
    substituted += pre.statistics().free_column_substitutions;
    optimal += discern::test::bruteForceSolve(pre.reduced()).optimal;
  }
  WARN("free column substitutions " << substituted << ", optimal " << optimal);
  CHECK(substituted > 200);
  CHECK(optimal > 300);
}

/// The LP as a model (for lp::solve).
discern::core::Model asModel(const LpProblem& p) {
  discern::core::Model m;
  for (int j = 0; j < p.numCols(); ++j)
    m.addColumn("x" + std::to_string(j), p.col_lower[j], p.col_upper[j], p.cost[j]);
  const discern::core::SparseMatrix rows = p.a.transposed();
  for (int i = 0; i < p.numRows(); ++i) {
    std::vector<int> cols(rows.index.begin() + rows.start[i], rows.index.begin() + rows.start[i + 1]);
    std::vector<double> vals(rows.value.begin() + rows.start[i], rows.value.begin() + rows.start[i + 1]);
    m.addRow("r" + std::to_string(i), p.row_lower[i], p.row_upper[i], cols, vals);
  }
  return m;
}

TEST_CASE("a Farkas row of the reduced LP, postsolved, proves the original infeasible",
          "[presolve][farkas]") {
  // The reduced LPs that the simplex (without presolve) finds infeasible: their Farkas rows,
  // mapped by postsolveFarkas, must pass the independent margin test on the original LP.
  std::mt19937 rng(1972);
  discern::lp::Options no_presolve;
  no_presolve.presolve = false;
  int proofs = 0, held = 0, moved = 0, through_new = 0;
  for (int trial = 0; trial < 60000; ++trial) {
    const LpProblem p = trial % 2 == 0 ? withParallelRows(structuredLp(rng), rng) : plantedLp(rng);
    Presolve pre;
    if (pre.run(p, kPresolveTol) != Presolve::Outcome::Reduced) continue;
    const discern::lp::Result r = discern::lp::solve(asModel(pre.reduced()), no_presolve);
    if (r.status != discern::core::Status::Infeasible) continue;
    INFO("trial " << trial);
    REQUIRE(discern::lp::farkasMargin(pre.reduced(), r.farkas_row) > 0.0);
    ++proofs;
    const std::vector<double> y = pre.postsolveFarkas(r.farkas_row);
    REQUIRE(static_cast<int>(y.size()) == p.numRows());
    held += discern::lp::farkasMargin(p, y) > 0.0;
    const auto& st = pre.statistics();
    through_new += st.doubleton_equations + st.free_column_substitutions + st.forcing_rows > 0;
    for (int i = 0; i < p.numRows(); ++i)  // a removed row took a multiplier
      if (y[i] != 0.0 && std::find(pre.rowMap().begin(), pre.rowMap().end(), i) == pre.rowMap().end()) {
        ++moved;
        break;
      }
  }
  WARN("reduced LPs proven infeasible " << proofs << ", postsolved proofs holding " << held
                                        << ", with a removed row's multiplier " << moved
                                        << ", through substitutions or forcing rows " << through_new);
  CHECK(through_new > 20);
  CHECK(proofs > 80);
  CHECK(held == proofs);
  CHECK(moved > 50);
}

TEST_CASE("parallel rows join their bounds; the active one gets the price", "[presolve]") {
  // min x0 + x1  s.t.  row 0: x0 + 2 x1 <= 10,  row 1: -2 x0 - 4 x1 <= -4 (x0 + 2 x1 >= 2),
  // row 2: 3 x0 + 6 x1 >= 4.5 (x0 + 2 x1 >= 1.5: looser than row 1);  x0, x1 in [0, 10].
  // Rows 1 and 2 are parallel to row 0 (lambda -2 and 3): one row 2 <= x0 + 2 x1 <= 10 remains.
  // The optimum x = (0, 1) has row 1 active: y1 = 1 / -4 (from d1 = 1 - 2 y = 0 -> y = 1/2 on the
  // joined row, divided by lambda = -2), rows 0 and 2 basic.
  const LpProblem p = makeLp(3, 2, {{0, 0, 1.0}, {0, 1, 2.0}, {1, 0, -2.0}, {1, 1, -4.0},
                                    {2, 0, 3.0}, {2, 1, 6.0}},
                             {1.0, 1.0}, {0.0, 0.0}, {10.0, 10.0}, {-kInf, -kInf, 4.5},
                             {10.0, -4.0, kInf});
  Presolve pre;
  REQUIRE(checkRoundTrip(p, pre) == Presolve::Outcome::Reduced);
  CHECK(pre.statistics().parallel_rows == 2);
  REQUIRE(pre.reduced().numRows() == 1);
  CHECK(pre.reduced().row_lower[0] == Approx(2.0));
  CHECK(pre.reduced().row_upper[0] == Approx(10.0));
  const auto red = discern::test::bruteForceSolve(pre.reduced());
  REQUIRE(red.optimal);
  const Presolve::Solution s = pre.postsolve(asSolution(red));
  CHECK(s.x[0] == Approx(0.0).margin(1e-12));
  CHECK(s.x[1] == Approx(1.0));
  CHECK(s.y[0] == Approx(0.0).margin(1e-12));
  CHECK(s.y[1] == Approx(-0.25));
  CHECK(s.y[2] == Approx(0.0).margin(1e-12));
  CHECK(s.basis.rows[1] == BasisStatus::AtUpper);  // -2 x0 - 4 x1 at its upper bound -4
  CHECK(s.basis.rows[0] == BasisStatus::Basic);
  CHECK(s.basis.rows[2] == BasisStatus::Basic);
  // Crossed bounds: row 1 asks x0 + 2 x1 >= 12 while row 0 allows at most 10.
  LpProblem q = p;
  q.row_upper[1] = -24.0;
  CHECK(pre.run(q, kPresolveTol) == Presolve::Outcome::Infeasible);
  // Rows that differ in one entry beyond the tolerance are not parallel.
  LpProblem r = p;
  r.a.value[1] = -2.0 * (1.0 + 1e-9);  // row 1's x0 entry
  REQUIRE(pre.run(r, kPresolveTol) == Presolve::Outcome::Reduced);
  CHECK(pre.statistics().parallel_rows == 1);
}

TEST_CASE("a doubleton equation whose bound moves to the kept column makes it basic",
          "[presolve]") {
  // min x1  s.t.  x0 + x1 = 4,  x0 in [0, 3],  x1 in [0, 10]. x0 is eliminated (x0 = 4 - x1) and
  // gives x1 the bounds [1, 4]; the optimum x1 = 1 sits at the bound that came from x0, so in
  // the original x0 is at its upper bound 3 (d0 = -1) and x1 is basic with the row's price 1.
  const LpProblem p = makeLp(1, 2, {{0, 0, 1.0}, {0, 1, 1.0}}, {0.0, 1.0}, {0.0, 0.0},
                             {3.0, 10.0}, {4.0}, {4.0});
  Presolve pre;
  REQUIRE(checkRoundTrip(p, pre) == Presolve::Outcome::Reduced);
  CHECK(pre.statistics().doubleton_equations == 1);
  const Presolve::Solution s = pre.postsolve(asSolution(discern::test::bruteForceSolve(pre.reduced())));
  CHECK(s.x[0] == Approx(3.0));
  CHECK(s.x[1] == Approx(1.0));
  CHECK(s.y[0] == Approx(1.0));
  CHECK(s.d[0] == Approx(-1.0));
  CHECK(s.basis.columns[0] == BasisStatus::AtUpper);
  CHECK(s.basis.columns[1] == BasisStatus::Basic);
  // With x1's own lower bound 2 tighter than the one from x0, x0 is the basic one.
  LpProblem q = p;
  q.col_lower[1] = 2.0;
  REQUIRE(checkRoundTrip(q, pre) == Presolve::Outcome::Reduced);
  const Presolve::Solution t = pre.postsolve(asSolution(discern::test::bruteForceSolve(pre.reduced())));
  CHECK(t.x[0] == Approx(2.0));
  CHECK(t.basis.columns[0] == BasisStatus::Basic);
  CHECK(t.basis.columns[1] == BasisStatus::AtLower);
}

TEST_CASE("a forcing row fixes its columns and takes the price that keeps them optimal",
          "[presolve]") {
  // min -x0 - 2 x1  s.t.  x0 + x1 <= 0,  x0, x1 in [0, 5]: the least activity 0 is the row's
  // upper bound, so x = 0. The row's price y = -2 (from x1: d1 = -2 - y = 0) keeps
  // d0 = -1 - y = 1 >= 0 at x0's lower bound; x1 turns basic, the row nonbasic at its upper bound.
  const LpProblem p = makeLp(1, 2, {{0, 0, 1.0}, {0, 1, 1.0}}, {-1.0, -2.0}, {0.0, 0.0},
                             {5.0, 5.0}, {-kInf}, {0.0});
  Presolve pre;
  REQUIRE(checkRoundTrip(p, pre) == Presolve::Outcome::Reduced);
  CHECK(pre.statistics().forcing_rows == 1);
  CHECK(pre.reduced().numCols() == 0);
  const Presolve::Solution s = pre.postsolve(Presolve::Solution{});
  CHECK(s.x == std::vector<double>{0.0, 0.0});
  CHECK(s.y[0] == Approx(-2.0));
  CHECK(s.d[0] == Approx(1.0));
  CHECK(s.basis.columns[1] == BasisStatus::Basic);
  CHECK(s.basis.rows[0] == BasisStatus::AtUpper);
  // The least activity above the upper bound is infeasible.
  LpProblem q = p;
  q.row_upper[0] = -1.0;
  CHECK(pre.run(q, kPresolveTol) == Presolve::Outcome::Infeasible);
}

TEST_CASE("dominated and weakly dominated columns go to the bound their reduced cost asks for",
          "[presolve]") {
  // min 2 x0 + x1  s.t.  x0 + x1 >= 1,  x0 in [0, 10], x1 >= 0. The column singleton x1 (no
  // upper bound) needs d1 = 1 - y >= 0, so y <= 1 and d0 = 2 - y >= 1 > 0 for every dual
  // feasible y: x0 = 0 (dominated).
  const LpProblem p = makeLp(1, 2, {{0, 0, 1.0}, {0, 1, 1.0}}, {2.0, 1.0}, {0.0, 0.0},
                             {10.0, kInf}, {1.0}, {kInf});
  Presolve pre;
  REQUIRE(checkRoundTrip(p, pre) == Presolve::Outcome::Reduced);
  CHECK(pre.statistics().dominated_columns >= 1);
  // min 0 x0 + x1  s.t.  x0 + x1 <= 4 (y <= 0),  x1 - x0 >= -1,  x0 in [1, 3], x1 in [0, 2]:
  // x0 has entry +1 in a row without lower bound and -1 in one without upper bound, and cost
  // 0: lowering it never violates a row, so x0 = 1 (weakly dominated).
  const LpProblem q = makeLp(2, 2, {{0, 0, 1.0}, {0, 1, 1.0}, {1, 0, -1.0}, {1, 1, 1.0}},
                             {0.0, 1.0}, {1.0, 0.0}, {3.0, 2.0}, {-kInf, -1.0}, {4.0, kInf});
  REQUIRE(checkRoundTrip(q, pre) == Presolve::Outcome::Reduced);
  CHECK(pre.statistics().weakly_dominated_columns >= 1);
  // A dominated column toward an infinite bound: x0 >= 0 with cost -2 has d0 = -2 - y <= -2
  // (y >= 0 on the >= row): no finite optimum.
  LpProblem r = p;
  r.cost[0] = -2.0;
  r.col_upper[0] = kInf;
  CHECK(pre.run(r, kPresolveTol) == Presolve::Outcome::Unbounded);
}

TEST_CASE("an empty row whose bounds exclude 0 is infeasible", "[presolve]") {
  Presolve pre;
  const LpProblem p = makeLp(2, 1, {{0, 0, 1.0}}, {1.0}, {0.0}, {1.0}, {0.0, 1.0}, {1.0, 2.0});
  CHECK(pre.run(p, kPresolveTol) == Presolve::Outcome::Infeasible);
  // Within the tolerance it is not.
  const LpProblem q = makeLp(2, 1, {{0, 0, 1.0}}, {1.0}, {0.0}, {1.0}, {0.0, 1e-12}, {1.0, 2.0});
  CHECK(pre.run(q, kPresolveTol) == Presolve::Outcome::Reduced);
}

TEST_CASE("a fixed column can leave a row empty and infeasible", "[presolve]") {
  // x0 = 2 fixed; row 0: x0 in [3, 4] -> empty row with bounds [1, 2].
  Presolve pre;
  const LpProblem p = makeLp(1, 2, {{0, 0, 1.0}}, {0.0, 1.0}, {2.0, 0.0}, {2.0, 1.0}, {3.0}, {4.0});
  CHECK(pre.run(p, kPresolveTol) == Presolve::Outcome::Infeasible);
}

TEST_CASE("an empty column with a cost towards an infinite bound is unbounded", "[presolve]") {
  Presolve pre;
  // min -x1, x1 >= 0 without an upper bound and in no row.
  const LpProblem p = makeLp(1, 2, {{0, 0, 1.0}}, {1.0, -1.0}, {0.0, 0.0}, {1.0, kInf}, {0.0}, {1.0});
  CHECK(pre.run(p, kPresolveTol) == Presolve::Outcome::Unbounded);
  // With zero cost it is just fixed at its finite bound.
  const LpProblem q = makeLp(1, 2, {{0, 0, 1.0}}, {1.0, 0.0}, {0.0, -kInf}, {1.0, kInf}, {0.0}, {1.0});
  REQUIRE(pre.run(q, kPresolveTol) == Presolve::Outcome::Reduced);
  CHECK(pre.reduced().numCols() == 0);  // x0 went too: singleton row, then empty column
  checkRoundTrip(q, pre);
}

TEST_CASE("singleton rows that contradict a column's bounds are infeasible", "[presolve]") {
  Presolve pre;
  // 2 <= 2 x0 <= 4 (x0 in [1, 2]) and x0 in [3, 5].
  const LpProblem p = makeLp(1, 1, {{0, 0, 2.0}}, {1.0}, {3.0}, {5.0}, {2.0}, {4.0});
  CHECK(pre.run(p, kPresolveTol) == Presolve::Outcome::Infeasible);
}

TEST_CASE("an active singleton row gets x_k's reduced cost as its dual", "[presolve]") {
  // min 3 x0 + x1  s.t.  -2 x0 <= -4 (x0 >= 2),  x0 + x1 >= 1,  x0, x1 in [0, 10].
  const LpProblem p = makeLp(2, 2, {{0, 0, -2.0}, {1, 0, 1.0}, {1, 1, 1.0}}, {3.0, 1.0},
                             {0.0, 0.0}, {10.0, 10.0}, {-kInf, 1.0}, {-4.0, kInf});
  Presolve pre;
  REQUIRE(checkRoundTrip(p, pre) == Presolve::Outcome::Reduced);
  CHECK(pre.statistics().singleton_rows == 1);
  const auto red = discern::test::bruteForceSolve(pre.reduced());
  REQUIRE(red.optimal);
  const Presolve::Solution s = pre.postsolve(asSolution(red));
  // x = (2, 0); row 1 (x0 + x1 = 2 >= 1) is slack so y1 = 0; d0 = 3 goes to row 0: y0 = 3 / -2.
  CHECK(s.x[0] == Approx(2.0));
  CHECK(s.x[1] == Approx(0.0));
  CHECK(s.y[0] == Approx(-1.5));
  CHECK(s.y[1] == Approx(0.0).margin(1e-12));
  CHECK(s.d[0] == Approx(0.0).margin(1e-12));
  CHECK(s.basis.rows[0] == BasisStatus::AtUpper);  // -2 x0 at its upper bound -4
  CHECK(s.basis.columns[0] == BasisStatus::Basic);
}

TEST_CASE("a free column singleton takes its row's price and meets the row", "[presolve]") {
  // min 2 x0 + x1 + x2  s.t.  row 0: 1 <= 2 x0 + x1 - x2 <= 5 (x0 free, only here),
  //                          row 1: x1 + x2 >= 1;  x1, x2 in [0, 4].
  // y0 = c0 / 2 = 1 > 0: row 0 at its lower bound 1; the reduced costs are x1: 1 - 1 = 0 and
  // x2: 1 + 1 = 2, so x1 = 1, x2 = 0 and x0 = (1 - 1 + 0) / 2 = 0; objective 1.
  const LpProblem p = makeLp(2, 3, {{0, 0, 2.0}, {0, 1, 1.0}, {0, 2, -1.0}, {1, 1, 1.0}, {1, 2, 1.0}},
                             {2.0, 1.0, 1.0}, {-kInf, 0.0, 0.0}, {kInf, 4.0, 4.0}, {1.0, 1.0},
                             {5.0, kInf});
  Presolve pre;
  REQUIRE(checkRoundTrip(p, pre) == Presolve::Outcome::Reduced);
  CHECK(pre.statistics().free_column_singletons == 1);
  const auto red = discern::test::bruteForceSolve(pre.reduced());
  REQUIRE(red.optimal);
  const Presolve::Solution s = pre.postsolve(asSolution(red));
  CHECK(s.y[0] == Approx(1.0));
  CHECK(s.basis.columns[0] == BasisStatus::Basic);
  CHECK(s.basis.rows[0] == BasisStatus::AtLower);
  CHECK(s.row_activity[0] == Approx(1.0));
  // With the price pointing at an infinite row bound the LP is unbounded (x0 -> -inf).
  LpProblem q = p;
  q.row_lower[0] = -kInf;
  CHECK(pre.run(q, kPresolveTol) == Presolve::Outcome::Unbounded);
}

TEST_CASE("presolve can remove everything", "[presolve]") {
  // x0 fixed, row 0 singleton on x1 (equality), row 1 empty after x0 is substituted.
  const LpProblem p = makeLp(2, 2, {{0, 1, 2.0}, {1, 0, 1.0}}, {1.0, -1.0}, {1.0, 0.0},
                             {1.0, 5.0}, {3.0, 0.0}, {3.0, 2.0});
  Presolve pre;
  REQUIRE(pre.run(p, kPresolveTol) == Presolve::Outcome::Reduced);
  CHECK(pre.reduced().numRows() == 0);
  CHECK(pre.reduced().numCols() == 0);
  CHECK(pre.reduced().offset == Approx(1.0 - 1.5));
  checkRoundTrip(p, pre);
  const Presolve::Solution s = pre.postsolve(Presolve::Solution{});
  CHECK(s.x[1] == Approx(1.5));
  CHECK(s.y[0] == Approx(-0.5));  // d1 = -1 at x1's (row-given) upper bound -> y0 = -1 / 2
  CHECK(s.basis.rows[1] == BasisStatus::Basic);
}

TEST_CASE("postsolve refuses a solution without a basis, and handles an empty LP", "[presolve]") {
  const LpProblem p = makeLp(2, 2, {{0, 0, 1.0}, {0, 1, 1.0}, {1, 0, 1.0}, {1, 1, -1.0}},
                             {-1.0, -2.0}, {0.0, 0.0}, {4.0, 4.0}, {-kInf, -1.0}, {3.0, 1.0});
  Presolve pre;
  REQUIRE(pre.run(p, kPresolveTol) == Presolve::Outcome::Reduced);
  Presolve::Solution no_basis{{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {}};
  CHECK_THROWS_AS(pre.postsolve(no_basis), std::invalid_argument);
  const LpProblem empty = makeLp(0, 0, {}, {}, {}, {}, {}, {});
  REQUIRE(pre.run(empty, kPresolveTol) == Presolve::Outcome::Reduced);
  const Presolve::Solution s = pre.postsolve(Presolve::Solution{});
  CHECK(s.x.empty());
  CHECK(s.basis.empty());
}

TEST_CASE("a problem with nothing to remove is passed through unchanged", "[presolve]") {
  const LpProblem p = makeLp(2, 2, {{0, 0, 1.0}, {0, 1, 1.0}, {1, 0, 1.0}, {1, 1, -1.0}},
                             {-1.0, -2.0}, {0.0, 0.0}, {4.0, 4.0}, {-kInf, -1.0}, {3.0, 1.0});
  Presolve pre;
  REQUIRE(checkRoundTrip(p, pre) == Presolve::Outcome::Reduced);
  CHECK(pre.reduced().numRows() == 2);
  CHECK(pre.reduced().numCols() == 2);
  CHECK(pre.reduced().a.value == p.a.value);
}

TEST_CASE("presolve reduces the small Netlib LPs without false infeasible/unbounded claims",
          "[presolve][netlib][netlib-data]") {
  // Every Netlib LP is feasible and bounded, so the only right outcome is Reduced.
  constexpr std::uintmax_t kMaxBytes = 60000;  // the small ones (gzip size), to stay quick
  int problems = 0;
  for (const std::string& path : discern::test::dataFiles("netlib", ".mps.gz", kMaxBytes)) {
    INFO(path);
    const LpProblem p = LpProblem::fromModel(discern::core::readMps(path));
    Presolve pre;
    REQUIRE(pre.run(p, kPresolveTol) == Presolve::Outcome::Reduced);
    const LpProblem& q = pre.reduced();
    CHECK(q.numRows() <= p.numRows());
    CHECK(q.numCols() <= p.numCols());
    // The reduced LP keeps the kept rows' entries in the kept columns, and tighter column bounds.
    for (int j = 0; j < q.numCols(); ++j) {
      const int oj = pre.colMap()[j];
      CHECK(q.col_lower[j] >= p.col_lower[oj]);
      CHECK(q.col_upper[j] <= p.col_upper[oj]);
      CHECK(q.col_lower[j] < q.col_upper[j]);  // fixed columns are gone
    }
    const discern::core::SparseMatrix rows = q.a.transposed();
    for (int i = 0; i < q.numRows(); ++i) CHECK(rows.columnLength(i) >= 2);  // no empty/singleton rows
    ++problems;
  }
  CHECK(problems > 10);
}
