#include "milp/sos_branching.hpp"

#include <cmath>
#include <numeric>
#include <algorithm>

namespace discern::milp {

std::vector<SosSetView> buildSosViews(const core::Model& model) {
  std::vector<SosSetView> out;
  for (const core::SosSet& s : model.sosSets()) {
    std::vector<int> idx(s.columns.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(),
                     [&](int a, int b) { return s.weights[a] < s.weights[b]; });
    SosSetView v{s.type, {}, {}, s.priority};
    for (int k : idx) {
      v.members.push_back(s.columns[k]);
      v.weights.push_back(s.weights[k]);
    }
    out.push_back(std::move(v));
  }
  return out;
}

int heaviestSupport(const SosSetView& s, std::span<const double> x) {
  const int n = static_cast<int>(s.members.size()), width = supportWidth(s);
  int best = 0;
  double best_mass = -1.0;
  for (int k = 0; k + width <= n; ++k) {
    double mass = 0.0;
    for (int w = 0; w < width; ++w) mass += std::abs(x[s.members[k + w]]);
    if (mass > best_mass) {
      best_mass = mass;
      best = k;
    }
  }
  return best;
}

bool sosViolated(const SosSetView& s, std::span<const double> x, double zero_tol) {
  int first = -1, last = -1, count = 0;
  for (int k = 0; k < static_cast<int>(s.members.size()); ++k)
    if (std::abs(x[s.members[k]]) > zero_tol) {
      if (first < 0) first = k;
      last = k;
      ++count;
    }
  if (s.type == core::SosType::One) return count > 1;
  return count > 2 || (count == 2 && last != first + 1);
}

namespace {
// Split index and score of one violated set (see the header).
bool splitSet(const SosSetView& s, std::span<const double> x, double zero_tol, int& split,
              double& score) {
  const int n = static_cast<int>(s.members.size());
  int first = -1, last = -1;
  double mass = 0.0, weighted = 0.0;
  for (int k = 0; k < n; ++k) {
    const double v = std::abs(x[s.members[k]]);
    if (v > zero_tol) {
      if (first < 0) first = k;
      last = k;
    }
    mass += v;
    weighted += v * s.weights[k];
  }
  if (first < 0 || mass <= 0.0) return false;
  const double wbar = weighted / mass;
  int r = 0;
  while (r + 1 < n && s.weights[r + 1] <= wbar) ++r;
  // SOS-1: both children cut x* off iff a nonzero lies at <= r and one at > r: r in [first, last-1].
  // SOS-2: need a nonzero at > r and one at < r: r in [first+1, last-1].
  const int lo = s.type == core::SosType::One ? first : first + 1;
  const int hi = last - 1;
  if (lo > hi) return false;
  r = std::clamp(r, lo, hi);
  double left = 0.0, right = 0.0;  // mass removed by each child
  for (int k = 0; k < n; ++k) {
    const double v = std::abs(x[s.members[k]]);
    if (k > r) left += v;
    if (s.type == core::SosType::One ? k <= r : k < r) right += v;
  }
  split = r;
  score = left * right;
  return true;
}
}  // namespace

namespace {
void fillSides(const SosSetView& s, SosBranch& b) {
  const int n = static_cast<int>(s.members.size());
  for (int k = 0; k < n; ++k) {
    if (k > b.split) b.left_zero.push_back(s.members[k]);
    if (s.type == core::SosType::One ? k <= b.split : k < b.split) b.right_zero.push_back(s.members[k]);
  }
}
}  // namespace

std::vector<SosBranch> sosCandidates(const std::vector<SosSetView>& sets, std::span<const double> x,
                                     double zero_tol, int max_candidates) {
  std::vector<SosBranch> out;
  for (int s = 0; s < static_cast<int>(sets.size()); ++s) {
    if (!sosViolated(sets[s], x, zero_tol)) continue;
    SosBranch b;
    if (!splitSet(sets[s], x, zero_tol, b.split, b.score)) continue;
    b.set = s;
    out.push_back(b);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const SosBranch& a, const SosBranch& b) { return a.score > b.score; });
  if (static_cast<int>(out.size()) > max_candidates) out.resize(std::max(1, max_candidates));
  for (SosBranch& b : out) fillSides(sets[b.set], b);
  return out;
}

