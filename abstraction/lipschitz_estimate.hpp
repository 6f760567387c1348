#pragma once
/// \file lipschitz_estimate.hpp
/// The Lipschitz constant from data, eq. (3), with per-point noise bounds
/// (docs/paper-reading.md, (3)):
///     L = max_{j != k} (|p_j - p_k| - eps_p,j - eps_p,k) / (||q_j - q_k||_i + eps_q,j + eps_q,k),
/// which is (3) when every point has the same eps_p, eps_q. The result is clamped at 0 (no pair
/// with a positive numerator gives L = 0) and is +inf when two points share q with no input noise
/// but differ in p by more than their output noise (pre-process with Alg. 1 first).
///
/// `estimateLipschitz` is exact (it returns the brute-force maximum bit for bit): a k-d tree
/// search per point with a bound on the largest slope between the point and a box, pruned
/// against the best slope found so far (shared by the threads).
#include <cstddef>

#include "abstraction/norm.hpp"
#include "abstraction/sample_set.hpp"

namespace discern::abstraction {

struct LipschitzOptions {
  Norm norm = Norm::Inf;
  int threads = 0;     ///< 0 = hardware concurrency
  int leaf_size = 16;  ///< k-d tree leaf size
  /// 0 (default): exact. tau > 0: a node is also skipped when its bound is <= (1 + tau) * best;
  /// then L may be below the true maximum, but upper_bound = (1 + tau) * L is >= it (use that
  /// one for a sound Prop. 1). Pruning is weak when very many pairs attain the maximum (exactly
  /// affine data): the exact search then approaches N^2 / 2 slopes, and tau > 0 helps.
  double relative_tolerance = 0.0;
};

struct LipschitzResult {
  double L = 0.0;
  double upper_bound = 0.0;           ///< >= the exact maximum: L, or (1 + tau) L with a tolerance
  std::size_t first = 0, second = 0;  ///< a pair attaining L (original indices; equal if L = 0)
  std::size_t pairs_evaluated = 0;    ///< slopes computed (brute force: N(N-1)/2)
};

/// The slope term of (3) for one pair (symmetric in j, k, bit for bit).
double pairSlope(const SampleSet& s, std::size_t j, std::size_t k, Norm norm);

LipschitzResult estimateLipschitz(const SampleSet& samples, const LipschitzOptions& options = {});
LipschitzResult estimateLipschitzBruteForce(const SampleSet& samples, Norm norm);

}  // namespace discern::abstraction
