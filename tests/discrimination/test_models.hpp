#pragma once
// Small inclusion models for the discrimination tests, a simulator of their trajectories, and a
// brute-force decision of Theorem 1 / Theorem 2 by enumerating every mode sequence (one LP per
// sequence, no propagation, no branch-and-bound): an independent check of the MILPs.
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/model.hpp"
#include "discrimination/discrimination.hpp"
#include "lp/solver.hpp"

namespace discern::test {

/// The one-output measurement sequence y_t = v[t] as a T x 1 matrix.
inline discrimination::Matrix column(const std::vector<double>& v) {
  discrimination::Matrix y(static_cast<long>(v.size()), 1);
  for (std::size_t t = 0; t < v.size(); ++t) y(static_cast<long>(t), 0) = v[t];
  return y;
}

using discrimination::Box;
using discrimination::InclusionModel;
using discrimination::Matrix;
using discrimination::StateRegion;
using discrimination::Vector;

/// Scalar x+ = x + h + w on [lo, hi] split into `pieces` equal regions, each with its own step
/// h[i] (one entry: the same step everywhere); |w| <= w, |v| <= v, y = x + v.
inline InclusionModel scalarModel(const std::string& name, std::vector<double> steps, double w,
                                  double v, double lo, double hi, int pieces) {
  if (steps.size() != 1 && steps.size() != static_cast<std::size_t>(pieces))
    throw std::invalid_argument("scalarModel: one step, or one per piece");
  InclusionModel m;
  m.name = name;
  m.state_names = {"x"};
  m.output_names = {"y"};
  m.C = Matrix::Identity(1, 1);
  m.W = Box::uniform(1, -w, w);
  m.V = Box::uniform(1, -v, v);
  for (int i = 0; i < pieces; ++i) {
    StateRegion r;
    const double a = lo + (hi - lo) * i / pieces, b = lo + (hi - lo) * (i + 1) / pieces;
    r.S = Matrix(2, 1);
    r.S << 1.0, -1.0;
    r.beta = Vector(2);
    r.beta << b, -a;
    r.A_lo = r.A_up = Matrix::Identity(1, 1);
    const double h = steps.size() == 1 ? steps[0] : steps[i];
    r.h_lo = r.h_up = Vector::Constant(1, h);
    m.regions.push_back(r);
  }
  m.finalize();
  return m;
}

/// 2-D double integrator x = (p, v): p+ = p + dt v, v+ in v + dt [acc_lo[i], acc_hi[i]] + w on
/// p-regions of [0, length] (v in [v_lo, v_hi]); output p (and v if both_outputs).
inline InclusionModel cartModel(const std::string& name, std::vector<double> acc_lo,
                                std::vector<double> acc_hi, double dt, double length, double v_lo,
                                double v_hi, double w, double v_noise, bool both_outputs) {
  InclusionModel m;
  m.name = name;
  m.state_names = {"p", "v"};
  const int p = both_outputs ? 2 : 1;
  m.output_names = both_outputs ? std::vector<std::string>{"p", "v"} : std::vector<std::string>{"p"};
  m.C = Matrix::Identity(p, 2);
  m.W = Box::uniform(2, -w, w);
  m.V = Box::uniform(p, -v_noise, v_noise);
  const int pieces = static_cast<int>(acc_lo.size());
  for (int i = 0; i < pieces; ++i) {
    StateRegion r;
    r.S = Matrix(4, 2);
    r.S << 1, 0, -1, 0, 0, 1, 0, -1;
    r.beta = Vector(4);
    r.beta << length * (i + 1) / pieces, -length * i / pieces, v_hi, -v_lo;
    r.A_lo = r.A_up = Matrix::Identity(2, 2);
    r.A_lo(0, 1) = r.A_up(0, 1) = dt;
    r.h_lo = Vector(2);
    r.h_lo << 0.0, dt * acc_lo[i];
    r.h_up = Vector(2);
    r.h_up << 0.0, dt * acc_hi[i];
    m.regions.push_back(r);
  }
  m.finalize();
  return m;
}

/// First region of m holding x (tolerance 1e-12), -1 if none.
inline int regionOf(const InclusionModel& m, const Vector& x) {
  for (std::size_t i = 0; i < m.regions.size(); ++i)
    if (((m.regions[i].S * x - m.regions[i].beta).array() <= 1e-12).all()) return static_cast<int>(i);
  return -1;
}

/// A random draw in [lo, hi]: at an end with probability `edge`, else uniform.
inline double draw(std::mt19937& rng, double lo, double hi, double edge) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = u(rng);
  if (r < edge / 2) return lo;
  if (r < edge) return hi;
  return lo + (hi - lo) * u(rng);
}

struct Trajectory {
  std::vector<Vector> x;
  Matrix y;
};

