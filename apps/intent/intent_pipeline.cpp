#include "apps/intent/intent_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <utility>

#include <fmt/format.h>

#include "apps/exported_answers.hpp"
#include "apps/intent/highd_reader.hpp"
#include "apps/intent/intent_tradeoff.hpp"
#include "core/error.hpp"
#include "core/stopwatch.hpp"
#include "discrimination/vehicle_model.hpp"

namespace discern::apps::intent {
namespace dd = discern::discrimination;
namespace {

/// Progress on stderr: "[intent 12.3 s] stage: what".
class Progress {
 public:
  explicit Progress(const IntentOptions& o) : fn_(o.progress) {}
  void operator()(const std::string& stage, const std::string& what) const {
    if (fn_) fn_(fmt::format("[intent {:7.1f} s] {}: {}", watch_.seconds(), stage, what));
  }
  /// The same, at most one line per `period` seconds (for work that reports every MILP).
  void throttled(double period, const std::string& stage, const std::string& what) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    const double now = watch_.seconds();
    if (now - last_ < period) return;
    last_ = now;
    (*this)(stage, what);
  }
  bool enabled() const { return static_cast<bool>(fn_); }

 private:
  std::function<void(const std::string&)> fn_;
  core::Stopwatch watch_;
  mutable std::mutex mutex_;
  mutable double last_ = -1e300;
};

/// Adds the seconds of a stage to run.stages when the scope ends.
class StageTimer {
 public:
  StageTimer(IntentRun& run, std::string name) : run_(run), name_(std::move(name)) {}
  ~StageTimer() { run_.stages.push_back({name_, watch_.seconds()}); }

 private:
  IntentRun& run_;
  std::string name_;
  core::Stopwatch watch_;
};

void loadData(IntentRun& run, const Progress& progress) {
  const IntentOptions& o = run.options;
  std::vector<std::string> paths = o.data;
  if (paths.empty()) {
    const std::string dir = (std::filesystem::path(o.out) / "data").string();
    HighwayOptions h = o.highway;
    h.seed = o.seed;
    writeHighway(dir, h);
    run.data_source = fmt::format("built-in synthetic highway (seed {}, {} vehicles x {} recording(s)), written to {}",
                                  o.seed, h.vehicles, h.recordings, dir);
    paths = {dir};
    progress("data", "generated " + dir);
  } else {
    for (const std::string& p : paths) run.data_source += (run.data_source.empty() ? "" : ", ") + p;
  }
  const HighdData data = readHighd(paths);
  run.tracks = data.tracks.size();
  progress("data", fmt::format("{} recording(s), {} tracks read", data.recordings.size(), data.tracks.size()));
  WindowOptions wo = o.windows;
  wo.seed = o.seed;
  run.windows = extractWindows(data.tracks, wo);
  if (run.windows.empty()) throw core::InputError("intent: no lane-change or lane-keeping window in the data");
  run.dt = run.windows.front().dt;
  SplitOptions so = o.split;
  so.seed = o.seed;
  run.split = splitByVehicle(run.windows, so);
  for (int i = 0; i < kIntents; ++i) {
    if (run.split.train[i].empty() || run.split.test[i].empty())
      throw core::InputError(fmt::format("intent: the data hold {} training and {} test windows of intent '{}'; "
                                         "every intent needs both",
                                         run.split.train[i].size(), run.split.test[i].size(),
                                         intentName(static_cast<Intent>(i))));
    progress("windows", fmt::format("{}: {} train, {} test", intentName(static_cast<Intent>(i)),
                                    run.split.train[i].size(), run.split.test[i].size()));
  }
}

void buildAbstractions(IntentRun& run, const Progress& progress) {
  const IntentOptions& o = run.options;
  for (int i = 0; i < kIntents; ++i) {
    run.samples[i] = buildSamples(run.split.train[i], o.noise);
    const IntentSamples& s = run.samples[i];
    const std::vector<double> nx(s.q_noise_x.begin(), s.q_noise_x.end()), nc(s.q_noise_c.begin(), s.q_noise_c.end());
    IntentFunctions& f = run.functions[i];
    f.a_x = buildFunctionData("a_x", kFxInputs, s.fx, nx, o.abstraction);
    f.a_y = buildFunctionData("a_y", kFxInputs, s.fy, nx, o.abstraction);
    f.p_y = buildFunctionData("p_y", kFcInputs, s.fc, nc, o.abstraction);
    if (o.compare_paper) {
      IntentFunctions& pf = run.paper_functions[i];
      pf = f;
      for (FunctionModel* g : pf.all()) {
        for (int n : o.regions) addPwa(*g, n, o.abstraction, true);
        if (g == &pf.p_y) widenBands(*g, o.noise.py_relation);
      }
    }
    for (int n : o.regions) {
      addPwaJoint(f.a_x, f.a_y, n, o.abstraction);
      addPwa(f.p_y, n, o.abstraction);
    }
    widenBands(f.p_y, o.noise.py_relation);
    for (FunctionModel* g : f.all()) {
      progress("abstraction", fmt::format("{} {}: {} -> {} points, L = {:.4g}, band at N={} {:.3g}, soundness {:.2g}",
                                          intentName(static_cast<Intent>(i)), g->name, g->raw.size(),
                                          g->data.merged_points, g->data.lipschitz, o.regions.back(), g->band_mean.back(),
                                          g->soundness.back().max_violation));
    }
  }
}

/// W and V of an intent's model (see IntentOptions::w_pos).
void noiseBoxes(IntentRun& run) {
  const IntentOptions& o = run.options;
  for (int i = 0; i < kIntents; ++i) {
    double a_max = 0.0;
    for (const FunctionModel* f : {&run.functions[i].a_x, &run.functions[i].a_y}) {
      const abstraction::SampleSet& raw = f->raw;
      for (std::size_t j = 0; j < raw.size(); ++j) a_max = std::max(a_max, std::fabs(raw.p(j)) + raw.epsP(j));
    }
    const double w_pos = o.w_pos >= 0 ? o.w_pos : 0.5 * o.w_pos_factor * a_max * run.dt * run.dt;
    run.W[i].lo = dd::Vector(4);
    run.W[i].hi = dd::Vector(4);
    run.W[i].hi << w_pos, o.w_vel + o.noise.a_relation * run.dt, w_pos, o.w_vel + o.noise.a_relation * run.dt;
    run.W[i].lo = -run.W[i].hi;
    run.V[i].hi = dd::Vector(4);
    run.V[i].hi << o.noise.pos, o.noise.vel, o.noise.pos, o.noise.vel;
    run.V[i].lo = -run.V[i].hi;
  }
}

}  // namespace

