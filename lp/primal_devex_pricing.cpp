#include "lp/primal_devex_pricing.hpp"

#include <algorithm>
#include <cmath>

namespace discern::lp {

// Basic and fixed variables never enter, free ones in either direction
// (SimplexState::dualInfeasibility).
double PrimalDevexPricing::scoreOf(const SimplexState& s, int v) const {
  const double infeas = s.dualInfeasibility(v);
  if (infeas <= tol_) return 0.0;
  return infeas * infeas / weights_[v];
}

void PrimalDevexPricing::reset(const SimplexState& s, double tol) {
  tol_ = tol;
  weights_.assign(s.n + s.m, 1.0);
  rescore(s);
}

void PrimalDevexPricing::rescore(const SimplexState& s) {
  const int nv = s.n + s.m;
  score_.assign(nv, 0.0);
  heap_.clear();
  for (int v = 0; v < nv; ++v) {
    const double score = scoreOf(s, v);
    score_[v] = score;
    if (score > 0.0) heap_.push_back({score, v});
  }
  std::make_heap(heap_.begin(), heap_.end(), before);
}

void PrimalDevexPricing::push(int v, double score) {
  score_[v] = score;
  if (score <= 0.0) return;
  heap_.push_back({score, v});
  std::push_heap(heap_.begin(), heap_.end(), before);
}

void PrimalDevexPricing::touch(const SimplexState& s, int v) {
  const double score = scoreOf(s, v);
  if (score != score_[v]) push(v, score);
}

int PrimalDevexPricing::choose(const SimplexState& s) {
  // Stale entries accumulate (one per change); past a few per variable, start afresh.
  if (heap_.size() > 4 * score_.size() + 1024) rescore(s);
  while (!heap_.empty()) {
    const Entry top = heap_.front();
    if (top.score == score_[top.v]) {
      const double now = scoreOf(s, top.v);
      if (now == top.score) return top.v;
      std::pop_heap(heap_.begin(), heap_.end(), before);  // a change nobody touched
      heap_.pop_back();
      push(top.v, now);
      continue;
    }
    std::pop_heap(heap_.begin(), heap_.end(), before);  // superseded by a newer entry
    heap_.pop_back();
  }
  // No candidate left in the heap: confirm by a full scan (and keep what it finds).
  rescore(s);
  return heap_.empty() ? -1 : heap_.front().v;
}

void PrimalDevexPricing::update(const SimplexState& s, const SimplexState::PivotRow& alpha_row,
                                int q, int leaving, double alpha_rq) {
  const double w_q = weights_[q];
  for (int v : alpha_row.index) {
    if (s.position[v] >= 0 || alpha_row.value[v] == 0.0) continue;
    const double ratio = alpha_row.value[v] / alpha_rq;
    weights_[v] = std::max(weights_[v], ratio * ratio * w_q);
  }
  weights_[leaving] = std::max(w_q / (alpha_rq * alpha_rq), 1.0);
}

}  // namespace discern::lp
