#pragma once
/// \file fuzz_abstraction_json.hpp
/// Fuzz check: the abstraction model JSON reader (apps/abstraction_json.cpp), the file
/// `discern abstract eval` loads. Text that is not JSON is rejected by nlohmann's parser (the
/// error loadAbstractionJson turns into core::InputError); a JSON document must either be
/// rejected with core::InputError or give a model that `abstract eval` can use: evaluating the
/// piecewise-affine bounds and the data-driven bounds (Prop. 1) at its own samples stays in
/// bounds, and saving it again gives the same JSON (load(save(x)) == x, abstraction_json.hpp).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "abstraction/data_driven_bounds.hpp"
#include "apps/abstraction_json.hpp"
#include "core/error.hpp"
#include "fuzz/fuzz_check.hpp"

namespace discern::fuzz {

/// Runs one input: false if the reader rejected it with core::InputError, true if it accepted
/// it and every promise held; throws InvariantBroken (or anything else) on a finding.
inline bool fuzzAbstractionJson(const std::uint8_t* data, std::size_t size) {
  using nlohmann::json;
  const json j = json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return false;
  apps::AbstractionModel m;
  try {
    m = apps::fromJson(j, "fuzz.json");
  } catch (const core::InputError&) {
    return false;
  }
  const json saved = apps::toJson(m);
  fuzz::require(apps::toJson(apps::fromJson(saved, "saved.json")) == saved,
                "JSON round trip of a loaded model changed it");

  // What `discern abstract eval` does with each point: scale, find the region, evaluate.
  const int n = m.pwa.dim();
  const abstraction::DataDrivenBounds bounds(m.samples, m.pwa.norm, m.pwa.lipschitz);
  std::vector<double> raw(n);
  for (std::size_t k = 0; k < m.samples.size(); ++k) {
    m.pwa.scaling.toRaw(m.samples.q(k), raw.data());
    double lo = 0.0, up = 0.0;
    m.pwa.evaluateRaw(raw.data(), lo, up);
    (void)bounds.lower(m.samples.q(k));
    (void)bounds.upper(m.samples.q(k));
  }
  for (std::size_t i = 0; i < m.pwa.regions.size(); ++i) (void)m.pwa.rawRegion(i);
  return true;
}

}  // namespace discern::fuzz
