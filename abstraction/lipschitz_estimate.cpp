#include "abstraction/lipschitz_estimate.hpp"

#include <atomic>
#include <cmath>
#include <limits>
#include <vector>

#include "abstraction/kd_tree.hpp"
#include "core/parallel.hpp"

namespace discern::abstraction {
namespace {

/// (|dp| - (e_p1 + e_p2)) / (d + (e_q1 + e_q2)), the one formula used everywhere. A zero
/// denominator with a positive numerator gives +inf; a non-positive numerator gives <= 0.
inline double slope(double abs_dp, double eps_p_sum, double dist, double eps_q_sum) {
  const double num = abs_dp - eps_p_sum;
  if (num <= 0.0) return 0.0;
  const double den = dist + eps_q_sum;
  if (den <= 0.0) return std::numeric_limits<double>::infinity();
  return num / den;
}

void atomicMax(std::atomic<double>& a, double v) {
  double cur = a.load(std::memory_order_relaxed);
  while (v > cur && !a.compare_exchange_weak(cur, v, std::memory_order_relaxed)) {
  }
}

}  // namespace

double pairSlope(const SampleSet& s, std::size_t j, std::size_t k, Norm norm) {
  return slope(std::abs(s.p(j) - s.p(k)), s.epsP(j) + s.epsP(k),
               distance(norm, s.q(j), s.q(k), s.dim()), s.epsQ(j) + s.epsQ(k));
}

LipschitzResult estimateLipschitzBruteForce(const SampleSet& s, Norm norm) {
  LipschitzResult r;
  for (std::size_t j = 0; j < s.size(); ++j)
    for (std::size_t k = j + 1; k < s.size(); ++k) {
      const double v = pairSlope(s, j, k, norm);
      ++r.pairs_evaluated;
      if (v > r.L) {
        r.L = v;
        r.first = j;
        r.second = k;
      }
    }
  r.upper_bound = r.L;
  return r;
}

LipschitzResult estimateLipschitz(const SampleSet& s, const LipschitzOptions& opt) {
  LipschitzResult result;
  const std::size_t N = s.size();  // (upper_bound stays 0 for N < 2, like L)
  if (N < 2) return result;
  const int n = s.dim();
  const Norm norm = opt.norm;
  const KdTree tree(s.inputs().data(), N, n, opt.leaf_size);

  // Per-position values and per-node aggregates for the bound.
  std::vector<double> p(N), ep(N), eq(N);
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t o = tree.original(i);
    p[i] = s.p(o);
    ep[i] = s.epsP(o);
    eq[i] = s.epsQ(o);
  }
  const std::vector<double> min_p = tree.nodeMinimum(p), max_p = tree.nodeMaximum(p);
  const std::vector<double> min_ep = tree.nodeMinimum(ep), min_eq = tree.nodeMinimum(eq);

  auto pair = [&](std::size_t a, std::size_t b) {
    const std::size_t oa = tree.original(a), ob = tree.original(b);
    // Same operands as pairSlope(s, oa, ob) (the slope is symmetric bit for bit).
    return slope(std::abs(s.p(oa) - s.p(ob)), s.epsP(oa) + s.epsP(ob),
                 distance(norm, s.q(oa), s.q(ob), n), s.epsQ(oa) + s.epsQ(ob));
  };
  // Upper bound on the slope between position i and any point of node `id`: the numerator
  // max |p_i - p_j| - (eps_p,i + min eps_p) and the denominator boxDistance + (eps_q,i + min
  // eps_q) are, in floating point, >= and <= those of every pair (monotone rounding), so the
  // bound is >= every slope in the node exactly.
  auto bound = [&](std::size_t i, int id) {
    const double dp = std::max(std::abs(p[i] - min_p[id]), std::abs(max_p[id] - p[i]));
    return slope(dp, ep[i] + min_ep[id], boxDistance(norm, tree.point(i), tree.lo(id), tree.hi(id), n),
                 eq[i] + min_eq[id]);
  };

  // A first lower bound from neighbours in tree order (close in space), so pruning bites early.
  std::atomic<double> best{0.0};
  {
    double b = 0.0;
    for (std::size_t i = 0; i + 1 < N; ++i) b = std::max(b, pair(i, i + 1));
    best.store(b);
  }

  const double prune_factor = 1.0 + std::max(0.0, opt.relative_tolerance);
  const int threads = core::resolveThreads(opt.threads);
  struct Local {
    double L = 0.0;
    std::size_t a = 0, b = 0, evaluated = 0;
  };
  std::vector<Local> local(threads);
  core::parallelFor(N, threads, 256, [&](std::size_t begin, std::size_t end, int tid) {
    Local& loc = local[tid];
    std::vector<int> stack;
    for (std::size_t i = begin; i < end; ++i) {
      // Pairs (i, j) with j > i only: nodes whose range ends at or before i+1 hold none.
      stack.assign(1, 0);
      while (!stack.empty()) {
        const int id = stack.back();
        stack.pop_back();
        const KdTree::Node& nd = tree.node(id);
        if (nd.end <= i + 1) continue;
        if (bound(i, id) <= prune_factor * best.load(std::memory_order_relaxed)) continue;
        if (nd.leaf()) {
          for (std::size_t j = std::max(nd.begin, i + 1); j < nd.end; ++j) {
            const double v = pair(i, j);
            ++loc.evaluated;
            if (v > loc.L) {
              loc.L = v;
              loc.a = i;
              loc.b = j;
            }
            if (v > best.load(std::memory_order_relaxed)) atomicMax(best, v);
          }
        } else {
          // Visit the child with the larger bound first (pushed last).
          const double bl = bound(i, nd.left), br = bound(i, nd.right);
          if (bl > br) {
            stack.push_back(nd.right);
            stack.push_back(nd.left);
          } else {
            stack.push_back(nd.left);
            stack.push_back(nd.right);
          }
        }
      }
    }
  });
  // The neighbour pass found `best` from a pair too; recover one attaining pair.
  for (const Local& loc : local) {
    result.pairs_evaluated += loc.evaluated;
    if (loc.L > result.L) {
      result.L = loc.L;
      result.first = tree.original(loc.a);
      result.second = tree.original(loc.b);
    }
  }
  if (result.L < best.load()) {
    // The maximum came from the neighbour pass and every search pruned against it.
    for (std::size_t i = 0; i + 1 < N; ++i)
      if (pair(i, i + 1) == best.load()) {
        result.L = best.load();
        result.first = tree.original(i);
        result.second = tree.original(i + 1);
        break;
      }
  }
  if (result.first > result.second) std::swap(result.first, result.second);
  result.upper_bound = prune_factor > 1.0 ? prune_factor * result.L : result.L;
  return result;
}

}  // namespace discern::abstraction
