#include "discrimination/vehicle_model.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace discern::discrimination {

namespace {

/// Relative widening of raw-unit bounds: rawRegion's unit conversion rounds (pwa_abstraction.hpp),
/// so the converted planes are moved outward by this much of their magnitude on the region.
constexpr double kRawRoundingMargin = 1e-12;

[[noreturn]] void fail(const VehicleModelSpec& s, const std::string& field, const std::string& msg) {
  throw core::InputError("vehicle model " + s.name, 0, field, msg);
}

void checkInputs(const VehicleModelSpec& s, const char* field,
                 const abstraction::PwaAbstraction* pwa, const std::vector<int>& inputs) {
  if (!pwa) return;
  if (static_cast<int>(inputs.size()) != pwa->dim())
    fail(s, field, "maps " + std::to_string(inputs.size()) + " inputs, the abstraction has " +
                       std::to_string(pwa->dim()));
  for (int k : inputs)
    if (k < 0 || k >= kVehicleStates) fail(s, field, "state index " + std::to_string(k) + " out of 0..3");
  if (pwa->regions.empty()) fail(s, field, "the abstraction has no regions");
}

/// A raw region of an abstraction with its bounds moved outward by the rounding margin.
abstraction::PwaRegion widenedRawRegion(const abstraction::PwaAbstraction& pwa, std::size_t i) {
  abstraction::PwaRegion r = pwa.rawRegion(i);
  double scale_up = 1.0 + std::abs(r.planes.F_up), scale_lo = 1.0 + std::abs(r.planes.F_lo);
  for (int k = 0; k < pwa.dim(); ++k) {
    const double size = std::max(std::abs(r.box.lo[k]), std::abs(r.box.hi[k]));
    scale_up += std::abs(r.planes.E_up[k]) * size;
    scale_lo += std::abs(r.planes.E_lo[k]) * size;
  }
  r.planes.F_up += kRawRoundingMargin * scale_up;
  r.planes.F_lo -= kRawRoundingMargin * scale_lo;
  return r;
}

/// Restricts state box `box` to a region box over the mapped states.
void restrict(Box& box, const abstraction::PwaRegion& r, const std::vector<int>& inputs) {
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    box.lo[inputs[k]] = std::max(box.lo[inputs[k]], r.box.lo[k]);
    box.hi[inputs[k]] = std::min(box.hi[inputs[k]], r.box.hi[k]);
  }
}

/// S x <= beta for the finite sides of a box: rows e_k^T x <= hi_k and -e_k^T x <= -lo_k.
void boxRows(const Box& box, Matrix& S, Vector& beta) {
  const int n = box.dim();
  std::vector<std::pair<int, double>> rows;  // (signed state index + 1, rhs)
  for (int k = 0; k < n; ++k) {
    if (std::isfinite(box.hi[k])) rows.push_back({k + 1, box.hi[k]});
    if (std::isfinite(box.lo[k])) rows.push_back({-(k + 1), -box.lo[k]});
  }
  S = Matrix::Zero(static_cast<long>(rows.size()), n);
  beta.resize(static_cast<long>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int k = std::abs(rows[r].first) - 1;
    S(static_cast<long>(r), k) = rows[r].first > 0 ? 1.0 : -1.0;
    beta[static_cast<long>(r)] = rows[r].second;
  }
}

/// Adds dt * E (mapped to states) to row `row` of A.
void addPlane(Matrix& A, int row, const std::vector<double>& E, const std::vector<int>& inputs,
              double dt) {
  for (std::size_t k = 0; k < inputs.size(); ++k) A(row, inputs[k]) += dt * E[k];
}

