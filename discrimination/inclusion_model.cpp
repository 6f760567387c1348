#include "discrimination/inclusion_model.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "discrimination/interval_rows.hpp"

namespace discern::discrimination {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kDomainRounds = 8;       // FBBT rounds per region for the domain
constexpr double kDomainTol = 1e-12;   // region emptiness tolerance for the domain

[[noreturn]] void fail(const InclusionModel& m, const std::string& field, const std::string& msg) {
  throw core::InputError("model " + (m.name.empty() ? std::string("<unnamed>") : m.name), 0,
                         field, msg);
}

void checkShape(const InclusionModel& m, const std::string& field, const Matrix& a, long rows,
                long cols) {
  if (rows >= 0 && a.rows() != rows)
    fail(m, field, "has " + std::to_string(a.rows()) + " rows, expected " + std::to_string(rows));
  if (a.cols() != cols)
    fail(m, field, "has " + std::to_string(a.cols()) + " columns, expected " + std::to_string(cols));
  if (!a.allFinite()) fail(m, field, "has a non-finite entry");
}

void checkVector(const InclusionModel& m, const std::string& field, const Vector& v, long size) {
  if (v.size() != size)
    fail(m, field, "has " + std::to_string(v.size()) + " entries, expected " + std::to_string(size));
  if (!v.allFinite()) fail(m, field, "has a non-finite entry");
}

void checkNoiseBox(const InclusionModel& m, const std::string& field, const Box& box, long size) {
  checkVector(m, field + ".lo", box.lo, size);
  checkVector(m, field + ".hi", box.hi, size);
  for (long k = 0; k < size; ++k)
    if (box.lo[k] > box.hi[k])
      fail(m, field, "lo > hi in entry " + std::to_string(k));
}

/// Hull of `acc` and `box`; `acc` may be "none yet" (empty vectors).
void hullInto(Box& acc, const Box& box) {
  if (acc.lo.size() == 0) acc = box; else acc = acc.hull(box);
}

RowSet stack(const Matrix& A1, const Vector& b1, const Matrix& A2, const Vector& b2) {
  RowSet rs;
  rs.A.resize(A1.rows() + A2.rows(), A1.cols());
  rs.A << A1, A2;
  rs.b.resize(b1.size() + b2.size());
  rs.b << b1, b2;
  return rs;
}
}  // namespace

Box Box::uniform(int n, double lo, double hi) {
  return Box{Vector::Constant(n, lo), Vector::Constant(n, hi)};
}

Box Box::unbounded(int n) { return uniform(n, -kInfinity, kInfinity); }

bool Box::empty(double tol) const {
  for (int k = 0; k < dim(); ++k)
    if (lo[k] > hi[k] + tol) return true;
  return false;
}

bool Box::contains(const Vector& x, double tol) const {
  for (int k = 0; k < dim(); ++k)
    if (x[k] < lo[k] - tol || x[k] > hi[k] + tol) return false;
  return true;
}

bool Box::finite() const { return lo.allFinite() && hi.allFinite(); }

Box Box::intersect(const Box& other) const {
  return Box{lo.cwiseMax(other.lo), hi.cwiseMin(other.hi)};
}

Box Box::hull(const Box& other) const {
  return Box{lo.cwiseMin(other.lo), hi.cwiseMax(other.hi)};
}

void InclusionModel::validate() const {
  const long n = stateDim();
  const long p = outputDim();
  if (n == 0) fail(*this, "states", "no states");
  if (p == 0) fail(*this, "outputs", "no outputs");
  checkShape(*this, "C", C, p, n);
  checkNoiseBox(*this, "W", W, n);
  checkNoiseBox(*this, "V", V, p);
  if (regions.empty()) fail(*this, "regions", "no state regions");
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const StateRegion& r = regions[i];
    const std::string f = "regions[" + std::to_string(i) + "].";
    checkShape(*this, f + "S", r.S, -1, n);
    checkVector(*this, f + "beta", r.beta, r.S.rows());
    checkShape(*this, f + "A_lo", r.A_lo, n, n);
    checkShape(*this, f + "A_up", r.A_up, n, n);
    checkVector(*this, f + "h_lo", r.h_lo, n);
    checkVector(*this, f + "h_up", r.h_up, n);
  }
  for (std::size_t j = 0; j < constraint_regions.size(); ++j) {
    const ConstraintRegion& r = constraint_regions[j];
    const std::string f = "constraint_regions[" + std::to_string(j) + "].";
    checkShape(*this, f + "G", r.G, -1, n);
    checkVector(*this, f + "g", r.g, r.G.rows());
    checkShape(*this, f + "B", r.B, -1, n);
    checkVector(*this, f + "b", r.b, r.B.rows());
  }
  if (state_bounds.lo.size() != 0 || state_bounds.hi.size() != 0) {
    if (state_bounds.lo.size() != n || state_bounds.hi.size() != n)
      fail(*this, "state_bounds", "needs " + std::to_string(n) + " entries in lo and hi");
    for (long k = 0; k < n; ++k)
      if (std::isnan(state_bounds.lo[k]) || std::isnan(state_bounds.hi[k]) ||
          state_bounds.lo[k] > state_bounds.hi[k])
        fail(*this, "state_bounds", "entry " + std::to_string(k) + " is NaN or has lo > hi");
  }
}

// The domain: hull over the state regions of (outer box tightened by S_i x <= beta_i),
// intersected with the hull over the constraint regions of (outer box tightened by
// G_j x <= g_j, B_j x <= b_j). Interval propagation only removes points outside a region, so
// the result contains every state a behaviour can visit (docs/paper-reading.md, Theorem 1: the
// regions cover the domain).
Box computeDomain(const InclusionModel& m) {
  const int n = m.stateDim();
  Box outer = m.state_bounds.lo.size() == n ? m.state_bounds : Box::unbounded(n);
  Box states;
  for (const StateRegion& r : m.regions) {
    Box box = outer;
    if (tightenByRows(RowSet{r.S, r.beta}, box, kDomainRounds, kDomainTol)) hullInto(states, box);
  }
  if (states.lo.size() == 0) fail(m, "regions", "every state region is empty");
  Box domain = states;
  if (!m.constraint_regions.empty()) {
    Box constrained;
    for (const ConstraintRegion& r : m.constraint_regions) {
      Box box = states;
      if (tightenByRows(stack(r.G, r.g, r.B, r.b), box, kDomainRounds, kDomainTol))
        hullInto(constrained, box);
    }
    if (constrained.lo.size() == 0)
      fail(m, "constraint_regions", "no constraint region meets the state regions");
    domain = domain.intersect(constrained);
  }
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(domain.lo[k]) || !std::isfinite(domain.hi[k]))
      fail(m, "state_bounds", "state " + m.state_names[k] +
                                  " is not bounded by the regions: give state_bounds");
  return domain;
}

void InclusionModel::finalize() {
  validate();
  domain = computeDomain(*this);
}

}  // namespace discern::discrimination
