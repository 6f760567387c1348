#include "apps/inclusion_model_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>

#include <nlohmann/json.hpp>

#include "apps/json_number.hpp"
#include "apps/text_file.hpp"
#include "core/error.hpp"

namespace discern::apps {

using discrimination::Box;
using discrimination::ConstraintRegion;
using discrimination::InclusionModel;
using discrimination::Matrix;
using discrimination::StateRegion;
using discrimination::Vector;
using nlohmann::json;

namespace {

constexpr const char* kFormat = "discern-inclusion-models";
constexpr int kVersion = 1;

json vec(const Vector& v) {
  json a = json::array();
  for (double x : v) a.push_back(jsonNumber(x));
  return a;
}
json mat(const Matrix& m) {
  json a = json::array();
  for (long r = 0; r < m.rows(); ++r) a.push_back(vec(m.row(r).transpose()));
  return a;
}
json box(const Box& b) { return json{{"lo", vec(b.lo)}, {"hi", vec(b.hi)}}; }

/// Reads fields, naming the path of the field ("models[0].regions[1].S") in every error.
struct Reader {
  const std::string& source;
  [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
    throw core::InputError(source, 0, field, msg);
  }
  const json& at(const json& j, const std::string& path, const char* key) const {
    if (!j.is_object()) fail(path, "expected an object");
    if (!j.contains(key)) fail(path + "." + key, "missing field");
    return j.at(key);
  }
  /// A number, +inf or -inf (NaN has no meaning in a model).
  double number(const json& v, const std::string& field) const {
    const std::optional<double> x = numberFromJson(v);
    if (!x || std::isnan(*x)) fail(field, "expected a number");
    return *x;
  }
  Vector vector(const json& v, const std::string& field) const {
    if (!v.is_array()) fail(field, "expected an array of numbers");
    Vector out(static_cast<long>(v.size()));
    for (std::size_t k = 0; k < v.size(); ++k)
      out[static_cast<long>(k)] = number(v[k], field + "[" + std::to_string(k) + "]");
    return out;
  }
  /// A matrix as an array of rows; `cols` columns each (an empty array is a 0 x cols matrix).
  Matrix matrix(const json& v, const std::string& field, long cols) const {
    if (!v.is_array()) fail(field, "expected an array of rows");
    Matrix out(static_cast<long>(v.size()), cols);
    for (std::size_t r = 0; r < v.size(); ++r) {
      const std::string rf = field + "[" + std::to_string(r) + "]";
      const Vector row = vector(v[r], rf);
      if (row.size() != cols)
        fail(rf, "has " + std::to_string(row.size()) + " entries, expected " + std::to_string(cols));
      out.row(static_cast<long>(r)) = row.transpose();
    }
    return out;
  }
  std::vector<std::string> names(const json& v, const std::string& field) const {
    if (!v.is_array()) fail(field, "expected an array of names");
    std::vector<std::string> out;
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!v[k].is_string()) fail(field + "[" + std::to_string(k) + "]", "expected a string");
      out.push_back(v[k].get<std::string>());
    }
    return out;
  }
  Box boxAt(const json& j, const std::string& path, const char* key) const {
    const json& b = at(j, path, key);
    const std::string f = path + "." + key;
    return Box{vector(at(b, f, "lo"), f + ".lo"), vector(at(b, f, "hi"), f + ".hi")};
  }
};

