#include "abstraction/affine_abstraction.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/model.hpp"
#include "lp/solver.hpp"

namespace discern::abstraction {

double AffinePair::lower(const double* q) const {
  double s = 0.0;
  for (int k = 0; k < dim(); ++k) s += E_lo[k] * q[k];
  return s + F_lo;
}

double AffinePair::upper(const double* q) const {
  double s = 0.0;
  for (int k = 0; k < dim(); ++k) s += E_up[k] * q[k];
  return s + F_up;
}

LemmaOneSolution solveLemmaOne(const LemmaOneProblem& pr, const lp::Options& options) {
  using core::kInf;
  const int n = pr.dim;
  const std::size_t np = pr.f_up.size();
  core::Model m;
  m.setName("lemma1");
  // Columns: E_up (n), F_up, E_lo (n), F_lo, theta.
  std::vector<int> e_up(n), e_lo(n);
  for (int k = 0; k < n; ++k) e_up[k] = m.addColumn("E_up" + std::to_string(k), -kInf, kInf, 0.0);
  const int f_up = m.addColumn("F_up", -kInf, kInf, 0.0);
  for (int k = 0; k < n; ++k) e_lo[k] = m.addColumn("E_lo" + std::to_string(k), -kInf, kInf, 0.0);
  const int f_lo = m.addColumn("F_lo", -kInf, kInf, 0.0);
  const int theta = m.addColumn("theta", 0.0, kInf, pr.error == ErrorNorm::Inf ? 1.0 : 0.0);

  std::vector<int> cols;
  std::vector<double> vals;
  auto planeRow = [&](const std::vector<int>& e, int f, const double* q) {
    cols.assign(e.begin(), e.end());
    cols.push_back(f);
    vals.assign(q, q + n);
    vals.push_back(1.0);
  };
  // (17a)
  for (std::size_t i = 0; i < np; ++i) {
    const double* q = pr.points.data() + i * n;
    planeRow(e_up, f_up, q);
    m.addRow("up" + std::to_string(i), pr.f_up[i], kInf, cols, vals);
    planeRow(e_lo, f_lo, q);
    m.addRow("lo" + std::to_string(i), -kInf, pr.f_lo[i], cols, vals);
  }
  // (17b)
  if (pr.previous) {
    const std::size_t nv = pr.previous_vertices.size() / std::max(n, 1);
    for (std::size_t i = 0; i < nv; ++i) {
      const double* v = pr.previous_vertices.data() + i * n;
      planeRow(e_up, f_up, v);
      m.addRow("prev_up" + std::to_string(i), pr.previous->upper(v), kInf, cols, vals);
      planeRow(e_lo, f_lo, v);
      m.addRow("prev_lo" + std::to_string(i), -kInf, pr.previous->lower(v), cols, vals);
    }
  }
  // (17c): (E_up - E_lo) v + F_up - F_lo - theta <= 0
  const std::size_t nh = pr.hull_vertices.size() / std::max(n, 1);
  for (std::size_t i = 0; i < nh; ++i) {
    const double* v = pr.hull_vertices.data() + i * n;
    cols.clear();
    vals.clear();
    for (int k = 0; k < n; ++k) {
      cols.push_back(e_up[k]);
      vals.push_back(v[k]);
      cols.push_back(e_lo[k]);
      vals.push_back(-v[k]);
    }
    cols.push_back(f_up);
    vals.push_back(1.0);
    cols.push_back(f_lo);
    vals.push_back(-1.0);
    cols.push_back(theta);
    vals.push_back(-1.0);
    m.addRow("gap" + std::to_string(i), -kInf, 0.0, cols, vals);
  }
  // 1-norm error: minimise the mean gap over the constrained points (a linear objective).
  if (pr.error == ErrorNorm::One && np > 0) {
    std::vector<double> mean(n, 0.0);
    for (std::size_t i = 0; i < np; ++i)
      for (int k = 0; k < n; ++k) mean[k] += pr.points[i * n + k] / static_cast<double>(np);
    for (int k = 0; k < n; ++k) {
      m.setCost(e_up[k], mean[k]);
      m.setCost(e_lo[k], -mean[k]);
    }
    m.setCost(f_up, 1.0);
    m.setCost(f_lo, -1.0);
  }

  lp::Solver solver(options);
  solver.load(m);
  const lp::Result r = solver.solve();
  LemmaOneSolution sol;
  sol.status = r.status;
  sol.iterations = static_cast<long>(r.iterations);
  if (r.status != core::Status::Optimal) return sol;
  sol.planes.E_up.resize(n);
  sol.planes.E_lo.resize(n);
  for (int k = 0; k < n; ++k) {
    sol.planes.E_up[k] = r.x[e_up[k]];
    sol.planes.E_lo[k] = r.x[e_lo[k]];
  }
  sol.planes.F_up = r.x[f_up];
  sol.planes.F_lo = r.x[f_lo];
  sol.theta = 0.0;
  for (std::size_t i = 0; i < nh; ++i) sol.theta = std::max(sol.theta, sol.planes.gap(pr.hull_vertices.data() + i * n));
  return sol;
}

double repairPlanes(AffinePair& planes, const std::vector<double>& points, const std::vector<double>& f_up,
                    const std::vector<double>& f_lo) {
  const int n = planes.dim();
  const std::size_t np = f_up.size();
  const double up0 = planes.F_up, lo0 = planes.F_lo;
  auto shift = [&] { return std::max(planes.F_up - up0, lo0 - planes.F_lo); };
  for (int round = 0; round < 60; ++round) {
    double vu = 0.0, vl = 0.0;
    for (std::size_t i = 0; i < np; ++i) {
      const double* q = points.data() + i * n;
      vu = std::max(vu, f_up[i] - planes.upper(q));
      vl = std::max(vl, planes.lower(q) - f_lo[i]);
    }
    if (vu <= 0.0 && vl <= 0.0) return shift();
    // The extra relative term absorbs the rounding of the evaluation itself.
    if (vu > 0.0) planes.F_up += vu + 1e-15 * (1.0 + std::abs(planes.F_up)) * (1 << std::min(round, 30));
    if (vl > 0.0) planes.F_lo -= vl + 1e-15 * (1.0 + std::abs(planes.F_lo)) * (1 << std::min(round, 30));
  }
  throw core::InputError("repairPlanes: could not make the planes valid (non-finite data?)");
}

double sigmaBound(SigmaRule rule, int n, double L2, double delta) {
  if (rule == SigmaRule::BoxCentre) return 0.5 * L2 * delta;
  const double c = std::sqrt(static_cast<double>(n) / (2.0 * (n + 1.0)));
  return c * L2 * delta;
}

}  // namespace discern::abstraction
