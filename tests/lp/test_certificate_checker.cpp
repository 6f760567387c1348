/// Tests of lp::checkResult, the independent certificate checker.
///
/// The reference optimal pairs come from brute force, not from any solver: for a small LP
///     min/max c^T x + c0,  rl <= A x <= ru,  l <= x <= u
/// every choice of n linearly independent active constraints (a row or a column at one of its
/// finite bounds) is a basis; its vertex x solves B x = b, its multipliers solve B^T lam = c.
/// A basis whose x is feasible and whose multipliers have the signs of lp_result.hpp is optimal
/// (weak duality), and we cross-check its objective against the best of all feasible vertices.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <catch2/catch.hpp>

#include "core/model.hpp"
#include "lp/certificate_checker.hpp"
#include "tests/support/combinations.hpp"

using discern::core::kInf;
using discern::core::Model;
using discern::core::ObjectiveSense;
using discern::core::Status;
using discern::lp::Check;
using discern::lp::CheckReport;
using discern::lp::checkResult;
using discern::lp::CheckTolerances;
using discern::lp::Result;

namespace {

/// A small dense LP, kept apart from core::Model so that it can be rebuilt with changes.
struct DenseLp {
  Eigen::MatrixXd a;  // m x n
  Eigen::VectorXd c;
  double c0 = 0.0;
  std::vector<double> l, u, rl, ru;
  bool maximize = false;

  int rows() const { return static_cast<int>(a.rows()); }
  int cols() const { return static_cast<int>(a.cols()); }
  double sigma() const { return maximize ? -1.0 : 1.0; }

  Model model(double cost_scale = 1.0) const {
    Model m;
    m.setSense(maximize ? ObjectiveSense::Maximize : ObjectiveSense::Minimize);
    m.setObjectiveConstant(c0 * cost_scale);
    for (int j = 0; j < cols(); ++j)
      m.addColumn("x" + std::to_string(j), l[j], u[j], c[j] * cost_scale);
    for (int i = 0; i < rows(); ++i) {
      std::vector<int> idx;
      std::vector<double> val;
      for (int j = 0; j < cols(); ++j)
        if (a(i, j) != 0.0) {
          idx.push_back(j);
          val.push_back(a(i, j));
        }
      m.addRow("r" + std::to_string(i), rl[i], ru[i], idx, val);
    }
    return m;
  }
};

std::vector<double> toStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }
Eigen::VectorXd toEigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// One constraint that can be active at a vertex: normal^T x = rhs.
struct Active {
  bool is_row;
  int index;
  int kind;  // -1: at lower bound, +1: at upper bound, 0: equality / fixed
  Eigen::VectorXd normal;
  double rhs;
};

std::vector<Active> activeCandidates(const DenseLp& lp) {
  std::vector<Active> out;
  const int n = lp.cols();
  auto add = [&](bool is_row, int idx, double lo, double up, const Eigen::VectorXd& normal) {
    if (lo == up) {
      out.push_back({is_row, idx, 0, normal, lo});
      return;
    }
    if (std::isfinite(lo)) out.push_back({is_row, idx, -1, normal, lo});
    if (std::isfinite(up)) out.push_back({is_row, idx, +1, normal, up});
  };
  for (int i = 0; i < lp.rows(); ++i) add(true, i, lp.rl[i], lp.ru[i], lp.a.row(i).transpose());
  for (int j = 0; j < n; ++j) add(false, j, lp.l[j], lp.u[j], Eigen::VectorXd::Unit(n, j));
  return out;
}

/// True if the feasible set can have vertices: the normals of all finite bounds span R^n.
bool pointed(const DenseLp& lp) {
  const auto cand = activeCandidates(lp);
  if (cand.empty()) return false;
  Eigen::MatrixXd all(static_cast<Eigen::Index>(cand.size()), lp.cols());
  for (std::size_t k = 0; k < cand.size(); ++k) all.row(k) = cand[k].normal.transpose();
  Eigen::FullPivLU<Eigen::MatrixXd> lu(all);
  lu.setThreshold(1e-9);
  return lu.rank() == lp.cols();
}

bool primalFeasible(const DenseLp& lp, const Eigen::VectorXd& x, double tol = 1e-9) {
  for (int j = 0; j < lp.cols(); ++j)
    if (x(j) < lp.l[j] - tol * (1 + std::fabs(lp.l[j])) ||
        x(j) > lp.u[j] + tol * (1 + std::fabs(lp.u[j])))
      return false;
  const Eigen::VectorXd ax = lp.a * x;
  for (int i = 0; i < lp.rows(); ++i)
    if (ax(i) < lp.rl[i] - tol * (1 + std::fabs(lp.rl[i])) ||
        ax(i) > lp.ru[i] + tol * (1 + std::fabs(lp.ru[i])))
      return false;
  return true;
}

