#include "abstraction/certified_shift.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace discern::abstraction {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRounding = 1e-12;  ///< relative safety for the rounding of one bound

/// One side of the excess, e(q) = min_j (a_j + L ||q - q_j||) + g.q + c0:
///   upper: f_up_D - plane_up,  a_j = p_j + eps_t,j,    g = -E_up, c0 = -F_up;
///   lower: plane_lo - f_lo_D,  a_j = -(p_j - eps_t,j), g = E_lo,  c0 = F_lo.
class Side {
 public:
  Side(const DataDrivenBounds& bounds, const AffinePair& planes, bool upper)
      : bounds_(bounds), upper_(upper), g_(planes.dim()), c0_(upper ? -planes.F_up : planes.F_lo) {
    for (int k = 0; k < planes.dim(); ++k) g_[k] = upper ? -planes.E_up[k] : planes.E_lo[k];
  }

  const std::vector<double>& centre() const { return centre_; }

  /// Bounds the cell [lo, hi]: returns the certified bound, sets `found` to the excess at its centre.
  double bound(const double* lo, const double* hi, int cones, double& found) {
    const int n = bounds_.dim();
    const SampleSet& s = bounds_.samples();
    const double L = bounds_.lipschitz();
    centre_.resize(static_cast<std::size_t>(n));
    double linear_centre = c0_, magnitude = std::abs(c0_);
    for (int k = 0; k < n; ++k) {
      centre_[k] = 0.5 * (lo[k] + hi[k]);
      linear_centre += g_[k] * centre_[k];
      magnitude += std::abs(g_[k]) * std::max(std::abs(lo[k]), std::abs(hi[k]));
    }
    bounds_.bestCones(centre_.data(), upper_, cones, best_);
    found = a(best_.front()) + L * distance(bounds_.norm(), centre_.data(), s.q(best_.front()), n) + linear_centre;
    double b = kInf;
    for (std::size_t j : best_) {
      const double v = vertexMaximum(bounds_.norm(), L, s.q(j), g_.data(), lo, hi, n);
      const double m = magnitude + std::abs(a(j)) + std::abs(v);
      b = std::min(b, a(j) + v + c0_ + kRounding * m);
    }
    return std::max(b, found);
  }

 private:
  double a(std::size_t j) const {
    const SampleSet& s = bounds_.samples();
    return upper_ ? s.p(j) + bounds_.epsT(j) : -(s.p(j) - bounds_.epsT(j));
  }

  const DataDrivenBounds& bounds_;
  bool upper_;
  std::vector<double> g_;
  double c0_;
  std::vector<double> centre_;
  std::vector<std::size_t> best_;
};

struct Cell {
  double bound;
  std::size_t offset;  ///< into the cell store: lo (n), then hi (n)
  bool operator<(const Cell& o) const { return bound < o.bound; }
};

struct SideResult {
  double bound = 0.0, found = 0.0;
  std::vector<double> at;
  bool converged = true;
};

