// Inclusion model JSON: a round trip keeps every number bit for bit (and the detection answers);
// malformed files are rejected naming the field.
#include <string>
#include <unistd.h>  // getpid: per-process temporary names (parallel test runs)
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/support/same_inclusion_model.hpp"
#include "apps/inclusion_model_json.hpp"
#include "core/error.hpp"
#include "discrimination/detectability.hpp"

using namespace discern;
using namespace discern::discrimination;

namespace {

InclusionModel sample(const std::string& name, double step, bool constrained) {
  InclusionModel m;
  m.name = name;
  m.state_names = {"p", "v"};
  m.output_names = {"p"};
  m.C = Matrix(1, 2);
  m.C << 1.0, 0.0;
  m.W = Box::uniform(2, -0.01, 0.01 / 3.0);
  m.V = Box::uniform(1, -0.1, 0.1);
  for (int i = 0; i < 2; ++i) {
    StateRegion r;
    r.S = Matrix(4, 2);
    r.S << 1, 0, -1, 0, 0, 1, 0, -1;
    r.beta = Vector(4);
    r.beta << 10.0 * (i + 1), -10.0 * i, 3.0, -0.5;
    r.A_lo = Matrix::Identity(2, 2);
    r.A_lo(0, 1) = 0.1;
    r.A_up = r.A_lo;
    r.A_up(1, 1) = 1.0 + 1e-3 / 7.0;
    r.h_lo = Vector(2);
    r.h_lo << 0.0, step * 0.1 - 0.01 * i;
    r.h_up = Vector(2);
    r.h_up << 0.0, step * 0.1 + 0.02;
    m.regions.push_back(r);
  }
  if (constrained) {
    ConstraintRegion c;
    c.G = Matrix(2, 2);
    c.G << 1, 0, -1, 0;
    c.g = Vector(2);
    c.g << 20.0, 0.0;
    c.B = Matrix(1, 2);
    c.B << 0.0, 1.0;
    c.b = Vector::Constant(1, 2.5);
    m.constraint_regions.push_back(c);
  }
  m.finalize();
  return m;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string errorOf(const nlohmann::json& j) {
  try {
    apps::inclusionModelsFromJson(j, "test.json");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("inclusion model JSON round trip is exact", "[json]") {
  const std::vector<InclusionModel> models = {sample("a", 1.0, true), sample("b", 2.0 / 3.0, false)};
  const std::string path = (std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_discern_h1_models.json")).string();
  apps::saveInclusionModelsJson(path, models);
  const std::vector<InclusionModel> back = apps::loadInclusionModelsJson(path);
  REQUIRE(back.size() == 2);
  for (std::size_t l = 0; l < 2; ++l) discern::test::requireSameModel(back[l], models[l]);
  // The same detection answers from the copies.
  HorizonOptions h;
  for (int T : {1, 3, 8})
    CHECK(checkDistinguishable(models[0], models[1], T, h).answer ==
          checkDistinguishable(back[0], back[1], T, h).answer);
  std::filesystem::remove(path);
}

TEST_CASE("malformed model JSON is rejected naming the field", "[json]") {
  const nlohmann::json good = apps::toJson({sample("a", 1.0, true)});
  REQUIRE(errorOf(good).empty());
  auto broken = [&](auto edit) {
    nlohmann::json j = good;
    edit(j);
    return errorOf(j);
  };
  CHECK_THAT(broken([](nlohmann::json& j) { j["models"][0]["regions"][1].erase("A_up"); }),
             Catch::Contains("models[0].regions[1].A_up") && Catch::Contains("missing"));
  CHECK_THAT(broken([](nlohmann::json& j) { j["models"][0]["regions"][0]["S"][2] = {1.0}; }),
             Catch::Contains("models[0].regions[0].S[2]"));
  CHECK_THAT(broken([](nlohmann::json& j) { j["models"][0]["regions"][0]["beta"][0] = "x"; }),
             Catch::Contains("models[0].regions[0].beta[0]") && Catch::Contains("number"));
  CHECK_THAT(broken([](nlohmann::json& j) { j["models"][0]["regions"][0]["h_lo"] = {1.0}; }),
             Catch::Contains("h_lo"));
  CHECK_THAT(broken([](nlohmann::json& j) { j["models"][0]["V"]["lo"] = {1.0}; }),
             Catch::Contains("models[0].V"));
  CHECK_THAT(broken([](nlohmann::json& j) { j["models"][0]["C"] = {{1.0, 0.0}, {0.0, 1.0}}; }),
             Catch::Contains("models[0].C"));
  CHECK_THAT(broken([](nlohmann::json& j) { j["models"][0]["constraint_regions"][0].erase("B"); }),
             Catch::Contains("models[0].constraint_regions[0].B"));
  CHECK_THAT(broken([](nlohmann::json& j) { j["models"] = nlohmann::json::array(); }),
             Catch::Contains("models"));
  CHECK_THAT(broken([](nlohmann::json& j) { j["models"][0]["regions"][0]["S"][0][0] = "inf"; }),
             Catch::Contains("regions[0].S"));
  // Unbounded domain: no region bounds v.
  CHECK_THAT(broken([](nlohmann::json& j) {
               for (auto& r : j["models"][0]["regions"]) {
                 r["S"] = {{1.0, 0.0}, {-1.0, 0.0}};
                 r["beta"] = {20.0, 0.0};
               }
             }),
             Catch::Contains("state_bounds"));
}

TEST_CASE("JSON syntax errors and missing files name the file and line", "[json]") {
  const std::string path = (std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_discern_h1_bad.json")).string();
  write(path, "{\n \"models\": [\n  {\"name\": \"a\",,}\n ]\n}\n");
  try {
    apps::loadInclusionModelsJson(path);
    FAIL("no error");
  } catch (const core::InputError& e) {
    CHECK(e.file() == path);
    CHECK(e.line() == 3);
  }
  std::filesystem::remove(path);
  CHECK_THROWS_AS(apps::loadInclusionModelsJson(path), core::InputError);
}
