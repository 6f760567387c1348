/// Numerical stress tests of the LP solver: badly scaled LPs (coefficients from 1e-8 to 1e8),
/// highly degenerate LPs, huge finite bounds, dense columns and near-singular bases.
///
/// Every LP is built around a known answer, from the optimality conditions, not from a solver:
/// pick a point x* and multipliers (y*, d*) with the signs of lp_result.hpp, set each row and
/// column bound active or not to match, and take c = A^T y* + d*. Then x* is primal feasible,
/// (y*, d*) dual feasible and complementary, so x* is optimal (KKT conditions are sufficient for
/// an LP) and the optimal objective is c^T x* (unique even when x* is not). Infeasible variants
/// add the row (A_i1 + A_i2) x <= b_i1 + b_i2 - delta under the active rows A_i1 x >= b_i1,
/// A_i2 x >= b_i2; unbounded variants add a column with cost -1 and entries only on rows
/// without an upper side.
///
/// The rule checked: the answer is certified by the independent checker
/// (lp/certificate_checker.hpp) and, for an optimum, equal to c^T x* (relative 1e-6), or it is
/// an honest NumericalTrouble; never a wrong "optimal", "infeasible" or "unbounded". Honest
/// trouble is allowed on a few of the 144 solves of a family (Family::max_trouble), and every
/// such case is reported (WARN), so that a solver that gives up more often fails.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "core/model.hpp"
#include "lp/certificate_checker.hpp"
#include "lp/solver.hpp"

namespace {

using discern::core::kInf;
using discern::core::Model;
using discern::core::Status;

/// How the test LP is built; each stress family sets a few of these.
struct Recipe {
  int rows = 20;
  int cols = 30;
  double density = 0.25;          ///< chance of a nonzero in A
  int log10_row_scale = 0;        ///< rows scaled by 10^k, k uniform in [-this, this]
  int log10_col_scale = 0;        ///< columns likewise (x = C x')
  double degenerate = 0.0;        ///< share of active bounds whose multiplier is 0
  double huge_bound = 0.0;        ///< inactive bounds at +-huge_bound instead of O(10) (0: off)
  int dense_cols = 0;             ///< columns with an entry in every row
  int near_dependent_rows = 0;    ///< rows = another row + 1e-9 * noise (consistent bounds)
  int duplicate_rows = 0;         ///< exact copies of a row, bounds kept
};

/// An LP with its known answer.
struct StressLp {
  Model model;
  Status expected = Status::Optimal;
  double optimum = 0.0;  ///< c^T x* for Optimal
  discern::lp::Result known;  ///< x*, y*, d* of the construction (scaled like the model)
};

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
bool chance(std::mt19937_64& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }
double pow10(std::mt19937_64& rng, int k) {
  return k == 0 ? 1.0 : std::pow(10.0, std::uniform_int_distribution<int>(-k, k)(rng));
}

/// A coefficient of size in [0.1, 1] with a random sign.
double coefficient(std::mt19937_64& rng) {
  return (chance(rng, 0.5) ? 1.0 : -1.0) * uniform(rng, 0.1, 1.0);
}

StressLp buildOptimal(const Recipe& r, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int m = r.rows, n = r.cols;
  // Dense storage: the instances are small, and the dense rows make the copies easy.
  std::vector<std::vector<double>> a(m, std::vector<double>(n, 0.0));
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      if (chance(rng, r.density) || j < r.dense_cols) a[i][j] = coefficient(rng);
  for (int i = 0; i < m; ++i) a[i][std::uniform_int_distribution<int>(0, n - 1)(rng)] = coefficient(rng);
  const int base_rows = m - r.near_dependent_rows - r.duplicate_rows;
  for (int i = base_rows; i < m; ++i) {
    const int src = std::uniform_int_distribution<int>(0, base_rows - 1)(rng);
    a[i] = a[src];
    if (i < base_rows + r.near_dependent_rows)
      for (int j = 0; j < n; ++j)
        if (a[i][j] != 0.0) a[i][j] += 1e-9 * uniform(rng, -1.0, 1.0);
  }
  const double far = r.huge_bound > 0 ? r.huge_bound : 10.0;

  // Columns: x* at the lower bound (d >= 0), at the upper bound (d <= 0) or between (d = 0).
  std::vector<double> x(n), d(n, 0.0), l(n), u(n);
  for (int j = 0; j < n; ++j) {
    const double kind = uniform(rng, 0.0, 1.0);
    l[j] = chance(rng, 0.2) ? -far : 0.0;
    u[j] = chance(rng, 0.3) ? kInf : (l[j] == 0.0 && !r.huge_bound ? uniform(rng, 1.0, 10.0) : far);
    const bool zero_multiplier = chance(rng, r.degenerate);
    if (kind < 0.4) {
      x[j] = l[j];
      d[j] = zero_multiplier ? 0.0 : uniform(rng, 0.1, 2.0);
    } else if (kind < 0.6 && std::isfinite(u[j])) {
      x[j] = u[j];
      d[j] = zero_multiplier ? 0.0 : -uniform(rng, 0.1, 2.0);
    } else {
      const double hi = std::isfinite(u[j]) ? std::min(u[j], l[j] + 10.0) : l[j] + 10.0;
      x[j] = uniform(rng, l[j], hi);
      if (x[j] <= l[j] || x[j] >= u[j]) x[j] = 0.5 * (l[j] + hi);
    }
  }
  // Rows: active at the lower side (y >= 0), the upper side (y <= 0), equalities, inactive.
  std::vector<double> act(m, 0.0), y(m, 0.0), rl(m), ru(m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) act[i] += a[i][j] * x[j];
  for (int i = 0; i < m; ++i) {
    const double kind = uniform(rng, 0.0, 1.0);
    const bool zero_multiplier = chance(rng, r.degenerate);
    const double slack = r.huge_bound > 0 ? r.huge_bound : uniform(rng, 0.5, 5.0);
    if (kind < 0.35) {
      rl[i] = act[i];
      ru[i] = chance(rng, 0.5) ? kInf : act[i] + slack;
      y[i] = zero_multiplier ? 0.0 : uniform(rng, 0.1, 2.0);
    } else if (kind < 0.55) {
      ru[i] = act[i];
      rl[i] = chance(rng, 0.5) ? -kInf : act[i] - slack;
      y[i] = zero_multiplier ? 0.0 : -uniform(rng, 0.1, 2.0);
    } else if (kind < 0.7) {
      rl[i] = ru[i] = act[i];
      y[i] = zero_multiplier ? 0.0 : uniform(rng, -2.0, 2.0);
    } else {
      rl[i] = act[i] - slack;
      ru[i] = chance(rng, 0.3) ? kInf : act[i] + slack;
    }
  }
  // c = A^T y + d: the optimality conditions hold at (x*, y*, d*).
  std::vector<double> c(d);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) c[j] += a[i][j] * y[i];
  double optimum = 0.0;
  for (int j = 0; j < n; ++j) optimum += c[j] * x[j];