/// Simulates `steps` states of m from x0: x+ = lambda (A_lo x + h_lo) + (1 - lambda)(A_up x +
/// h_up) + w per component (lambda, w, v drawn with ends likely); stops early when x leaves the
/// regions. Needs A_lo x + h_lo <= A_up x + h_up on the regions (true for the models above).
inline Trajectory simulate(const InclusionModel& m, Vector x0, int steps, std::mt19937& rng,
                           double edge = 0.5) {
  Trajectory tr;
  Vector x = x0;
  for (int t = 0; t < steps; ++t) {
    const int i = regionOf(m, x);
    if (i < 0) break;
    tr.x.push_back(x);
    const StateRegion& r = m.regions[i];
    const Vector lo = r.A_lo * x + r.h_lo, hi = r.A_up * x + r.h_up;
    Vector next(x.size());
    for (int k = 0; k < x.size(); ++k)
      next[k] = draw(rng, lo[k], hi[k], edge) + draw(rng, m.W.lo[k], m.W.hi[k], edge);
    x = next;
  }
  tr.y.resize(static_cast<long>(tr.x.size()), m.outputDim());
  for (std::size_t t = 0; t < tr.x.size(); ++t) {
    const Vector yt = m.C * tr.x[t];
    for (int k = 0; k < m.outputDim(); ++k)
      tr.y(static_cast<long>(t), k) = yt[k] + draw(rng, m.V.lo[k], m.V.hi[k], edge);
  }
  return tr;
}

/// Adds state columns of m over T steps (domain bounds) and the rows of the mode sequence.
inline std::vector<std::vector<int>> addFixedModes(core::Model& lp, const InclusionModel& m, int T,
                                                   const std::vector<int>& modes,
                                                   const std::string& prefix) {
  const int n = m.stateDim();
  std::vector<std::vector<int>> x(T, std::vector<int>(n));
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < n; ++k)
      x[t][k] = lp.addColumn(prefix + std::to_string(t) + "_" + std::to_string(k), m.domain.lo[k],
                             m.domain.hi[k], 0.0);
  auto row = [&](const Vector& a_now, const Vector& a_next, double rhs, int t) {
    std::vector<int> idx;
    std::vector<double> val;
    for (int k = 0; k < n; ++k) {
      if (a_now[k] != 0) { idx.push_back(x[t][k]); val.push_back(a_now[k]); }
      if (a_next.size() && a_next[k] != 0) { idx.push_back(x[t + 1][k]); val.push_back(a_next[k]); }
    }
    lp.addRow("", -core::kInf, rhs, idx, val);
  };
  int rows = 0;
  for (int t = 0; t < T; ++t) {
    const StateRegion& r = m.regions[modes[t]];
    for (int q = 0; q < r.S.rows(); ++q) row(r.S.row(q).transpose(), Vector(), r.beta[q], t), ++rows;
    if (t + 1 == T) continue;
    for (int k = 0; k < n; ++k) {
      Vector e = Vector::Zero(n);
      e[k] = 1.0;
      row(-r.A_up.row(k).transpose(), e, r.h_up[k] + m.W.hi[k], t);
      row(r.A_lo.row(k).transpose(), -e, -(r.h_lo[k] + m.W.lo[k]), t);
    }
  }
  return x;
}

/// Calls f on every sequence of T indices in [0, q).
inline void forEachSequence(int q, int T, const std::function<void(const std::vector<int>&)>& f) {
  std::vector<int> seq(T, 0);
  while (true) {
    f(seq);
    int k = 0;
    while (k < T && ++seq[k] == q) seq[k++] = 0;
    if (k == T) return;
  }
}

/// Theorem 1 by enumeration: true if some pair of mode sequences admits a common behaviour.
inline bool bruteForceCommonBehaviour(const InclusionModel& a, const InclusionModel& b, int T) {
  bool found = false;
  forEachSequence(static_cast<int>(a.regions.size()), T, [&](const std::vector<int>& ma) {
    if (found) return;
    forEachSequence(static_cast<int>(b.regions.size()), T, [&](const std::vector<int>& mb) {
      if (found) return;
      core::Model lp;
      const auto xa = addFixedModes(lp, a, T, ma, "a");
      const auto xb = addFixedModes(lp, b, T, mb, "b");
      for (int t = 0; t < T; ++t)
        for (int k = 0; k < a.outputDim(); ++k) {
          std::vector<int> idx;
          std::vector<double> val;
          for (int j = 0; j < a.stateDim(); ++j)
            if (a.C(k, j) != 0) { idx.push_back(xa[t][j]); val.push_back(a.C(k, j)); }
          for (int j = 0; j < b.stateDim(); ++j)
            if (b.C(k, j) != 0) { idx.push_back(xb[t][j]); val.push_back(-b.C(k, j)); }
          lp.addRow("", b.V.lo[k] - a.V.hi[k], b.V.hi[k] - a.V.lo[k], idx, val);
        }
      if (lp::solve(lp).status == core::Status::Optimal) found = true;
    });
  });
  return found;
}

/// Theorem 2 by enumeration: true if some mode sequence explains the outputs y (T x p).
inline bool bruteForceConsistent(const InclusionModel& m, const Matrix& y) {
  const int T = static_cast<int>(y.rows());
  bool found = false;
  forEachSequence(static_cast<int>(m.regions.size()), T, [&](const std::vector<int>& modes) {
    if (found) return;
    core::Model lp;
    const auto x = addFixedModes(lp, m, T, modes, "a");
    for (int t = 0; t < T; ++t)
      for (int k = 0; k < m.outputDim(); ++k) {
        std::vector<int> idx;
        std::vector<double> val;
        for (int j = 0; j < m.stateDim(); ++j)
          if (m.C(k, j) != 0) { idx.push_back(x[t][j]); val.push_back(m.C(k, j)); }
        lp.addRow("", y(t, k) - m.V.hi[k], y(t, k) - m.V.lo[k], idx, val);
      }
    if (lp::solve(lp).status == core::Status::Optimal) found = true;
  });
  return found;
}

}  // namespace discern::test