/// Branch and bound over the cells of `grid` for one side.
SideResult maximizeExcess(Side& side, const Grid& grid, const ShiftOptions& opt, double tol, std::size_t& cells) {
  const int n = grid.dim();
  const std::size_t w = 2 * static_cast<std::size_t>(n);
  std::vector<double> store;
  store.reserve(w * (grid.numCells() + 2 * std::min<std::size_t>(opt.max_splits, 4096)));
  std::priority_queue<Cell> heap;
  SideResult r;
  r.found = -kInf;
  auto add = [&](std::size_t offset) {
    double found = 0.0;
    const double b = side.bound(store.data() + offset, store.data() + offset + n, opt.cones, found);
    if (found > r.found) {
      r.found = found;
      r.at = side.centre();
    }
    heap.push({b, offset});
    ++cells;
  };
  std::vector<int> idx(n);
  for (std::size_t c = 0; c < grid.numCells(); ++c) {
    std::size_t rest = c;
    const std::size_t offset = store.size();
    store.resize(offset + w);
    for (int k = 0; k < n; ++k) {
      idx[k] = static_cast<int>(rest % static_cast<std::size_t>(grid.intervals()[k]));
      rest /= static_cast<std::size_t>(grid.intervals()[k]);
      store[offset + k] = grid.line(k, idx[k]);
      store[offset + n + k] = grid.line(k, idx[k] + 1);
    }
    add(offset);
  }
  std::size_t split = 0;
  for (; split < opt.max_splits && heap.top().bound > r.found + tol; ++split) {
    const Cell top = heap.top();
    heap.pop();
    int widest = 0;
    for (int k = 1; k < n; ++k)
      if (store[top.offset + n + k] - store[top.offset + k] > store[top.offset + n + widest] - store[top.offset + widest])
        widest = k;
    const double mid = 0.5 * (store[top.offset + widest] + store[top.offset + n + widest]);
    for (int half = 0; half < 2; ++half) {
      const std::size_t offset = store.size();
      store.resize(offset + w);
      std::copy_n(store.begin() + static_cast<long>(top.offset), w, store.begin() + static_cast<long>(offset));
      store[offset + (half == 0 ? n + widest : widest)] = mid;
      add(offset);
    }
  }
  r.bound = heap.top().bound;
  r.converged = r.bound <= r.found + tol;
  return r;
}

}  // namespace

double vertexMaximum(Norm norm, double L, const double* c, const double* g, const double* lo, const double* hi,
                     int n) {
  auto term = [&](int k, double v) { return L * std::abs(v - c[k]) + g[k] * v; };
  switch (norm) {
    case Norm::One: {
      double s = 0.0;
      for (int k = 0; k < n; ++k) s += std::max(term(k, lo[k]), term(k, hi[k]));
      return s;
    }
    case Norm::Inf: {
      // max_v (L max_k |v_k - c_k| + g.v) = max_k (max_{v_k} (L |v_k - c_k| + g_k v_k) + sum_{i != k} G_i)
      double linear = 0.0, best = -kInf;
      for (int k = 0; k < n; ++k) linear += std::max(g[k] * lo[k], g[k] * hi[k]);
      for (int k = 0; k < n; ++k)
        best = std::max(best, std::max(term(k, lo[k]), term(k, hi[k])) - std::max(g[k] * lo[k], g[k] * hi[k]));
      return linear + best;
    }
    case Norm::Two: {
      if (n <= 12) {
        double best = -kInf;
        for (unsigned mask = 0; mask < (1u << n); ++mask) {
          double sq = 0.0, lin = 0.0;
          for (int k = 0; k < n; ++k) {
            const double v = ((mask >> k) & 1u) ? hi[k] : lo[k];
            sq += (v - c[k]) * (v - c[k]);
            lin += g[k] * v;
          }
          best = std::max(best, L * std::sqrt(sq) + lin);
        }
        return best;
      }
      double sq = 0.0, lin = 0.0;
      for (int k = 0; k < n; ++k) {
        const double d = std::max(std::abs(lo[k] - c[k]), std::abs(hi[k] - c[k]));
        sq += d * d;
        lin += std::max(g[k] * lo[k], g[k] * hi[k]);
      }
      return L * std::sqrt(sq) + lin;
    }
  }
  return kInf;
}

ShiftResult certifiedShift(const DataDrivenBounds& bounds, const AffinePair& planes, const Grid& grid,
                           const ShiftOptions& opt, double scale) {
  ShiftResult r;
  const double tol = opt.absolute_tolerance + opt.relative_tolerance * std::max(0.0, scale);
  Side up(bounds, planes, true), lo(bounds, planes, false);
  SideResult u = maximizeExcess(up, grid, opt, tol, r.cells);
  SideResult l = maximizeExcess(lo, grid, opt, tol, r.cells);
  r.upper = u.bound;
  r.upper_found = u.found;
  r.upper_at = std::move(u.at);
  r.lower = l.bound;
  r.lower_found = l.found;
  r.lower_at = std::move(l.at);
  r.converged = u.converged && l.converged;
  return r;
}

}  // namespace discern::abstraction
