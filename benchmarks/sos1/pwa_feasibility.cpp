#include "benchmarks/sos1/pwa_feasibility.hpp"

#include <algorithm>
#include <random>
#include <vector>

namespace discern::bench {

std::string toString(PwaTarget t) {
  switch (t) {
    case PwaTarget::Reach: return "reach";
    case PwaTarget::Random: return "random";
    case PwaTarget::Unreachable: return "unreach";
  }
  return "?";
}

core::Model pwaFeasibility(const PwaSpec& p) {
  std::mt19937_64 rng(p.seed);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  const int d = p.dim, R = p.regions, T = p.steps;
  const double B = p.box;
  // Region data: guards partition [-B, B]; A_i with row 1-norms <= 0.6, |b| <= 0.3 B.
  std::vector<double> guard(R + 1);
  for (int i = 0; i <= R; ++i) guard[i] = -B + 2.0 * B * i / R;
  std::vector<std::vector<double>> A(R, std::vector<double>(d * d)), b(R, std::vector<double>(d));
  for (int i = 0; i < R; ++i)
    for (int k = 0; k < d; ++k) {
      double norm = 0.0;
      for (int l = 0; l < d; ++l) norm += std::abs(A[i][k * d + l] = uni(-1, 1));
      for (int l = 0; l < d; ++l) A[i][k * d + l] *= 0.6 / std::max(norm, 1e-9) * uni(0.5, 1.0);
      b[i][k] = uni(-0.3, 0.3) * B;
    }
  core::Model m;
  m.setName("pwa_R" + std::to_string(R) + "_T" + std::to_string(T) + "_" + toString(p.target) +
            "_" + std::to_string(p.seed));
  // states
  std::vector<std::vector<int>> x(T + 1, std::vector<int>(d));
  for (int t = 0; t <= T; ++t)
    for (int k = 0; k < d; ++k)
      x[t][k] = m.addColumn("x" + std::to_string(t) + "_" + std::to_string(k), -B, B, 0.0);
  for (int t = 0; t < T; ++t) {
    std::vector<int> as;
    for (int i = 0; i < R; ++i) {
      const std::string tag = std::to_string(i) + "_" + std::to_string(t);
      const int a = m.addColumn("a" + tag, 0, 1, 0.0, core::VarType::Integer);
      as.push_back(a);
      const int u = m.addColumn("u" + tag, -core::kInf, core::kInf, 0.0);
      m.addRow("g" + tag, guard[i], guard[i + 1], {x[t][0], u}, {1.0, -1.0});
      m.addSos(core::SosType::One, "sg" + tag, {a, u}, {1.0, 2.0});
      for (int k = 0; k < d; ++k) {
        const std::string tk = tag + "_" + std::to_string(k);
        const int s = m.addColumn("s" + tk, -core::kInf, core::kInf, 0.0);
        std::vector<int> cols{x[t + 1][k], s};
        std::vector<double> vals{1.0, -1.0};
        for (int l = 0; l < d; ++l) {
          cols.push_back(x[t][l]);
          vals.push_back(-A[i][k * d + l]);
        }
        m.addRow("f" + tk, b[i][k] - p.eps, b[i][k] + p.eps, cols, vals);
        m.addSos(core::SosType::One, "sf" + tk, {a, s}, {1.0, 2.0});
      }
    }
    m.addRow("one" + std::to_string(t), 1.0, 1.0, as, std::vector<double>(R, 1.0));
  }
  // target box on x_T
  std::vector<double> centre(d);
  if (p.target == PwaTarget::Reach) {
    std::vector<double> s(d), next(d);
    for (double& v : s) v = uni(-B, B);
    for (int t = 0; t < T; ++t) {
      int i = std::clamp(static_cast<int>((s[0] + B) / (2 * B) * R), 0, R - 1);
      for (int k = 0; k < d; ++k) {
        next[k] = b[i][k] + uni(-0.5, 0.5) * p.eps;
        for (int l = 0; l < d; ++l) next[k] += A[i][k * d + l] * s[l];
      }
      s = next;
    }
    centre = s;
  } else {
    for (double& v : centre) v = uni(-B, B);
  }
  for (int k = 0; k < d; ++k) {
    double lo = std::max(-B, centre[k] - p.target_radius), up = std::min(B, centre[k] + p.target_radius);
    if (p.target == PwaTarget::Unreachable && k == 0) lo = 0.95 * B, up = B;
    m.setColumnBounds(x[T][k], lo, up);
  }
  return m;
}

}  // namespace discern::bench
