#pragma once
/// \file data_driven_bounds.hpp
/// The data-driven abstraction of Proposition 1, eq. (2), with a per-point eps_t
/// (docs/paper-reading.md, Prop. 1):
///     f_up_D(q) = min_j (p_j + eps_t,j + L ||q - q_j||_i),
///     f_lo_D(q) = max_j (p_j - eps_t,j - L ||q - q_j||_i),   eps_t,j = eps_p,j + (L+1) eps_q,j.
/// Queries go through a k-d tree: a node is skipped when min_node(p + eps_t) + L * boxDistance
/// cannot beat the best value so far. That bound is <= every term in the node in floating point
/// too (monotone rounding), so the result equals the brute-force min/max bit for bit.
///
/// Guarantee (Prop. 1): if the unknown f has Lipschitz constant <= L in norm i (in the scaled
/// inputs the samples are given in), and each sample obeys its noise bounds, then
/// f_lo_D <= f <= f_up_D everywhere.
#include <cstddef>
#include <vector>

#include "abstraction/kd_tree.hpp"
#include "abstraction/norm.hpp"
#include "abstraction/sample_set.hpp"

namespace discern::abstraction {

struct BoundsOptions {
  int leaf_size = 16;  ///< k-d tree leaf size
  int threads = 0;     ///< for batch queries; 0 = hardware concurrency
};

class DataDrivenBounds {
 public:
  /// Throws core::InputError if L is negative or not finite, or the set is empty.
  DataDrivenBounds(SampleSet samples, Norm norm, double L, BoundsOptions options = {});

  double upper(const double* q) const;
  double lower(const double* q) const;
  /// Batch queries: qs row-major m x dim; out has m entries.
  void upper(const double* qs, std::size_t m, double* out) const;
  void lower(const double* qs, std::size_t m, double* out) const;

  /// The k cones lowest at q (upper side: the k smallest p_j + eps_t,j + L ||q - q_j||; lower side:
  /// the k largest p_j - eps_t,j - L ||q - q_j||), best first, as sample indices into samples().
  /// Fewer than k when there are fewer samples; k is at most 64. `out` is resized; it allocates only then.
  void bestCones(const double* q, bool upper_side, int k, std::vector<std::size_t>& out) const;

  /// The same by a full scan (for tests and benchmarks).
  double upperBruteForce(const double* q) const;
  double lowerBruteForce(const double* q) const;

  /// eps_t,j = eps_p,j + (L + 1) eps_q,j (Prop. 1 with per-point noise, docs/paper-reading.md, (2)).
  double epsT(std::size_t j) const;

  const SampleSet& samples() const { return samples_; }
  Norm norm() const { return norm_; }
  double lipschitz() const { return L_; }
  int dim() const { return samples_.dim(); }

 private:
  SampleSet samples_;
  Norm norm_;
  double L_;
  BoundsOptions options_;
  KdTree tree_;
  std::vector<double> up_term_;   ///< p_j + eps_t,j per tree position
  std::vector<double> lo_term_;   ///< p_j - eps_t,j per tree position
  std::vector<double> node_min_up_, node_max_lo_;
};

}  // namespace discern::abstraction
