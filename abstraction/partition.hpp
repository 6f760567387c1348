#pragma once
/// \file partition.hpp
/// Algorithm 3: split a box into sub-boxes and abstract each with Algorithm 2.
///
/// divBounds (Sec. IV-B.2) with any number of pieces per dimension (docs/paper-reading.md, Alg. 3:
/// the paper's m^n is the same m on every dimension). Regions that hug the data: a cell with fewer
/// than `min_points` samples is dropped, and a kept cell is shrunk to the bounding box of its
/// samples plus `margin` (clipped to the cell). The regions' union is the abstraction's domain.
/// A sample belongs to the cell floor((q - lo) / width * m) (clamped), so cells are disjoint.
#include <vector>

#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/incremental_abstraction.hpp"
#include "abstraction/pwa_abstraction.hpp"

namespace discern::abstraction {

struct PartitionOptions {
  std::vector<int> pieces;   ///< per dimension (empty: 1 everywhere)
  int min_points = 1;        ///< cells with fewer samples are dropped (0 keeps every cell)
  bool shrink_to_data = true;
  double margin = 0.02;      ///< added around the samples' bounding box (scaled units)
  int threads = 0;           ///< regions solved in parallel; 0 = hardware concurrency
  AbstractionOptions abstraction;
};

/// divBounds: the cells of `box` with pieces[k] equal intervals along k (dimension 0 fastest).
std::vector<Box> divideBox(const Box& box, const std::vector<int>& pieces);

/// A PwaAbstraction without regions that records how its regions are built: the scaling, the
/// data side (norm, L, delta_q, output range), the options of Alg. 2 and the partition's
/// pieces, bound, margin and cell rules. Both the fixed partition and the refinement start here.
PwaAbstraction emptyAbstraction(const DataDrivenBounds& bounds, const AbstractionOptions& abstraction,
                                const InputScaling& scaling, double delta_q, const std::vector<int>& pieces,
                                const Box& bound, double margin, int min_points, bool shrink_to_data);

/// The bounding box of the samples.
Box dataBox(const SampleSet& samples);

/// Copies one box's abstraction (planes, shifts, theta, LP counts) into a region.
void setRegionAbstraction(PwaRegion& region, const BoxAbstraction& a);

/// Band statistics of a region at the samples `members` (output_range: max p - min p, for the
/// relative ones).
RegionStats regionStats(const PwaRegion& region, const SampleSet& samples, const std::vector<std::size_t>& members,
                        double output_range);

/// Algorithm 3 over `bound` for the data-driven bounds (whose samples decide which cells are kept).
/// `scaling` and `delta_q` are recorded in the result.
PwaAbstraction abstractPartition(const DataDrivenBounds& bounds, const Box& bound, const PartitionOptions& options,
                                 const InputScaling& scaling, double delta_q = 0.0);

}  // namespace discern::abstraction
