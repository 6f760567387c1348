// discern.detect, discern.detect_all (Theorem 1, the smallest T of a pair) and
// discern.invalidate (Algorithm 4 with Theorem 2 over an output trajectory), as
// `discern detect` and `discern invalidate` run them.
#include <string>
#include <utility>
#include <vector>

#include <pybind11/stl.h>

#include "core/error.hpp"
#include "discrimination/detectability.hpp"
#include "discrimination/invalidation.hpp"
#include "python/bindings.hpp"
#include "python/inclusion_model_binding.hpp"
#include "python/interruptible_call.hpp"
#include "python/model_binding.hpp"
#include "python/numpy_arrays.hpp"
#include "python/solve_options.hpp"

namespace discern::python {

using namespace pybind11::literals;
namespace dd = discern::discrimination;

namespace {

py::dict recordDict(const dd::SolveRecord& r) {
  return py::dict("T"_a = r.T, "answer"_a = dd::toString(r.answer), "status"_a = std::string(core::toString(r.status)),
                  "by_propagation"_a = r.by_propagation, "rows"_a = r.rows, "columns"_a = r.cols,
                  "binaries"_a = r.binaries, "binaries_fixed"_a = r.binaries_fixed, "sos_sets"_a = r.sos_sets,
                  "nodes"_a = r.nodes, "build_seconds"_a = r.build_seconds, "solve_seconds"_a = r.solve_seconds,
                  "formulation"_a = dd::toString(r.formulation), "mps_file"_a = r.mps_file);
}

dd::HorizonOptions horizonOf(const std::string& formulation, const py::handle& time_limit) {
  dd::HorizonOptions h;
  h.formulation = dd::parseFormulation(formulation);
  h.time_limit = timeLimitOf(time_limit);
  return h;
}

void checkPair(const std::pair<int, int>& p, std::size_t models) {
  const int n = static_cast<int>(models);
  if (p.first < 0 || p.second < 0 || p.first >= n || p.second >= n || p.first == p.second)
    throw core::InputError({}, 0, "pair", "indices " + std::to_string(p.first) + "," + std::to_string(p.second) +
                                              " out of range for " + std::to_string(n) + " models");
}

/// The T search of `pair` (every pair when null), with the GIL released; Ctrl-C leaves at
/// the next MILP solved (KeyboardInterrupt, no result).
std::vector<dd::PairResult> searchPairs(const py::handle& models_arg, const std::pair<int, int>* pair,
                                        int t_max, const std::string& formulation,
                                        const std::string& search, const py::handle& time_limit, int threads,
                                        const py::handle& export_mps, const py::object& progress) {
  const std::vector<dd::InclusionModel> models = modelsArgument(models_arg);
  if (pair) checkPair(*pair, models.size());
  else if (models.size() < 2) throw core::InputError({}, 0, "models", "needs at least two models");
  if (t_max < 1) throw core::InputError({}, 0, "t_max", "expected a positive number");
  dd::DetectOptions opt;
  opt.horizon = horizonOf(formulation, time_limit);
  if (!export_mps.is_none()) opt.horizon.export_mps_dir = pathOf(export_mps);
  opt.search = dd::parseSearch(search);
  opt.t_max = t_max;
  opt.threads = threads;
  InterruptibleCall call;
  opt.progress = progressCallback(progress, call);
  auto work = [&] { return pair ? dd::detectPairs(models, {*pair}, opt) : dd::detectAllPairs(models, opt); };
  return call.run(work);
}

/// The outputs for model m, N x p: a 2-D array (the model's outputs in its order), or a mapping
/// from output names to columns (each model takes its own, as `discern invalidate` reads a CSV).
dd::Matrix outputsFor(const dd::InclusionModel& m, const py::handle& y) {
  if (py::hasattr(y, "keys") && py::hasattr(y, "__getitem__")) {
    std::vector<std::vector<double>> columns;
    for (const std::string& name : m.output_names) {
      if (!y.attr("__contains__")(name).cast<bool>())
        throw core::InputError({}, 0, name, "missing column (output of model " + m.name + ")");
      columns.push_back(toVector(y[py::str(name)], "y['" + name + "']"));
    }
    const std::size_t N = columns.empty() ? 0 : columns[0].size();
    dd::Matrix out(static_cast<Eigen::Index>(N), m.outputDim());
    for (int k = 0; k < m.outputDim(); ++k) {
      if (columns[k].size() != N) throw core::InputError({}, 0, "y", "columns of different lengths");
      for (std::size_t t = 0; t < N; ++t) out(static_cast<Eigen::Index>(t), k) = columns[k][t];
    }
    return out;
  }
  std::size_t rows = 0, cols = 0;
  const std::vector<double> v = toRowMajor(y, "y", m.outputDim() == 1, rows, cols);
  if (static_cast<int>(cols) != m.outputDim())
    throw core::InputError({}, 0, "y", "has " + std::to_string(cols) + " columns, model " + m.name + " has " +
                                           std::to_string(m.outputDim()) + " outputs");
  dd::Matrix out(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (std::size_t t = 0; t < rows; ++t)
    for (std::size_t k = 0; k < cols; ++k) out(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(k)) = v[t * cols + k];
  return out;
}

struct InvalidationResult {
  std::vector<std::string> names;
  py::object flags;  ///< models x steps, 1 consistent, 0 invalidated
  py::list t_max;    ///< per model: the first step with flag 0, or None
  std::vector<std::size_t> solves;
  std::vector<double> seconds;
  py::list records;  ///< per model: a list of the solve records
};

InvalidationResult invalidate(const py::handle& models_arg, const py::handle& y, int window, bool all_data,
                              const std::string& formulation, const py::handle& time_limit, int threads,
                              const py::object& progress) {
  const std::vector<dd::InclusionModel> models = modelsArgument(models_arg);
  if (window < 1) throw core::InputError({}, 0, "window", "expected a positive number");
  std::vector<dd::Matrix> outputs;
  for (const dd::InclusionModel& m : models) outputs.push_back(outputsFor(m, y));
  dd::OnlineOptions opt;
  opt.horizon = horizonOf(formulation, time_limit);
  opt.window = all_data ? dd::Window::AllData : dd::Window::Sliding;
  opt.T = window;
  opt.threads = threads;
  InterruptibleCall call;
  opt.progress = progressCallback(progress, call);
  // One model at a time, each with its own outputs (as `discern invalidate`).
  auto work = [&] {
    std::vector<dd::OnlineResult> results;
    for (std::size_t l = 0; l < models.size(); ++l) results.push_back(dd::runOnline({models[l]}, outputs[l], opt));
    return results;
  };
  const std::vector<dd::OnlineResult> results = call.run(work);
  InvalidationResult out;
  const std::size_t N = outputs.empty() ? 0 : static_cast<std::size_t>(outputs[0].rows());
  py::array_t<int> flags({models.size(), N});
  for (std::size_t l = 0; l < models.size(); ++l) {
    const dd::OnlineResult& r = results[l];
    out.names.push_back(models[l].name);
    for (std::size_t t = 0; t < N; ++t) flags.mutable_at(l, t) = t < r.flags[0].size() ? r.flags[0][t] : 1;
    out.t_max.append(r.t_max[0] < 0 ? py::object(py::none()) : py::object(py::int_(r.t_max[0])));
    double seconds = 0.0;
    py::list records;
    for (const dd::SolveRecord& rec : r.records[0]) {
      seconds += rec.build_seconds + rec.solve_seconds;
      records.append(recordDict(rec));
    }
    out.solves.push_back(r.records[0].size());
    out.seconds.push_back(seconds);
    out.records.append(records);
  }
  out.flags = flags;
  return out;
}

}  // namespace

void bindDiscrimination(py::module_& m) {
  py::class_<dd::PairResult>(m, "DetectResult", R"doc(
The T search of one pair (Theorem 1): T is the smallest T proven T-distinguishable (None if
none up to t_max); minimal is False when an unknown answer (a limit) left a gap below T; tries
lists every T solved, in the order tried.)doc")
      .def_readonly("a", &dd::PairResult::a)
      .def_readonly("b", &dd::PairResult::b)
      .def_readonly("name_a", &dd::PairResult::name_a)
      .def_readonly("name_b", &dd::PairResult::name_b)
      .def_readonly("detected", &dd::PairResult::detected)
      .def_property_readonly("T", [](const dd::PairResult& p) -> py::object {
        if (!p.detected) return py::none();
        return py::int_(p.T);
      })
      .def_readonly("minimal", &dd::PairResult::minimal)
      .def_readonly("t_max", &dd::PairResult::t_max)
      .def_readonly("seconds", &dd::PairResult::seconds)
      .def_property_readonly("tries", [](const dd::PairResult& p) {
        py::list out;
        for (const dd::SolveRecord& r : p.tries) out.append(recordDict(r));
        return out;
      }, "per T tried: T, answer (feasible, infeasible, unknown), status, by_propagation, rows, "
         "columns, binaries, binaries_fixed, sos_sets, nodes, build_seconds, solve_seconds, ...")
      .def("__repr__", [](const dd::PairResult& p) {
        return "<discern.DetectResult " + p.name_a + " / " + p.name_b + ": " +
               (p.detected ? "T = " + std::to_string(p.T) + (p.minimal ? "" : " (upper bound)")
                           : "not distinguishable up to T_max = " + std::to_string(p.t_max)) + ">";
      });

  py::class_<InvalidationResult>(m, "InvalidationResult", R"doc(
Algorithm 4 over a trajectory: flags[l, t] is 1 when model l is consistent with the window
ending at step t, 0 when it is invalidated (proven); t_max[l] is the first step with flag 0
(None: never invalidated).)doc")
      .def_readonly("names", &InvalidationResult::names)
      .def_readonly("flags", &InvalidationResult::flags)
      .def_readonly("t_max", &InvalidationResult::t_max)
      .def_readonly("solves", &InvalidationResult::solves)
      .def_readonly("seconds", &InvalidationResult::seconds)
      .def_readonly("records", &InvalidationResult::records);

  const char* detect_doc = R"doc(
The smallest T for which models[i] and models[j] are T-distinguishable (Theorem 1): doubling then
bisection (search="bisect") or T = 1, 2, ... (search="linear"). models: a list of
InclusionModel or a model file. formulation: "auto", "sos1", "bigm" or "hull"; time_limit:
seconds per MILP (a hit makes that answer unknown); export_mps: a folder for every MILP as MPS;
progress: a callable receiving a line per MILP solved. The GIL is released; Ctrl-C stops after
the MILP being solved and raises KeyboardInterrupt.)doc";
  m.def("detect", [](const py::handle& models, const py::handle& pair, int t_max, const std::string& formulation,
                     const std::string& search, const py::handle& time_limit, int threads,
                     const py::handle& export_mps, const py::object& progress) {
    const auto p = pair.cast<std::pair<int, int>>();
    return searchPairs(models, &p, t_max, formulation, search, time_limit, threads, export_mps, progress).at(0);
  }, "models"_a, "pair"_a = py::make_tuple(0, 1), "t_max"_a = 256, "formulation"_a = "auto", "search"_a = "bisect",
     "time_limit"_a = py::none(), "threads"_a = 0, "export_mps"_a = py::none(), "progress"_a = py::none(), detect_doc);
  m.def("detect_all", [](const py::handle& models, int t_max, const std::string& formulation, const std::string& search,
                         const py::handle& time_limit, int threads, const py::handle& export_mps,
                         const py::object& progress) {
    return searchPairs(models, nullptr, t_max, formulation, search, time_limit, threads, export_mps, progress);
  }, "models"_a, "t_max"_a = 256, "formulation"_a = "auto", "search"_a = "bisect", "time_limit"_a = py::none(),
     "threads"_a = 0, "export_mps"_a = py::none(), "progress"_a = py::none(),
     "detect() for every pair i < j, in the order (0,1), (0,2), ..., (1,2), ...; pairs run in parallel (threads)");
  m.def("invalidate", &invalidate, "models"_a, "y"_a, "window"_a = 10, "all_data"_a = false,
        "formulation"_a = "auto", "time_limit"_a = py::none(), "threads"_a = 0, "progress"_a = py::none(), R"doc(
Algorithm 4 online over outputs y (Theorem 2): at every step each model gets the flag of the
window of the last `window` steps (all_data=True: every step so far). y: an N x p array (NaN:
not measured), or a mapping from output names to columns (each model takes its own outputs, as
`discern invalidate` reads a CSV). Returns an InvalidationResult.)doc");
}

}  // namespace discern::python
