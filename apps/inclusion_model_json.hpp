#pragma once
/// \file inclusion_model_json.hpp
/// JSON save/load of a set of inclusion models (docs/inclusion-model-json.md; the design keeps
/// JSON in apps/). Doubles are written with round-trip precision: load(save(x)) == x; infinite
/// bounds are the strings "inf" / "-inf".
///
/// \code
///   std::vector<discrimination::InclusionModel> models = loadInclusionModelsJson("models.json");
///   saveInclusionModelsJson("copy.json", models);    // temp file + rename
/// \endcode
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "discrimination/inclusion_model.hpp"

namespace discern::apps {

nlohmann::json toJson(const std::vector<discrimination::InclusionModel>& models);
/// Reads and finalizes every model. Throws core::InputError naming `source` and the field
/// (e.g. "models[1].regions[0].A_lo").
std::vector<discrimination::InclusionModel> inclusionModelsFromJson(const nlohmann::json& j,
                                                                    const std::string& source);
void saveInclusionModelsJson(const std::string& path,
                             const std::vector<discrimination::InclusionModel>& models);
/// Throws core::InputError naming the file (and the line of a JSON syntax error).
std::vector<discrimination::InclusionModel> loadInclusionModelsJson(const std::string& path);

}  // namespace discern::apps
