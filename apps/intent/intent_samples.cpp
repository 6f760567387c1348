#include "apps/intent/intent_samples.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "core/error.hpp"

namespace discern::apps::intent {

IntentSamples buildSamples(const std::vector<const IntentWindow*>& windows, const NoiseBounds& noise) {
  IntentSamples s;
  const State n = noise.state();
  for (std::size_t k = 0; k < kFxInputs.size(); ++k) {
    s.q_noise_x[k] = n[kFxInputs[k]];
    s.fx.input_names.push_back(kStateNames[kFxInputs[k]]);
  }
  for (std::size_t k = 0; k < kFcInputs.size(); ++k) {
    s.q_noise_c[k] = n[kFcInputs[k]];
    s.fc.input_names.push_back(kStateNames[kFcInputs[k]]);
  }
  s.fy.input_names = s.fx.input_names;
  s.fx.output_name = "a_x";
  s.fy.output_name = "a_y";
  s.fc.output_name = "p_y";
  for (const IntentWindow* w : windows) {
    const double eps_a = 2.0 * noise.vel / w->dt + noise.a_relation;
    for (std::size_t t = 0; t < w->x.size(); ++t) {
      const State& x = w->x[t];
      const double z[3] = {x[kPx], x[kVx], x[kVy]};  // the inputs kFcInputs
      s.fc.add(std::span<const double>(z, 3), x[kPy], 0.0, noise.pos + noise.py_relation);
      if (t + 1 == w->x.size()) continue;
      const State& next = w->x[t + 1];
      s.fx.add(std::span<const double>(x.data(), 4), (next[kVx] - x[kVx]) / w->dt, 0.0, eps_a);
      s.fy.add(std::span<const double>(x.data(), 4), (next[kVy] - x[kVy]) / w->dt, 0.0, eps_a);
    }
    ++s.windows;
  }
  return s;
}

Split splitByVehicle(const std::vector<IntentWindow>& windows, const SplitOptions& o) {
  if (!(o.test_fraction >= 0 && o.test_fraction < 1))
    throw core::InputError("intent: the test fraction must lie in [0, 1)");
  // Vehicles per intent, in order of first appearance (deterministic), then shuffled.
  std::array<std::vector<std::string>, kIntents> vehicles;
  std::map<std::string, int> intent_of;
  for (const IntentWindow& w : windows)
    if (intent_of.emplace(w.vehicle, static_cast<int>(w.intent)).second)
      vehicles[static_cast<int>(w.intent)].push_back(w.vehicle);
  std::mt19937_64 rng(o.seed);
  std::map<std::string, bool> is_test;
  for (int i = 0; i < kIntents; ++i) {
    std::vector<std::string>& v = vehicles[i];
    for (std::size_t j = v.size(); j > 1; --j) std::swap(v[j - 1], v[(rng() >> 11) % j]);  // Fisher-Yates
    std::size_t n_test = v.empty() ? 0 : static_cast<std::size_t>(std::ceil(o.test_fraction * v.size()));
    if (o.test_fraction > 0 && n_test == 0 && v.size() > 1) n_test = 1;
    if (n_test >= v.size() && v.size() > 1) n_test = v.size() - 1;
    for (std::size_t j = 0; j < v.size(); ++j) is_test[v[j]] = j < n_test;
  }
  Split split;
  for (const IntentWindow& w : windows) {
    const int i = static_cast<int>(w.intent);
    auto& side = is_test.at(w.vehicle) ? split.test[i] : split.train[i];
    const std::size_t cap = is_test.at(w.vehicle) ? o.max_test : o.max_train;
    if (cap == 0 || side.size() < cap) side.push_back(&w);
  }
  return split;
}

}  // namespace discern::apps::intent
