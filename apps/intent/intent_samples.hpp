#pragma once
/// \file intent_samples.hpp
/// The sample sets of one intent (Sec. II-C, eqs. (6)-(9) with (6) corrected as in
/// docs/paper-reading.md, (6)) and the train/test split by vehicle.
///
/// From every step t of a window (state x_t = [p_x, v_x, p_y, v_y]):
///   f^x: q = x_t, p = (v_x(t+1) - v_x(t)) / dt     (t < last step)
///   f^y: q = x_t, p = (v_y(t+1) - v_y(t)) / dt
///   f^c: q = (p_x, v_x, v_y)(t), p = p_y(t)
/// The accelerations are differences of the recorded velocity columns over one step, not of
/// positions: exactly the increment (6) the inclusion model uses, and far less noisy than a
/// second difference of positions. Noise bounds (raw units): an input k carries noise
/// `state_noise[k]` (positions: pos_noise, velocities: vel_noise); the acceleration outputs
/// eps_p = 2 vel_noise / dt + a_relation, p_y eps_p = pos_noise + py_relation.
#include <array>
#include <cstdint>
#include <vector>

#include "abstraction/sample_set.hpp"
#include "apps/intent/intent_windows.hpp"

namespace discern::apps::intent {

struct NoiseBounds {
  double pos = 0.02;  ///< |recorded - true| position bound (m)
  double vel = 0.01;  ///< velocity bound (m/s)
  /// Relation half-widths (for soundness, docs/intent.md): naturalistic data are not a
  /// function of the state; p_y is taken to lie within `py_relation` of an L-Lipschitz function
  /// g^c(z), and the accelerations within `a_relation` of L-Lipschitz g^x, g^y. The samples carry
  /// these in eps_p (so Prop. 1 bounds g), and the model adds them back: the f^c band is widened
  /// by py_relation, the process noise W_v gets a_relation * dt.
  double py_relation = 0.0;
  double a_relation = 0.0;
  /// Per state component, by StateIndex.
  State state() const {
    State n{};
    n[kPx] = n[kPy] = pos;
    n[kVx] = n[kVy] = vel;
    return n;
  }
};

struct IntentSamples {
  abstraction::SampleSet fx{4}, fy{4}, fc{3};
  std::array<double, 4> q_noise_x{};  ///< per input of f^x / f^y
  std::array<double, 3> q_noise_c{};  ///< per input of f^c
  std::size_t windows = 0;
};

/// Index maps from the abstraction inputs to the state: f^x, f^y take the whole state, f^c
/// the state without p_y.
inline const std::vector<int> kFxInputs = {kPx, kVx, kPy, kVy};
inline const std::vector<int> kFcInputs = {kPx, kVx, kVy};

/// Samples of the windows (all of one intent). eps_q is left 0 in the sets: the per-input noise
/// is in q_noise_* (the abstraction stage scales it per input); eps_p as above.
IntentSamples buildSamples(const std::vector<const IntentWindow*>& windows, const NoiseBounds& noise);

struct SplitOptions {
  double test_fraction = 0.25;  ///< of the vehicles of each intent (at least one if any)
  std::size_t max_train = 0;    ///< per intent, 0 = all
  std::size_t max_test = 0;     ///< per intent, 0 = all
  std::uint64_t seed = 1;
};

struct Split {
  std::array<std::vector<const IntentWindow*>, kIntents> train, test;
};

/// Seeded split by vehicle: the windows of one vehicle all go to the same side. Vehicles are
/// shuffled per intent (a vehicle with windows of two intents is assigned by its first).
Split splitByVehicle(const std::vector<IntentWindow>& windows, const SplitOptions& options);

}  // namespace discern::apps::intent
