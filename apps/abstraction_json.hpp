#pragma once
/// \file abstraction_json.hpp
/// JSON save/load of a piecewise-affine abstraction (JSON stays in apps/: the libraries know no
/// file format). The file holds every parameter that produced the abstraction (norm, L, epsilons,
/// delta_q, r, pieces, scales), per region S, beta, planes, sigma, theta and band statistics, and
/// the pre-processed samples (scaled inputs) so that `discern abstract eval` can recompute the
/// data-driven bounds. Doubles are written with round-trip precision: load(save(x)) == x.
///
/// \code
///   AbstractionModel m;  m.pwa = ...;  m.samples = ...;
///   saveAbstractionJson("model.json", m);          // temp file + rename
///   AbstractionModel back = loadAbstractionJson("model.json");
/// \endcode
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/csv.hpp"
#include "abstraction/pwa_abstraction.hpp"
#include "abstraction/sample_set.hpp"

namespace discern::apps {

struct AbstractionModel {
  abstraction::PwaAbstraction pwa;
  abstraction::SampleSet samples;       ///< pre-processed samples, scaled inputs
  /// The CSV columns of the raw samples (inputs in the order of q, output) and their noise
  /// bounds: constant ones, or the per-point columns ("" = none).
  abstraction::CsvColumns columns;
  std::string source;                   ///< the sample file
};

nlohmann::json toJson(const AbstractionModel& model);
/// Throws core::InputError (naming `source`) on a missing or ill-typed field.
AbstractionModel fromJson(const nlohmann::json& j, const std::string& source = "model");

/// Writes through `path + ".tmp"` renamed at the end. Throws core::InputError if it cannot write.
void saveAbstractionJson(const std::string& path, const AbstractionModel& model);
/// Throws core::InputError naming the file (and line/column for a JSON syntax error).
AbstractionModel loadAbstractionJson(const std::string& path);

}  // namespace discern::apps