// (19) corrected (docs/paper-reading.md, (19)): nominal N plus the data-driven rows of a_x (row v_x)
// and a_y (row v_y).
StateRegion stateRegion(const VehicleModelSpec& s, const Box& box, const abstraction::PwaRegion& rx,
                        const abstraction::PwaRegion& ry) {
  StateRegion r;
  boxRows(box, r.S, r.beta);
  Matrix N = Matrix::Identity(kVehicleStates, kVehicleStates);
  N(kPx, kVx) = s.dt;
  N(kPy, kVy) = s.dt;
  r.A_lo = N;
  r.A_up = N;
  addPlane(r.A_lo, kVx, rx.planes.E_lo, s.fx_inputs, s.dt);
  addPlane(r.A_up, kVx, rx.planes.E_up, s.fx_inputs, s.dt);
  addPlane(r.A_lo, kVy, ry.planes.E_lo, s.fy_inputs, s.dt);
  addPlane(r.A_up, kVy, ry.planes.E_up, s.fy_inputs, s.dt);
  r.h_lo = Vector::Zero(kVehicleStates);
  r.h_up = Vector::Zero(kVehicleStates);
  r.h_lo[kVx] = rx.planes.F_lo * s.dt;
  r.h_up[kVx] = rx.planes.F_up * s.dt;
  r.h_lo[kVy] = ry.planes.F_lo * s.dt;
  r.h_up[kVy] = ry.planes.F_up * s.dt;
  return r;
}

// (21) corrected (docs/paper-reading.md, (21)): G = S^{fc} T_x^z,
// B = [e_py^T - E_up T_x^z ; E_lo T_x^z - e_py^T], b = [F_up ; -F_lo].
ConstraintRegion constraintRegion(const VehicleModelSpec& s, const abstraction::PwaRegion& rc) {
  Box box = Box::unbounded(kVehicleStates);
  restrict(box, rc, s.fc_inputs);
  ConstraintRegion c;
  boxRows(box, c.G, c.g);
  c.B = Matrix::Zero(2, kVehicleStates);
  c.B(0, kPy) = 1.0;
  c.B(1, kPy) = -1.0;
  for (std::size_t k = 0; k < s.fc_inputs.size(); ++k) {
    c.B(0, s.fc_inputs[k]) -= rc.planes.E_up[k];
    c.B(1, s.fc_inputs[k]) += rc.planes.E_lo[k];
  }
  c.b = Vector(2);
  c.b << rc.planes.F_up, -rc.planes.F_lo;
  return c;
}

}  // namespace

InclusionModel buildVehicleModel(const VehicleModelSpec& s) {
  if (!(s.dt > 0.0) || !std::isfinite(s.dt)) fail(s, "dt", "must be positive and finite");
  if (!s.fx) fail(s, "fx", "missing abstraction of f^x");
  if (!s.fy) fail(s, "fy", "missing abstraction of f^y");
  checkInputs(s, "fx_inputs", s.fx, s.fx_inputs);
  checkInputs(s, "fy_inputs", s.fy, s.fy_inputs);
  checkInputs(s, "fc_inputs", s.fc, s.fc_inputs);

  InclusionModel m;
  m.name = s.name;
  m.state_names = {"p_x", "v_x", "p_y", "v_y"};
  m.C = s.C.size() == 0 ? Matrix(Matrix::Identity(kVehicleStates, kVehicleStates)) : s.C;
  m.output_names = s.output_names.empty() ? m.state_names : s.output_names;
  m.W = s.W;
  m.V = s.V;
  m.state_bounds = s.state_bounds;

  // State regions: the full-dimensional intersections of the f^x and f^y regions (sets of
  // measure zero are covered by the neighbouring closed intersections).
  for (std::size_t i = 0; i < s.fx->regions.size(); ++i) {
    const abstraction::PwaRegion rx = widenedRawRegion(*s.fx, i);
    for (std::size_t j = 0; j < s.fy->regions.size(); ++j) {
      const abstraction::PwaRegion ry = widenedRawRegion(*s.fy, j);
      Box box = Box::unbounded(kVehicleStates);
      restrict(box, rx, s.fx_inputs);
      restrict(box, ry, s.fy_inputs);
      bool thin = false;
      for (int k = 0; k < kVehicleStates; ++k)
        if (box.hi[k] - box.lo[k] < s.min_region_width) thin = true;
      if (!thin) m.regions.push_back(stateRegion(s, box, rx, ry));
    }
  }
  if (m.regions.empty()) fail(s, "fx/fy", "the regions of f^x and f^y do not intersect");
  if (s.fc)
    for (std::size_t j = 0; j < s.fc->regions.size(); ++j)
      m.constraint_regions.push_back(constraintRegion(s, widenedRawRegion(*s.fc, j)));
  m.finalize();
  return m;
}

}  // namespace discern::discrimination
