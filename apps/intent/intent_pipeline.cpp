#include "apps/intent/intent_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

#include <fmt/format.h>

#include "apps/intent/highd_reader.hpp"
#include "apps/intent/intent_tradeoff.hpp"
#include "core/error.hpp"
#include "core/stopwatch.hpp"
#include "discrimination/vehicle_model.hpp"

namespace discern::apps::intent {
namespace dd = discern::discrimination;
namespace {

/// Progress on stderr: "[intent] stage: what (elapsed 12.3 s)".
class Progress {
 public:
  explicit Progress(const IntentOptions& o) : fn_(o.progress) {}
  void operator()(const std::string& stage, const std::string& what) const {
    if (fn_) fn_(fmt::format("[intent {:7.1f} s] {}: {}", watch_.seconds(), stage, what));
  }

 private:
  std::function<void(const std::string&)> fn_;
  core::Stopwatch watch_;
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
  d.horizon.export_mps_dir = o.export_mps_dir;
  return d;
}

namespace {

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
  dd::DetectOptions dt = d;
  dt.threads = 1;
  for (std::size_t n = 0; n < o.regions.size(); ++n)
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const auto& m = run.models[n];
      run.pairs[p].transit.push_back(dd::pairTransitTime(m[pairs[p].first], m[pairs[p].second], dt));
      progress("transit", fmt::format("N={} pair {}&{}: {} steps{}", o.regions[n],
                                      intentModel(static_cast<Intent>(pairs[p].first)),
                                      intentModel(static_cast<Intent>(pairs[p].second)), run.pairs[p].transit.back().T,
                                      run.pairs[p].transit.back().bounded ? "" : " (not bounded within t_max)"));
    }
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
                                           r.t_max[i] < 0 ? "consistent" : "INVALIDATED", tr.seconds.back()));
      tr.result.push_back(std::move(r));
    }
    run.online.push_back(std::move(tr));
  }
}

int stepsOutside(const dd::InclusionModel& m, const IntentWindow& w) {
  int out = 0;
  for (const State& x : w.x) {
    const dd::Vector v = Eigen::Map<const dd::Vector>(x.data(), 4);
    bool in = false;
    for (const dd::StateRegion& r : m.regions)
      if (((r.S * v).array() <= r.beta.array() + 1e-9).all()) in = true;
    out += in ? 0 : 1;
  }
  return out;
}

void identification(IntentRun& run, const Progress& progress) {
  const IntentOptions& o = run.options;
  std::size_t done = 0, total = 0;
  for (int i = 0; i < kIntents; ++i) total += run.split.test[i].size();
  for (int i = 0; i < kIntents; ++i)
    for (const IntentWindow* w : run.split.test[i]) {
      Identification id;
      id.window = static_cast<std::size_t>(w - run.windows.data());
      id.intent = static_cast<Intent>(i);
      const dd::Matrix y = windowOutputs(*w);
      for (std::size_t n = 0; n < o.regions.size(); ++n) {
        const auto& m = run.models[n];
        const std::vector<int> valid =
            dd::findModels(std::vector<dd::InclusionModel>(m.begin(), m.end()), y, detectOptions(o).horizon);
        const bool own = std::find(valid.begin(), valid.end(), i) != valid.end();
        id.valid.push_back(valid);
        id.verdict.push_back(!own ? "wrong" : valid.size() == 1 ? "correct" : "ambiguous");
        id.steps_outside.push_back(stepsOutside(m[i], *w));
      }
      run.identification.push_back(std::move(id));
      ++done;
      if (done % 5 == 0 || done == total) progress("identification", fmt::format("{} / {} test trajectories", done, total));
    }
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
