#pragma once
/// \file local_lipschitz.hpp
/// Per-region Lipschitz constants (opt-in, `AbstractionOptions::local_lipschitz`): eq. (3)
/// estimated from the samples in the region enlarged by one grid cell, and the data-driven
/// bounds of Prop. 1 with that constant over those samples.
///
/// The assumption. Prop. 1 holds for an f whose Lipschitz constant is at most L, and eq. (3)
/// only estimates that constant from the data (docs/paper-reading.md, (3)). A local constant
/// assumes the same of f on the enlarged region R+: |f(q) - f(q')| <= L_R ||q - q'|| for q, q'
/// in R+, with L_R the estimate (3) over the samples in R+ times the same factor as the global
/// one. Under it, for q in the region R and a sample j in R+ the segment [q, q_j] lies in R+ (a
/// box is convex), so f(q) <= p_j + eps_t,j + L_R ||q - q_j|| with eps_t,j = eps_p,j +
/// (L_R + 1) eps_q,j: the bounds over R+'s samples with L_R sandwich f on R. It is an assumption
/// of the same kind as (3) itself, checked on less data; a region with fewer than `min_samples`
/// samples in R+ keeps the global bounds. Reports show each region's L beside the global one.
///
/// \code
///   LocalLipschitzOptions o;  o.factor = 1.0;
///   const LocalBounds lb = localBounds(bounds, region_box, cell_sides, o);
///   // abstract region_box against *lb.bounds; record lb.lipschitz and lb.box with the region
/// \endcode
#include <memory>
#include <vector>

#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/grid.hpp"

namespace discern::abstraction {

struct LocalLipschitzOptions {
  double factor = 1.0;  ///< L_R = factor x estimate (3) over R+'s samples
  int min_samples = 0;  ///< fewer samples in R+ keep the global bounds; 0: 2n + 1
};

struct LocalBounds {
  Box box;              ///< R+: the region widened by one grid cell on every side
  double lipschitz = 0.0;
  bool local = false;   ///< false: too few samples, the global bounds
  std::shared_ptr<const DataDrivenBounds> bounds;  ///< null when !local (use the global ones)
};

/// The samples of `s` inside `box` (noise bounds kept).
SampleSet samplesIn(const SampleSet& s, const Box& box);

/// The local bounds of `region` (cell: the sides of one grid cell of the region, per input).
LocalBounds localBounds(const DataDrivenBounds& global, const Box& region, const std::vector<double>& cell,
                        const LocalLipschitzOptions& options);

/// The bounds a region was abstracted against, rebuilt from its recorded box and L (for checks).
std::shared_ptr<const DataDrivenBounds> rebuildLocalBounds(const DataDrivenBounds& global, const Box& box,
                                                           double lipschitz);

}  // namespace discern::abstraction
