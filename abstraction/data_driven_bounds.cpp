#include "abstraction/data_driven_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace discern::abstraction {

DataDrivenBounds::DataDrivenBounds(SampleSet samples, Norm norm, double L, BoundsOptions options)
    : samples_(std::move(samples)), norm_(norm), L_(L), options_(options) {
  if (!std::isfinite(L) || L < 0.0)
    throw core::InputError({}, 0, "lipschitz", "Lipschitz constant must be finite and >= 0");
  if (samples_.empty()) throw core::InputError("data-driven bounds need at least one sample");
  tree_ = KdTree(samples_.inputs().data(), samples_.size(), samples_.dim(), options_.leaf_size);
  const std::size_t N = samples_.size();
  up_term_.resize(N);
  lo_term_.resize(N);
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t j = tree_.original(i);
    up_term_[i] = samples_.p(j) + epsT(j);
    lo_term_[i] = samples_.p(j) - epsT(j);
  }
  node_min_up_ = tree_.nodeMinimum(up_term_);
  node_max_lo_ = tree_.nodeMaximum(lo_term_);
}

double DataDrivenBounds::epsT(std::size_t j) const {
  return samples_.epsP(j) + (L_ + 1.0) * samples_.epsQ(j);
}

// Both searches: depth first with a stack of (node, bound); the child with the better bound
// is visited first; a node is skipped when its bound cannot beat the best value so far. The
// bound of a node, min_node(p + eps_t) + L * boxDistance (resp. max_node(p - eps_t) - L * ...),
// is never better than any of its terms in floating point, so nothing that could win is skipped.
double DataDrivenBounds::upper(const double* q) const {
  const int n = dim();
  double best = std::numeric_limits<double>::infinity();
  int stack[160];
  double bound[160];
  int top = 0;
  bound[top] = -std::numeric_limits<double>::infinity();
  stack[top++] = 0;
  while (top > 0) {
    --top;
    const int id = stack[top];
    if (bound[top] >= best) continue;
    const KdTree::Node& nd = tree_.node(id);
    if (nd.leaf()) {
      for (std::size_t i = nd.begin; i < nd.end; ++i) {
        const double v = up_term_[i] + L_ * distance(norm_, q, tree_.point(i), n);
        if (v < best) best = v;
      }
      continue;
    }
    const double bl = node_min_up_[nd.left] + L_ * boxDistance(norm_, q, tree_.lo(nd.left), tree_.hi(nd.left), n);
    const double br = node_min_up_[nd.right] + L_ * boxDistance(norm_, q, tree_.lo(nd.right), tree_.hi(nd.right), n);
    const bool left_first = bl < br;
    bound[top] = left_first ? br : bl;
    stack[top++] = left_first ? nd.right : nd.left;
    bound[top] = left_first ? bl : br;
    stack[top++] = left_first ? nd.left : nd.right;
  }
  return best;
}

double DataDrivenBounds::lower(const double* q) const {
  const int n = dim();
  double best = -std::numeric_limits<double>::infinity();
  int stack[160];
  double bound[160];
  int top = 0;
  bound[top] = std::numeric_limits<double>::infinity();
  stack[top++] = 0;
  while (top > 0) {
    --top;
    const int id = stack[top];
    if (bound[top] <= best) continue;
    const KdTree::Node& nd = tree_.node(id);
    if (nd.leaf()) {
      for (std::size_t i = nd.begin; i < nd.end; ++i) {
        const double v = lo_term_[i] - L_ * distance(norm_, q, tree_.point(i), n);
        if (v > best) best = v;
      }
      continue;
    }
    const double bl = node_max_lo_[nd.left] - L_ * boxDistance(norm_, q, tree_.lo(nd.left), tree_.hi(nd.left), n);
    const double br = node_max_lo_[nd.right] - L_ * boxDistance(norm_, q, tree_.lo(nd.right), tree_.hi(nd.right), n);
    const bool left_first = bl > br;
    bound[top] = left_first ? br : bl;
    stack[top++] = left_first ? nd.right : nd.left;
    bound[top] = left_first ? bl : br;
    stack[top++] = left_first ? nd.left : nd.right;
  }
  return best;
}

