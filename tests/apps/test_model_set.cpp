// The learned intent models saved with their parameters (apps/identify/model_set.hpp) read back
// equal to the ones in memory: every matrix entry, the parameters, and the same answers of the
// discrimination code: the detection time T of a pair (Theorem 1) and the invalidation flags of
// a held-out window at every step (Algorithm 4, runOnline). Bad files are rejected naming the
// file and the field.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/apps/small_intent.hpp"
#include "apps/identify/model_set.hpp"
#include "core/error.hpp"
#include "tests/support/same_inclusion_model.hpp"
#include "tests/support/temp_dir.hpp"

using namespace discern::apps;
namespace dd = discern::discrimination;


TEST_CASE("intent model sets: saved models read back equal and decide the same", "[intent][identify]") {
  const discern::test::TempDir out("model_set");
  const intent::IntentOptions o = discern::test::smallIntentOptions(out.path() + "/report", 24, 3);
  const intent::IntentRun run = intent::runIntentPipeline(o);

  const std::vector<std::string> files = identify::saveIntentModelSets(out.path() + "/models", run);
  REQUIRE(files.size() == 1);
  CHECK(std::filesystem::path(files[0]).filename() == "models_N2.json");
  // No temporary file is left beside it.
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(out.path() + "/models")) entries += e.is_regular_file();
  CHECK(entries == 1);

  const std::vector<identify::IntentModelSet> sets = identify::loadIntentModelSets(out.path() + "/models");
  REQUIRE(sets.size() == 1);
  const identify::IntentModelSet& s = sets[0];
  CHECK(s.regions == 2);
  CHECK(s.dt == run.dt);
  CHECK(s.window_before == o.windows.before);
  CHECK(s.window_length == o.windows.length);
  CHECK(s.pos_noise == o.noise.pos);
  CHECK(s.vel_noise == o.noise.vel);
  CHECK(s.intents[0] == "left");
  CHECK(s.intents[2] == "keep");
  REQUIRE(s.models.size() == 3);
  for (int i = 0; i < 3; ++i) discern::test::requireSameModel(s.models[i], run.models[0][i]);
  for (int p = 0; p < 3; ++p) CHECK(s.detection_T[p] == (run.pairs[p].detect[0].detected ? run.pairs[p].detect[0].T : 0));

  // Same detection time of the pair I & III (Theorem 1), searched again on both copies.
  dd::DetectOptions d;
  d.t_max = 60;
  d.threads = 1;
  d.horizon.time_limit = 2;
  const dd::PairResult mem = dd::detectionTime(run.models[0][0], run.models[0][2], d);
  const dd::PairResult disk = dd::detectionTime(s.models[0], s.models[2], d);
  CHECK(mem.detected == disk.detected);
  CHECK(mem.T == disk.T);
  // Same flags of Algorithm 4 at every step of a held-out window.
  const intent::IntentWindow& w = *run.split.test[0].front();
  const dd::Matrix y = intent::windowOutputs(w);
  dd::OnlineOptions on;
  on.threads = 1;
  const std::vector<dd::InclusionModel> m_mem(run.models[0].begin(), run.models[0].end());
  const dd::OnlineResult a = dd::runOnline(m_mem, y, on);
  const dd::OnlineResult b = dd::runOnline(s.models, y, on);
  CHECK(a.flags == b.flags);
  CHECK(a.t_max == b.t_max);
  CHECK(a.verdicts == b.verdicts);
}

TEST_CASE("intent model sets: a missing file or field is named", "[intent][identify]") {
  const discern::test::TempDir out("model_set_bad");
  std::filesystem::create_directories(out.path());
  CHECK_THROWS_WITH(identify::loadIntentModelSet(out.path() + "/none.json"), Catch::Contains("none.json"));
  CHECK_THROWS_WITH(identify::loadIntentModelSets(out.path()), Catch::Contains("no models_N*.json"));
  // A plain inclusion-model file without the intent parameters.
  const std::string plain = out.path() + "/models_N1.json";
  std::filesystem::copy_file(std::string(DISCERN_TEST_DIR) + "/../data/scalar_pair.json", plain,
                             std::filesystem::copy_options::overwrite_existing);
  CHECK_THROWS_WITH(identify::loadIntentModelSet(plain), Catch::Contains("models_N1.json") && Catch::Contains("'intent'"));
  std::ofstream(out.path() + "/broken.json") << "{\"models\": [\n";
  CHECK_THROWS_WITH(identify::loadIntentModelSet(out.path() + "/broken.json"),
                    Catch::Contains("broken.json:2"));
}
