#include "discrimination/domain_check.hpp"

#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "core/error.hpp"
#include "discrimination/interval_rows.hpp"
#include "discrimination/invalidation.hpp"

namespace discern::discrimination {

namespace {

/// Every point of the box satisfies a x <= b (up to the relative slack).
bool boxInRows(const RowSet& rows, const Box& box, double tol) {
  for (int r = 0; r < rows.A.rows(); ++r)
    if (maxActivity(rows.A.row(r).transpose(), box) > rows.b[r] + tol * (1.0 + std::abs(rows.b[r]))) return false;
  return true;
}

/// Some row of the set is violated on the whole box (the box misses the set).
bool boxMissesRows(const RowSet& rows, const Box& box, double tol) {
  for (int r = 0; r < rows.A.rows(); ++r)
    if (minActivity(rows.A.row(r).transpose(), box) > rows.b[r] + tol * (1.0 + std::abs(rows.b[r]))) return true;
  return false;
}

/// A coordinate and value at which to split `box`: a face x_k = b / a_k of an axis-aligned row
/// of a set that meets the box, cutting the box's interior; else the middle of the widest side
/// (width relative to the top-level box `scale`).
std::pair<int, double> splitPoint(const std::vector<const RowSet*>& meeting, const Box& box, const Box& scale) {
  for (const RowSet* s : meeting)
    for (int r = 0; r < s->A.rows(); ++r) {
      int k = -1, nonzeros = 0;
      for (int c = 0; c < s->A.cols(); ++c)
        if (s->A(r, c) != 0.0) k = c, ++nonzeros;
      if (nonzeros != 1) continue;
      const double cut = s->b[r] / s->A(r, k);
      const double eps = 1e-12 * (1.0 + std::abs(cut));
      if (cut > box.lo[k] + eps && cut < box.hi[k] - eps) return {k, cut};
    }
  int widest = 0;
  double best = -1.0;
  for (int k = 0; k < box.dim(); ++k) {
    const double w = (box.hi[k] - box.lo[k]) / std::max(scale.hi[k] - scale.lo[k], 1e-300);
    if (w > best) best = w, widest = k;
  }
  return {widest, 0.5 * (box.lo[widest] + box.hi[widest])};
}

/// Is `top` covered by the union of `sets`? Each piece either lies in one set, or is split at a
/// face of a set it meets; a piece that meets no set, or a budget of `max_boxes` pieces
/// exhausted, answers no.
bool coveredBy(const std::vector<RowSet>& sets, const Box& top, const DomainCheckOptions& opt) {
  std::vector<Box> open{top};
  int examined = 0;
  while (!open.empty()) {
    const Box box = std::move(open.back());
    open.pop_back();
    if (++examined > opt.max_boxes) return false;
    std::vector<const RowSet*> meeting;
    bool placed = false;
    for (const RowSet& s : sets) {
      if (boxInRows(s, box, opt.tol)) {
        placed = true;
        break;
      }
      if (!boxMissesRows(s, box, opt.tol)) meeting.push_back(&s);
    }
    if (placed) continue;
    if (meeting.empty()) return false;
    const auto [k, cut] = splitPoint(meeting, box, top);
    if (!(cut > box.lo[k] && cut < box.hi[k])) return false;  // a point: no split left
    Box left = box, right = box;
    left.hi[k] = cut;
    right.lo[k] = cut;
    open.push_back(std::move(left));
    open.push_back(std::move(right));
  }
  return true;
}

}  // namespace

const char* toString(DomainStatus s) {
  switch (s) {
    case DomainStatus::Inside: return "inside";
    case DomainStatus::Edge: return "edge";
    case DomainStatus::Outside: return "outside";
  }
  return "unknown";
}

InclusionModel domainOnly(const InclusionModel& m) {
  InclusionModel d = m;
  for (ConstraintRegion& r : d.constraint_regions) {
    r.B = Matrix(0, m.stateDim());
    r.b = Vector(0);
  }
  try {
    d.domain = computeDomain(d);
  } catch (const core::InputError&) {
    d.domain = m.domain;  // the sets alone are unbounded: the model's box holds every behaviour
  }
  return d;
}

std::optional<Box> consistentBox(const InclusionModel& m, const Vector& y, const DomainCheckOptions& opt) {
  const int n = m.stateDim();
  std::vector<int> measured;
  for (int k = 0; k < m.outputDim(); ++k)
    if (!std::isnan(y[k])) measured.push_back(k);
  if (static_cast<int>(measured.size()) < n) return std::nullopt;
  Matrix C(static_cast<long>(measured.size()), n);
  Vector z_lo(C.rows()), z_hi(C.rows());
  for (std::size_t r = 0; r < measured.size(); ++r) {
    const int k = measured[r];
    C.row(static_cast<long>(r)) = m.C.row(k);
    z_lo[static_cast<long>(r)] = y[k] - m.V.hi[k];
    z_hi[static_cast<long>(r)] = y[k] - m.V.lo[k];
  }
  Eigen::CompleteOrthogonalDecomposition<Matrix> cod(C);
  cod.setThreshold(opt.rank_tol);
  if (cod.rank() < n) return std::nullopt;
  Matrix P = cod.pseudoInverse();
  // Entries at rounding level (C = I gives exactly I up to them) would widen the box by nothing
  // but rounding; they are set to 0.
  const double small = 1e-14 * P.cwiseAbs().maxCoeff();
  P = P.unaryExpr([small](double v) { return std::abs(v) <= small ? 0.0 : v; });
  // Every consistent x satisfies x = C^+ C x = C^+ z with z = C x in [z_lo, z_hi]: interval
  // arithmetic gives a box holding X(y).
  Box box{Vector::Zero(n), Vector::Zero(n)};
  for (int k = 0; k < n; ++k)
    for (long r = 0; r < C.rows(); ++r) {
      const double p = P(k, r);
      box.lo[k] += p > 0 ? p * z_lo[r] : p * z_hi[r];
      box.hi[k] += p > 0 ? p * z_hi[r] : p * z_lo[r];
    }
  return box;
}

bool boxInDomain(const InclusionModel& m, const Box& box, const DomainCheckOptions& opt) {
  const int n = m.stateDim();
  if (m.state_bounds.lo.size() == n &&
      !((box.lo.array() >= m.state_bounds.lo.array()).all() && (box.hi.array() <= m.state_bounds.hi.array()).all()))
    return false;
  std::vector<RowSet> states;
  for (const StateRegion& r : m.regions) states.push_back(RowSet{r.S, r.beta});
  if (!coveredBy(states, box, opt)) return false;
  if (m.constraint_regions.empty()) return true;
  std::vector<RowSet> constraints;
  for (const ConstraintRegion& r : m.constraint_regions) constraints.push_back(RowSet{r.G, r.g});
  return coveredBy(constraints, box, opt);
}

std::vector<DomainStatus> domainStatus(const InclusionModel& m, const Matrix& y, const HorizonOptions& horizon,
                                       const DomainCheckOptions& opt) {
  if (y.cols() != m.outputDim())
    throw core::InputError("model " + m.name, 0, "outputs",
                           "the data has " + std::to_string(y.cols()) + " outputs, the model " +
                               std::to_string(m.outputDim()));
  const InclusionModel sets = domainOnly(m);
  HorizonOptions one = horizon;
  one.export_mps_dir.clear();
  std::vector<DomainStatus> status(static_cast<std::size_t>(y.rows()), DomainStatus::Edge);
  for (long t = 0; t < y.rows(); ++t) {
    const Vector yt = y.row(t).transpose();
    const std::optional<Box> box = consistentBox(m, yt, opt);
    if (box && boxInDomain(m, *box, opt)) {
      status[static_cast<std::size_t>(t)] = DomainStatus::Inside;
      continue;
    }
    const SolveRecord r = checkConsistent(sets, y.middleRows(t, 1), one);
    if (r.answer == Feasibility::Infeasible) status[static_cast<std::size_t>(t)] = DomainStatus::Outside;
  }
  return status;
}

}  // namespace discern::discrimination
