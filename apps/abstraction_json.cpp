#include "apps/abstraction_json.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include <nlohmann/json.hpp>

#include "apps/json_input.hpp"
#include "apps/json_number.hpp"
#include "apps/json_output.hpp"
#include "apps/text_file.hpp"
#include "core/error.hpp"

namespace discern::apps {
namespace {

using nlohmann::json;
using namespace discern::abstraction;

constexpr const char* kFormat = "discern-pwa-abstraction";
constexpr int kVersion = 1;

json nums(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(jsonNumber(x));
  return a;
}

struct Reader {
  const std::string& source;
  [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
    throw core::InputError(source, 0, field, msg);
  }
  const json& at(const json& j, const char* key) const {
    if (!j.is_object() || !j.contains(key)) fail(key, "missing field");
    return j.at(key);
  }
  double toDouble(const json& v, const char* key) const {
    const std::optional<double> x = numberFromJson(v);
    if (!x) fail(key, "expected a number");
    return *x;
  }
  double d(const json& j, const char* key) const { return toDouble(at(j, key), key); }
  long long i(const json& j, const char* key) const {
    const json& v = at(j, key);
    if (!v.is_number_integer()) fail(key, "expected an integer");
    if (v.is_number_unsigned() && v.get<unsigned long long>() > std::numeric_limits<long long>::max())
      fail(key, "integer out of range");
    return v.get<long long>();
  }
  /// A count or size: an integer in [0, INT_MAX].
  int count(const json& j, const char* key) const {
    const long long v = i(j, key);
    if (v < 0 || v > std::numeric_limits<int>::max()) fail(key, "expected an integer in [0, 2^31)");
    return static_cast<int>(v);
  }
  /// A finite number (planes, scales, offsets: NaN or inf there would make every bound NaN).
  double finite(const json& j, const char* key) const {
    const double v = d(j, key);
    if (!std::isfinite(v)) fail(key, "expected a finite number");
    return v;
  }
  std::vector<double> finiteVector(const json& j, const char* key) const {
    std::vector<double> v = vd(j, key);
    for (double x : v)
      if (!std::isfinite(x)) fail(key, "expected finite numbers");
    return v;
  }
  bool b(const json& j, const char* key) const {
    const json& v = at(j, key);
    if (!v.is_boolean()) fail(key, "expected true or false");
    return v.get<bool>();
  }
  std::string s(const json& j, const char* key) const {
    const json& v = at(j, key);
    if (!v.is_string()) fail(key, "expected a string");
    return v.get<std::string>();
  }
  std::vector<double> vd(const json& j, const char* key) const {
    const json& v = at(j, key);
    if (!v.is_array()) fail(key, "expected an array");
    std::vector<double> out;
    out.reserve(v.size());
    for (const json& x : v) out.push_back(toDouble(x, key));
    return out;
  }
  std::vector<int> vi(const json& j, const char* key) const {
    const json& v = at(j, key);
    if (!v.is_array()) fail(key, "expected an array");
    std::vector<int> out;
    for (const json& x : v) {
      if (!x.is_number_integer()) fail(key, "expected integers");
      if (x.get<long long>() < std::numeric_limits<int>::min() ||
          x.get<long long>() > std::numeric_limits<int>::max() ||
          (x.is_number_unsigned() && x.get<unsigned long long>() > std::numeric_limits<int>::max()))
        fail(key, "integer out of range");
      out.push_back(x.get<int>());
    }
    return out;
  }
  std::vector<std::string> vs(const json& j, const char* key) const {
    const json& v = at(j, key);
    if (!v.is_array()) fail(key, "expected an array");
    std::vector<std::string> out;
    for (const json& x : v) {
      if (!x.is_string()) fail(key, "expected strings");
      out.push_back(x.get<std::string>());
    }
    return out;
  }
};

const char* modeName(AbstractionMode m) { return m == AbstractionMode::OneShot ? "one_shot" : "incremental"; }
const char* errorName(ErrorNorm e) { return e == ErrorNorm::One ? "1" : "inf"; }
const char* sigmaName(SigmaRule r) { return r == SigmaRule::BoxCentre ? "box_centre" : "proposition2"; }
const char* shiftName(ShiftRule r) { return r == ShiftRule::Certified ? "certified" : "proposition2"; }
const char* scalingName(ScalingMode m) {
  switch (m) {
    case ScalingMode::DataRange: return "data_range";
    case ScalingMode::User: return "user";
    case ScalingMode::Raw: break;
  }
  return "raw";
}

json boxJson(const Box& b) { return json{{"lo", nums(b.lo)}, {"hi", nums(b.hi)}}; }
Box boxFrom(const Reader& r, const json& j) {
  Box b;
  b.lo = r.vd(j, "lo");
  b.hi = r.vd(j, "hi");
  if (b.lo.size() != b.hi.size()) r.fail("box", "lo and hi differ in size");
  for (std::size_t k = 0; k < b.lo.size(); ++k)
    if (!(b.lo[k] <= b.hi[k])) r.fail("box", "needs lo <= hi (no NaN)");
  return b;
}

}  // namespace

json toJson(const AbstractionModel& m) {
  const PwaAbstraction& p = m.pwa;
  json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["source"] = m.source;
  j["inputs"] = m.columns.inputs;
  j["output"] = m.columns.output;
  j["parameters"] = {
      {"norm", std::string(toString(p.norm))},
      {"lipschitz", jsonNumber(p.lipschitz)},
      {"eps_q", jsonNumber(m.columns.eps_q)},
      {"eps_p", jsonNumber(m.columns.eps_p)},
      {"eps_q_column", m.columns.eps_q_column},
      {"eps_p_column", m.columns.eps_p_column},
      {"delta_q", jsonNumber(p.delta_q)},
      {"resolution", jsonNumber(p.resolution)},
      {"pieces", p.pieces},
      {"mode", modeName(p.mode)},
      {"error", errorName(p.error)},
      {"sigma_rule", sigmaName(p.sigma_rule)},
      {"shift", shiftName(p.shift)},
      {"max_regions", p.max_regions},
      {"band_ratio", jsonNumber(p.band_ratio)},
      {"local_lipschitz", p.local_lipschitz},
      {"min_points", p.min_points},
      {"shrink_to_data", p.shrink_to_data},
      {"margin", jsonNumber(p.margin)},
      {"output_range", jsonNumber(p.output_range)}};
  j["scaling"] = {{"mode", scalingName(p.scaling.mode)},
                  {"offset", nums(p.scaling.offset)},
                  {"scale", nums(p.scaling.scale)}};
  j["bound"] = boxJson(p.bound);
  json regions = json::array();
  for (const PwaRegion& r : p.regions) {
    regions.push_back({{"box", boxJson(r.box)},
                       {"S", nums(r.S)},
                       {"beta", nums(r.beta)},
                       {"cell", r.cell},
                       {"intervals", r.intervals},
                       {"E_lo", nums(r.planes.E_lo)},
                       {"F_lo", jsonNumber(r.planes.F_lo)},
                       {"E_up", nums(r.planes.E_up)},
                       {"F_up", jsonNumber(r.planes.F_up)},
                       {"theta", jsonNumber(r.theta)},
                       {"theta_lp", jsonNumber(r.theta_lp)},
                       {"sigma", jsonNumber(r.sigma)},
                       {"shift_up", jsonNumber(r.shift_up)},
                       {"shift_lo", jsonNumber(r.shift_lo)},
                       {"fd_band_max", jsonNumber(r.fd_band_max)},
                       {"lipschitz", jsonNumber(r.lipschitz)},
                       {"local_lipschitz", r.local_lipschitz},
                       {"lipschitz_box", boxJson(r.lipschitz_box)},
                       {"lp_solves", r.lp_solves},
                       {"lp_iterations", r.lp_iterations},
                       {"stats",
                        {{"data_points", r.stats.data_points},
                         {"band_mean", jsonNumber(r.stats.band_mean)},
                         {"band_max", jsonNumber(r.stats.band_max)},
                         {"band_mean_relative", jsonNumber(r.stats.band_mean_relative)},
                         {"band_max_relative", jsonNumber(r.stats.band_max_relative)}}}});
  }
  j["regions"] = std::move(regions);
  const SampleSet& s = m.samples;
  json q = json::array();
  for (std::size_t k = 0; k < s.size(); ++k)
    q.push_back(nums(std::vector<double>(s.q(k), s.q(k) + s.dim())));
  j["samples"] = {{"dim", s.dim()},
                  {"q_scaled", std::move(q)},
                  {"p", nums(s.outputs())},
                  {"eps_q", nums(s.epsQ())},
                  {"eps_p", nums(s.epsP())}};
  return j;
}

namespace {

/// Every field the writer writes: a model with one region and one sample.
const json& schema() {
  static const json example = [] {
    AbstractionModel m;
    m.pwa.regions.resize(1);
    m.samples = SampleSet(1);
    m.samples.add(std::vector<double>{0.0}, 0.0, 0.0, 0.0);
    return toJson(m);
  }();
  return example;
}

}  // namespace

AbstractionModel fromJson(const json& j, const std::string& source) {
  const Reader r{source};
  if (!j.is_object()) r.fail({}, "not a JSON object");
  checkKeysLike(j, schema(), source);
  if (r.s(j, "format") != kFormat) r.fail("format", "not a discern abstraction model");
  if (r.i(j, "version") != kVersion) r.fail("version", "unsupported version");
  AbstractionModel m;
  m.source = r.s(j, "source");
  m.columns.inputs = r.vs(j, "inputs");
  if (m.columns.inputs.empty()) r.fail("inputs", "needs at least one input");
  m.columns.output = r.s(j, "output");
  PwaAbstraction& p = m.pwa;
  const json& par = r.at(j, "parameters");
  try {
    p.norm = parseNorm(r.s(par, "norm"));
  } catch (const core::InputError& e) {
    r.fail("norm", e.what());
  }
  p.lipschitz = r.d(par, "lipschitz");
  if (!(std::isfinite(p.lipschitz) && p.lipschitz >= 0.0))
    r.fail("lipschitz", "Lipschitz constant must be finite and >= 0");
  m.columns.eps_q = r.d(par, "eps_q");
  m.columns.eps_p = r.d(par, "eps_p");
  m.columns.eps_q_column = r.s(par, "eps_q_column");
  m.columns.eps_p_column = r.s(par, "eps_p_column");
  p.delta_q = r.d(par, "delta_q");
  p.resolution = r.d(par, "resolution");
  p.pieces = r.vi(par, "pieces");
  const std::string mode = r.s(par, "mode");
  if (mode == "one_shot") p.mode = AbstractionMode::OneShot;
  else if (mode == "incremental") p.mode = AbstractionMode::Incremental;
  else r.fail("mode", "expected incremental or one_shot");
  const std::string err = r.s(par, "error");
  if (err == "1") p.error = ErrorNorm::One;
  else if (err == "inf") p.error = ErrorNorm::Inf;
  else r.fail("error", "expected 1 or inf");
  const std::string sig = r.s(par, "sigma_rule");
  if (sig == "box_centre") p.sigma_rule = SigmaRule::BoxCentre;
  else if (sig == "proposition2") p.sigma_rule = SigmaRule::Proposition2;
  else r.fail("sigma_rule", "expected proposition2 or box_centre");
  // Fields of the certified shift and the refinement; a model without them has Prop. 2's sigma
  // and the fixed partition.
  if (par.contains("shift")) {
    const std::string sh = r.s(par, "shift");
    if (sh == "certified") p.shift = ShiftRule::Certified;
    else if (sh == "proposition2") p.shift = ShiftRule::Proposition2;
    else r.fail("shift", "expected proposition2 or certified");
  }
  if (par.contains("max_regions")) p.max_regions = r.count(par, "max_regions");
  if (par.contains("band_ratio")) p.band_ratio = r.d(par, "band_ratio");
  if (par.contains("local_lipschitz")) p.local_lipschitz = r.b(par, "local_lipschitz");
  p.min_points = r.count(par, "min_points");
  p.shrink_to_data = r.b(par, "shrink_to_data");
  p.margin = r.d(par, "margin");
  p.output_range = r.d(par, "output_range");

  const json& sc = r.at(j, "scaling");
  const std::string smode = r.s(sc, "mode");
  if (smode == "data_range") p.scaling.mode = ScalingMode::DataRange;
  else if (smode == "user") p.scaling.mode = ScalingMode::User;
  else if (smode == "raw") p.scaling.mode = ScalingMode::Raw;
  else r.fail("scaling.mode", "expected data_range, raw or user");
  p.scaling.offset = r.finiteVector(sc, "offset");
  p.scaling.scale = r.finiteVector(sc, "scale");
  for (double x : p.scaling.scale)
    if (!(x > 0.0)) r.fail("scaling.scale", "scales must be > 0");
  p.bound = boxFrom(r, r.at(j, "bound"));
  const int n = p.bound.dim();
  if (p.scaling.dim() != n || static_cast<int>(p.scaling.offset.size()) != n ||
      static_cast<int>(m.columns.inputs.size()) != n)
    r.fail("scaling", "dimensions do not match the bound box / inputs");

  const json& regions = r.at(j, "regions");
  if (!regions.is_array()) r.fail("regions", "expected an array");
  for (const json& rj : regions) {
    PwaRegion g;
    g.box = boxFrom(r, r.at(rj, "box"));
    g.S = r.vd(rj, "S");
    g.beta = r.vd(rj, "beta");
    g.cell = r.vi(rj, "cell");
    g.intervals = r.vi(rj, "intervals");
    g.planes.E_lo = r.finiteVector(rj, "E_lo");
    g.planes.F_lo = r.finite(rj, "F_lo");
    g.planes.E_up = r.finiteVector(rj, "E_up");
    g.planes.F_up = r.finite(rj, "F_up");
    g.theta = r.d(rj, "theta");
    g.theta_lp = r.d(rj, "theta_lp");
    g.sigma = r.d(rj, "sigma");
    g.shift_up = rj.contains("shift_up") ? r.d(rj, "shift_up") : g.sigma;
    g.shift_lo = rj.contains("shift_lo") ? r.d(rj, "shift_lo") : g.sigma;
    if (rj.contains("fd_band_max")) g.fd_band_max = r.d(rj, "fd_band_max");
    g.lipschitz = rj.contains("lipschitz") ? r.d(rj, "lipschitz") : p.lipschitz;
    if (!(std::isfinite(g.lipschitz) && g.lipschitz >= 0.0))
      r.fail("regions.lipschitz", "Lipschitz constant must be finite and >= 0");
    if (rj.contains("local_lipschitz")) g.local_lipschitz = r.b(rj, "local_lipschitz");
    if (rj.contains("lipschitz_box")) g.lipschitz_box = boxFrom(r, rj.at("lipschitz_box"));
    g.lp_solves = r.count(rj, "lp_solves");
    g.lp_iterations = static_cast<long>(r.i(rj, "lp_iterations"));
    if (g.lp_iterations < 0) r.fail("lp_iterations", "expected an integer >= 0");
    const json& st = r.at(rj, "stats");
    g.stats.data_points = static_cast<std::size_t>(r.count(st, "data_points"));
    g.stats.band_mean = r.d(st, "band_mean");
    g.stats.band_max = r.d(st, "band_max");
    g.stats.band_mean_relative = r.d(st, "band_mean_relative");
    g.stats.band_max_relative = r.d(st, "band_max_relative");
    if (g.box.dim() != n || static_cast<int>(g.planes.E_lo.size()) != n ||
        static_cast<int>(g.planes.E_up.size()) != n)
      r.fail("regions", "region dimension does not match the bound box");
    p.regions.push_back(std::move(g));
  }

  const json& sj = r.at(j, "samples");
  const int dim = r.count(sj, "dim");
  if (dim != n) r.fail("samples.dim", "does not match the bound box");
  const json& q = r.at(sj, "q_scaled");
  if (!q.is_array()) r.fail("samples.q_scaled", "expected an array");
  const std::vector<double> pv = r.vd(sj, "p"), eq = r.vd(sj, "eps_q"), ep = r.vd(sj, "eps_p");
  if (pv.size() != q.size() || eq.size() != q.size() || ep.size() != q.size())
    r.fail("samples", "q_scaled, p, eps_q, eps_p differ in length");
  m.samples = SampleSet(dim);
  m.samples.reserve(q.size());
  m.samples.input_names = m.columns.inputs;
  m.samples.output_name = m.columns.output;
  std::vector<double> row;
  for (std::size_t k = 0; k < q.size(); ++k) {
    if (!q[k].is_array() || static_cast<int>(q[k].size()) != dim) r.fail("samples.q_scaled", "bad row");
    row.clear();
    for (const json& x : q[k]) row.push_back(r.toDouble(x, "samples.q_scaled"));
    m.samples.add(row, pv[k], eq[k], ep[k]);
  }
  return m;
}

void saveAbstractionJson(const std::string& path, const AbstractionModel& model) {
  writeTextFile(path, dumpJson(toJson(model), 1) + "\n");
}

AbstractionModel loadAbstractionJson(const std::string& path) {
  return fromJson(readJsonFile(path), path);
}

}  // namespace discern::apps
