#include "abstraction/soundness_check.hpp"

#include "abstraction/local_lipschitz.hpp"

#include <algorithm>
#include <memory>
#include <random>
#include <sstream>

namespace discern::abstraction {
namespace {

std::string describe(const char* what, std::size_t region, const double* q, int n) {
  std::ostringstream os;
  os.precision(17);
  os << what << " in region " << region << " at (";
  for (int k = 0; k < n; ++k) os << (k ? ", " : "") << q[k];
  os << ")";
  return os.str();
}

}  // namespace

SoundnessReport checkSoundness(const PwaAbstraction& pwa, const DataDrivenBounds& bounds, const SoundnessOptions& opt) {
  SoundnessReport rep;
  const int n = bounds.dim();
  std::mt19937_64 rng(opt.seed);
  rep.max_violation = -std::numeric_limits<double>::infinity();
  auto note = [&](double v, const char* what, std::size_t region, const double* q) {
    if (v > rep.max_violation) {
      rep.max_violation = v;
      rep.worst = describe(what, region, q, n);
    }
  };

  std::vector<double> pts;
  for (std::size_t r = 0; r < pwa.regions.size(); ++r) {
    const PwaRegion& reg = pwa.regions[r];
    // A region with its own L sandwiches the bounds of its samples' box with that L.
    const std::shared_ptr<const DataDrivenBounds> local =
        reg.local_lipschitz ? rebuildLocalBounds(bounds, reg.lipschitz_box, reg.lipschitz) : nullptr;
    const DataDrivenBounds& rb = local ? *local : bounds;
    pts = reg.box.corners();
    if (!reg.intervals.empty()) {
      const Grid g(reg.box, reg.intervals);
      const std::size_t step = std::max<std::size_t>(1, g.numPoints() / opt.max_grid_points_per_region);
      std::vector<double> q(n);
      for (std::size_t i = 0; i < g.numPoints(); i += step) {
        g.point(i, q.data());
        pts.insert(pts.end(), q.begin(), q.end());
      }
      const std::size_t cstep = std::max<std::size_t>(1, g.numCells() / opt.max_grid_points_per_region);
      for (std::size_t i = 0; i < g.numCells(); i += cstep) {
        g.cellCentre(i, q.data());
        pts.insert(pts.end(), q.begin(), q.end());
      }
    }
    for (int i = 0; i < opt.random_per_region; ++i)
      for (int k = 0; k < n; ++k) {
        std::uniform_real_distribution<double> u(reg.box.lo[k], reg.box.hi[k]);
        pts.push_back(reg.box.hi[k] > reg.box.lo[k] ? u(rng) : reg.box.lo[k]);
      }
    const std::size_t m = pts.size() / n;
    std::vector<double> fu(m), fl(m);
    rb.upper(pts.data(), m, fu.data());
    rb.lower(pts.data(), m, fl.data());
    for (std::size_t i = 0; i < m; ++i) {
      const double* q = pts.data() + i * n;
      const double lo = reg.planes.lower(q), up = reg.planes.upper(q);
      const double vl = lo - fl[i], vo = fl[i] - fu[i], vu = fu[i] - up;
      rep.lower_violation = std::max(rep.lower_violation, vl);
      rep.order_violation = std::max(rep.order_violation, vo);
      rep.upper_violation = std::max(rep.upper_violation, vu);
      note(vl, "f_lo_pwa > f_lo_D", r, q);
      note(vo, "f_lo_D > f_up_D", r, q);
      note(vu, "f_up_D > f_up_pwa", r, q);
    }
    rep.points_checked += m;
  }

  const SampleSet& s = bounds.samples();
  for (std::size_t j = 0; j < s.size(); ++j) {
    double lo = 0.0, up = 0.0;
    if (!pwa.evaluate(s.q(j), lo, up)) continue;
    const PwaRegion& reg = pwa.regions[*pwa.findRegion(s.q(j))];
    const double L = reg.local_lipschitz ? reg.lipschitz : bounds.lipschitz();
    const double slack = s.epsP(j) + L * s.epsQ(j);
    const double v = std::max((s.p(j) - slack) - up, lo - (s.p(j) + slack));
    rep.data_violation = std::max(rep.data_violation, v);
    note(v, "data point outside the band", *pwa.findRegion(s.q(j)), s.q(j));
    ++rep.data_checked;
  }
  if (rep.points_checked == 0 && rep.data_checked == 0) rep.max_violation = 0.0;
  rep.ok = rep.max_violation <= opt.tolerance;
  return rep;
}

}  // namespace discern::abstraction
