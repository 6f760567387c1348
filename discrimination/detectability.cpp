#include "discrimination/detectability.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <mutex>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/stopwatch.hpp"
#include "discrimination/horizon_builder.hpp"
#include "discrimination/t_search.hpp"

namespace discern::discrimination {

namespace {

/// A file-name-safe version of a model name.
std::string stem(const std::string& name) {
  std::string s = name.empty() ? "model" : name;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '_';
  return s;
}

void checkPair(const InclusionModel& a, const InclusionModel& b) {
  if (a.outputDim() != b.outputDim())
    throw core::InputError("model " + b.name, 0, "outputs",
                           "has " + std::to_string(b.outputDim()) + " outputs, model " + a.name +
                               " has " + std::to_string(a.outputDim()));
}

void checkT(int T) {
  if (T < 1) throw core::InputError({}, 0, "T", "horizon must be at least 1");
}

/// Serializes the progress callback across worker threads.
class Progress {
 public:
  explicit Progress(const std::function<void(const std::string&)>& fn) : fn_(fn) {}
  void operator()(const std::string& line) {
    if (!fn_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    fn_(line);
  }

 private:
  const std::function<void(const std::string&)>& fn_;
  std::mutex mutex_;
};

std::string describe(const char* what, const std::string& names, const SolveRecord& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s %s T=%d %s%s rows=%d cols=%d bin=%d nodes=%lld %.3f s", what,
                names.c_str(), r.T, toString(r.answer), r.by_propagation ? " (propagation)" : "",
                r.rows, r.cols, r.binaries, static_cast<long long>(r.nodes),
                r.build_seconds + r.solve_seconds);
  return buf;
}

}  // namespace

const char* toString(Search s) { return s == Search::Bisect ? "bisect" : "linear"; }

Search parseSearch(const std::string& text) {
  if (text == "bisect") return Search::Bisect;
  if (text == "linear") return Search::Linear;
  throw core::InputError({}, 0, "search", "unknown search '" + text + "' (bisect|linear)");
}

std::string detectionTag(const InclusionModel& a, const InclusionModel& b, const HorizonOptions& opt) {
  if (!opt.export_tag.empty()) return stem(opt.export_tag);
  std::string tag = "N";
  tag += std::to_string(a.regions.size());
  if (a.regions.size() != b.regions.size()) (tag += '-') += std::to_string(b.regions.size());
  return tag;
}

std::string detectionStem(const InclusionModel& a, const InclusionModel& b, int T, const HorizonOptions& opt) {
  return "detect_" + stem(a.name) + "_" + stem(b.name) + "_" + detectionTag(a, b, opt) + "_T" + std::to_string(T);
}

core::Model buildDetectionMilp(const InclusionModel& a, const InclusionModel& b, int T,
                               const HorizonOptions& opt, SolveRecord* record) {
  checkPair(a, b);
  checkT(T);
  SolveRecord local;
  SolveRecord& rec = record ? *record : local;
  rec.T = T;
  const core::Stopwatch watch;
  const std::string name = detectionStem(a, b, T, opt);
  auto [ba, bb] = tightenPair(a, b, T, opt.tightening);
  if (ba.empty || bb.empty) {
    markPropagationInfeasible(rec);
    rec.build_seconds = watch.seconds();
    return infeasiblePlaceholder(name);
  }
  HorizonBuilder builder(opt, rec, name);
  const StateColumns xa = builder.addCopy(a, ba, "A");
  const StateColumns xb = builder.addCopy(b, bb, "B");
  builder.addCoupling(a, xa, b, xb);
  core::Model m = builder.finish();
  rec.build_seconds = watch.seconds();
  return m;
}

SolveRecord checkDistinguishable(const InclusionModel& a, const InclusionModel& b, int T,
                                 const HorizonOptions& opt) {
  const std::string name = detectionStem(a, b, T, opt);
  return buildAndSolve(
      [&](const HorizonOptions& o, SolveRecord& rec) { return buildDetectionMilp(a, b, T, o, &rec); },
      opt, name);
}

SolveRecord exportDetectionMilp(const InclusionModel& a, const InclusionModel& b, int T,
                                const HorizonOptions& opt) {
  if (opt.export_mps_dir.empty()) throw core::InputError({}, 0, "export_mps_dir", "no folder to export to");
  HorizonOptions o = opt;
  if (o.formulation == Formulation::Auto) o.formulation = Formulation::BigM;
  SolveRecord rec;
  rec.formulation = o.formulation;
  core::Model model = buildDetectionMilp(a, b, T, o, &rec);
  if (rec.by_propagation) {  // the MILP before propagation, which an outside solver can confirm
    o.tightening.enabled = false;
    SolveRecord scratch;
    model = buildDetectionMilp(a, b, T, o, &scratch);
  }
  rec.mps_file = exportMps(model, o.export_mps_dir, detectionStem(a, b, T, o) + "_" + toString(o.formulation));
  return rec;
}

core::Model buildBehaviourMilp(const InclusionModel& m, int T, const HorizonOptions& opt,
                               SolveRecord* record) {
  checkT(T);
  SolveRecord local;
  SolveRecord& rec = record ? *record : local;
  rec.T = T;
  const core::Stopwatch watch;
  const std::string name = "behaviour_" + stem(m.name) + "_T" + std::to_string(T);
  const HorizonBoxes boxes = tightenSingle(m, T, nullptr, opt.tightening);
  if (boxes.empty) {
    markPropagationInfeasible(rec);
    rec.build_seconds = watch.seconds();
    return infeasiblePlaceholder(name);
  }
  HorizonBuilder builder(opt, rec, name);
  builder.addCopy(m, boxes, "A");
  core::Model model = builder.finish();
  rec.build_seconds = watch.seconds();
  return model;
}

namespace {
SolveRecord checkBehaviour(const InclusionModel& m, int T, const HorizonOptions& opt) {
  const std::string name = "behaviour_" + stem(m.name) + "_T" + std::to_string(T);
  return buildAndSolve(
      [&](const HorizonOptions& o, SolveRecord& rec) { return buildBehaviourMilp(m, T, o, &rec); },
      opt, name);
}

PairResult detectionTimeWith(const InclusionModel& a, const InclusionModel& b,
                             const DetectOptions& opt, Progress& progress) {
  const core::Stopwatch watch;
  const std::string names = a.name + "/" + b.name;
  auto solve = [&](int T) {
    SolveRecord r = checkDistinguishable(a, b, T, opt.horizon);
    progress(describe("pair", names, r));
    return r;
  };
  TSearchResult s = searchSmallestInfeasible(solve, opt.t_max, opt.search);
  PairResult res;
  res.name_a = a.name;
  res.name_b = b.name;
  res.detected = s.found;
  res.T = s.found ? s.first_infeasible : 0;
  res.minimal = s.minimal;
  res.t_max = opt.t_max;
  res.tries = std::move(s.tries);
  res.seconds = watch.seconds();
  return res;
}
}  // namespace

PairResult detectionTime(const InclusionModel& a, const InclusionModel& b,
                         const DetectOptions& opt) {
  checkPair(a, b);
  checkT(opt.t_max);
  Progress progress(opt.progress);
  return detectionTimeWith(a, b, opt, progress);
}

std::vector<PairResult> detectPairs(const std::vector<InclusionModel>& models,
                                    const std::vector<std::pair<int, int>>& pairs,
                                    const DetectOptions& opt) {
  checkT(opt.t_max);
  const int count = static_cast<int>(models.size());
  for (const auto& [i, j] : pairs) {
    if (i < 0 || j < 0 || i >= count || j >= count || i == j)
      throw core::InputError({}, 0, "pair",
                             "bad pair " + std::to_string(i) + "," + std::to_string(j) +
                                 " for " + std::to_string(count) + " models");
    checkPair(models[i], models[j]);
  }
  std::vector<PairResult> results(pairs.size());
  Progress progress(opt.progress);
  core::parallelForEach(static_cast<int>(pairs.size()), opt.threads, [&](int k) {
    results[k] = detectionTimeWith(models[pairs[k].first], models[pairs[k].second], opt, progress);
    results[k].a = pairs[k].first;
    results[k].b = pairs[k].second;
  });
  return results;
}

std::vector<PairResult> detectAllPairs(const std::vector<InclusionModel>& models,
                                       const DetectOptions& opt) {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < static_cast<int>(models.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(models.size()); ++j) pairs.emplace_back(i, j);
  return detectPairs(models, pairs, opt);
}

TransitResult domainTransitTime(const InclusionModel& m, const DetectOptions& opt) {
  checkT(opt.t_max);
  const core::Stopwatch watch;
  Progress progress(opt.progress);
  auto solve = [&](int T) {
    SolveRecord r = checkBehaviour(m, T, opt.horizon);
    progress(describe("transit", m.name, r));
    return r;
  };
  // The smallest T without a behaviour, minus one.
  TSearchResult s = searchSmallestInfeasible(solve, opt.t_max, opt.search);
  TransitResult res;
  res.bounded = s.found;
  res.T = s.found ? s.first_infeasible - 1 : s.last_feasible;
  res.exact = s.found && s.minimal;
  res.tries = std::move(s.tries);
  res.seconds = watch.seconds();
  return res;
}

TransitResult shorterTransit(const TransitResult& ta, const TransitResult& tb) {
  // An unbounded one (no empty T up to t_max) counts as longer than any bounded one.
  const bool a_smaller = ta.bounded && (!tb.bounded || ta.T <= tb.T);
  TransitResult res = a_smaller ? ta : tb;
  if (!ta.bounded && !tb.bounded) res.T = std::min(ta.T, tb.T);
  return res;
}

bool vacuousDetection(const PairResult& p, const TransitResult& pair_transit) {
  return p.detected && pair_transit.bounded && p.T > pair_transit.T;
}

TransitResult pairTransitTime(const InclusionModel& a, const InclusionModel& b,
                              const DetectOptions& opt) {
  TransitResult ta = domainTransitTime(a, opt);
  TransitResult tb = domainTransitTime(b, opt);
  TransitResult res = shorterTransit(ta, tb);
  res.tries = ta.tries;
  res.tries.insert(res.tries.end(), tb.tries.begin(), tb.tries.end());
  res.seconds = ta.seconds + tb.seconds;
  return res;
}

}  // namespace discern::discrimination
