#include "abstraction/local_lipschitz.hpp"

#include <cmath>

#include "abstraction/lipschitz_estimate.hpp"

namespace discern::abstraction {

SampleSet samplesIn(const SampleSet& s, const Box& box) {
  SampleSet out(s.dim());
  out.input_names = s.input_names;
  out.output_name = s.output_name;
  for (std::size_t j = 0; j < s.size(); ++j)
    if (box.contains(s.q(j)))
      out.add(std::span<const double>(s.q(j), static_cast<std::size_t>(s.dim())), s.p(j), s.epsQ(j), s.epsP(j));
  return out;
}

LocalBounds localBounds(const DataDrivenBounds& global, const Box& region, const std::vector<double>& cell,
                        const LocalLipschitzOptions& opt) {
  const int n = global.dim();
  LocalBounds lb;
  lb.box = region;
  for (int k = 0; k < n; ++k) {
    lb.box.lo[k] -= cell[k];
    lb.box.hi[k] += cell[k];
  }
  lb.lipschitz = global.lipschitz();
  SampleSet local = samplesIn(global.samples(), lb.box);
  const std::size_t need = static_cast<std::size_t>(opt.min_samples > 0 ? opt.min_samples : 2 * n + 1);
  if (local.size() < need) return lb;
  LipschitzOptions lo;
  lo.norm = global.norm();
  lo.threads = 1;
  const double L = opt.factor * estimateLipschitz(local, lo).upper_bound;
  if (!std::isfinite(L)) return lb;
  lb.lipschitz = L;
  lb.local = true;
  BoundsOptions bo;
  bo.threads = 1;  // regions run in parallel already
  lb.bounds = std::make_shared<const DataDrivenBounds>(std::move(local), global.norm(), L, bo);
  return lb;
}

std::shared_ptr<const DataDrivenBounds> rebuildLocalBounds(const DataDrivenBounds& global, const Box& box,
                                                           double lipschitz) {
  BoundsOptions bo;
  bo.threads = 1;
  return std::make_shared<const DataDrivenBounds>(samplesIn(global.samples(), box), global.norm(), lipschitz, bo);
}

}  // namespace discern::abstraction