InclusionModel readModel(const Reader& rd, const json& j, const std::string& path) {
  InclusionModel m;
  const json& name = rd.at(j, path, "name");
  if (!name.is_string()) rd.fail(path + ".name", "expected a string");
  m.name = name.get<std::string>();
  m.state_names = rd.names(rd.at(j, path, "states"), path + ".states");
  m.output_names = rd.names(rd.at(j, path, "outputs"), path + ".outputs");
  const long n = m.stateDim();
  m.C = rd.matrix(rd.at(j, path, "C"), path + ".C", n);
  m.W = rd.boxAt(j, path, "W");
  m.V = rd.boxAt(j, path, "V");
  if (j.contains("state_bounds")) m.state_bounds = rd.boxAt(j, path, "state_bounds");
  const json& regions = rd.at(j, path, "regions");
  if (!regions.is_array()) rd.fail(path + ".regions", "expected an array");
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const std::string f = path + ".regions[" + std::to_string(i) + "]";
    const json& r = regions[i];
    StateRegion s;
    s.S = rd.matrix(rd.at(r, f, "S"), f + ".S", n);
    s.beta = rd.vector(rd.at(r, f, "beta"), f + ".beta");
    s.A_lo = rd.matrix(rd.at(r, f, "A_lo"), f + ".A_lo", n);
    s.h_lo = rd.vector(rd.at(r, f, "h_lo"), f + ".h_lo");
    s.A_up = rd.matrix(rd.at(r, f, "A_up"), f + ".A_up", n);
    s.h_up = rd.vector(rd.at(r, f, "h_up"), f + ".h_up");
    m.regions.push_back(std::move(s));
  }
  if (j.contains("constraint_regions")) {
    const json& cr = j.at("constraint_regions");
    if (!cr.is_array()) rd.fail(path + ".constraint_regions", "expected an array");
    for (std::size_t i = 0; i < cr.size(); ++i) {
      const std::string f = path + ".constraint_regions[" + std::to_string(i) + "]";
      ConstraintRegion c;
      c.G = rd.matrix(rd.at(cr[i], f, "G"), f + ".G", n);
      c.g = rd.vector(rd.at(cr[i], f, "g"), f + ".g");
      c.B = rd.matrix(rd.at(cr[i], f, "B"), f + ".B", n);
      c.b = rd.vector(rd.at(cr[i], f, "b"), f + ".b");
      m.constraint_regions.push_back(std::move(c));
    }
  }
  // The library's checks (sizes, finite values, lo <= hi, bounded domain) with the field path.
  try {
    m.finalize();
  } catch (const core::InputError& e) {
    rd.fail(path + "." + e.field(), e.what());
  }
  return m;
}

/// 1-based line of a byte offset in `text`.
long lineOf(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(byte, text.size());
  return 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
}

}  // namespace

json toJson(const std::vector<InclusionModel>& models) {
  json list = json::array();
  for (const InclusionModel& m : models) {
    json j{{"name", m.name},       {"states", m.state_names}, {"outputs", m.output_names},
           {"C", mat(m.C)},        {"W", box(m.W)},           {"V", box(m.V)}};
    if (m.state_bounds.lo.size() != 0) j["state_bounds"] = box(m.state_bounds);
    json regions = json::array();
    for (const StateRegion& r : m.regions)
      regions.push_back(json{{"S", mat(r.S)}, {"beta", vec(r.beta)}, {"A_lo", mat(r.A_lo)},
                             {"h_lo", vec(r.h_lo)}, {"A_up", mat(r.A_up)}, {"h_up", vec(r.h_up)}});
    j["regions"] = regions;
    json cons = json::array();
    for (const ConstraintRegion& c : m.constraint_regions)
      cons.push_back(json{{"G", mat(c.G)}, {"g", vec(c.g)}, {"B", mat(c.B)}, {"b", vec(c.b)}});
    j["constraint_regions"] = cons;
    list.push_back(j);
  }
  return json{{"format", kFormat}, {"version", kVersion}, {"models", list}};
}

std::vector<InclusionModel> inclusionModelsFromJson(const json& j, const std::string& source) {
  const Reader rd{source};
  if (!j.is_object()) rd.fail("", "expected an object with a \"models\" array");
  if (j.contains("format") && j.at("format") != kFormat)
    rd.fail("format", std::string("expected \"") + kFormat + "\"");
  const json& list = rd.at(j, "", "models");
  if (!list.is_array() || list.empty()) rd.fail("models", "expected a nonempty array");
  std::vector<InclusionModel> models;
  for (std::size_t i = 0; i < list.size(); ++i)
    models.push_back(readModel(rd, list[i], "models[" + std::to_string(i) + "]"));
  return models;
}

void saveInclusionModelsJson(const std::string& path, const std::vector<InclusionModel>& models) {
  writeTextFile(path, toJson(models).dump(1) + "\n");
}

std::vector<InclusionModel> loadInclusionModelsJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path, 0, {}, "cannot open file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw core::InputError(path, lineOf(text, e.byte), {}, std::string("not valid JSON: ") + e.what());
  }
  return inclusionModelsFromJson(j, path);
}

}  // namespace discern::apps
