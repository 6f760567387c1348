#pragma once
/// \file fuzz_inclusion_model_json.hpp
/// Fuzz check: the inclusion model JSON reader (apps/inclusion_model_json.cpp,
/// docs/inclusion-model-json.md), the file `discern detect` and `discern invalidate` load. Text
/// that is not JSON is rejected by nlohmann's parser (the error loadInclusionModelsJson turns into
/// core::InputError); a JSON document must either be rejected with core::InputError or give
/// models that finalize() accepted: the sizes of every field agree with n = |states| and
/// p = |outputs| (eqs. (19)-(21)), the domain is a finite box of dimension n, and saving the
/// models again gives the same JSON (load(save(x)) == x, inclusion_model_json.hpp).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/inclusion_model_json.hpp"
#include "core/error.hpp"
#include "discrimination/inclusion_model.hpp"
#include "fuzz/fuzz_check.hpp"

namespace discern::fuzz {

/// What the reader promises about one model it returns (inclusion_model.hpp, finalize()).
inline void checkInclusionModel(const discrimination::InclusionModel& m) {
  const long n = m.stateDim(), p = m.outputDim();
  require(n > 0 && p > 0, "no states or no outputs");
  require(m.C.rows() == p && m.C.cols() == n && m.C.allFinite(), "C shape or values");
  require(m.W.dim() == n && m.W.hi.size() == n && m.V.dim() == p && m.V.hi.size() == p,
          "noise box sizes");
  require(!m.regions.empty(), "no state regions");
  for (const discrimination::StateRegion& r : m.regions) {
    require(r.S.cols() == n && r.beta.size() == r.S.rows(), "region S / beta shape");
    require(r.A_lo.rows() == n && r.A_lo.cols() == n && r.A_up.rows() == n && r.A_up.cols() == n,
            "region A shape");
    require(r.h_lo.size() == n && r.h_up.size() == n, "region h size");
  }
  for (const discrimination::ConstraintRegion& c : m.constraint_regions)
    require(c.G.cols() == n && c.g.size() == c.G.rows() && c.B.cols() == n &&
                c.b.size() == c.B.rows(),
            "constraint region shape");
  require(m.domain.dim() == n && m.domain.hi.size() == n && m.domain.finite(),
          "domain not a finite box of dimension n");
}

/// Runs one input: false if the reader rejected it with core::InputError, true if it accepted
/// it and every promise held; throws InvariantBroken (or anything else) on a finding.
inline bool fuzzInclusionModelJson(const std::uint8_t* data, std::size_t size) {
  using nlohmann::json;
  const json j = json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return false;
  std::vector<discrimination::InclusionModel> models;
  try {
    models = apps::inclusionModelsFromJson(j, "fuzz.json");
  } catch (const core::InputError&) {
    return false;
  }
  require(!models.empty(), "no models");
  for (const discrimination::InclusionModel& m : models) checkInclusionModel(m);
  const json saved = apps::toJson(models);
  require(apps::toJson(apps::inclusionModelsFromJson(saved, "saved.json")) == saved,
          "JSON round trip of loaded models changed them");
  return true;
}

}  // namespace discern::fuzz