dd::DetectOptions detectOptions(const IntentOptions& o) {
  dd::DetectOptions d;
  d.t_max = o.t_max;
  d.threads = o.threads;
  d.horizon.formulation = o.formulation;
  d.horizon.time_limit = o.milp_time_limit;
  return d;
}

namespace {

/// --export-mps: the detection MILPs at T and T - 1 of every pair and N (T infeasible, T - 1
/// feasible when T is minimal), in the big-M form (which every MPS reader takes) and, when the
/// searches use it, the SOS-1 form, and answers.csv with discern's answers, for outside solvers.
void exportDetection(IntentRun& run, const std::vector<std::pair<int, int>>& pairs) {
  const IntentOptions& o = run.options;
  std::vector<ExportedAnswer> rows;
  std::vector<dd::Formulation> forms{dd::Formulation::BigM};
  if (o.formulation != dd::Formulation::BigM) forms.push_back(o.formulation);
  for (std::size_t n = 0; n < o.regions.size(); ++n)
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const dd::PairResult& d = run.pairs[p].detect[n];
      if (!d.detected) continue;
      dd::HorizonOptions h = detectOptions(o).horizon;
      h.export_mps_dir = o.export_mps_dir;
      h.export_tag = fmt::format("N{}", o.regions[n]);
      const auto& m = run.models[n];
      for (const dd::Formulation form : forms)
        for (int T : {d.T - 1, d.T}) {
          if (T < 1) continue;
          h.formulation = form;
          dd::SolveRecord rec = dd::exportDetectionMilp(m[pairs[p].first], m[pairs[p].second], T, h);
          rec.answer = dd::Feasibility::Unknown;  // discern's answer at T from the search, if tried
          for (const dd::SolveRecord& tried : d.tries)
            if (tried.T == T && tried.answer != dd::Feasibility::Unknown) rec.answer = tried.answer;
          if (T == d.T - 1 && d.minimal) rec.answer = dd::Feasibility::Feasible;
          run.exported.push_back(rec.mps_file);
          rows.push_back({rec, m[pairs[p].first].name + "/" + m[pairs[p].second].name, h.export_tag});
        }
    }
  writeExportedAnswers(o.export_mps_dir, rows);
}