struct BruteForce {
  int feasible_vertices = 0;
  double best = 0.0;  // best objective over feasible vertices (model sense)
  std::vector<Eigen::VectorXd> vertices;
  std::vector<double> vertex_objective;
  bool has_pair = false;  // a basis that is primal and dual feasible
  Eigen::VectorXd x, y, d;
  double pair_objective = 0.0;
};

/// Enumerates all n-subsets of the candidate active constraints.
BruteForce enumerate(const DenseLp& lp) {
  BruteForce bf;
  const int n = lp.cols();
  const auto cand = activeCandidates(lp);
  const int k = static_cast<int>(cand.size());
  if (k < n) return bf;
  std::vector<int> pick(n);
  for (int t = 0; t < n; ++t) pick[t] = t;
  const double sigma = lp.sigma();
  while (true) {
    Eigen::MatrixXd b(n, n);
    Eigen::VectorXd rhs(n);
    for (int t = 0; t < n; ++t) {
      b.row(t) = cand[pick[t]].normal.transpose();
      rhs(t) = cand[pick[t]].rhs;
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(b);
    lu.setThreshold(1e-10);
    if (lu.rank() == n) {
      const Eigen::VectorXd x = lu.solve(rhs);
      if (primalFeasible(lp, x)) {
        const double obj = lp.c.dot(x) + lp.c0;
        if (bf.feasible_vertices == 0 || sigma * obj < sigma * bf.best) bf.best = obj;
        ++bf.feasible_vertices;
        bf.vertices.push_back(x);
        bf.vertex_objective.push_back(obj);
        // multipliers: c = B^T lam; signs (min form): lower >= 0, upper <= 0, equality free
        const Eigen::VectorXd lam = b.transpose().fullPivLu().solve(lp.c);
        bool dual_ok = (b.transpose() * lam - lp.c).norm() <= 1e-9 * (1 + lp.c.norm());
        for (int t = 0; t < n && dual_ok; ++t) {
          const int kind = cand[pick[t]].kind;
          if (kind == -1 && sigma * lam(t) < -1e-9) dual_ok = false;
          if (kind == +1 && sigma * lam(t) > 1e-9) dual_ok = false;
        }
        if (dual_ok && !bf.has_pair) {
          bf.has_pair = true;
          bf.x = x;
          bf.y = Eigen::VectorXd::Zero(lp.rows());
          bf.d = Eigen::VectorXd::Zero(n);
          for (int t = 0; t < n; ++t) {
            const Active& c = cand[pick[t]];
            (c.is_row ? bf.y : bf.d)(c.index) += lam(t);
          }
          bf.pair_objective = obj;
        }
      }
    }
    if (!discern::test::nextCombination(pick, k)) break;
  }
  return bf;
}

/// Random LP with mixed bound types: columns boxed / lower / upper / free / fixed, rows
/// >= / <= / ranged / equality / free; integer data so the vertices are exact rationals.
DenseLp randomLp(std::mt19937& rng) {
  std::uniform_int_distribution<int> rows_d(2, 6), cols_d(2, 4), coef(-5, 5), small(-4, 4),
      width(0, 5), kind(0, 99);
  DenseLp lp;
  const int m = rows_d(rng), n = cols_d(rng);
  lp.a = Eigen::MatrixXd::Zero(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      if (kind(rng) < 65) lp.a(i, j) = coef(rng);
  lp.c.resize(n);
  for (int j = 0; j < n; ++j) lp.c(j) = coef(rng);
  lp.c0 = small(rng);
  lp.maximize = kind(rng) < 50;
  for (int j = 0; j < n; ++j) {
    const int t = kind(rng);
    const double lo = small(rng), hi = lo + width(rng);
    if (t < 45) { lp.l.push_back(lo); lp.u.push_back(hi); }
    else if (t < 70) { lp.l.push_back(lo); lp.u.push_back(kInf); }
    else if (t < 82) { lp.l.push_back(-kInf); lp.u.push_back(hi); }
    else if (t < 94) { lp.l.push_back(-kInf); lp.u.push_back(kInf); }
    else { lp.l.push_back(lo); lp.u.push_back(lo); }
  }
  for (int i = 0; i < m; ++i) {
    const int t = kind(rng);
    const double lo = 2 * small(rng), hi = lo + 2 * width(rng);
    if (t < 30) { lp.rl.push_back(lo); lp.ru.push_back(kInf); }
    else if (t < 60) { lp.rl.push_back(-kInf); lp.ru.push_back(hi); }
    else if (t < 80) { lp.rl.push_back(lo); lp.ru.push_back(hi); }
    else if (t < 90) { lp.rl.push_back(lo); lp.ru.push_back(lo); }
    else { lp.rl.push_back(-kInf); lp.ru.push_back(kInf); }
  }
  return lp;
}

Result optimalResult(const DenseLp& lp, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                     double cost_scale = 1.0) {
  Result r;
  r.status = Status::Optimal;
  r.x = toStd(x);
  r.row_activity = toStd(lp.a * x);
  r.row_dual = toStd(y * cost_scale);
  r.reduced_cost = toStd(lp.c * cost_scale - lp.a.transpose() * (y * cost_scale));
  r.objective = cost_scale * (lp.c.dot(x) + lp.c0);
  return r;
}

/// An m x n matrix whose entries are, with chance 1/2 each, 0 or an integer in [-4, 4].
Eigen::MatrixXd halfSparseMatrix(std::mt19937& rng, int m, int n) {
  std::uniform_int_distribution<int> coef(-4, 4), coin(0, 1);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = coin(rng) ? coef(rng) : 0;
  return a;
}

std::set<Check> checksOf(const CheckReport& rep) {
  std::set<Check> s;
  for (const auto& f : rep.details) s.insert(f.check);
  return s;
}

}  // namespace

// ------------------------------------------------------------------------------------------
TEST_CASE("random LPs: brute-force optimal pairs are accepted, perturbed ones rejected",
          "[certificate_checker]") {
  std::mt19937 rng(20261214);
  int accepted = 0, attempts = 0;
  int n_col_moved = 0, n_row_sign = 0, n_col_sign = 0, n_gap = 0, n_ranged_flip = 0, n_max = 0;
  while (accepted < 300 && attempts < 50000) {
    ++attempts;
    const DenseLp lp = randomLp(rng);
    if (!pointed(lp)) continue;
    const BruteForce bf = enumerate(lp);
    if (!bf.has_pair) continue;  // infeasible or unbounded: no optimal basis
    ++accepted;
    if (lp.maximize) ++n_max;
    const Model model = lp.model();
    const double sigma = lp.sigma();
    INFO("LP #" << accepted << " (" << lp.rows() << "x" << lp.cols()
                << (lp.maximize ? ", max" : ", min") << ")");

    // independent cross-check of the reference: the primal-dual feasible basis attains the best
    // objective over all feasible vertices
    REQUIRE(bf.pair_objective == Approx(bf.best).margin(1e-9));

    // (1) the exact pair passes, and D, P are what we know they are
    const Result exact = optimalResult(lp, bf.x, bf.y);
    const CheckReport ok = checkResult(model, exact);
    INFO(ok.summary());
    REQUIRE(ok.ok);
    REQUIRE(ok.primal_objective == Approx(bf.best).margin(1e-9));
    REQUIRE(ok.dual_objective == Approx(bf.best).margin(1e-9));
    REQUIRE(ok.relative_gap < 1e-12);

    // (2) costs scaled by 1e6 and 1e-6 (duals scale with them): still accepted
    for (double scale : {1e6, 1e-6}) {
      const CheckReport s = checkResult(lp.model(scale), optimalResult(lp, bf.x, bf.y, scale));
      INFO("cost scale " << scale << ": " << s.summary());
      REQUIRE(s.ok);
    }

    // (3) wrong reported objective: exactly the objective check fails, by the amount we set
    {
      Result r = exact;
      r.objective += 1e-3 * (1 + std::fabs(r.objective));
      const CheckReport rep = checkResult(model, r);
      REQUIRE(checksOf(rep) == std::set<Check>{Check::Objective});
      REQUIRE(rep.details[0].amount ==
              Approx(1e-3 * (1 + std::fabs(exact.objective)) / (1 + std::fabs(exact.objective))));
    }

    // (4) a reported reduced cost that is not c - A^T y
    {
      Result r = exact;
      r.reduced_cost[0] += 0.5;
      REQUIRE(checksOf(checkResult(model, r)) == std::set<Check>{Check::ReducedCost});
    }

    // (5) a primal point moved outside a finite column bound
    for (int j = 0; j < lp.cols(); ++j) {
      if (!std::isfinite(lp.l[j])) continue;
      Result r = exact;
      const double shift = 0.01 * (1 + std::fabs(lp.l[j]));
      r.x[j] = lp.l[j] - shift;
      const CheckReport rep = checkResult(model, r);
      REQUIRE(rep.failed(Check::ColumnBound));
      REQUIRE_FALSE(rep.ok);
      const auto it = std::find_if(rep.details.begin(), rep.details.end(),
                                   [](const auto& f) { return f.check == Check::ColumnBound; });
      REQUIRE(it->index == j);
      REQUIRE(it->amount == Approx(0.01));
      ++n_col_moved;
      break;
    }

    // (6) a row dual flipped to point at an infinite row bound (reported d kept consistent)
    for (int i = 0; i < lp.rows(); ++i) {
      const bool one_sided = std::isfinite(lp.rl[i]) != std::isfinite(lp.ru[i]);
      const bool ranged = std::isfinite(lp.rl[i]) && std::isfinite(lp.ru[i]) && lp.rl[i] < lp.ru[i];
      if (std::fabs(bf.y(i)) < 1e-3 || lp.a.row(i).norm() == 0.0) continue;
      Eigen::VectorXd y = bf.y;
      y(i) = -y(i);
      const CheckReport rep = checkResult(model, optimalResult(lp, bf.x, y));
      // (an equality row may accept the flip: with fixed columns any y can be optimal)
      if (one_sided) {
        REQUIRE_FALSE(rep.ok);
        REQUIRE(rep.failed(Check::DualSignRow));
        ++n_row_sign;
      } else if (ranged) {
        // a sign-feasible but non-complementary dual: the row's complementarity term becomes
        // |y_i| (ru_i - rl_i) > 0, caught by the gap (or by the columns' signs)
        REQUIRE_FALSE(rep.ok);
        REQUIRE((rep.failed(Check::DualityGap) || rep.failed(Check::DualSignColumn)));
        ++n_ranged_flip;
      }
    }

    // (7) a reduced cost of the wrong sign on a column with one infinite bound: change y_i by
    //     2 d_j / A_ij, which turns d_j into -d_j
    for (int j = 0; j < lp.cols(); ++j) {
      const bool one_sided = std::isfinite(lp.l[j]) != std::isfinite(lp.u[j]);
      if (!one_sided || std::fabs(bf.d(j)) < 1e-3) continue;
      int row = -1;
      for (int i = 0; i < lp.rows(); ++i)
        if (lp.a(i, j) != 0.0) row = i;
      if (row < 0) continue;
      Eigen::VectorXd y = bf.y;
      y(row) += 2 * bf.d(j) / lp.a(row, j);
      const Result r = optimalResult(lp, bf.x, y);
      REQUIRE(r.reduced_cost[j] == Approx(-bf.d(j)));
      const CheckReport rep = checkResult(model, r);
      REQUIRE(rep.failed(Check::DualSignColumn));
      ++n_col_sign;
      break;
    }

    // (8) a worse feasible vertex with the optimal dual: primal and dual feasible, so only the
    //     gap fails, and it equals |P' - D| / (1 + |P'|) with D the optimum
    for (std::size_t v = 0; v < bf.vertices.size(); ++v) {
      const double pv = bf.vertex_objective[v];
      if (sigma * (pv - bf.best) < 1e-3 * (1 + std::fabs(bf.best))) continue;
      const CheckReport rep = checkResult(model, optimalResult(lp, bf.vertices[v], bf.y));
      INFO(rep.summary());
      REQUIRE(checksOf(rep) == std::set<Check>{Check::DualityGap});
      REQUIRE(rep.dual_objective == Approx(bf.best).margin(1e-9));
      REQUIRE(rep.relative_gap == Approx(std::fabs(pv - bf.best) / (1 + std::fabs(pv))));
      ++n_gap;
      break;
    }
  }
  INFO("attempts " << attempts);
  REQUIRE(accepted == 300);
  // the perturbations were really exercised
  CHECK(n_max >= 50);
  CHECK(n_col_moved >= 100);
  CHECK(n_row_sign >= 30);
  CHECK(n_ranged_flip >= 10);
  CHECK(n_col_sign >= 30);
  CHECK(n_gap >= 100);
}

// ------------------------------------------------------------------------------------------
TEST_CASE("hand-built optimal pairs, min and max, objective constant", "[certificate_checker]") {
  // min -x - y + 10  s.t.  x + 2y <= 4,  3x + y <= 6,  x, y >= 0.  Optimum (1.6, 1.2), P = 7.2;
  // both rows at their upper bounds with y = (-0.4, -0.2): c = A^T y, d = 0.
  Model m;
  m.addColumn("x", 0, kInf, -1);
  m.addColumn("y", 0, kInf, -1);
  m.addRow("a", -kInf, 4, {0, 1}, {1, 2});
  m.addRow("b", -kInf, 6, {0, 1}, {3, 1});
  m.setObjectiveConstant(10);
  Result r;
  r.status = Status::Optimal;
  r.x = {1.6, 1.2};
  r.row_dual = {-0.4, -0.2};
  r.objective = 7.2;
  CheckReport rep = checkResult(m, r);
  INFO(rep.summary());
  REQUIRE(rep.ok);
  REQUIRE(rep.dual_objective == Approx(7.2));  // -0.4*4 - 0.2*6 + 10

  SECTION("objective without the constant is rejected") {
    r.objective = -2.8;
    rep = checkResult(m, r);
    REQUIRE(checksOf(rep) == std::set<Check>{Check::Objective});
    REQUIRE(rep.summary().find("objective_mismatch") != std::string::npos);
  }
  SECTION("the same as a maximisation: duals flip sign") {
    m.setSense(ObjectiveSense::Maximize);
    m.setCost(0, 1);
    m.setCost(1, 1);
    m.setObjectiveConstant(0);
    r.objective = 2.8;
    r.row_dual = {0.4, 0.2};
    REQUIRE(checkResult(m, r).ok);
    r.row_dual = {-0.4, -0.2};  // min-signed duals in a max problem
    rep = checkResult(m, r);
    REQUIRE(rep.failed(Check::DualSignRow));
    REQUIRE(rep.failures.front().rfind("dual_sign_row", 0) == 0);
  }
  SECTION("a suboptimal vertex (0, 2) with the optimal duals: gap") {
    r.x = {0, 2};
    r.objective = 8;
    rep = checkResult(m, r);
    REQUIRE(checksOf(rep) == std::set<Check>{Check::DualityGap});
    REQUIRE(rep.relative_gap == Approx(0.8 / 9));
  }
  SECTION("tolerance edges: 1e-8 relative outside a row bound passes, 1e-4 fails") {
    r.x = {1.6 + 4e-8, 1.2};  // row b: 6 + 1.2e-7 -> relative 1.2e-7/7
    r.objective = 7.2 - 4e-8;
    REQUIRE(checkResult(m, r).ok);
    r.x = {1.6 + 1e-3, 1.2};
    r.objective = 7.2 - 1e-3;
    rep = checkResult(m, r);
    REQUIRE(rep.failed(Check::RowBound));
    REQUIRE(rep.primal_violation == Approx(3e-3 / 7));
  }
  SECTION("missing or non-finite data") {
    r.row_dual.clear();
    REQUIRE(checkResult(m, r).failed(Check::Sizes));
    r.row_dual = {-0.4, -0.2};
    r.x = {std::nan(""), 1.2};
    REQUIRE(checkResult(m, r).failed(Check::NotFinite));
  }
  SECTION("reported row activity must be A x") {
    r.row_activity = {4, 6};
    REQUIRE(checkResult(m, r).ok);
    r.row_activity = {4, 5};
    REQUIRE(checksOf(checkResult(m, r)) == std::set<Check>{Check::RowActivity});
  }
}

TEST_CASE("dual sign checks on columns and free rows", "[certificate_checker]") {
  // min x + y  s.t.  x + y >= 1,  free row x - y,  x, y >= 0.  Optimum P = 1, y_row = 1, d = 0.
  Model m;
  m.addColumn("x", 0, kInf, 1);
  m.addColumn("y", 0, kInf, 1);
  m.addRow("cover", 1, kInf, {0, 1}, {1, 1});
  m.addRow("free", -kInf, kInf, {0, 1}, {1, -1});
  Result r;
  r.status = Status::Optimal;
  r.x = {0.5, 0.5};
  r.row_dual = {1, 0};
  r.objective = 1;
  REQUIRE(checkResult(m, r).ok);

  r.row_dual = {2, 0};  // d = (-1, -1) < 0 on columns without upper bounds
  CheckReport rep = checkResult(m, r);
  REQUIRE(rep.failed(Check::DualSignColumn));
  REQUIRE(rep.details[0].count == 2);
  REQUIRE(rep.dual_violation == Approx(1.0 / 3));  // |d_j| / (1 + max(|c_j|, |A_ij y_i|))

  r.row_dual = {1, 0.25};  // a multiplier on a free row
  rep = checkResult(m, r);
  REQUIRE(rep.failed(Check::DualSignRow));
  REQUIRE(rep.details[0].index == 1);
}

// ------------------------------------------------------------------------------------------
TEST_CASE("Farkas certificates of hand-built infeasible LPs", "[certificate_checker]") {
  SECTION("x + y >= 3 with x, y in [0, 1]") {
    Model m;
    m.addColumn("x", 0, 1, 0);
    m.addColumn("y", 0, 1, 0);
    m.addRow("r", 3, kInf, {0, 1}, {1, 1});
    Result r;
    r.status = Status::Infeasible;
    r.farkas_row = {1};
    CheckReport rep = checkResult(m, r);
    INFO(rep.summary());
    REQUIRE(rep.ok);
    // lower = 3, upper = 2, S = 3 + 1 + 1
    REQUIRE(rep.farkas_margin == Approx(1.0 / 6));
    r.farkas_row = {2.5e7};  // any positive multiple
    REQUIRE(checkResult(m, r).ok);
    r.farkas_row = {-1};  // points at ru = +inf
    REQUIRE(checkResult(m, r).failed(Check::FarkasRowBound));
    r.farkas_row = {0};
    REQUIRE(checkResult(m, r).failed(Check::FarkasEmpty));
    r.farkas_row = {};
    REQUIRE(checkResult(m, r).failed(Check::Sizes));
  }
  SECTION("a ranged row and a <= row") {
    // 2 <= x + y <= 5, x - y <= -4, x, y in [0, 1]: x - y >= -1 contradicts row 2.
    Model m;
    m.addColumn("x", 0, 1, 1);
    m.addColumn("y", 0, 1, 1);
    m.addRow("ranged", 2, 5, {0, 1}, {1, 1});
    m.addRow("le", -kInf, -4, {0, 1}, {1, -1});
    Result r;
    r.status = Status::Infeasible;
    r.farkas_row = {0, -1};  // lower = 4, z = (-1, 1), upper = 0 + 1
    REQUIRE(checkResult(m, r).ok);
    r.farkas_row = {0, 1};
    REQUIRE(checkResult(m, r).failed(Check::FarkasRowBound));
    r.farkas_row = {1, 0};  // lower = 2 = upper: no proof (the LP without row 2 is feasible)
    CheckReport rep = checkResult(m, r);
    REQUIRE(checksOf(rep) == std::set<Check>{Check::FarkasMargin});
    REQUIRE(rep.farkas_margin == Approx(0.0).margin(1e-15));
  }
  SECTION("equality rows with a free column") {
    // x + w = 1 and x + w = 3, x >= 0, w free: y = (-1, 1) gives z = 0, lower = 2.
    Model m;
    m.addColumn("x", 0, kInf, 0);
    m.addColumn("w", -kInf, kInf, 0);
    m.addRow("e1", 1, 1, {0, 1}, {1, 1});
    m.addRow("e2", 3, 3, {0, 1}, {1, 1});
    Result r;
    r.status = Status::Infeasible;
    r.farkas_row = {-1, 1};
    REQUIRE(checkResult(m, r).ok);
    r.farkas_row = {0, 1};  // z_w = 1 on a free column
    CheckReport rep = checkResult(m, r);
    REQUIRE(rep.failed(Check::FarkasColumnBound));
    REQUIRE(rep.farkas_margin == -kInf);
  }
  SECTION("rounding-level z_j on a free column is treated as zero") {
    // 0.1 w + x >= 2, 0.2 w >= 0, 0.3 w <= 0, x in [0, 1], w free: w = 0, x >= 2: infeasible.
    // y = (1, 1, -1): z_w = 0.1 + 0.2 - 0.3 = 5.55e-17 in floating point, z_x = 1.
    Model m;
    m.addColumn("x", 0, 1, 0);
    m.addColumn("w", -kInf, kInf, 0);
    m.addRow("a", 2, kInf, {0, 1}, {1, 0.1});
    m.addRow("b", 0, kInf, {1}, {0.2});
    m.addRow("c", -kInf, 0, {1}, {0.3});
    Result r;
    r.status = Status::Infeasible;
    r.farkas_row = {1, 1, -1};
    CheckReport rep = checkResult(m, r);
    INFO(rep.summary());
    REQUIRE(rep.ok);
    REQUIRE(rep.farkas_dropped > 0.0);
    REQUIRE_FALSE(rep.notes.empty());
    CheckTolerances strict;
    strict.dual = 0.0;
    REQUIRE(checkResult(m, r, strict).failed(Check::FarkasColumnBound));
    // and a tiny y_i on a row whose needed bound is infinite is cleaned away
    r.farkas_row = {1, 1, -1};
    m.addRow("free", -kInf, kInf, {0}, {1});
    r.farkas_row.push_back(1e-9);
    REQUIRE(checkResult(m, r).ok);
    r.farkas_row.back() = 1e-2;
    REQUIRE(checkResult(m, r).failed(Check::FarkasRowBound));
  }
}

TEST_CASE("random infeasible LPs built around a Farkas vector", "[certificate_checker]") {
  // Choose A and y, then bounds with lower(y) - upper(A^T y) = +1 (a certificate) or -1/2 (not
  // one). Vertex enumeration confirms independently that the first kind has no feasible point.
  std::mt19937 rng(4242);
  std::uniform_int_distribution<int> rows_d(2, 5), cols_d(2, 4), yv(-3, 3),
      bnd(-5, 5), width(0, 4), coin(0, 1);
  int checked = 0, confirmed = 0;
  for (int trial = 0; trial < 200; ++trial) {
    DenseLp lp;
    const int m = rows_d(rng), n = cols_d(rng);
    lp.a = halfSparseMatrix(rng, m, n);
    Eigen::VectorXd y(m);
    for (int i = 0; i < m; ++i) y(i) = yv(rng);
    if (y.cwiseAbs().maxCoeff() == 0) y(0) = 1;
    const Eigen::VectorXd z = lp.a.transpose() * y;
    lp.c = Eigen::VectorXd::Zero(n);
    lp.maximize = coin(rng);
    for (int j = 0; j < n; ++j) {  // the bound z_j points at must be finite
      const double lo = bnd(rng), hi = lo + width(rng);
      lp.l.push_back(z(j) < 0 || coin(rng) ? lo : -kInf);
      lp.u.push_back(z(j) > 0 || coin(rng) ? hi : kInf);
    }
    for (int i = 0; i < m; ++i) {  // the bound y_i points at must be finite
      const double lo = bnd(rng), hi = lo + width(rng);
      lp.rl.push_back(y(i) > 0 || coin(rng) ? lo : -kInf);
      lp.ru.push_back(y(i) < 0 || coin(rng) ? hi : kInf);
    }
    auto lowerY = [&] {
      double s = 0;
      for (int i = 0; i < m; ++i) s += y(i) > 0 ? y(i) * lp.rl[i] : y(i) < 0 ? y(i) * lp.ru[i] : 0;
      return s;
    };
    double upper = 0;
    for (int j = 0; j < n; ++j) upper += z(j) > 0 ? z(j) * lp.u[j] : z(j) < 0 ? z(j) * lp.l[j] : 0;
    // shift the bound of the first row with y_k != 0 to set the margin
    int k = 0;
    while (y(k) == 0) ++k;
    auto setMargin = [&](double target) {
      const double delta = (target - (lowerY() - upper)) / y(k);  // y_k * b_k grows by target - margin
      if (y(k) > 0) {
        lp.rl[k] += delta;
        if (lp.ru[k] < lp.rl[k]) lp.ru[k] = lp.rl[k] + 1;
      } else {
        lp.ru[k] += delta;
        if (lp.rl[k] > lp.ru[k]) lp.rl[k] = lp.ru[k] - 1;
      }
    };
    setMargin(1.0);
    REQUIRE(lowerY() - upper == Approx(1.0));
    Result r;
    r.status = Status::Infeasible;
    r.farkas_row = toStd(y);
    CheckReport rep = checkResult(lp.model(), r);
    INFO(rep.summary());
    REQUIRE(rep.ok);
    REQUIRE(rep.farkas_margin > 0);
    if (pointed(lp)) {  // a nonempty pointed polyhedron has a vertex
      REQUIRE(enumerate(lp).feasible_vertices == 0);
      ++confirmed;
    }
    r.farkas_row = toStd(-y);  // the opposite vector is never a certificate here
    REQUIRE_FALSE(checkResult(lp.model(), r).ok);

    setMargin(-0.5);
    r.farkas_row = toStd(y);
    rep = checkResult(lp.model(), r);
    REQUIRE(checksOf(rep) == std::set<Check>{Check::FarkasMargin});
    REQUIRE(rep.farkas_margin < 0);
    ++checked;
  }
  REQUIRE(checked == 200);
  CHECK(confirmed >= 50);
}

// ------------------------------------------------------------------------------------------
TEST_CASE("unbounded: hand-built rays", "[certificate_checker]") {
  // min -x  s.t.  x - y <= 1,  x, y >= 0: feasible x = (0, 0), ray (1, 1) with A r = 0.
  Model m;
  m.addColumn("x", 0, kInf, -1);
  m.addColumn("y", 0, kInf, 0);
  m.addRow("r", -kInf, 1, {0, 1}, {1, -1});
  Result r;
  r.status = Status::Unbounded;
  r.x = {0, 0};
  r.primal_ray = {1, 1};
  CheckReport rep = checkResult(m, r);
  INFO(rep.summary());
  REQUIRE(rep.ok);
  REQUIRE(rep.ray_descent == Approx(-1.0));

  r.primal_ray = {3e5, 3e5};  // any positive multiple
  REQUIRE(checkResult(m, r).ok);
  r.primal_ray = {-1, -1};  // leaves x, y >= 0 and increases the objective
  rep = checkResult(m, r);
  REQUIRE(checksOf(rep) == std::set<Check>{Check::RayColumnBound, Check::RayDirection});
  r.primal_ray = {1, 0};  // A r = 1 > 0 against ru = 1
  rep = checkResult(m, r);
  REQUIRE(checksOf(rep) == std::set<Check>{Check::RayRowBound});
  r.primal_ray = {0, 1};  // a recession direction, but c^T r = 0
  REQUIRE(checksOf(checkResult(m, r)) == std::set<Check>{Check::RayDirection});
  r.primal_ray = {0, 0};
  REQUIRE(checkResult(m, r).failed(Check::RayEmpty));

  r.primal_ray = {1, 1};
  r.x = {2, 0};  // infeasible starting point
  REQUIRE(checksOf(checkResult(m, r)) == std::set<Check>{Check::RowBound});

  SECTION("as a maximisation the ray must increase c^T x") {
    m.setSense(ObjectiveSense::Maximize);
    r.x = {0, 0};
    REQUIRE(checkResult(m, r).failed(Check::RayDirection));
    m.setCost(0, 1);
    REQUIRE(checkResult(m, r).ok);
  }
  SECTION("dual infeasible: the ray alone") {
    r.status = Status::DualInfeasible;
    r.x.clear();
    REQUIRE(checkResult(m, r).ok);
  }
}

TEST_CASE("random unbounded LPs built around a ray", "[certificate_checker]") {
  // Choose A, a point x0 and a ray r; bounds that contain x0 and are infinite exactly where r
  // (or A r) moves; costs with sigma c^T r < 0. Independently: x0 + t r stays feasible and the
  // objective improves without bound.
  std::mt19937 rng(777);
  std::uniform_int_distribution<int> rows_d(1, 5), cols_d(2, 5), coef(-4, 4), rv(-2, 2),
      xv(-3, 3), width(0, 4), coin(0, 1);
  int tested_bound = 0;
  for (int trial = 0; trial < 200; ++trial) {
    DenseLp lp;
    const int m = rows_d(rng), n = cols_d(rng);
    lp.a = halfSparseMatrix(rng, m, n);
    Eigen::VectorXd x0(n), ray(n), c(n);
    for (int j = 0; j < n; ++j) {
      x0(j) = xv(rng);
      ray(j) = rv(rng);
      c(j) = coef(rng);
    }
    if (ray.cwiseAbs().maxCoeff() == 0) ray(0) = 1;
    lp.maximize = coin(rng);
    const double sigma = lp.sigma();
    if (sigma * c.dot(ray) >= 0) {  // make the ray improving
      int j = 0;
      while (ray(j) == 0) ++j;
      c(j) -= sigma * (sigma * c.dot(ray) + 1) / ray(j);
    }
    lp.c = c;
    for (int j = 0; j < n; ++j) {
      lp.l.push_back(ray(j) < 0 ? -kInf : x0(j) - width(rng));
      lp.u.push_back(ray(j) > 0 ? kInf : x0(j) + width(rng));
    }
    const Eigen::VectorXd ax = lp.a * x0, ar = lp.a * ray;
    for (int i = 0; i < m; ++i) {
      lp.rl.push_back(ar(i) < 0 ? -kInf : ax(i) - width(rng));
      lp.ru.push_back(ar(i) > 0 ? kInf : ax(i) + width(rng));
    }
    // independent: far along the ray the point is feasible and the objective improves
    REQUIRE(sigma * c.dot(ray) < 0);
    REQUIRE(primalFeasible(lp, x0 + 1e3 * ray));

    Result r;
    r.status = Status::Unbounded;
    r.x = toStd(x0);
    r.primal_ray = toStd(ray);
    const Model model = lp.model();
    CheckReport rep = checkResult(model, r);
    INFO(rep.summary());
    REQUIRE(rep.ok);

    // the opposite sense: the same ray now worsens the objective
    DenseLp flipped = lp;
    flipped.maximize = !lp.maximize;
    REQUIRE(checksOf(checkResult(flipped.model(), r)) == std::set<Check>{Check::RayDirection});

    // a ray component pushed against a finite upper bound
    for (int j = 0; j < n; ++j) {
      if (!std::isfinite(lp.u[j])) continue;
      Result bad = r;
      bad.primal_ray[j] = ray.cwiseAbs().maxCoeff();
      rep = checkResult(model, bad);
      REQUIRE(rep.failed(Check::RayColumnBound));
      ++tested_bound;
      break;
    }
  }
  CHECK(tested_bound >= 100);
}

TEST_CASE("statuses without a claim, and Feasible", "[certificate_checker]") {
  Model m;
  m.addColumn("x", 0, 1, 1);
  m.addRow("r", 0.5, kInf, {0}, {1});
  Result r;
  for (Status s : {Status::NotSolved, Status::IterationLimit, Status::TimeLimit,
                   Status::NumericalTrouble}) {
    r.status = s;
    const CheckReport rep = checkResult(m, r);
    REQUIRE(rep.ok);
    REQUIRE(rep.summary().find("nothing to check") != std::string::npos);
  }
  r.status = Status::Feasible;
  r.x = {0.7};
  r.objective = 0.7;
  REQUIRE(checkResult(m, r).ok);
  r.x = {0.2};
  r.objective = 0.2;
  REQUIRE(checksOf(checkResult(m, r)) == std::set<Check>{Check::RowBound});
}