  // Scaling: row i times R_i (bounds too), column j: x_j = C_j x'_j (entries and cost times
  // C_j, bounds divided by C_j). The optimum c^T x* is unchanged.
  std::vector<double> rs(m), cs(n);
  for (int i = 0; i < m; ++i) rs[i] = pow10(rng, r.log10_row_scale);
  for (int j = 0; j < n; ++j) cs[j] = pow10(rng, r.log10_col_scale);

  StressLp out;
  out.optimum = optimum;
  out.known.status = Status::Optimal;
  out.known.objective = optimum;
  for (int j = 0; j < n; ++j) out.known.x.push_back(x[j] / cs[j]);
  for (int j = 0; j < n; ++j) out.known.reduced_cost.push_back(d[j] * cs[j]);
  for (int i = 0; i < m; ++i) out.known.row_dual.push_back(y[i] / rs[i]);
  for (int j = 0; j < n; ++j)
    out.model.addColumn("x" + std::to_string(j), l[j] / cs[j], u[j] / cs[j], c[j] * cs[j]);
  for (int i = 0; i < m; ++i) {
    std::vector<int> cols;
    std::vector<double> vals;
    for (int j = 0; j < n; ++j)
      if (a[i][j] != 0.0) {
        cols.push_back(j);
        vals.push_back(a[i][j] * rs[i] * cs[j]);
      }
    out.model.addRow("r" + std::to_string(i), rl[i] * rs[i], ru[i] * rs[i], cols, vals);
  }
  return out;
}