/// The domain transit time of each model (detectability.hpp), once per model and N, and of each
/// pair the shorter of its two (Table I). Table I needs it to tell whether T is vacuous, that is
/// T > transit: a search up to the largest T of the model's pairs decides that, so it stops there
/// (a transit not bounded within it prints as ">= T") instead of searching up to --t-max with
/// MILPs over ever longer horizons. A model none of whose pairs is detected is searched up to
/// --t-max.
void transitTimes(IntentRun& run, const std::vector<std::pair<int, int>>& pairs, const dd::DetectOptions& d,
                  const Progress& progress) {
  const IntentOptions& o = run.options;
  dd::DetectOptions dt = d;
  dt.threads = 1;
  for (std::size_t n = 0; n < o.regions.size(); ++n) {
    const auto& m = run.models[n];
    std::array<dd::TransitResult, kIntents> own;
    for (int i = 0; i < kIntents; ++i) {
      int t_max = 0;
      for (std::size_t p = 0; p < pairs.size(); ++p) {
        const dd::PairResult& r = run.pairs[p].detect[n];
        if ((pairs[p].first == i || pairs[p].second == i) && r.detected) t_max = std::max(t_max, r.T);
      }
      dt.t_max = t_max > 0 ? t_max : o.t_max;
      // Each transit search solves one MILP per T tried: a line every progress_seconds.
      if (progress.enabled())
        dt.progress = [&, n](const std::string& line) {
          progress.throttled(o.progress_seconds, "transit", fmt::format("N={} {}", o.regions[n], line));
        };
      own[i] = dd::domainTransitTime(m[i], dt);
      progress("transit", fmt::format("N={} model {}: {}{} steps", o.regions[n], intentModel(static_cast<Intent>(i)),
                                      own[i].bounded ? "" : ">= ", own[i].T));
    }
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const dd::TransitResult& ta = own[pairs[p].first];
      const dd::TransitResult& tb = own[pairs[p].second];
      dd::TransitResult t = dd::shorterTransit(ta, tb);
      t.tries = ta.tries;
      t.tries.insert(t.tries.end(), tb.tries.begin(), tb.tries.end());
      t.seconds = ta.seconds + tb.seconds;
      run.pairs[p].transit.push_back(std::move(t));
    }
  }
}

void detection(IntentRun& run, const Progress& progress) {
  const IntentOptions& o = run.options;
  const std::vector<std::pair<int, int>> pairs = {{0, 1}, {1, 2}, {0, 2}};  // Table I order
  run.pairs.clear();
  for (auto [a, b] : pairs) run.pairs.push_back({a, b, {}, {}, {}, {}});
  dd::DetectOptions d = detectOptions(o);
  for (std::size_t n = 0; n < o.regions.size(); ++n) {
    const auto& m = run.models[n];
    const std::vector<dd::InclusionModel> list(m.begin(), m.end());
    const std::vector<dd::PairResult> res = dd::detectPairs(list, pairs, d);
    if (o.compare_paper) {
      const auto& pm = run.paper_models[n];
      const std::vector<dd::PairResult> pres = dd::detectPairs({pm.begin(), pm.end()}, pairs, d);
      for (std::size_t p = 0; p < pairs.size(); ++p) run.pairs[p].paper_detect.push_back(pres[p]);
    }
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      run.pairs[p].detect.push_back(res[p]);
      run.pairs[p].witness.push_back(res[p].detected ? dd::explainDetection(m[pairs[p].first], m[pairs[p].second],
                                                                            res[p].T, d.horizon)
                                                     : dd::WitnessAnalysis{});
      progress("detectability", fmt::format("N={} pair {}&{}: T = {} ({}), {:.2f} s", o.regions[n],
                                            intentModel(static_cast<Intent>(pairs[p].first)),
                                            intentModel(static_cast<Intent>(pairs[p].second)),
                                            res[p].detected ? std::to_string(res[p].T) : "none",
                                            res[p].minimal ? "minimal" : "not proven minimal", res[p].seconds));
    }
  }
  if (!o.export_mps_dir.empty()) exportDetection(run, pairs);
  transitTimes(run, pairs, d, progress);
}

