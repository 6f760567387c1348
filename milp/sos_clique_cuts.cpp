#include "milp/sos_clique_cuts.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace discern::milp {

namespace {
/// Bounds beyond this magnitude give coefficients too small to matter: such members are left out.
constexpr double kMaxBound = 1e9;
}  // namespace

SosCliqueSeparator::SosCliqueSeparator(const core::Model& model, int max_set_for_edges)
    : adj_(model.numColumns()) {
  for (const core::SosSet& s : model.sosSets()) {
    if (s.type != core::SosType::One || s.columns.size() < 2) continue;
    if (static_cast<int>(s.columns.size()) > max_set_for_edges) {
      large_sets_.push_back(s.columns);
      continue;
    }
    for (int a : s.columns)
      for (int b : s.columns)
        if (a != b) adj_[a].push_back(b);
  }
  for (std::vector<int>& a : adj_) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    has_edges_ = has_edges_ || !a.empty();
  }
}

bool SosCliqueSeparator::adjacent(int i, int j) const {
  return std::binary_search(adj_[i].begin(), adj_[i].end(), j);
}

double SosCliqueSeparator::scale(double lo, double up) {
  if (lo >= 0.0 && up > 0.0 && up <= kMaxBound) return 1.0 / up;
  if (up <= 0.0 && lo < 0.0 && lo >= -kMaxBound) return 1.0 / lo;
  return 0.0;
}

bool SosCliqueSeparator::addIfViolated(const std::vector<int>& clique,
                                       const std::vector<double>& x,
                                       const std::vector<double>& lo,
                                       const std::vector<double>& up, double min_violation,
                                       std::vector<Cut>& out) const {
  Cut c;
  c.upper = 1.0;
  double lhs = 0.0;
  for (int j : clique) {
    const double s = scale(lo[j], up[j]);
    if (s == 0.0) continue;
    c.cols.push_back(j);
    c.values.push_back(s);
    lhs += s * x[j];
  }
  if (c.cols.size() < 2 || lhs <= 1.0 + min_violation) return false;
  out.push_back(std::move(c));
  return true;
}

void SosCliqueSeparator::separate(const std::vector<double>& x, const std::vector<double>& lo,
                                  const std::vector<double>& up, double min_violation,
                                  int max_cuts, std::vector<Cut>& out) const {
  int found = 0;
  for (const std::vector<int>& set : large_sets_) {
    if (found >= max_cuts) return;
    if (addIfViolated(set, x, lo, up, min_violation, out)) ++found;
  }
  if (!has_edges_) return;
  const int n = static_cast<int>(adj_.size());
  std::vector<double> w(n, 0.0);
  std::vector<int> order;
  for (int j = 0; j < n; ++j) {
    const double s = scale(lo[j], up[j]);
    if (adj_[j].empty() || s == 0.0) continue;
    w[j] = s * x[j];
    if (w[j] > min_violation) order.push_back(j);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return w[a] > w[b]; });
  std::set<std::vector<int>> seen;
  std::vector<int> cands, clique;
  for (int v : order) {
    if (found >= max_cuts) return;
    cands.clear();
    for (int u : adj_[v])
      if (scale(lo[u], up[u]) != 0.0) cands.push_back(u);
    std::stable_sort(cands.begin(), cands.end(), [&](int a, int b) { return w[a] > w[b]; });
    clique.assign(1, v);
    for (int u : cands) {
      bool all = true;
      for (int c : clique)
        if (!adjacent(u, c)) { all = false; break; }
      if (all) clique.push_back(u);
    }
    std::vector<int> key = clique;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) continue;
    if (addIfViolated(key, x, lo, up, min_violation, out)) ++found;
  }
}

}  // namespace discern::milp
