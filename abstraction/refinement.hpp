#pragma once
/// \file refinement.hpp
/// Adaptive refinement of the partition of Algorithm 3: regions that follow the data, split
/// where the piecewise-affine band is widest, until every band is within a target of the
/// data-driven band or a budget of regions is spent.
///
/// Regions. Refinement starts from the nonempty cells of `pieces` over the given box (one region
/// when empty). Every region keeps, per face, whether it is *shared* (a split
/// face, or a face between two kept starting cells) or *outer*. An outer face is moved to the
/// region's samples plus `margin` (a margin tied to the data: by default Algorithm 1's radius
/// delta_q plus the input noise, abstraction_builder.hpp); a shared face stays where the split
/// put it, so the regions tile the data where it is dense and leave out the empty space around
/// it. Every sample lies in a region.
///
/// Target. A region is done when its largest band at its samples is at most `band_ratio` times
/// its largest f_up_D - f_lo_D at its samples; with a data-driven band of 0 there (noise-free,
/// unmerged samples) it never is, and the budget decides.
///
/// Several functions of the same inputs (`refinePartitionJoint`: f^x and f^y of the vehicle
/// model, which the paper gives one partition) share the regions: a region's samples are every
/// function's, its score the largest theta of a function in units of that function's mean f_D
/// band at its samples, and it is done when every function meets the target.
///
/// Refinement. While fewer than `max_regions` regions exist: the region with the largest theta
/// (its band at the corners, shifts included) among those not done is split at the median of its
/// samples (between two distinct values) along the input whose split gives the children the
/// smallest larger theta; every input is tried (Algorithm 2 on both children, in parallel). A
/// split leaving a child fewer than `min_points` samples (2n + 1 by default: enough to span the
/// child in every input) is not taken.
///
/// \code
///   RefinementOptions o;
///   o.max_regions = 64;  o.band_ratio = 2.0;  o.margin = 0.01;
///   o.abstraction.shift = ShiftRule::Certified;
///   const PwaAbstraction pwa = refinePartition(bounds, dataBox(bounds.samples()), o, scaling);
/// \endcode
#include <vector>

#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/incremental_abstraction.hpp"
#include "abstraction/pwa_abstraction.hpp"

namespace discern::abstraction {

struct RefinementOptions {
  std::vector<int> pieces;   ///< the partition refinement starts from (empty: one region)
  int max_regions = 16;      ///< K: the budget of regions
  double band_ratio = 2.0;   ///< R: a region is done when its band <= R x its f_D band (at its samples)
  double margin = 0.0;       ///< outer faces: the samples' extent plus this (scaled inputs)
  int min_points = 0;        ///< a split leaving a child fewer samples is not taken; 0: 2n + 1
  int threads = 0;           ///< candidate splits in parallel; 0 = hardware concurrency
  AbstractionOptions abstraction;
};

/// Refines a partition of `bound` (which should contain the samples) for the bounds' samples.
/// `scaling` and `delta_q` are recorded in the result.
PwaAbstraction refinePartition(const DataDrivenBounds& bounds, const Box& bound, const RefinementOptions& options,
                               const InputScaling& scaling, double delta_q = 0.0);

/// One refined partition for several functions of the same (scaled) inputs: one abstraction per
/// function, with the same region boxes.
std::vector<PwaAbstraction> refinePartitionJoint(const std::vector<const DataDrivenBounds*>& bounds, const Box& bound,
                                                 const RefinementOptions& options,
                                                 const std::vector<InputScaling>& scaling, double delta_q = 0.0);

}  // namespace discern::abstraction