/// The same LP plus a row that contradicts two rows active at their lower side: infeasible.
StressLp buildInfeasible(const Recipe& r, std::uint64_t seed) {
  StressLp lp = buildOptimal(r, seed);
  Model& m = lp.model;
  std::vector<int> lower_rows;
  for (int i = 0; i < m.numRows(); ++i)
    if (std::isfinite(m.rowLower()[i])) lower_rows.push_back(i);
  REQUIRE(lower_rows.size() >= 2);
  const int i1 = lower_rows.front(), j2 = lower_rows[lower_rows.size() / 2];
  // Row i1 + row j2 (each divided by its largest entry, so neither dominates): its activity is
  // >= rl_i1 / s1 + rl_j2 / s2 for every feasible x; the new upper bound is below that.
  const discern::core::SparseMatrix rows = m.matrix().transposed();
  auto scaleOf = [&](int i) {
    double s = 0.0;
    for (int k = rows.start[i]; k < rows.start[i + 1]; ++k) s = std::max(s, std::abs(rows.value[k]));
    return s;
  };
  const double s1 = scaleOf(i1), s2 = scaleOf(j2);
  std::vector<double> dense(m.numColumns(), 0.0);
  for (int k = rows.start[i1]; k < rows.start[i1 + 1]; ++k) dense[rows.index[k]] += rows.value[k] / s1;
  for (int k = rows.start[j2]; k < rows.start[j2 + 1]; ++k) dense[rows.index[k]] += rows.value[k] / s2;
  std::vector<int> cols;
  std::vector<double> vals;
  for (int j = 0; j < m.numColumns(); ++j)
    if (dense[j] != 0.0) {
      cols.push_back(j);
      vals.push_back(dense[j]);
    }
  const double floor_sum = m.rowLower()[i1] / s1 + m.rowLower()[j2] / s2;
  m.addRow("contradiction", -kInf, floor_sum - 0.1 * (1.0 + std::abs(floor_sum)), cols, vals);
  lp.expected = Status::Infeasible;
  return lp;
}

/// The same LP plus a column with cost -1 whose entries sit only on rows with no upper side
/// (positive entries) or no lower side (negative): it can grow without bound.
StressLp buildUnbounded(const Recipe& r, std::uint64_t seed) {
  StressLp lp = buildOptimal(r, seed);
  Model& m = lp.model;
  std::vector<int> cols;
  std::vector<double> vals;
  const int j = m.addColumn("ray", 0.0, kInf, -1.0);
  for (int i = 0; i < m.numRows(); ++i) {
    if (m.rowUpper()[i] == kInf && std::isfinite(m.rowLower()[i])) m.addCoefficient(i, j, 1.0);
    else if (m.rowLower()[i] == -kInf && std::isfinite(m.rowUpper()[i])) m.addCoefficient(i, j, -1.0);
  }
  lp.expected = Status::Unbounded;
  return lp;
}

struct Tally {
  int solved = 0;
  std::vector<std::string> trouble;  ///< the instances that ended in NumericalTrouble
};

/// Solves one instance and checks the rule; an honest NumericalTrouble is counted in the tally.
void solveAndCheck(const StressLp& lp, const discern::lp::Options& options, const std::string& what,
                   Tally& tally) {
  const discern::lp::Result res = discern::lp::solve(lp.model, options);
  INFO(what << ": status " << discern::core::toString(res.status) << ", expected "
            << discern::core::toString(lp.expected));
  if (res.status == Status::NumericalTrouble) {
    tally.trouble.push_back(what + ", expected " +
                            std::string(discern::core::toString(lp.expected)));
    return;
  }
  REQUIRE(res.status == lp.expected);
  const discern::lp::CheckReport report = discern::lp::checkResult(lp.model, res);
  INFO(report.summary());
  CHECK(report.ok);
  if (lp.expected == Status::Optimal) {
    INFO("objective " << res.objective << ", known optimum " << lp.optimum);
    CHECK(std::abs(res.objective - lp.optimum) <= 1e-6 * (1.0 + std::abs(lp.optimum)));
  }
  ++tally.solved;
}

