#include "abstraction/grid.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace discern::abstraction {

bool Box::contains(const double* q) const {
  for (int k = 0; k < dim(); ++k)
    if (!(q[k] >= lo[k] && q[k] <= hi[k])) return false;
  return true;
}

std::vector<double> Box::corners() const {
  const int n = dim();
  std::vector<double> out;
  for (std::size_t mask = 0; mask < (std::size_t{1} << n); ++mask) {
    bool duplicate = false;
    for (int k = 0; k < n; ++k)
      if (((mask >> k) & 1u) && !(hi[k] > lo[k])) duplicate = true;
    if (duplicate) continue;
    for (int k = 0; k < n; ++k) out.push_back(((mask >> k) & 1u) ? hi[k] : lo[k]);
  }
  return out;
}

Grid::Grid(Box box, double resolution, int min_intervals) : box_(std::move(box)) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw core::InputError({}, 0, "resolution", "grid resolution must be finite and > 0");
  intervals_.resize(dim());
  for (int k = 0; k < dim(); ++k) {
    const double w = box_.hi[k] - box_.lo[k];
    intervals_[k] = w > 0.0 ? std::max({1, min_intervals, static_cast<int>(std::ceil(w / resolution - 1e-9))}) : 1;
  }
  num_points_ = 1;
  for (int k = 0; k < dim(); ++k) num_points_ *= static_cast<std::size_t>(intervals_[k] + 1);
}

Grid::Grid(Box box, std::vector<int> intervals) : box_(std::move(box)), intervals_(std::move(intervals)) {
  if (static_cast<int>(intervals_.size()) != dim())
    throw core::InputError("grid: one interval count per dimension expected");
  num_points_ = 1;
  for (int k = 0; k < dim(); ++k) {
    if (intervals_[k] < 1) throw core::InputError("grid: interval counts must be >= 1");
    num_points_ *= static_cast<std::size_t>(intervals_[k] + 1);
  }
}

std::size_t Grid::numCells() const {
  std::size_t c = 1;
  for (int m : intervals_) c *= static_cast<std::size_t>(m);
  return c;
}

double Grid::line(int k, int i) const {
  if (i >= intervals_[k]) return box_.hi[k];
  if (i <= 0) return box_.lo[k];
  return box_.lo[k] + (box_.hi[k] - box_.lo[k]) * (static_cast<double>(i) / intervals_[k]);
}

void Grid::multiIndex(std::size_t index, int* out) const {
  for (int k = 0; k < dim(); ++k) {
    const std::size_t m = static_cast<std::size_t>(intervals_[k] + 1);
    out[k] = static_cast<int>(index % m);
    index /= m;
  }
}

std::size_t Grid::linearIndex(const int* multi) const {
  std::size_t index = 0;
  for (int k = dim() - 1; k >= 0; --k) index = index * static_cast<std::size_t>(intervals_[k] + 1) + multi[k];
  return index;
}

void Grid::point(std::size_t index, double* out) const {
  for (int k = 0; k < dim(); ++k) {
    const std::size_t m = static_cast<std::size_t>(intervals_[k] + 1);
    out[k] = line(k, static_cast<int>(index % m));
    index /= m;
  }
}

void Grid::cellCentre(std::size_t index, double* out) const {
  for (int k = 0; k < dim(); ++k) {
    const std::size_t m = static_cast<std::size_t>(intervals_[k]);
    const int i = static_cast<int>(index % m);
    index /= m;
    out[k] = 0.5 * (line(k, i) + line(k, i + 1));
  }
}

double Grid::cellDiameter() const {
  double s = 0.0;
  for (int k = 0; k < dim(); ++k) {
    const double h = (box_.hi[k] - box_.lo[k]) / intervals_[k];
    s += h * h;
  }
  double mag = 0.0;
  for (int k = 0; k < dim(); ++k) mag = std::max({mag, std::abs(box_.lo[k]), std::abs(box_.hi[k])});
  return std::sqrt(s) * (1.0 + 1e-12) + 1e-15 * std::sqrt(static_cast<double>(dim())) * mag;
}

}  // namespace discern::abstraction
