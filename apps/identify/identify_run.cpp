#include "apps/identify/identify_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/identify/atomic_file.hpp"
#include "apps/intent/highd_reader.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/stopwatch.hpp"

namespace discern::apps::identify {
namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::string> verdictChangeRows(const intent::VehicleTrack& track, const std::vector<StepVerdict>& steps) {
  std::vector<std::string> rows;
  std::string last_set;
  Label last_label = Label::Ambiguous;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const StepVerdict& s = steps[k];
    std::string set = s.consistentList();
    if (k == 0 || s.label != last_label || set != last_set)
      rows.push_back(fmt::format("{},{},{},{},{}", track.recording, track.id, s.frame, set, labelName(s.label)));
    last_label = s.label;
    last_set = std::move(set);
  }
  return rows;
}

IdentifyResult identifyHighd(const IntentModelSet& set, const IdentifyRunOptions& options) {
  intent::HighdData data = intent::readHighd(options.data);
  IdentifyResult r;
  r.set = &set;
  r.tracks = std::move(data.tracks);
  r.results.resize(r.tracks.size());
  r.threads = core::resolveThreads(options.threads);
  r.ranks = options.mpi ? options.mpi->size() : 1;
  r.window = options.identify.window > 0 ? options.identify.window : set.windowSteps();
  for (const intent::VehicleTrack& t : r.tracks) {
    intent::frameStep(set.dt, t.frame_rate);  // InputError before any work if dt does not fit
    r.vehicle_frames += static_cast<long>(t.size());
  }
  const core::Stopwatch watch;
  auto identifyOne = [&](std::size_t k) {
    TrackResult out;
    out.steps = identifyTrack(set, options.identify, r.tracks[k]);
    out.events = laneEvents(r.tracks[k], out.steps, set);
    return out;
  };
  if (!options.mpi) {
    // Chunks of one track: a shared counter is the work queue (tracks differ in length).
    core::parallelFor(r.tracks.size(), r.threads, 1, [&](std::size_t begin, std::size_t end, int) {
      for (std::size_t k = begin; k < end; ++k) r.results[k] = identifyOne(k);
    });
  } else {
    std::vector<std::vector<double>> packed;
    runTrackQueue(*options.mpi, r.tracks.size(), r.threads,
                  [&](std::size_t k) { return packTrackResult(identifyOne(k)); }, packed);
    if (options.mpi->rank() != 0) {
      r.results.clear();
      return r;
    }
    for (std::size_t k = 0; k < packed.size(); ++k) r.results[k] = unpackTrackResult(packed[k]);
  }
  r.seconds = watch.seconds();
  for (const TrackResult& t : r.results) r.vehicle_steps += static_cast<long>(t.steps.size());
  if (options.progress)
    options.progress(fmt::format("identified {} tracks, {} vehicle-steps in {:.2f} s ({} threads)", r.tracks.size(),
                                 r.vehicle_steps, r.seconds, r.threads));
  return r;
}

std::vector<double> packTrackResult(const TrackResult& r) {
  std::vector<double> p{static_cast<double>(r.steps.size())};
  for (const StepVerdict& s : r.steps) {
    p.insert(p.end(), {static_cast<double>(s.frame), static_cast<double>(s.step), static_cast<double>(s.label)});
    for (discrimination::Verdict v : s.verdicts) p.push_back(static_cast<double>(v));
  }
  p.push_back(static_cast<double>(r.events.size()));
  for (const LaneEvent& e : r.events) {
    const auto outcome = std::find(kOutcomes.begin(), kOutcomes.end(), e.outcome) - kOutcomes.begin();
    p.insert(p.end(), {static_cast<double>(e.recording), static_cast<double>(e.vehicle), static_cast<double>(e.intent),
                       static_cast<double>(e.crossing_frame), static_cast<double>(e.first_frame),
                       static_cast<double>(e.last_frame), static_cast<double>(e.steps),
                       static_cast<double>(e.decided_frame), static_cast<double>(e.decided),
                       static_cast<double>(outcome), e.lead_seconds, static_cast<double>(e.own_dynamics)});
  }
  return p;
}