SosStrongResult strongBranchSos(const std::vector<SosBranch>& cands, NodeLp& lp,
                                const lp::Basis& basis, double z, double cutoff, double sigma,
                                std::int64_t iteration_limit, double time_left,
                                std::int64_t& lps) {
  SosStrongResult res;
  double best = -1.0;
  for (int c = 0; c < static_cast<int>(cands.size()); ++c) {
    double gain[2] = {0.0, 0.0}, bound[2] = {-std::numeric_limits<double>::infinity(),
                                             -std::numeric_limits<double>::infinity()};
    bool empty[2] = {false, false};
    for (int side = 0; side < 2; ++side) {
      const std::vector<int>& zero = side == 0 ? cands[c].left_zero : cands[c].right_zero;
      for (int j : zero)
        if (lp.lower()[j] > 0.0 || lp.upper()[j] < 0.0) empty[side] = true;
      if (empty[side]) continue;
      std::vector<double> saved_lo, saved_up;
      for (int j : zero) {
        saved_lo.push_back(lp.lower()[j]);
        saved_up.push_back(lp.upper()[j]);
        lp.setBounds(j, 0.0, 0.0);
      }
      const lp::Result r = lp.solve(time_left, iteration_limit);
      ++lps;
      for (std::size_t k = 0; k < zero.size(); ++k) lp.setBounds(zero[k], saved_lo[k], saved_up[k]);
      lp.setBasis(basis);
      if (r.status == core::Status::Infeasible) {
        empty[side] = true;
      } else if (r.status == core::Status::Optimal || r.status == core::Status::IterationLimit) {
        const double obj = sigma * r.objective;
        gain[side] = std::max(0.0, obj - z);
        if (r.status == core::Status::Optimal) {
          bound[side] = obj;
          if (obj >= cutoff) empty[side] = true;
        }
      }
    }
    if (empty[0] && empty[1]) {
      res.node_infeasible = true;
      return res;
    }
    if (empty[0] || empty[1]) {  // the other child's fixings hold at this node
      res.fix_zero = empty[0] ? cands[c].right_zero : cands[c].left_zero;
      res.chosen = -1;
      return res;
    }
    // product score; the mass score breaks ties (all gains zero in feasibility problems)
    const double score = std::max(gain[0], 1e-6) * std::max(gain[1], 1e-6) * (1.0 + 1e-3 * cands[c].score);
    if (score > best) {
      best = score;
      res.chosen = c;
      res.left_bound = bound[0];
      res.right_bound = bound[1];
    }
  }
  return res;
}

SosBranch selectSosBranch(const std::vector<SosSetView>& sets, std::span<const double> x,
                          double zero_tol) {
  SosBranch best;
  for (int s = 0; s < static_cast<int>(sets.size()); ++s) {
    if (!sosViolated(sets[s], x, zero_tol)) continue;
    int r;
    double score;
    if (!splitSet(sets[s], x, zero_tol, r, score)) continue;
    if (best.set < 0 || score > best.score) {
      best.set = s;
      best.split = r;
      best.score = score;
    }
  }
  if (best.set >= 0) {
    const SosSetView& s = sets[best.set];
    const int n = static_cast<int>(s.members.size());
    for (int k = 0; k < n; ++k) {
      if (k > best.split) best.left_zero.push_back(s.members[k]);
      if (s.type == core::SosType::One ? k <= best.split : k < best.split)
        best.right_zero.push_back(s.members[k]);
    }
  }
  return best;
}

}  // namespace discern::milp
