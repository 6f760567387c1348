#pragma once
/// \file vehicle_model.hpp
/// The vehicle inclusion model of the paper, eqs. (6)-(10) and (18)-(21) with the corrections of
/// docs/paper-reading.md, (6), (19)-(21): state x = [p_x, v_x, p_y, v_y], step
///     x_{t+1} = x_t + [v_x, a_x, v_y, a_y] dt + w_t,   a_x = f^x(x), a_y = f^y(x),
/// and the state-dependent constraint p_y = f^c(z), z = T_x^z x = (p_x, v_x, v_y).
///
/// From piecewise affine abstractions (abstraction::PwaAbstraction, regions taken in raw units
/// with `rawRegion`) of f^x, f^y and f^c:
///   (19) A_lo = N + e_2 (E_lo^{fx} dt) + e_4 (E_lo^{fy} dt),  A_up likewise with E_up,
///        N = [[1,dt,0,0],[0,1,0,0],[0,0,1,dt],[0,0,0,1]],  h = [0, F^{fx} dt, 0, F^{fy} dt];
///   state regions: the nonempty (full-dimensional) intersections of the f^x and f^y regions;
///   (21) constraint region j of f^c: G_j = S_j^{fc} T_x^z, g_j = beta_j,
///        B_j = [e_py^T - E_up,j T_x^z ; E_lo,j T_x^z - e_py^T],  b_j = [F_up,j ; -F_lo,j].
/// The abstractions' inputs may be any subset and order of the states: `*_inputs[k]` is the
/// state index (0 p_x, 1 v_x, 2 p_y, 3 v_y) of input k of that abstraction.
///
/// \code
///   VehicleModelSpec spec;
///   spec.name = "left";  spec.dt = 0.04;
///   spec.fx = &ax_abstraction;  spec.fx_inputs = {0, 1, 2, 3};
///   spec.fy = &ay_abstraction;  spec.fy_inputs = {0, 1, 2, 3};
///   spec.fc = &py_abstraction;  spec.fc_inputs = {0, 1, 3};     // T_x^z
///   spec.W = Box::uniform(4, -0.01, 0.01);  spec.V = Box::uniform(4, -0.05, 0.05);
///   InclusionModel model = buildVehicleModel(spec);   // finalized
/// \endcode
#include <string>
#include <vector>

#include "abstraction/pwa_abstraction.hpp"
#include "discrimination/inclusion_model.hpp"

namespace discern::discrimination {

inline constexpr int kVehicleStates = 4;  ///< [p_x, v_x, p_y, v_y]
inline constexpr int kPx = 0, kVx = 1, kPy = 2, kVy = 3;

struct VehicleModelSpec {
  std::string name;
  double dt = 0.04;  ///< highD: 25 Hz
  const abstraction::PwaAbstraction* fx = nullptr;  ///< a_x bounds (required)
  const abstraction::PwaAbstraction* fy = nullptr;  ///< a_y bounds (required)
  const abstraction::PwaAbstraction* fc = nullptr;  ///< p_y bounds (optional: no (21) if null)
  std::vector<int> fx_inputs, fy_inputs, fc_inputs;  ///< state index of each abstraction input
  Box W;  ///< process noise (4)
  Box V;  ///< measurement noise (outputs)
  /// Output matrix (p x 4); empty = identity (y = x + v, eq. (10)).
  Matrix C;
  std::vector<std::string> output_names;  ///< empty = {"p_x","v_x","p_y","v_y"} (needs C = I)
  Box state_bounds;  ///< optional extra bounds on the states (empty = none)
  double min_region_width = 1e-9;  ///< intersections thinner than this are dropped (measure 0)
};

/// Builds and finalizes the vehicle model. Throws core::InputError on an inconsistent spec
/// (missing abstraction, wrong input mapping, dt <= 0, no nonempty intersection, ...).
InclusionModel buildVehicleModel(const VehicleModelSpec& spec);

}  // namespace discern::discrimination
