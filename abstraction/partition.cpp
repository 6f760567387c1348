#include "abstraction/partition.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace discern::abstraction {

std::vector<Box> divideBox(const Box& box, const std::vector<int>& pieces) {
  const int n = box.dim();
  if (static_cast<int>(pieces.size()) != n) throw core::InputError({}, 0, "pieces", "one count per dimension expected");
  for (int m : pieces)
    if (m < 1) throw core::InputError({}, 0, "pieces", "piece counts must be >= 1");
  const Grid g(box, pieces);  // the cells of divBounds are the cells of this grid
  std::vector<Box> cells(g.numCells());
  std::vector<int> idx(n);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    std::size_t rest = c;
    cells[c].lo.resize(n);
    cells[c].hi.resize(n);
    for (int k = 0; k < n; ++k) {
      idx[k] = static_cast<int>(rest % pieces[k]);
      rest /= pieces[k];
      cells[c].lo[k] = g.line(k, idx[k]);
      cells[c].hi[k] = g.line(k, idx[k] + 1);
    }
  }
  return cells;
}

Box dataBox(const SampleSet& samples) {
  Box b;
  samples.inputRange(b.lo, b.hi);
  return b;
}

void setRegionAbstraction(PwaRegion& reg, const BoxAbstraction& a) {
  reg.intervals = a.intervals;
  reg.planes = a.planes;
  reg.theta = a.theta;
  reg.theta_lp = a.theta_lp;
  reg.sigma = a.sigma;
  reg.shift_up = a.shift_up;
  reg.shift_lo = a.shift_lo;
  reg.fd_band_max = a.fd_band_max;
  reg.lipschitz = a.lipschitz;
  reg.local_lipschitz = a.local_lipschitz;
  reg.lipschitz_box = a.lipschitz_box;
  reg.lp_solves = a.lp_solves;
  reg.lp_iterations = a.lp_iterations;
}

RegionStats regionStats(const PwaRegion& reg, const SampleSet& s, const std::vector<std::size_t>& members,
                        double output_range) {
  RegionStats st;
  st.data_points = members.size();
  double sum = 0.0;
  for (std::size_t j : members) {
    const double band = reg.planes.gap(s.q(j));
    sum += band;
    st.band_max = std::max(st.band_max, band);
  }
  st.band_mean = st.data_points ? sum / static_cast<double>(st.data_points) : 0.0;
  if (output_range > 0.0) {
    st.band_mean_relative = st.band_mean / output_range;
    st.band_max_relative = st.band_max / output_range;
  }
  return st;
}

PwaAbstraction emptyAbstraction(const DataDrivenBounds& bounds, const AbstractionOptions& abstraction,
                                const InputScaling& scaling, double delta_q, const std::vector<int>& pieces,
                                const Box& bound, double margin, int min_points, bool shrink_to_data) {
  PwaAbstraction out;
  out.scaling = scaling;
  out.norm = bounds.norm();
  out.lipschitz = bounds.lipschitz();
  out.delta_q = delta_q;
  out.resolution = abstraction.resolution;
  out.pieces = pieces;
  out.mode = abstraction.mode;
  out.error = abstraction.error;
  out.sigma_rule = abstraction.sigma_rule;
  out.shift = abstraction.shift;
  out.local_lipschitz = abstraction.local_lipschitz;
  out.min_points = min_points;
  out.shrink_to_data = shrink_to_data;
  out.margin = margin;
  out.bound = bound;
  out.output_range = bounds.samples().maxOutput() - bounds.samples().minOutput();
  return out;
}

PwaAbstraction abstractPartition(const DataDrivenBounds& bounds, const Box& bound, const PartitionOptions& opt,
                                 const InputScaling& scaling, double delta_q) {
  const int n = bounds.dim();
  if (bound.dim() != n) throw core::InputError("abstractPartition: box dimension does not match the data");
  std::vector<int> pieces = opt.pieces.empty() ? std::vector<int>(n, 1) : opt.pieces;
  const std::vector<Box> cells = divideBox(bound, pieces);
  const SampleSet& s = bounds.samples();
  PwaAbstraction out = emptyAbstraction(bounds, opt.abstraction, scaling, delta_q, pieces, bound, opt.margin,
                                        opt.min_points, opt.shrink_to_data);

  // Samples per cell.
  std::vector<std::vector<std::size_t>> members(cells.size());
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double* q = s.q(j);
    if (!bound.contains(q)) continue;
    std::size_t c = 0, stride = 1;
    for (int k = 0; k < n; ++k) {
      const double w = bound.hi[k] - bound.lo[k];
      int i = w > 0.0 ? static_cast<int>(std::floor((q[k] - bound.lo[k]) / w * pieces[k])) : 0;
      i = std::clamp(i, 0, pieces[k] - 1);
      c += stride * static_cast<std::size_t>(i);
      stride *= static_cast<std::size_t>(pieces[k]);
    }
    members[c].push_back(j);
  }

  // Kept cells and their regions.
  std::vector<std::size_t> kept;
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (static_cast<int>(members[c].size()) >= opt.min_points) kept.push_back(c);
  out.regions.resize(kept.size());
  for (std::size_t r = 0; r < kept.size(); ++r) {
    const std::size_t c = kept[r];
    PwaRegion& reg = out.regions[r];
    reg.box = cells[c];
    if (opt.shrink_to_data && !members[c].empty()) {
      Box b;
      b.lo.assign(s.q(members[c][0]), s.q(members[c][0]) + n);
      b.hi = b.lo;
      for (std::size_t j : members[c])
        for (int k = 0; k < n; ++k) {
          b.lo[k] = std::min(b.lo[k], s.q(j)[k]);
          b.hi[k] = std::max(b.hi[k], s.q(j)[k]);
        }
      for (int k = 0; k < n; ++k) {
        reg.box.lo[k] = std::max(cells[c].lo[k], b.lo[k] - opt.margin);
        reg.box.hi[k] = std::min(cells[c].hi[k], b.hi[k] + opt.margin);
      }
    }
    boxToHalfspaces(reg.box, reg.S, reg.beta);
    reg.cell.resize(n);
    std::size_t rest = c;
    for (int k = 0; k < n; ++k) {
      reg.cell[k] = static_cast<int>(rest % pieces[k]);
      rest /= pieces[k];
    }
  }

  // Alg. 3 lines 3-5: one Alg. 2 run per region (independent: in parallel).
  core::parallelFor(kept.size(), opt.threads, 1, [&](std::size_t b, std::size_t e, int) {
    for (std::size_t r = b; r < e; ++r) {
      PwaRegion& reg = out.regions[r];
      setRegionAbstraction(reg, abstractBox(bounds, reg.box, opt.abstraction));
      reg.stats = regionStats(reg, s, members[kept[r]], out.output_range);
    }
  });
  return out;
}

}  // namespace discern::abstraction
