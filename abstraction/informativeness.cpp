#include "abstraction/informativeness.hpp"

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

namespace discern::abstraction {

BandComparison compareBands(const PwaAbstraction& pwa, const DataDrivenBounds& bounds, const double* points,
                            std::size_t m) {
  const int n = bounds.dim();
  BandComparison c;
  std::vector<double> inside, band;
  for (std::size_t i = 0; i < m; ++i) {
    double lo = 0.0, up = 0.0;
    if (!pwa.evaluate(points + i * n, lo, up)) {
      ++c.outside;
      continue;
    }
    inside.insert(inside.end(), points + i * n, points + (i + 1) * n);
    band.push_back(up - lo);
  }
  c.inside = band.size();
  if (c.inside == 0) return c;
  std::vector<double> fu(c.inside), fl(c.inside);
  bounds.upper(inside.data(), c.inside, fu.data());
  bounds.lower(inside.data(), c.inside, fl.data());
  for (std::size_t i = 0; i < c.inside; ++i) {
    c.band.mean += band[i];
    c.band.max = std::max(c.band.max, band[i]);
    c.fd_band.mean += fu[i] - fl[i];
    c.fd_band.max = std::max(c.fd_band.max, fu[i] - fl[i]);
  }
  c.band.mean /= static_cast<double>(c.inside);
  c.fd_band.mean /= static_cast<double>(c.inside);
  c.ratio = c.fd_band.mean > 0.0 ? c.band.mean / c.fd_band.mean : std::numeric_limits<double>::infinity();
  return c;
}

Informativeness assessInformativeness(const PwaAbstraction& pwa, const DataDrivenBounds& bounds, const double* points,
                                      std::size_t m, const InformativenessOptions& opt) {
  const int n = bounds.dim();
  Informativeness info;
  info.at_points = compareBands(pwa, bounds, points, m);
  info.regions = pwa.regions.size();
  info.lipschitz_min = std::numeric_limits<double>::infinity();
  for (const PwaRegion& r : pwa.regions) {
    info.largest_shift = std::max({info.largest_shift, r.shift_up, r.shift_lo});
    info.largest_sigma = std::max(info.largest_sigma, r.sigma);
    info.lipschitz_min = std::min(info.lipschitz_min, r.lipschitz);
    info.lipschitz_max = std::max(info.lipschitz_max, r.lipschitz);
  }
  if (pwa.regions.empty()) info.lipschitz_min = 0.0;
  if (m == 0 || opt.box_points == 0) return info;
  std::vector<double> lo(points, points + n), hi = lo;
  for (std::size_t i = 1; i < m; ++i)
    for (int k = 0; k < n; ++k) {
      lo[k] = std::min(lo[k], points[i * n + k]);
      hi[k] = std::max(hi[k], points[i * n + k]);
    }
  std::mt19937_64 rng(opt.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> box(opt.box_points * n);
  for (std::size_t i = 0; i < opt.box_points; ++i)
    for (int k = 0; k < n; ++k) box[i * n + k] = lo[k] + (hi[k] - lo[k]) * u(rng);
  info.in_box = compareBands(pwa, bounds, box.data(), opt.box_points);
  info.coverage = static_cast<double>(info.in_box.inside) / static_cast<double>(opt.box_points);
  return info;
}

}  // namespace discern::abstraction
