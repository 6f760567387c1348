#include "abstraction/incremental_abstraction.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace discern::abstraction {
namespace {

/// Corners of the index box [a, b] of the grid, as coordinates (duplicates removed).
std::vector<double> indexBoxCorners(const Grid& g, const std::vector<int>& a, const std::vector<int>& b) {
  Box box;
  box.lo.resize(g.dim());
  box.hi.resize(g.dim());
  for (int k = 0; k < g.dim(); ++k) {
    box.lo[k] = g.line(k, a[k]);
    box.hi[k] = g.line(k, b[k]);
  }
  return box.corners();
}

/// The Lemma 1 LP is feasible and bounded for any data (theta large enough, theta >= 0), so any
/// other status than optimal is a numerical failure of the solve.
void requireOptimal(const LemmaOneSolution& s) {
  if (s.status != core::Status::Optimal)
    throw core::NumericalError("Lemma 1 LP not solved: status " + std::string(core::toString(s.status)));
}

}  // namespace

BoxAbstraction abstractBox(const DataDrivenBounds& global, const Box& box, const AbstractionOptions& opt) {
  const int n = global.dim();
  if (box.dim() != n) throw core::InputError("abstractBox: box dimension does not match the data");
  const Grid grid(box, opt.resolution, opt.min_intervals);
  BoxAbstraction out;
  out.box = box;
  out.lipschitz = global.lipschitz();
  LocalBounds local;
  if (opt.local_lipschitz) {
    std::vector<double> cell(n);
    for (int k = 0; k < n; ++k) cell[k] = (box.hi[k] - box.lo[k]) / grid.intervals()[k];
    local = localBounds(global, box, cell, opt.local);
    out.local_lipschitz = local.local;
    if (local.local) {
      out.lipschitz = local.lipschitz;
      out.lipschitz_box = local.box;
    }
  }
  const DataDrivenBounds& bounds = local.local ? *local.bounds : global;
  out.intervals = grid.intervals();
  out.grid_points = grid.numPoints();

  // f_D at every grid point (batch queries through the k-d tree).
  const std::size_t G = grid.numPoints();
  std::vector<double> pts(G * n), fu(G), fl(G);
  for (std::size_t i = 0; i < G; ++i) grid.point(i, pts.data() + i * n);
  bounds.upper(pts.data(), G, fu.data());
  bounds.lower(pts.data(), G, fl.data());

  LemmaOneProblem pr;
  pr.dim = n;
  pr.error = opt.error;
  AffinePair planes;
  if (opt.mode == AbstractionMode::OneShot || opt.error == ErrorNorm::One) {
    pr.points = pts;
    pr.f_up = fu;
    pr.f_lo = fl;
    pr.hull_vertices = box.corners();
    const LemmaOneSolution s = solveLemmaOne(pr, opt.lp);
    requireOptimal(s);
    planes = s.planes;
    out.lp_solves = 1;
    out.lp_iterations = s.iterations;
  } else {
    // Alg. 2: layers of grid indices around the centre index.
    std::vector<int> centre(n), idx(n), a(n), b(n), pa(n), pb(n);
    int layers = 0;
    for (int k = 0; k < n; ++k) {
      centre[k] = grid.intervals()[k] / 2;
      layers = std::max({layers, centre[k], grid.intervals()[k] - centre[k]});
    }
    std::optional<AffinePair> previous;
    std::vector<double> previous_vertices;
    for (int layer = 1; layer <= std::max(layers, 1); ++layer) {
      for (int k = 0; k < n; ++k) {
        a[k] = std::max(0, centre[k] - layer);
        b[k] = std::min(grid.intervals()[k], centre[k] + layer);
        pa[k] = std::max(0, centre[k] - (layer - 1));
        pb[k] = std::min(grid.intervals()[k], centre[k] + (layer - 1));
      }
      pr.points.clear();
      pr.f_up.clear();
      pr.f_lo.clear();
      // New points: in [a, b] but not in [pa, pb] (at layer 1, [pa, pb] = {centre} is new too).
      for (std::size_t i = 0; i < G; ++i) {
        grid.multiIndex(i, idx.data());
        bool in = true, in_prev = layer > 1;
        for (int k = 0; k < n; ++k) {
          if (idx[k] < a[k] || idx[k] > b[k]) in = false;
          if (idx[k] < pa[k] || idx[k] > pb[k]) in_prev = false;
        }
        if (!in || in_prev) continue;
        pr.points.insert(pr.points.end(), pts.begin() + i * n, pts.begin() + (i + 1) * n);
        pr.f_up.push_back(fu[i]);
        pr.f_lo.push_back(fl[i]);
      }
      if (pr.f_up.empty()) continue;
      pr.previous = previous;
      pr.previous_vertices = previous_vertices;
      pr.hull_vertices = indexBoxCorners(grid, a, b);
      const LemmaOneSolution s = solveLemmaOne(pr, opt.lp);
      requireOptimal(s);
      ++out.lp_solves;
      out.lp_iterations += s.iterations;
      previous = s.planes;
      previous_vertices = pr.hull_vertices;  // V_k = corners of R_k's box
    }
    planes = *previous;
  }

  // Exact validity at every grid point, then step 5 of Alg. 2: sigma, or the certified shifts
  // (the smaller of the two on each side; both are valid once the planes hold at the grid points).
  out.repair_shift = repairPlanes(planes, pts, fu, fl);
  for (std::size_t i = 0; i < G; ++i) out.fd_band_max = std::max(out.fd_band_max, fu[i] - fl[i]);
  const std::vector<double> corners = box.corners();
  for (std::size_t i = 0; i < corners.size() / n; ++i)
    out.theta_lp = std::max(out.theta_lp, planes.gap(corners.data() + i * n));
  const double L2 = bounds.lipschitz() * toTwoNormFactor(bounds.norm(), n);
  out.sigma = sigmaBound(opt.sigma_rule, n, L2, grid.cellDiameter());
  out.shift_up = out.shift_lo = out.sigma;
  if (opt.shift == ShiftRule::Certified) {
    out.certified = certifiedShift(bounds, planes, grid, opt.shift_options, out.theta_lp);
    out.shift_up = std::min(out.sigma, out.certified.upper);
    out.shift_lo = std::min(out.sigma, out.certified.lower);
  }
  planes.F_up += out.shift_up;
  planes.F_lo -= out.shift_lo;
  out.planes = planes;
  for (std::size_t i = 0; i < corners.size() / n; ++i)
    out.theta = std::max(out.theta, planes.gap(corners.data() + i * n));
  return out;
}

}  // namespace discern::abstraction
