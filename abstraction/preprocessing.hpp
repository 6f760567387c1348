#pragma once
/// \file preprocessing.hpp
/// Data pre-processing, Algorithm 1 with eq. (16). Reading of Alg. 1 (docs/paper-reading.md, Alg. 1):
/// the points are scanned in their order; a cluster D_N starts with the first remaining point; each
/// remaining point i (in order) joins when ||q_i - mu_{D_N}||_i <= delta_q, where mu_{D_N} is the
/// mean of the members so far; members leave D. Each cluster becomes one point (mu_q, mu_p) with
///     eps_q = max_j (||q_j - mu_q||_i + eps_q,j),   eps_p = max_j (|p_j - mu_p| + eps_p,j),
/// i.e. (16) plus the original noise of each member (docs/paper-reading.md, (16): the spread alone
/// can break (1)). Sound: the true input of member j lies within ||q_j - mu_q|| + eps_q,j of mu_q
/// and its true output within |p_j - mu_p| + eps_p,j of mu_p.
///
/// `preprocess` finds exactly the clusters of `preprocessDirect` (the transcription, quadratic)
/// in near-linear time: a hash grid (cells at least 2 delta_q wide) holds the remaining
/// points by index; the next member of a cluster is the smallest remaining index after the scan
/// position, among the cells that the delta_q-ball around the current mean touches, that passes
/// the same test. Points in other cells fail that test in the transcription too.
#include <vector>

#include "abstraction/norm.hpp"
#include "abstraction/sample_set.hpp"

namespace discern::abstraction {

struct PreprocessOptions {
  double delta_q = 0.0;  ///< merge radius, in the (scaled) input norm
  Norm norm = Norm::Inf;
  /// Grid cell side = cell_factor * delta_q (with 2 the ball touches 2^n cells; 1 gives 3^n
  /// smaller cells). 0 (default): max(2 delta_q, the side holding about points_per_cell points
  /// if the data filled their bounding box evenly), which keeps probes few on sparse data.
  double cell_factor = 0.0;
  double points_per_cell = 4.0;
  /// The ball's extent per coordinate is taken as delta_q * (1 + cell_slack) when choosing the
  /// cells, so that rounding in the distance test can never admit a point of another cell.
  double cell_slack = 1e-9;
};

struct PreprocessResult {
  SampleSet merged;                 ///< one point per cluster, in the order clusters were formed
  std::vector<std::size_t> cluster; ///< cluster of each input point
  std::vector<std::size_t> cluster_size;
};

PreprocessResult preprocess(const SampleSet& samples, const PreprocessOptions& options);
/// A direct transcription of Algorithm 1 (O(N^2) in the worst case), for tests.
PreprocessResult preprocessDirect(const SampleSet& samples, const PreprocessOptions& options);

}  // namespace discern::abstraction