// The k best cones: the same depth-first search, pruned against the k-th best value so far; the
// k best are kept sorted in small arrays (insertion), stored as tree positions.
void DataDrivenBounds::bestCones(const double* q, bool upper_side, int k, std::vector<std::size_t>& out) const {
  const int n = dim();
  const double sign = upper_side ? 1.0 : -1.0;  // lower side: minimise -(p - eps - L d)
  constexpr int kMaxCones = 64;
  k = std::max(1, std::min({k, kMaxCones, static_cast<int>(std::min<std::size_t>(samples_.size(), kMaxCones))}));
  out.assign(static_cast<std::size_t>(k), 0);
  double value[kMaxCones];
  int have = 0;
  auto kth = [&] { return have < k ? std::numeric_limits<double>::infinity() : value[k - 1]; };
  auto term = [&](std::size_t pos) { return upper_side ? up_term_[pos] : -lo_term_[pos]; };
  const std::vector<double>& node_best = upper_side ? node_min_up_ : node_max_lo_;
  int stack[160];
  double bound[160];
  int top = 0;
  bound[top] = -std::numeric_limits<double>::infinity();
  stack[top++] = 0;
  while (top > 0) {
    --top;
    const int id = stack[top];
    if (bound[top] >= kth()) continue;
    const KdTree::Node& nd = tree_.node(id);
    if (nd.leaf()) {
      for (std::size_t i = nd.begin; i < nd.end; ++i) {
        const double v = term(i) + L_ * distance(norm_, q, tree_.point(i), n);
        if (v >= kth()) continue;
        int at = have < k ? have++ : k - 1;
        while (at > 0 && value[at - 1] > v) {
          value[at] = value[at - 1];
          out[static_cast<std::size_t>(at)] = out[static_cast<std::size_t>(at - 1)];
          --at;
        }
        value[at] = v;
        out[static_cast<std::size_t>(at)] = i;
      }
      continue;
    }
    const double bl = sign * node_best[nd.left] + L_ * boxDistance(norm_, q, tree_.lo(nd.left), tree_.hi(nd.left), n);
    const double br = sign * node_best[nd.right] + L_ * boxDistance(norm_, q, tree_.lo(nd.right), tree_.hi(nd.right), n);
    const bool left_first = bl < br;
    bound[top] = left_first ? br : bl;
    stack[top++] = left_first ? nd.right : nd.left;
    bound[top] = left_first ? bl : br;
    stack[top++] = left_first ? nd.left : nd.right;
  }
  out.resize(static_cast<std::size_t>(have));
  for (std::size_t& pos : out) pos = tree_.original(pos);
}

void DataDrivenBounds::upper(const double* qs, std::size_t m, double* out) const {
  const int n = dim();
  core::parallelFor(m, options_.threads, 512, [&](std::size_t b, std::size_t e, int) {
    for (std::size_t i = b; i < e; ++i) out[i] = upper(qs + i * n);
  });
}

void DataDrivenBounds::lower(const double* qs, std::size_t m, double* out) const {
  const int n = dim();
  core::parallelFor(m, options_.threads, 512, [&](std::size_t b, std::size_t e, int) {
    for (std::size_t i = b; i < e; ++i) out[i] = lower(qs + i * n);
  });
}

double DataDrivenBounds::upperBruteForce(const double* q) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < samples_.size(); ++j) {
    const double v = (samples_.p(j) + epsT(j)) + L_ * distance(norm_, q, samples_.q(j), dim());
    if (v < best) best = v;
  }
  return best;
}

double DataDrivenBounds::lowerBruteForce(const double* q) const {
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < samples_.size(); ++j) {
    const double v = (samples_.p(j) - epsT(j)) - L_ * distance(norm_, q, samples_.q(j), dim());
    if (v > best) best = v;
  }
  return best;
}

}  // namespace discern::abstraction