void invalidation(IntentRun& run, const Progress& progress) {
  const IntentOptions& o = run.options;
  for (int i = 0; i < kIntents; ++i) {
    OnlineTrace tr;
    tr.intent = static_cast<Intent>(i);
    const IntentWindow* w = run.split.test[i].front();
    tr.window = static_cast<std::size_t>(w - run.windows.data());
    const dd::Matrix y = windowOutputs(*w);
    for (std::size_t n = 0; n < o.regions.size(); ++n) {
      const auto& m = run.models[n];
      dd::OnlineOptions on;
      on.window = o.online_window;
      on.T = static_cast<int>(w->x.size());
      on.threads = o.threads;
      on.horizon = detectOptions(o).horizon;
      const core::Stopwatch watch;
      dd::OnlineResult r = dd::runOnline(std::vector<dd::InclusionModel>(m.begin(), m.end()), y, on);
      tr.seconds.push_back(watch.seconds());
      int at = 0;
      for (int l = 0; l < kIntents; ++l)
        if (l != i) at = r.t_max[l] < 0 || at < 0 ? -1 : std::max(at, r.t_max[l]);
      tr.identified_at.push_back(at);
      progress("invalidation", fmt::format("N={} test trajectory of model {}: t_max = {}, own model {}, {:.2f} s",
                                           o.regions[n], intentModel(tr.intent), at,
                                           r.t_max[i] < 0 ? "consistent"
                                                          : fmt::format("invalidated ({})", dd::toString(r.reason[i])),
                                           tr.seconds.back()));
      tr.result.push_back(std::move(r));
    }
    run.online.push_back(std::move(tr));
  }
}

/// The verdict of a held-out trajectory of intent `own` (Identification).
std::string verdictOf(const std::vector<dd::Judgement>& judged, int own) {
  switch (judged[static_cast<std::size_t>(own)].verdict) {
    case dd::Verdict::Consistent: break;
    case dd::Verdict::OutsideDomain: return "outside";
    case dd::Verdict::InconsistentDynamics: return "wrong";
  }
  int left = 0;
  for (const dd::Judgement& j : judged) left += j.verdict == dd::Verdict::Consistent ? 1 : 0;
  return left == 1 ? "correct" : "ambiguous";
}

Identification identify(const IntentRun& run, const IntentWindow& w, int i) {
  const IntentOptions& o = run.options;
  Identification id;
  id.window = static_cast<std::size_t>(&w - run.windows.data());
  id.intent = static_cast<Intent>(i);
  const dd::Matrix y = windowOutputs(w);
  const dd::HorizonOptions h = detectOptions(o).horizon;
  for (std::size_t n = 0; n < o.regions.size(); ++n) {
    const auto& m = run.models[n];
    const std::vector<dd::Judgement> judged =
        dd::judgeModels(std::vector<dd::InclusionModel>(m.begin(), m.end()), y, h, dd::DomainCheckOptions{});
    std::vector<int> valid;
    std::array<dd::Verdict, kIntents> reasons{};
    std::array<int, kIntents> inside{}, edge{}, outside{};
    int covering = 0;
    for (int l = 0; l < kIntents; ++l) {
      const dd::Judgement& j = judged[static_cast<std::size_t>(l)];
      if (j.verdict == dd::Verdict::Consistent) valid.push_back(l);
      reasons[l] = j.verdict;
      inside[l] = j.inside, edge[l] = j.edge, outside[l] = j.outside;
      covering += j.inside == static_cast<int>(y.rows()) ? 1 : 0;
    }
    id.verdict.push_back(verdictOf(judged, i));
    id.failure_step.push_back(id.verdict.back() == "wrong" ? dd::firstInvalidatingStep(m[i], y, h) : -1);
    id.valid.push_back(std::move(valid));
    id.reasons.push_back(reasons);
    id.inside.push_back(inside);
    id.edge.push_back(edge);
    id.outside.push_back(outside);
    id.covering.push_back(covering);
  }
  return id;
}

