#pragma once
/// \file grid.hpp
/// Boxes and the tensor grids of Alg. 2 ("grid resolution r"): a box [lo, hi] split along
/// dimension k into ceil(width_k / r) equal intervals (at least 1), in scaled inputs. The grid
/// points are every corner of every cell, so an affine function above f at all grid points is
/// above the cell-wise linear interpolation of f everywhere in the box (used with Prop. 2).
#include <cstddef>
#include <vector>

namespace discern::abstraction {

struct Box {
  std::vector<double> lo, hi;
  int dim() const { return static_cast<int>(lo.size()); }
  bool contains(const double* q) const;
  /// Row-major 2^n x n corners (fewer if some side has zero width: duplicates are kept out).
  std::vector<double> corners() const;
};

class Grid {
 public:
  Grid() = default;
  /// resolution r > 0: the largest cell side; at least `min_intervals` intervals per dimension.
  Grid(Box box, double resolution, int min_intervals = 1);
  /// Explicit interval counts per dimension.
  Grid(Box box, std::vector<int> intervals);

  const Box& box() const { return box_; }
  int dim() const { return box_.dim(); }
  const std::vector<int>& intervals() const { return intervals_; }
  std::size_t numPoints() const { return num_points_; }
  std::size_t numCells() const;
  /// Coordinate of grid line i (0..intervals[k]) along k; line intervals[k] is exactly hi[k].
  double line(int k, int i) const;
  /// Grid point by linear index (dimension 0 fastest).
  void point(std::size_t index, double* out) const;
  /// Multi-index of a grid point.
  void multiIndex(std::size_t index, int* out) const;
  std::size_t linearIndex(const int* multi) const;
  /// Centre of cell `index` (cells numbered like points, with intervals[k] per dimension).
  void cellCentre(std::size_t index, double* out) const;
  /// Diameter delta = sqrt(sum h_k^2) of a cell (2-norm), with a relative safety 1e-12 for the
  /// rounding of the grid lines.
  double cellDiameter() const;

 private:
  Box box_;
  std::vector<int> intervals_;
  std::size_t num_points_ = 0;
};

}  // namespace discern::abstraction