/// Seeds per family: 6 solves each (3 variants, 2 option sets), so 144 LPs per family; all five
/// families take well under a second in a Release build. The seeds include LPs that call for
/// care: badly scaled ones that look unbounded without scaling (seeds 2000018, 3000021,
/// 10000042), Farkas rows at the edge of BTRAN noise (most infeasible variants), and
/// rounding-level infeasibilities that invite cycling (huge bounds 3000020, near singular
/// 13000052).
constexpr int kSeedsPerFamily = 24;

/// A stress family: its name, how its LPs are built, and how many of its 6 * kSeedsPerFamily
/// solves may end in NumericalTrouble: one more than the solver gives on these seeds, so that
/// any new trouble case fails the test.
struct Family {
  const char* name;
  Recipe recipe;
  int max_trouble;
};

const Family kFamilies[] = {
    {"badly scaled", {.log10_row_scale = 4, .log10_col_scale = 4}, 8},
    {"degenerate", {.rows = 30, .cols = 30, .degenerate = 0.8, .duplicate_rows = 4}, 1},
    {"huge bounds", {.huge_bound = 1e12}, 4},
    {"dense columns", {.rows = 40, .cols = 40, .density = 0.05, .dense_cols = 6}, 1},
    {"near singular", {.near_dependent_rows = 5, .duplicate_rows = 3}, 2},
};

const Family& family(std::string_view name) {
  for (const Family& f : kFamilies)
    if (name == f.name) return f;
  FAIL("no stress family " << name);
  return kFamilies[0];
}

/// Runs a family: kSeedsPerFamily seeds, each as optimal, infeasible and unbounded variant, with
/// the default options and with scaling and presolve off (the scaling must not be what saves
/// it). Reports the tally and every trouble case.
void runFamily(std::string_view family_name) {
  const Family& fam = family(family_name);
  const std::string name = fam.name;
  Tally tally;
  discern::lp::Options plain;
  plain.scale = false;
  plain.presolve = false;
  for (int k = 0; k < kSeedsPerFamily; ++k) {
    const std::uint64_t seed = 1000003ULL * static_cast<std::uint64_t>(k + 1) + name.size();
    const std::string what = name + " seed " + std::to_string(seed);
    const StressLp variants[] = {buildOptimal(fam.recipe, seed), buildInfeasible(fam.recipe, seed),
                                 buildUnbounded(fam.recipe, seed)};
    for (const StressLp& lp : variants) {
      solveAndCheck(lp, discern::lp::Options{}, what + " (default options)", tally);
      solveAndCheck(lp, plain, what + " (no scaling, no presolve)", tally);
    }
  }
  const int trouble = static_cast<int>(tally.trouble.size());
  const int total = tally.solved + trouble;
  WARN(name << ": " << tally.solved << " certified, " << trouble << " numerical trouble of "
            << total);
  for (const std::string& t : tally.trouble) WARN("numerical trouble: " << t);
  CHECK(total == 6 * kSeedsPerFamily);
  CHECK(trouble <= fam.max_trouble);
}

}  // namespace

TEST_CASE("stress: badly scaled LPs (entries 1e-8 .. 1e8) are certified or honest trouble", "[stress]") {
  runFamily("badly scaled");
}

TEST_CASE("stress: highly degenerate LPs (most active bounds with zero multiplier)", "[stress]") {
  runFamily("degenerate");
}

TEST_CASE("stress: huge finite bounds (1e12) are not mistaken for infinite ones", "[stress]") {
  runFamily("huge bounds");
}

TEST_CASE("stress: dense columns (entries in every row)", "[stress]") {
  runFamily("dense columns");
}

TEST_CASE("stress: near-singular bases (rows equal up to 1e-9, duplicates)", "[stress]") {
  runFamily("near singular");
}

TEST_CASE("stress: the constructions are optimal by their own certificates", "[stress]") {
  // The known answers come from the construction, not from the solver: the checker accepts
  // (x*, y*, d*) as an optimal pair of the LPs of the default recipe and of every family.
  std::vector<Recipe> recipes = {Recipe{}};
  for (const Family& f : kFamilies) recipes.push_back(f.recipe);
  for (const Recipe& r : recipes)
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const StressLp lp = buildOptimal(r, seed);
      const discern::lp::CheckReport report = discern::lp::checkResult(lp.model, lp.known);
      INFO("seed " << seed << ": " << report.summary());
      CHECK(report.ok);
    }
}
