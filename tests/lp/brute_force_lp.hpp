#pragma once
/// \file brute_force_lp.hpp
/// Test-only reference for small LPs (a handful of columns): vertex enumeration with Eigen.
///
/// A vertex of {x : l <= x <= u, rl <= A x <= ru} is fixed by n linearly independent active
/// constraints (column bounds and row bounds). For each such choice M x = b, the multipliers
/// M^T lambda = c split c into c = A^T y + d (lambda of a row bound is y_i, of a column bound
/// d_j). A choice whose x is feasible and whose multipliers have the optimality signs (>= 0 at a
/// lower bound, <= 0 at an upper one) is optimal by LP duality, and it is a basis: the chosen
/// constraints are the nonbasic variables, the other n + m - n = m variables are basic.
/// For an LP with an optimal vertex such a choice exists; the enumeration returns the first.
/// Also: checks a solution for optimality (KKT) and a basis for validity.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "lp/lp_problem.hpp"
#include "lp/lp_result.hpp"
#include "tests/support/combinations.hpp"

namespace discern::test {

using lp::BasisStatus;
using lp::LpProblem;

inline Eigen::MatrixXd denseMatrix(const core::SparseMatrix& a) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(a.rows, a.cols);
  for (int j = 0; j < a.cols; ++j)
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) d(a.index[k], j) = a.value[k];
  return d;
}

struct BruteForceResult {
  bool optimal = false;  ///< false: infeasible, unbounded, or no vertex
  double objective = 0.0;
  std::vector<double> x, row_activity, y, d;
  lp::Basis basis;
};

struct Tolerances {
  double feas = 1e-9;    ///< relative to 1 + |bound|
  double sign = 1e-9;    ///< multiplier sign slack
  double rank = 1e-10;   ///< pivot threshold for independence
};

inline BruteForceResult bruteForceSolve(const LpProblem& p, Tolerances tol = {}) {
  const int m = p.numRows(), n = p.numCols();
  const Eigen::MatrixXd a = denseMatrix(p.a);
  struct Constraint {
    bool is_row;
    int index;
    bool upper;
    double rhs;
  };
  std::vector<Constraint> cons;
  for (int j = 0; j < n; ++j) {
    if (std::isfinite(p.col_lower[j])) cons.push_back({false, j, false, p.col_lower[j]});
    if (std::isfinite(p.col_upper[j])) cons.push_back({false, j, true, p.col_upper[j]});
  }
  for (int i = 0; i < m; ++i) {
    if (std::isfinite(p.row_lower[i])) cons.push_back({true, i, false, p.row_lower[i]});
    if (std::isfinite(p.row_upper[i])) cons.push_back({true, i, true, p.row_upper[i]});
  }
  const int k_total = static_cast<int>(cons.size());
  const Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(p.cost.data(), n);
  auto within = [&](double v, double lo, double hi) {
    return v >= lo - tol.feas * (1.0 + std::abs(lo)) && v <= hi + tol.feas * (1.0 + std::abs(hi));
  };

  BruteForceResult res;
  if (n > k_total) return res;
  std::vector<int> pick(n);
  for (int t = 0; t < n; ++t) pick[t] = t;
  while (true) {
    Eigen::MatrixXd mat(n, n);
    Eigen::VectorXd b(n);
    for (int t = 0; t < n; ++t) {
      const Constraint& q = cons[pick[t]];
      if (q.is_row) mat.row(t) = a.row(q.index);
      else mat.row(t) = Eigen::RowVectorXd::Unit(n, q.index);
      b(t) = q.rhs;
    }
    // Eigen's LU asserts on a 0 x 0 matrix; with no columns the empty point is the vertex.
    Eigen::FullPivLU<Eigen::MatrixXd> lu;
    if (n > 0) lu.compute(mat);
    lu.setThreshold(tol.rank);
    if (n == 0 || lu.rank() == n) {
      const Eigen::VectorXd x = n > 0 ? Eigen::VectorXd(lu.solve(b)) : Eigen::VectorXd(0);
      const Eigen::VectorXd act = a * x;
      bool feasible = true;
      for (int j = 0; j < n && feasible; ++j) feasible = within(x(j), p.col_lower[j], p.col_upper[j]);
      for (int i = 0; i < m && feasible; ++i) feasible = within(act(i), p.row_lower[i], p.row_upper[i]);
      if (feasible) {
        const Eigen::VectorXd lambda =
            n > 0 ? Eigen::VectorXd(mat.transpose().fullPivLu().solve(c)) : Eigen::VectorXd(0);
        bool signs = true;
        for (int t = 0; t < n && signs; ++t)
          signs = cons[pick[t]].upper ? lambda(t) <= tol.sign : lambda(t) >= -tol.sign;
        if (signs) {
          res.optimal = true;
          res.x.assign(x.data(), x.data() + n);
          res.row_activity.assign(act.data(), act.data() + m);
          res.y.assign(m, 0.0);
          res.d.assign(n, 0.0);
          res.basis.columns.assign(n, BasisStatus::Basic);
          res.basis.rows.assign(m, BasisStatus::Basic);
          for (int t = 0; t < n; ++t) {
            const Constraint& q = cons[pick[t]];
            const BasisStatus st = q.upper ? BasisStatus::AtUpper : BasisStatus::AtLower;
            if (q.is_row) {
              res.y[q.index] = lambda(t);
              res.basis.rows[q.index] = st;
            } else {
              res.d[q.index] = lambda(t);
              res.basis.columns[q.index] = st;
            }
          }
          res.objective = c.dot(x) + p.offset;
          return res;
        }
      }
    }
    if (!nextCombination(pick, k_total)) break;
  }
  return res;
}