TrackResult unpackTrackResult(const std::vector<double>& p) {
  TrackResult r;
  std::size_t at = 0;
  auto next = [&] { return static_cast<int>(p.at(at++)); };
  r.steps.resize(static_cast<std::size_t>(next()));
  for (StepVerdict& s : r.steps) {
    s.frame = next();
    s.step = next();
    s.label = static_cast<Label>(next());
    for (discrimination::Verdict& v : s.verdicts) v = static_cast<discrimination::Verdict>(next());
  }
  r.events.resize(static_cast<std::size_t>(next()));
  for (LaneEvent& e : r.events) {
    e.recording = next();
    e.vehicle = next();
    e.intent = static_cast<intent::Intent>(next());
    e.crossing_frame = next();
    e.first_frame = next();
    e.last_frame = next();
    e.steps = next();
    e.decided_frame = next();
    e.decided = static_cast<Label>(next());
    e.outcome = kOutcomes.at(static_cast<std::size_t>(next()));
    e.lead_seconds = p.at(at++);
    e.own_dynamics = next();
  }
  return r;
}

long IdentifySummary::wrong() const {
  long w = 0;
  for (const auto& c : counts) w += c[3];
  return w;
}

double quantile(const std::vector<double>& v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = p * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

IdentifySummary summarize(const IdentifyResult& result) {
  IdentifySummary s;
  for (const TrackResult& t : result.results)
    for (const LaneEvent& e : t.events) {
      const auto k = std::find(kOutcomes.begin(), kOutcomes.end(), e.outcome) - kOutcomes.begin();
      ++s.counts[static_cast<int>(e.intent)][static_cast<std::size_t>(k)];
      s.own_dynamics_steps += e.own_dynamics;
      if (e.intent == intent::Intent::Keep) continue;
      ++s.lane_changes;
      if (e.outcome == "correct") {
        ++s.lane_changes_correct;
        s.lead_seconds.push_back(e.lead_seconds);
      }
    }
  std::sort(s.lead_seconds.begin(), s.lead_seconds.end());
  return s;
}

namespace {

std::string vehicleRow(const LaneEvent& e) {
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}", e.recording, e.vehicle, intent::intentName(e.intent),
                     e.crossing_frame >= 0 ? std::to_string(e.crossing_frame) : "", e.first_frame, e.last_frame,
                     e.steps, e.decided_frame >= 0 ? std::to_string(e.decided_frame) : "",
                     e.decided_frame >= 0 ? labelName(e.decided) : "", e.outcome,
                     e.outcome == "correct" && e.crossing_frame >= 0 ? fmt::format("{:.2f}", e.lead_seconds) : "",
                     e.own_dynamics);
}

json number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json summaryJson(const IdentifyResult& r, const IdentifySummary& s) {
  json outcomes = json::object();
  for (int i = 0; i < intent::kIntents; ++i) {
    json c = json::object();
    for (std::size_t k = 0; k < kOutcomes.size(); ++k) c[kOutcomes[k]] = s.counts[i][k];
    outcomes[intent::intentName(static_cast<intent::Intent>(i))] = c;
  }
  const std::vector<double>& l = s.lead_seconds;
  return json{{"models", r.set->source},
              {"regions", r.set->regions},
              {"dt", r.set->dt},
              {"window_steps", r.window},
              {"tracks", r.tracks.size()},
              {"vehicle_frames", r.vehicle_frames},
              {"vehicle_steps", r.vehicle_steps},
              {"outcomes", outcomes},
              {"lane_changes", s.lane_changes},
              {"lane_changes_correct", s.lane_changes_correct},
              {"accuracy", s.accuracy()},
              {"wrong", s.wrong()},
              {"own_dynamics_steps", s.own_dynamics_steps},
              {"lead_seconds",
               {{"count", l.size()},
                {"min", number(l.empty() ? NAN : l.front())},
                {"q1", number(quantile(l, 0.25))},
                {"median", number(quantile(l, 0.5))},
                {"q3", number(quantile(l, 0.75))},
                {"max", number(l.empty() ? NAN : l.back())}}},
              {"throughput",
               {{"seconds", r.seconds},
                {"ranks", r.ranks},
                {"threads_per_rank", r.threads},
                {"vehicle_steps_per_second", r.seconds > 0 ? r.vehicle_steps / r.seconds : 0.0},
                {"vehicle_steps_per_second_per_thread",
                 r.seconds > 0 ? r.vehicle_steps / r.seconds / (r.threads * r.ranks) : 0.0}}}};
}

