#include "apps/identify/model_set.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include <nlohmann/json.hpp>

#include "apps/identify/atomic_file.hpp"
#include "apps/inclusion_model_json.hpp"
#include "apps/json_input.hpp"
#include "core/error.hpp"

namespace discern::apps::identify {
namespace fs = std::filesystem;
using nlohmann::json;

int IntentModelSet::windowSteps() const { return std::max(1, static_cast<int>(std::lround(window_length / dt))); }

IntentModelSet modelSetOf(const intent::IntentRun& run, std::size_t n) {
  IntentModelSet s;
  s.regions = run.options.regions.at(n);
  s.dt = run.dt;
  s.window_before = run.options.windows.before;
  s.window_length = run.options.windows.length;
  s.pos_noise = run.options.noise.pos;
  s.vel_noise = run.options.noise.vel;
  for (int i = 0; i < intent::kIntents; ++i) s.intents[i] = intent::intentName(static_cast<intent::Intent>(i));
  for (std::size_t p = 0; p < run.pairs.size() && p < 3; ++p) {
    const discrimination::PairResult& d = run.pairs[p].detect.at(n);
    s.detection_T[p] = d.detected ? d.T : 0;
  }
  s.data_source = run.data_source;
  s.models.assign(run.models.at(n).begin(), run.models.at(n).end());
  return s;
}

json toJson(const IntentModelSet& s) {
  json j = apps::toJson(s.models);
  j["intent"] = json{{"regions", s.regions},
                     {"dt", s.dt},
                     {"window_before", s.window_before},
                     {"window_length", s.window_length},
                     {"pos_noise", s.pos_noise},
                     {"vel_noise", s.vel_noise},
                     {"intents", s.intents},
                     {"detection_T", s.detection_T},
                     {"data", s.data_source}};
  return j;
}

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& field, const std::string& message) {
  throw core::InputError(source, 0, field, message);
}

/// The number `key` of the parameters, > 0 (or >= 0 when `zero_ok`).
double number(const json& p, const std::string& source, const char* key, bool zero_ok = false) {
  if (!p.contains(key)) fail(source, std::string("intent.") + key, "missing field");
  const json& v = p.at(key);
  const bool ok = v.is_number() && std::isfinite(v.get<double>()) &&
                  (zero_ok ? v.get<double>() >= 0 : v.get<double>() > 0);
  if (!ok) fail(source, std::string("intent.") + key, zero_ok ? "expected a number >= 0" : "expected a positive number");
  return v.get<double>();
}

}  // namespace

IntentModelSet intentModelSetFromJson(const json& j, const std::string& source) {
  IntentModelSet s;
  if (!j.is_object() || !j.contains("intent") || !j.at("intent").is_object())
    fail(source, "intent", "missing object (the parameters written by discern intent --save-models)");
  json models = j;  // the inclusion-model file of docs/inclusion-model-json.md, without the block
  models.erase("intent");
  s.models = inclusionModelsFromJson(models, source);
  s.source = source;
  const json& p = j.at("intent");
  s.dt = number(p, source, "dt");
  s.window_before = number(p, source, "window_before", true);
  s.window_length = number(p, source, "window_length");
  s.pos_noise = number(p, source, "pos_noise", true);
  s.vel_noise = number(p, source, "vel_noise", true);
  if (!p.contains("regions") || !p.at("regions").is_number_integer() || p.at("regions").get<int>() < 1)
    fail(source, "intent.regions", "expected an integer >= 1");
  s.regions = p.at("regions").get<int>();
  if (!p.contains("intents") || !p.at("intents").is_array() || p.at("intents").size() != intent::kIntents)
    fail(source, "intent.intents", "expected the three intent names");
  if (s.models.size() != intent::kIntents) fail(source, "models", "expected three models (left, right, keep)");
  for (int i = 0; i < intent::kIntents; ++i) {
    const json& name = p.at("intents").at(i);
    const std::string want = intent::intentName(static_cast<intent::Intent>(i));
    if (!name.is_string() || name.get<std::string>() != want)
      fail(source, "intent.intents[" + std::to_string(i) + "]", "expected \"" + want + "\"");
    s.intents[i] = want;
    if (s.models[i].outputDim() != 4)
      fail(source, "models[" + std::to_string(i) + "].outputs", "expected the four outputs p_x, v_x, p_y, v_y");
  }
  if (p.contains("detection_T") && p.at("detection_T").is_array() && p.at("detection_T").size() == 3)
    for (int k = 0; k < 3; ++k)
      if (p.at("detection_T").at(k).is_number_integer()) s.detection_T[k] = p.at("detection_T").at(k).get<int>();
  if (p.contains("data") && p.at("data").is_string()) s.data_source = p.at("data").get<std::string>();
  return s;
}

std::vector<std::string> saveIntentModelSets(const std::string& dir, const intent::IntentRun& run) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw core::InputError(dir, 0, {}, "cannot create folder: " + ec.message());
  std::vector<std::string> files;
  for (std::size_t n = 0; n < run.models.size(); ++n) {
    const IntentModelSet s = modelSetOf(run, n);
    const std::string path = (fs::path(dir) / ("models_N" + std::to_string(s.regions) + ".json")).string();
    writeFileAtomically(path, toJson(s).dump(1) + "\n");
    files.push_back(path);
  }
  return files;
}

IntentModelSet loadIntentModelSet(const std::string& path) {
  return intentModelSetFromJson(readJsonFile(path), path);
}

std::vector<IntentModelSet> loadIntentModelSets(const std::string& dir_or_file) {
  std::error_code ec;
  if (!fs::is_directory(dir_or_file, ec)) return {loadIntentModelSet(dir_or_file)};
  std::vector<IntentModelSet> sets;
  for (const fs::directory_entry& e : fs::directory_iterator(dir_or_file)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("models_N", 0) == 0 && e.path().extension() == ".json")
      sets.push_back(loadIntentModelSet(e.path().string()));
  }
  if (sets.empty()) throw core::InputError(dir_or_file, 0, {}, "no models_N*.json file in the folder");
  std::sort(sets.begin(), sets.end(), [](const IntentModelSet& a, const IntentModelSet& b) { return a.regions < b.regions; });
  return sets;
}

}  // namespace discern::apps::identify
