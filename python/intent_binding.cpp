// discern._discern._intent_run: the intent pipeline of `discern intent` (apps/intent/
// intent_pipeline.hpp) with its tables as lists of dicts; discern/intent.py wraps it.
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "abstraction/norm.hpp"
#include "apps/intent/intent_pipeline.hpp"
#include "apps/intent/intent_report.hpp"
#include "discrimination/invalidation.hpp"
#include "core/error.hpp"
#include "python/abstraction_binding.hpp"
#include "python/bindings.hpp"
#include "python/interruptible_call.hpp"
#include "python/numpy_arrays.hpp"
#include "python/solve_options.hpp"

namespace discern::python {

using namespace pybind11::literals;
namespace it = discern::apps::intent;
namespace dd = discern::discrimination;

namespace {

std::vector<int> splitStatesOf(const py::handle& v) {
  std::vector<int> out;
  for (const std::string& name : v.cast<std::vector<std::string>>()) {
    int k = 0;
    while (k < 4 && name != it::kStateNames[k]) ++k;
    if (k == 4) throw core::InputError({}, 0, "split_states", "expected p_x, v_x, p_y or v_y, got '" + name + "'");
    out.push_back(k);
  }
  return out;
}

/// IntentOptions from the keywords of discern.intent.run (the names of `discern intent`'s options).
it::IntentOptions intentOptionsOf(const py::dict& options) {
  it::IntentOptions o;
  for (const auto& item : options) {
    const std::string key = py::str(item.first).cast<std::string>();
    const py::handle v = item.second;
    if (v.is_none()) continue;  // the default
    if (key == "data") o.data = v.cast<std::vector<std::string>>();
    else if (key == "regions") o.regions = v.cast<std::vector<int>>();
    else if (key == "out") o.out = v.cast<std::string>();
    else if (key == "seed") o.seed = v.cast<std::uint64_t>();
    else if (key == "vehicles") o.highway.vehicles = v.cast<int>();
    else if (key == "split_states") o.abstraction.split_states = splitStatesOf(v);
    else if (key == "dt") o.windows.dt = v.cast<double>();
    else if (key == "before") o.windows.before = v.cast<double>();
    else if (key == "length") o.windows.length = v.cast<double>();
    else if (key == "pos_noise") o.noise.pos = v.cast<double>();
    else if (key == "vel_noise") o.noise.vel = v.cast<double>();
    else if (key == "py_relation") o.noise.py_relation = v.cast<double>();
    else if (key == "a_relation") o.noise.a_relation = v.cast<double>();
    else if (key == "test_fraction") o.split.test_fraction = v.cast<double>();
    else if (key == "max_train") o.split.max_train = v.cast<std::size_t>();
    else if (key == "max_test") o.split.max_test = v.cast<std::size_t>();
    else if (key == "norm") o.abstraction.norm = abstraction::parseNorm(v.cast<std::string>());
    else if (key == "delta_q") o.abstraction.delta_q = v.cast<double>();
    else if (key == "resolution") o.abstraction.resolution = v.cast<double>();
    else if (key == "margin") o.abstraction.margin = v.cast<double>();
    else if (key == "lipschitz_factor") o.abstraction.lipschitz_factor = v.cast<double>();
    else if (key == "w_pos") o.w_pos = v.cast<double>();
    else if (key == "w_vel") o.w_vel = v.cast<double>();
    else if (key == "t_max") o.t_max = v.cast<int>();
    else if (key == "formulation") {
      const std::string f = v.cast<std::string>();
      if (f != "sos1" && f != "bigm") throw core::InputError({}, 0, key, "expected sos1 or bigm, got '" + f + "'");
      o.formulation = dd::parseFormulation(f);
    } else if (key == "online_window") {
      const std::string w = v.cast<std::string>();
      if (w != "all" && w != "sliding") throw core::InputError({}, 0, key, "expected all or sliding, got '" + w + "'");
      o.online_window = w == "sliding" ? dd::Window::Sliding : dd::Window::AllData;
    } else if (key == "milp_time_limit") o.milp_time_limit = timeLimitOf(v, key);
    else if (key == "export_mps") o.export_mps_dir = v.cast<std::string>();
    else if (key == "threads") o.threads = v.cast<int>();
    else if (key == "figures") o.figures = v.cast<bool>();
    else if (key == "shift") {
      const std::string sh = v.cast<std::string>();
      if (sh != "certified" && sh != "prop2") throw core::InputError({}, 0, key, "expected certified or prop2, got '" + sh + "'");
      o.abstraction.shift = sh == "prop2" ? abstraction::ShiftRule::Proposition2 : abstraction::ShiftRule::Certified;
    } else if (key == "pieces") o.abstraction.refine = !v.cast<bool>();
    else if (key == "refine") o.abstraction.refine = v.cast<bool>();
    else if (key == "max_regions") o.abstraction.max_regions = v.cast<int>();
    else if (key == "band_ratio") o.abstraction.band_ratio = v.cast<double>();
    else if (key == "data_margin") o.abstraction.data_margin = v.cast<double>();
    else if (key == "local_lipschitz") o.abstraction.local_lipschitz = v.cast<bool>();
    else if (key == "paper_comparison") o.compare_paper = v.cast<bool>();
    else throw py::type_error("intent.run() got an unexpected keyword argument '" + key + "'");
  }
  o.abstraction.threads = o.threads;  // as `discern intent`
  return o;
}

py::object intOrNone(int v) { return v < 0 ? py::object(py::none()) : py::object(py::int_(v)); }

std::string pairName(const it::PairTable& p) {
  return std::string(it::intentModel(static_cast<it::Intent>(p.a))) + "&" + it::intentModel(static_cast<it::Intent>(p.b));
}

/// Index of N among the paper's columns (-1: the paper has none).
int paperColumn(int regions) {
  for (int k = 0; k < 3; ++k)
    if (it::PaperTables::kRegions[k] == regions) return k;
  return -1;
}

/// Table I, one dict per pair and N (the columns of table1.csv).
py::list tableOne(const it::IntentRun& run) {
  py::list rows;
  for (std::size_t p = 0; p < run.pairs.size(); ++p)
    for (std::size_t n = 0; n < run.options.regions.size(); ++n) {
      const dd::PairResult& d = run.pairs[p].detect[n];
      const dd::TransitResult& t = run.pairs[p].transit[n];
      const int c = paperColumn(run.options.regions[n]);
      rows.append(py::dict("pair"_a = pairName(run.pairs[p]), "regions"_a = run.options.regions[n],
                           "T"_a = d.detected ? py::object(py::int_(d.T)) : py::object(py::none()),
                           "T_seconds"_a = d.detected ? py::object(py::float_(d.T * run.dt)) : py::object(py::none()),
                           "detected"_a = d.detected, "minimal"_a = d.minimal, "transit_steps"_a = t.T,
                           "transit_bounded"_a = t.bounded, "cpu_seconds"_a = d.seconds, "milps"_a = d.tries.size(),
                           "paper_T"_a = c >= 0 ? py::object(py::int_(it::PaperTables::kT[p][c])) : py::object(py::none()),
                           "paper_cpu_seconds"_a = c >= 0 ? py::object(py::float_(it::PaperTables::kTCpu[p][c])) : py::object(py::none())));
    }
  return rows;
}

/// Table II, one dict per model and N (the columns of table2.csv).
py::list tableTwo(const it::IntentRun& run) {
  py::list rows;
  for (int i = 0; i < it::kIntents; ++i)
    for (std::size_t n = 0; n < run.options.regions.size(); ++n) {
      const it::OnlineTrace& tr = run.online[i];
      const int at = tr.identified_at[n];
      const int c = paperColumn(run.options.regions[n]);
      rows.append(py::dict("model"_a = it::intentModel(tr.intent), "regions"_a = run.options.regions[n],
                           "t_max"_a = intOrNone(at),
                           "t_max_seconds"_a = at >= 0 ? py::object(py::float_(at * run.dt)) : py::object(py::none()),
                           "own_model_consistent"_a = tr.result[n].t_max[i] < 0, "cpu_seconds"_a = tr.seconds[n],
                           "paper_t_max"_a = c >= 0 ? py::object(py::int_(it::PaperTables::kTmax[i][c])) : py::object(py::none()),
                           "paper_cpu_seconds"_a = c >= 0 ? py::object(py::float_(it::PaperTables::kTmaxCpu[i][c])) : py::object(py::none())));
    }
  return rows;
}

py::list identification(const it::IntentRun& run) {
  py::list rows;
  for (const it::Identification& id : run.identification)
    for (std::size_t n = 0; n < run.options.regions.size(); ++n) {
      const it::IntentWindow& w = run.windows[id.window];
      py::list valid;
      for (int l : id.valid[n]) valid.append(it::intentModel(static_cast<it::Intent>(l)));
      const int own = static_cast<int>(id.intent);
      py::dict reasons;
      for (int l = 0; l < it::kIntents; ++l)
        reasons[it::intentModel(static_cast<it::Intent>(l))] = discern::discrimination::shortName(id.reasons[n][l]);
      rows.append(py::dict("vehicle"_a = w.vehicle, "first_frame"_a = w.first_frame,
                           "true_model"_a = it::intentModel(id.intent), "regions"_a = run.options.regions[n],
                           "valid_models"_a = valid, "verdict"_a = id.verdict[n],
                           "own_model_reason"_a = discern::discrimination::shortName(id.reasons[n][own]),
                           "steps"_a = w.x.size(), "steps_inside_own_domain"_a = id.inside[n][own],
                           "steps_edge_own_domain"_a = id.edge[n][own],
                           "steps_outside_own_domain"_a = id.outside[n][own], "models_covering"_a = id.covering[n],
                           "reasons"_a = reasons, "failure_step"_a = id.failure_step[n]));
    }
  return rows;
}

/// Per intent the test trajectory of Table II and Fig. 2: its states and every model's flags.
py::list onlineTraces(const it::IntentRun& run) {
  py::list traces;
  for (const it::OnlineTrace& tr : run.online) {
    py::list flags, identified;
    for (std::size_t n = 0; n < tr.result.size(); ++n) {
      const auto& f = tr.result[n].flags;
      py::array_t<int> a({f.size(), f.empty() ? std::size_t{0} : f[0].size()});
      for (std::size_t l = 0; l < f.size(); ++l)
        for (std::size_t t = 0; t < f[l].size(); ++t) a.mutable_at(l, t) = f[l][t];
      flags.append(a);
      identified.append(intOrNone(tr.identified_at[n]));
    }
    const it::IntentWindow& w = run.windows[tr.window];
    traces.append(py::dict("model"_a = it::intentModel(tr.intent), "vehicle"_a = w.vehicle,
                           "states"_a = toArray2d(it::windowOutputs(w)), "flags"_a = flags,
                           "identified_at"_a = identified));
  }
  return traces;
}

/// Per model and function (a_x, a_y, p_y): the raw training samples and one Abstraction per N.
py::dict abstractions(const it::IntentRun& run) {
  py::dict models;
  for (int i = 0; i < it::kIntents; ++i) {
    py::dict functions;
    for (const it::FunctionModel* f : run.functions[i].all()) {
      abstraction::CsvColumns columns;
      for (int k : f->state_of_input) columns.inputs.push_back(it::kStateNames[k]);
      columns.output = f->name;
      py::list per_n;
      for (std::size_t n = 0; n < f->pwa.size(); ++n) {
        abstraction::Abstraction built = f->data;
        built.pwa = f->pwa[n];
        built.soundness = f->soundness[n];
        per_n.append(PyAbstraction::fromBuild(built, columns, "intent " + std::string(it::intentModel(static_cast<it::Intent>(i)))));
      }
      const abstraction::SampleSet& raw = f->raw;
      functions[py::str(f->name)] = py::dict(
          "inputs"_a = columns.inputs, "abstractions"_a = per_n,
          "q"_a = toArray2d(raw.inputs().data(), raw.size(), static_cast<std::size_t>(raw.dim())),
          "p"_a = toArray(raw.outputs()), "eps_p"_a = toArray(raw.epsP()));
    }
    models[it::intentModel(static_cast<it::Intent>(i))] = functions;
  }
  return models;
}

py::dict intentRun(const py::dict& options, bool write_report, const py::object& progress) {
  const it::IntentOptions o = intentOptionsOf(options);
  InterruptibleCall call;
  it::IntentOptions with_progress = o;
  with_progress.progress = progressCallback(progress, call);
  it::ReportSummary summary;
  auto work = [&] {
    it::IntentRun run = it::runIntentPipeline(with_progress);
    if (write_report) summary = it::writeIntentReport(run);
    return run;
  };
  const it::IntentRun run = call.run(work);
  py::list models;
  for (const auto& per_n : run.models) models.append(std::vector<dd::InclusionModel>(per_n.begin(), per_n.end()));
  py::list stages;
  for (const it::StageTime& s : run.stages) stages.append(py::make_tuple(s.stage, s.seconds));
  return py::dict("table1"_a = tableOne(run), "table2"_a = tableTwo(run), "identification"_a = identification(run),
                  "online"_a = onlineTraces(run), "abstractions"_a = abstractions(run), "models"_a = models,
                  "regions"_a = run.options.regions, "dt"_a = run.dt, "data_source"_a = run.data_source,
                  "tracks"_a = run.tracks, "stages"_a = stages, "figures"_a = run.figures,
                  "figure_error"_a = run.figure_error, "report"_a = write_report ? py::object(py::str(summary.text)) : py::object(py::none()),
                  "sound"_a = write_report ? py::object(py::bool_(summary.sound)) : py::object(py::none()));
}

}  // namespace

void bindIntent(py::module_& m) {
  m.def("_intent_run", &intentRun, "options"_a, "write_report"_a, "progress"_a = py::none(),
        "the intent pipeline (discern.intent.run is the documented entry)");
}

}  // namespace discern::python
