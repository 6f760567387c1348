#include "discrimination/bound_tightening.hpp"

#include <algorithm>
#include <cmath>

#include "discrimination/region_rows.hpp"

namespace discern::discrimination {

namespace {

Box concat(const Box& a, const Box& b) {
  Box z;
  z.lo.resize(a.dim() + b.dim());
  z.hi.resize(a.dim() + b.dim());
  z.lo << a.lo, b.lo;
  z.hi << a.hi, b.hi;
  return z;
}

Box part(const Box& z, int start, int n) {
  return Box{z.lo.segment(start, n), z.hi.segment(start, n)};
}

void hullInto(Box& acc, bool& any, const Box& box) {
  acc = any ? acc.hull(box) : box;
  any = true;
}

/// The propagation state of one model copy.
struct Copy {
  const InclusionModel* model;
  ModelRows rows;
  HorizonBoxes boxes;
};

Copy makeCopy(const InclusionModel& m, int T, const std::vector<Box>* start) {
  Copy c{&m, regionRows(m), {}};
  c.boxes.x.assign(T, m.domain);
  if (start)
    for (int t = 0; t < T && t < static_cast<int>(start->size()); ++t)
      if ((*start)[t].dim() == m.stateDim()) c.boxes.x[t] = c.boxes.x[t].intersect((*start)[t]);
  c.boxes.region_possible.assign(T, std::vector<char>(m.regions.size(), 1));
  c.boxes.constraint_possible.assign(T, std::vector<char>(m.constraint_regions.size(), 1));
  for (const Box& b : c.boxes.x)
    if (b.empty()) c.boxes.empty = true;
  return c;
}

// State regions at step t (both directions): per possible region, FBBT of its rows over
// (X_t, X_{t+1}); X_t becomes the hull of the survivors, X_{t+1} is intersected with theirs.
bool propagateRegions(Copy& c, int t, const TighteningOptions& opt) {
  const int n = c.model->stateDim();
  const int T = static_cast<int>(c.boxes.x.size());
  const bool has_next = t + 1 < T;
  Box acc_now, acc_next;
  bool any = false;
  for (std::size_t i = 0; i < c.model->regions.size(); ++i) {
    if (!c.boxes.region_possible[t][i]) continue;
    Box z = has_next ? concat(c.boxes.x[t], c.boxes.x[t + 1]) : c.boxes.x[t];
    const RowSet& rows = has_next ? c.rows.transition[i] : c.rows.last[i];
    if (!tightenByRows(rows, z, opt.fbbt_rounds, opt.feasibility_tol)) {
      c.boxes.region_possible[t][i] = 0;
      continue;
    }
    const Box now = part(z, 0, n);
    if (has_next) {
      const Box next = part(z, n, n);
      acc_next = any ? acc_next.hull(next) : next;
    }
    acc_now = any ? acc_now.hull(now) : now;
    any = true;
  }
  if (!any) return false;
  c.boxes.x[t] = c.boxes.x[t].intersect(acc_now);
  if (has_next) c.boxes.x[t + 1] = c.boxes.x[t + 1].intersect(acc_next);
  return !c.boxes.x[t].empty(opt.feasibility_tol) &&
         !(has_next && c.boxes.x[t + 1].empty(opt.feasibility_tol));
}

// Constraint regions (21) at step t: X_t becomes the hull over the possible regions of
// (X_t tightened by G_j x <= g_j, B_j x <= b_j).
bool propagateConstraints(Copy& c, int t, const TighteningOptions& opt) {
  if (c.model->constraint_regions.empty()) return true;
  Box acc;
  bool any = false;
  for (std::size_t j = 0; j < c.model->constraint_regions.size(); ++j) {
    if (!c.boxes.constraint_possible[t][j]) continue;
    Box z = c.boxes.x[t];
    if (!tightenByRows(c.rows.constraint[j], z, opt.fbbt_rounds, opt.feasibility_tol)) {
      c.boxes.constraint_possible[t][j] = 0;
      continue;
    }
    hullInto(acc, any, z);
  }
  if (!any) return false;
  c.boxes.x[t] = c.boxes.x[t].intersect(acc);
  return true;
}

// (23h): y_t - v_up <= C x_t <= y_t - v_lo, as rows [C; -C] x <= [y - v_lo; v_up - y];
// outputs that are NaN (not measured) give no rows.
RowSet measuredOutputRows(const InclusionModel& m, const Matrix& y, int t) {
  const int p = m.outputDim();
  const int n = m.stateDim();
  RowSet rows;
  rows.A = Matrix::Zero(2 * p, n);
  rows.b = Vector::Zero(2 * p);
  int r = 0;
  for (int k = 0; k < p; ++k) {
    if (std::isnan(y(t, k))) continue;
    rows.A.row(r) = m.C.row(k);
    rows.b[r++] = y(t, k) - m.V.lo[k];
    rows.A.row(r) = -m.C.row(k);
    rows.b[r++] = m.V.hi[k] - y(t, k);
  }
  rows.A.conservativeResize(r, n);
  rows.b.conservativeResize(r);
  return rows;
}

// (22f) with y and v eliminated: v^b_lo - v^a_up <= C^a x^a - C^b x^b <= v^b_up - v^a_lo,
// rows over z = (x^a_t, x^b_t).
RowSet couplingRows(const InclusionModel& a, const InclusionModel& b) {
  const int p = a.outputDim();
  RowSet rows;
  rows.A.resize(2 * p, a.stateDim() + b.stateDim());
  rows.A << a.C, -b.C, -a.C, b.C;
  rows.b.resize(2 * p);
  rows.b << b.V.hi - a.V.lo, a.V.hi - b.V.lo;
  return rows;
}

double change(const std::vector<Box>& before, const std::vector<Box>& after) {
  double worst = 0.0;
  for (std::size_t t = 0; t < before.size(); ++t)
    for (int k = 0; k < before[t].dim(); ++k) {
      const double w = 1.0 + std::abs(before[t].hi[k] - before[t].lo[k]);
      worst = std::max(worst, (after[t].lo[k] - before[t].lo[k]) / w);
      worst = std::max(worst, (before[t].hi[k] - after[t].hi[k]) / w);
    }
  return worst;
}

/// One step t of one copy: data rows, constraint regions, state regions.
bool propagateStep(Copy& c, int t, const RowSet* data, const TighteningOptions& opt) {
  if (data && !tightenByRows(*data, c.boxes.x[t], opt.fbbt_rounds, opt.feasibility_tol))
    return false;
  return propagateConstraints(c, t, opt) && propagateRegions(c, t, opt);
}

bool coupleStep(Copy& a, Copy& b, const RowSet& rows, int t, const TighteningOptions& opt) {
  const int na = a.model->stateDim();
  Box z = concat(a.boxes.x[t], b.boxes.x[t]);
  if (!tightenByRows(rows, z, opt.fbbt_rounds, opt.feasibility_tol)) return false;
  a.boxes.x[t] = part(z, 0, na);
  b.boxes.x[t] = part(z, na, b.model->stateDim());
  return true;
}

/// Forward then backward sweeps over every copy until nothing moves (or max_passes).
/// `step(t)` propagates step t of all copies; false means empty.
template <class StepFn>
bool sweep(int T, std::vector<Copy*> copies, const TighteningOptions& opt, StepFn step) {
  for (int pass = 0; pass < opt.max_passes; ++pass) {
    std::vector<std::vector<Box>> before;
    for (Copy* c : copies) before.push_back(c->boxes.x);
    for (int t = 0; t < T; ++t)
      if (!step(t)) return false;
    for (int t = T - 1; t >= 0; --t)
      if (!step(t)) return false;
    double moved = 0.0;
    for (std::size_t k = 0; k < copies.size(); ++k)
      moved = std::max(moved, change(before[k], copies[k]->boxes.x));
    if (moved <= opt.min_change) break;
  }
  return true;
}

}  // namespace

HorizonBoxes tightenSingle(const InclusionModel& m, int T, const OutputWindow* outputs,
                           const TighteningOptions& opt, const std::vector<Box>* start) {
  Copy c = makeCopy(m, T, start);
  if (c.boxes.empty || !opt.enabled) return c.boxes;
  std::vector<RowSet> data;
  if (outputs)
    for (int t = 0; t < T; ++t) data.push_back(measuredOutputRows(m, outputs->y, t));
  const bool ok = sweep(T, {&c}, opt, [&](int t) {
    return propagateStep(c, t, outputs ? &data[t] : nullptr, opt);
  });
  if (!ok) c.boxes.empty = true;
  return c.boxes;
}

std::pair<HorizonBoxes, HorizonBoxes> tightenPair(const InclusionModel& a, const InclusionModel& b,
                                                  int T, const TighteningOptions& opt) {
  Copy ca = makeCopy(a, T, nullptr);
  Copy cb = makeCopy(b, T, nullptr);
  if (opt.enabled) {
    const RowSet coupling = couplingRows(a, b);
    const bool ok = sweep(T, {&ca, &cb}, opt, [&](int t) {
      return coupleStep(ca, cb, coupling, t, opt) && propagateStep(ca, t, nullptr, opt) &&
             propagateStep(cb, t, nullptr, opt);
    });
    if (!ok) ca.boxes.empty = cb.boxes.empty = true;
  }
  return {std::move(ca.boxes), std::move(cb.boxes)};
}

}  // namespace discern::discrimination