std::string summaryText(const IdentifyResult& r, const IdentifySummary& s) {
  std::string t = "# discern identify\n\n";
  t += fmt::format("Models: {} (N = {}, dt = {} s), sliding window W = {} steps ({:.1f} s).\n", r.set->source,
                   r.set->regions, r.set->dt, r.window, r.window * r.set->dt);
  t += fmt::format("Tracks: {}, {} vehicle-frames, {} vehicle-steps judged (one per dt).\n\n", r.tracks.size(),
                   r.vehicle_frames, r.vehicle_steps);
  t += "| true intent | correct | ambiguous | outside | wrong | unobserved |\n|---|---|---|---|---|---|\n";
  for (int i = 0; i < intent::kIntents; ++i)
    t += fmt::format("| {} | {} | {} | {} | {} | {} |\n", intent::intentName(static_cast<intent::Intent>(i)),
                     s.counts[i][0], s.counts[i][1], s.counts[i][2], s.counts[i][3], s.counts[i][4]);
  t += fmt::format("\nLane changes: {}, identified correctly {} ({:.1f} %), wrong {}.\n", s.lane_changes,
                   s.lane_changes_correct, 100.0 * s.accuracy(), s.counts[0][3] + s.counts[1][3]);
  t += fmt::format("Steps whose true model was dropped for its dynamics inside its domain: {}.\n", s.own_dynamics_steps);
  const std::vector<double>& l = s.lead_seconds;
  if (!l.empty())
    t += fmt::format("Lead time before the crossing (s, correct lane changes): min {:.2f}, q1 {:.2f}, median {:.2f}, "
                     "q3 {:.2f}, max {:.2f}.\n", l.front(), quantile(l, 0.25), quantile(l, 0.5), quantile(l, 0.75), l.back());
  t += fmt::format("Throughput: {:.2f} s wall on {} rank(s) x {} thread(s), {:.1f} vehicle-steps/s ({:.1f} per thread).\n",
                   r.seconds, r.ranks, r.threads, r.seconds > 0 ? r.vehicle_steps / r.seconds : 0.0,
                   r.seconds > 0 ? r.vehicle_steps / r.seconds / (r.threads * r.ranks) : 0.0);
  return t;
}

}  // namespace

std::string writeIdentifyOutputs(const std::string& out, const IdentifyResult& r, const IdentifySummary& s) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw core::InputError(out, 0, {}, "cannot create folder: " + ec.message());
  std::map<int, std::pair<std::string, std::string>> files;  // recording -> (verdicts, vehicles)
  for (std::size_t k = 0; k < r.tracks.size(); ++k) {
    auto [it, fresh] = files.try_emplace(r.tracks[k].recording);
    if (fresh) {
      it->second.first = std::string(kVerdictHeader) + "\n";
      it->second.second =
          "recording,vehicle,intent,crossing_frame,first_frame,last_frame,steps,decided_frame,decided,outcome,lead_s,"
          "own_dynamics_steps\n";
    }
    for (const std::string& row : verdictChangeRows(r.tracks[k], r.results[k].steps)) it->second.first += row + "\n";
    for (const LaneEvent& e : r.results[k].events) it->second.second += vehicleRow(e) + "\n";
  }
  for (const auto& [rec, text] : files) {
    writeFileAtomically((fs::path(out) / fmt::format("{:02d}_verdicts.csv", rec)).string(), text.first);
    writeFileAtomically((fs::path(out) / fmt::format("{:02d}_vehicles.csv", rec)).string(), text.second);
  }
  writeFileAtomically((fs::path(out) / "summary.json").string(), summaryJson(r, s).dump(1) + "\n");
  const std::string md = summaryText(r, s);
  writeFileAtomically((fs::path(out) / "summary.md").string(), md);
  return md;
}

}  // namespace discern::apps::identify
