#pragma once
/// \file model_set.hpp
/// The learned intent models of `discern intent` for one number of regions N, with the
/// parameters needed to use them without relearning: the three inclusion models (I left lane
/// change, II right, III lane keeping; docs/inclusion-model-json.md, apps/inclusion_model_json.hpp)
/// and, under the key "intent", the step dt, the window of the training data (seconds before the
/// crossing, length), the noise bounds of the data, the intent names and the detection times T
/// of the pairs (Table I). The file is an inclusion-model file: `discern detect` and
/// `discern invalidate` read it as it is (they ignore the extra key).
///
/// \code
///   saveIntentModelSets("models", run);                    // models/models_N2.json, ...
///   IntentModelSet s = loadIntentModelSet("models/models_N2.json");
///   std::vector<IntentModelSet> all = loadIntentModelSets("models");  // sorted by N
/// \endcode
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "apps/intent/intent_pipeline.hpp"
#include "discrimination/inclusion_model.hpp"

namespace discern::apps::identify {

struct IntentModelSet {
  int regions = 0;              ///< N
  double dt = 0.0;              ///< model step (s)
  double window_before = 0.0;   ///< training windows: seconds from their start to the crossing
  double window_length = 0.0;   ///< training windows: length (s)
  double pos_noise = 0.0, vel_noise = 0.0;  ///< measurement noise bounds of the data (V)
  std::array<std::string, intent::kIntents> intents{};  ///< "left", "right", "keep"
  /// Detection times T (steps) of the pairs I&II, II&III, I&III; 0 where none was found.
  std::array<int, 3> detection_T{};
  std::string data_source;      ///< what the models were learned from
  std::vector<discrimination::InclusionModel> models;  ///< by intent (I, II, III), finalized
  std::string source;           ///< the file read (empty when built in memory)

  /// Steps of the training window length (round(window_length / dt)).
  int windowSteps() const;
};

/// The model set of regions index `n` of a finished pipeline run.
IntentModelSet modelSetOf(const intent::IntentRun& run, std::size_t n);

nlohmann::json toJson(const IntentModelSet& set);
/// Throws core::InputError naming `source` and the field.
IntentModelSet intentModelSetFromJson(const nlohmann::json& j, const std::string& source);

/// `DIR/models_N<N>.json` for every N of the run (DIR created), each written atomically.
/// Returns the files written.
std::vector<std::string> saveIntentModelSets(const std::string& dir, const intent::IntentRun& run);

/// One file. Throws core::InputError naming the file (missing, not JSON, a bad field).
IntentModelSet loadIntentModelSet(const std::string& path);
/// A file, or every `models_N*.json` of a folder, sorted by N (InputError if none).
std::vector<IntentModelSet> loadIntentModelSets(const std::string& dir_or_file);

}  // namespace discern::apps::identify