/// Per N and model: the held-out steps inside its domain (its own intent's, and all).
void coverage(IntentRun& run) {
  const std::size_t N = run.options.regions.size();
  run.coverage.assign(N, {});
  for (const Identification& id : run.identification) {
    const long steps = static_cast<long>(run.windows[id.window].x.size());
    for (std::size_t n = 0; n < N; ++n)
      for (int l = 0; l < kIntents; ++l) {
        Coverage& c = run.coverage[n][l];
        c.all_steps += steps;
        c.all_inside += id.inside[n][l];
        if (static_cast<int>(id.intent) != l) continue;
        c.own_steps += steps;
        c.own_inside += id.inside[n][l];
        c.own_edge += id.edge[n][l];
        c.own_outside += id.outside[n][l];
      }
  }
}

void identification(IntentRun& run, const Progress& progress) {
  std::size_t done = 0, total = 0;
  for (int i = 0; i < kIntents; ++i) total += run.split.test[i].size();
  for (int i = 0; i < kIntents; ++i)
    for (const IntentWindow* w : run.split.test[i]) {
      run.identification.push_back(identify(run, *w, i));
      ++done;
      if (done % 5 == 0 || done == total) progress("identification", fmt::format("{} / {} test trajectories", done, total));
    }
  coverage(run);
}

}  // namespace

dd::Matrix windowOutputs(const IntentWindow& w) {
  dd::Matrix y(static_cast<Eigen::Index>(w.x.size()), 4);
  for (std::size_t t = 0; t < w.x.size(); ++t)
    for (int k = 0; k < 4; ++k) y(static_cast<Eigen::Index>(t), k) = w.x[t][k];
  return y;
}

dd::InclusionModel buildIntentModel(const IntentRun& run, int i, std::size_t n, bool paper) {
  return buildIntentModel(paper ? run.paper_functions[i] : run.functions[i], i, n, run.dt, run.W[i], run.V[i]);
}

dd::InclusionModel buildIntentModel(const IntentFunctions& f, int i, std::size_t n, double dt, const dd::Box& W,
                                    const dd::Box& V) {
  dd::VehicleModelSpec spec;
  spec.name = intentName(static_cast<Intent>(i));
  spec.dt = dt;
  spec.fx = &f.a_x.pwa[n];
  spec.fy = &f.a_y.pwa[n];
  spec.fc = &f.p_y.pwa[n];
  spec.fx_inputs = kFxInputs;
  spec.fy_inputs = kFxInputs;
  spec.fc_inputs = kFcInputs;
  spec.W = W;
  spec.V = V;
  return dd::buildVehicleModel(spec);
}

IntentRun runIntentPipeline(const IntentOptions& options) {
  IntentRun run;
  run.options = options;
  if (options.regions.empty()) throw core::InputError("intent: --regions needs at least one number");
  for (int n : options.regions)
    if (n < 1) throw core::InputError("intent: every number of regions must be >= 1");
  const Progress progress(options);
  {
    StageTimer t{run, "data, windows, split"};
    loadData(run, progress);
  }
  {
    StageTimer t{run, "abstraction (Alg. 1, eq. 3, Prop. 1, Alg. 2/3, check)"};
    buildAbstractions(run, progress);
  }
  {
    StageTimer t{run, "inclusion models (18)-(21)"};
    noiseBoxes(run);
    for (std::size_t n = 0; n < options.regions.size(); ++n) {
      std::array<dd::InclusionModel, kIntents> m;
      for (int i = 0; i < kIntents; ++i) m[i] = buildIntentModel(run, i, n);
      run.models.push_back(std::move(m));
      if (!options.compare_paper) continue;
      for (int i = 0; i < kIntents; ++i) m[i] = buildIntentModel(run, i, n, true);
      run.paper_models.push_back(std::move(m));
    }
    progress("models", fmt::format("{} x {} inclusion models", options.regions.size(), kIntents));
  }
  {
    StageTimer t{run, "T-detectability and transit times (Table I)"};
    detection(run, progress);
  }
  {
    StageTimer t{run, "invalidation over time (Table II)"};
    invalidation(run, progress);
  }
  {
    StageTimer t{run, "identification of the held-out trajectories"};
    identification(run, progress);
  }
  if (!options.tradeoff.empty()) {
    StageTimer t{run, "trade-off over region budgets"};
    run.tradeoff = runTradeoff(run, options.tradeoff, [&](const std::string& line) { progress("tradeoff", line); });
    run.tradeoff_pick = pickBudget(run.tradeoff);
  }
  return run;
}

}  // namespace discern::apps::intent
