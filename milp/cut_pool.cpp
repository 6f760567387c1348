#include "milp/cut_pool.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace discern::milp {

std::uint64_t CutPool::fingerprint(const Cut& c) {
  // FNV-1a over the support and the coefficients and right-hand side rounded to 1e-9
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::uint64_t v) {
    h ^= v;
    h *= 1099511628211ull;
  };
  for (std::size_t k = 0; k < c.cols.size(); ++k) {
    mix(static_cast<std::uint64_t>(c.cols[k]));
    mix(static_cast<std::uint64_t>(std::llround(c.values[k] * 1e9)));
  }
  mix(static_cast<std::uint64_t>(std::llround(c.upper * 1e9)));
  return h;
}

bool CutPool::add(Cut cut) {
  double maxabs = 0.0;
  for (double v : cut.values) maxabs = std::max(maxabs, std::abs(v));
  if (maxabs <= 0.0 || !std::isfinite(maxabs)) return false;
  for (double& v : cut.values) v /= maxabs;
  cut.upper /= maxabs;
  if (!seen_.insert(fingerprint(cut)).second) return false;
  cuts_.push_back(std::move(cut));
  return true;
}

std::vector<Cut> CutPool::select(const std::vector<double>& x, int max_cuts, double min_efficacy,
                                 double max_parallelism) {
  std::vector<std::pair<double, int>> order;
  for (int k = 0; k < static_cast<int>(cuts_.size()); ++k) {
    const double e = cutEfficacy(cuts_[k], x);
    if (e > min_efficacy) order.push_back({-e, k});
  }
  std::sort(order.begin(), order.end());
  std::vector<int> taken;
  std::vector<char> remove(cuts_.size(), 0);
  std::unordered_map<int, double> dense;  // the taken cut being compared, by column
  for (const auto& [neg_e, k] : order) {
    (void)neg_e;
    if (static_cast<int>(taken.size()) >= max_cuts) break;
    const Cut& c = cuts_[k];
    const double nc = cutNorm(c);
    bool parallel = false;
    for (int t : taken) {
      const Cut& d = cuts_[t];
      dense.clear();
      for (std::size_t q = 0; q < d.cols.size(); ++q) dense[d.cols[q]] = d.values[q];
      double dot = 0.0;
      for (std::size_t q = 0; q < c.cols.size(); ++q) {
        auto it = dense.find(c.cols[q]);
        if (it != dense.end()) dot += it->second * c.values[q];
      }
      if (dot / (nc * cutNorm(d)) > max_parallelism) { parallel = true; break; }
    }
    if (parallel) continue;
    taken.push_back(k);
    remove[k] = 1;
  }
  std::vector<Cut> out, keep;
  for (int t : taken) out.push_back(cuts_[t]);
  for (std::size_t k = 0; k < cuts_.size(); ++k)
    if (!remove[k]) keep.push_back(std::move(cuts_[k]));
  cuts_ = std::move(keep);
  return out;
}

}  // namespace discern::milp