/// KKT of a solution of p (min): primal feasibility, c = A^T y + d, complementary signs.
inline void checkOptimal(const LpProblem& p, const std::vector<double>& x,
                         const std::vector<double>& y, const std::vector<double>& d,
                         double expected_objective, double tol) {
  const int m = p.numRows(), n = p.numCols();
  REQUIRE(static_cast<int>(x.size()) == n);
  REQUIRE(static_cast<int>(y.size()) == m);
  REQUIRE(static_cast<int>(d.size()) == n);
  std::vector<double> act(m, 0.0);
  p.a.multiplyAdd(x, act);
  auto near = [&](double v, double bound) { return std::abs(v - bound) <= tol * (1.0 + std::abs(bound)); };
  // v in [lo, up], and its multiplier of the optimality sign: > 0 only at lo, < 0 only at up.
  auto checkSide = [&](double v, double lo, double up, double multiplier) {
    INFO(v << " in [" << lo << ", " << up << "], multiplier " << multiplier);
    CHECK(v >= lo - tol * (1.0 + std::abs(lo)));
    CHECK(v <= up + tol * (1.0 + std::abs(up)));
    if (multiplier > tol) CHECK(near(v, lo));
    if (multiplier < -tol) CHECK(near(v, up));
  };
  for (int j = 0; j < n; ++j) {
    INFO("column " << j);
    checkSide(x[j], p.col_lower[j], p.col_upper[j], d[j]);
    // c = A^T y + d
    CHECK(std::abs(p.cost[j] - p.a.columnDot(j, y) - d[j]) <= tol * (1.0 + std::abs(p.cost[j])));
  }
  for (int i = 0; i < m; ++i) {
    INFO("row " << i << " (activity)");
    checkSide(act[i], p.row_lower[i], p.row_upper[i], y[i]);
  }
  double obj = p.offset;
  for (int j = 0; j < n; ++j) obj += p.cost[j] * x[j];
  CHECK(obj == Approx(expected_objective).epsilon(tol).margin(tol));
}

/// A basis of p consistent with x: m basic variables, nonsingular basis matrix (columns of
/// [A  -I]), nonbasic variables at the bound their status names, basic duals zero, and the
/// basic variables solved from the nonbasic ones reproduce x and A x.
inline void checkBasis(const LpProblem& p, const lp::Basis& basis, const std::vector<double>& x,
                       const std::vector<double>& y, const std::vector<double>& d, double tol,
                       Tolerances ref_tol = {}) {
  const int m = p.numRows(), n = p.numCols();
  REQUIRE(static_cast<int>(basis.columns.size()) == n);
  REQUIRE(static_cast<int>(basis.rows.size()) == m);
  std::vector<int> basic;
  Eigen::VectorXd z(n + m);  // z = (x, s) with s = A x
  std::vector<double> act(m, 0.0);
  p.a.multiplyAdd(x, act);
  for (int j = 0; j < n; ++j) z(j) = x[j];
  for (int i = 0; i < m; ++i) z(n + i) = act[i];
  auto nonbasicValue = [&](BasisStatus st, double lo, double hi) {
    return st == BasisStatus::AtLower ? lo : st == BasisStatus::AtUpper ? hi : 0.0;
  };
  for (int v = 0; v < n + m; ++v) {
    const bool is_col = v < n;
    const BasisStatus st = is_col ? basis.columns[v] : basis.rows[v - n];
    const double lo = is_col ? p.col_lower[v] : p.row_lower[v - n];
    const double hi = is_col ? p.col_upper[v] : p.row_upper[v - n];
    INFO("variable " << v << " (n=" << n << ") status " << static_cast<int>(st) << " value "
                     << z(v) << " in [" << lo << ", " << hi << "]");
    if (st == BasisStatus::Basic) {
      basic.push_back(v);
      CHECK(std::abs(is_col ? d[v] : y[v - n]) <= tol);
      continue;
    }
    if (st == BasisStatus::AtLower) REQUIRE(std::isfinite(lo));
    if (st == BasisStatus::AtUpper) REQUIRE(std::isfinite(hi));
    if (st == BasisStatus::Free) CHECK((lo == -INFINITY && hi == INFINITY));
    CHECK(std::abs(z(v) - nonbasicValue(st, lo, hi)) <= tol * (1.0 + std::abs(z(v))));
  }
  REQUIRE(static_cast<int>(basic.size()) == m);
  if (m == 0) return;
  // [A -I] z = 0  =>  B z_B = -N z_N
  Eigen::MatrixXd full(m, n + m);
  full << denseMatrix(p.a), -Eigen::MatrixXd::Identity(m, m);
  Eigen::MatrixXd bmat(m, m);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
  for (int t = 0; t < m; ++t) bmat.col(t) = full.col(basic[t]);
  for (int v = 0; v < n + m; ++v) {
    const BasisStatus st = v < n ? basis.columns[v] : basis.rows[v - n];
    if (st == BasisStatus::Basic) continue;
    const double lo = v < n ? p.col_lower[v] : p.row_lower[v - n];
    const double hi = v < n ? p.col_upper[v] : p.row_upper[v - n];
    rhs -= full.col(v) * nonbasicValue(st, lo, hi);
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(bmat);
  lu.setThreshold(ref_tol.rank);
  REQUIRE(lu.rank() == m);
  const Eigen::VectorXd zb = lu.solve(rhs);
  for (int t = 0; t < m; ++t) {
    INFO("basic variable " << basic[t]);
    CHECK(std::abs(zb(t) - z(basic[t])) <= tol * (1.0 + std::abs(z(basic[t]))));
  }
}

}  // namespace discern::test
