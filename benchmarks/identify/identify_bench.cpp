// discern_identify_bench: the per-step cost of `discern identify` (Algorithm 4 online with the
// sliding window along every track, apps/identify/track_identifier.hpp) on a generated highD
// recording: vehicle-steps per second of wall time and per CPU second, for several window
// lengths W, with the domain status computed lazily (only for invalidated models) or for every
// model; the scaling over threads; and the per-frame latency of the live feed (--follow) with
// the vehicles in view. Every configuration is repeated and the median printed; the verdicts
// of every configuration are checked equal to the first one's.
//
//   discern_identify_bench [--models DIR|FILE] [--vehicles 30] [--seed 2] [--windows 10,20,40]
//                          [--threads 1,2] [--repeats 3] [--spacing 1.6]
// Without --models the models are learned first (the pipeline of `discern intent`, N = 2).
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/identify/follow_feed.hpp"
#include "apps/identify/identify_run.hpp"
#include "apps/intent/highd_reader.hpp"
#include "apps/intent/highway_generator.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/stopwatch.hpp"

using namespace discern::apps;
namespace fs = std::filesystem;

namespace {

struct Timing {
  double wall = 0.0, cpu = 0.0;
  long steps = 0;
  long invalidated = 0, checks = 0;
  std::vector<std::vector<identify::StepVerdict>> verdicts;
};

Timing runOnce(const identify::IntentModelSet& set, const identify::IdentifyOptions& o,
               const std::vector<intent::VehicleTrack>& tracks, int threads) {
  Timing t;
  t.verdicts.resize(tracks.size());
  const std::clock_t c0 = std::clock();
  const discern::core::Stopwatch watch;
  discern::core::parallelFor(tracks.size(), threads, 1, [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t k = begin; k < end; ++k) t.verdicts[k] = identify::identifyTrack(set, o, tracks[k]);
  });
  t.wall = watch.seconds();
  t.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  for (const auto& v : t.verdicts) {
    t.steps += static_cast<long>(v.size());
    for (const identify::StepVerdict& s : v)
      for (int l = 0; l < intent::kIntents; ++l) t.invalidated += s.consistent(l) ? 0 : 1, ++t.checks;
  }
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return identify::quantile(v, 0.5);
}

bool sameVerdicts(const Timing& a, const Timing& b) {
  if (a.verdicts.size() != b.verdicts.size()) return false;
  for (std::size_t k = 0; k < a.verdicts.size(); ++k) {
    if (a.verdicts[k].size() != b.verdicts[k].size()) return false;
    for (std::size_t s = 0; s < a.verdicts[k].size(); ++s)
      if (a.verdicts[k][s].verdicts != b.verdicts[k][s].verdicts) return false;
  }
  return true;
}

identify::IntentModelSet learnModels(const std::string& tmp) {
  intent::IntentOptions o;
  o.out = tmp + "/report";
  o.regions = {2};
  o.figures = false;
  std::fprintf(stderr, "learning the models (discern intent pipeline, N = 2) ...\n");
  const intent::IntentRun run = intent::runIntentPipeline(o);
  return identify::modelSetOf(run, 0);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Per-step cost of discern identify: vehicle-steps per second per core, and --follow latency"};
  std::string models;
  int vehicles = 30, repeats = 3;
  double spacing = 1.6;
  std::uint64_t seed = 2;
  std::vector<int> windows = {10, 20, 40}, thread_counts = {1, 2};
  app.add_option("--models", models, "models of discern intent --save-models (default: learn them first)");
  app.add_option("--vehicles", vehicles, "vehicles of the generated recording")->capture_default_str();
  app.add_option("--seed", seed, "seed of the generated recording")->capture_default_str();
  app.add_option("--spacing", spacing, "seconds between vehicle entries (denser traffic: smaller)")->capture_default_str();
  app.add_option("--windows", windows, "window lengths W (steps)")->delimiter(',');
  app.add_option("--threads", thread_counts, "thread counts of the scaling table")->delimiter(',');
  app.add_option("--repeats", repeats, "repeats per configuration (median)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const std::string tmp = (fs::temp_directory_path() / ("discern_identify_bench_" + std::to_string(::getpid()))).string();
    const identify::IntentModelSet set = models.empty() ? learnModels(tmp) : identify::loadIntentModelSets(models).front();
    intent::HighwayOptions h;
    h.seed = seed;
    h.vehicles = vehicles;
    h.entry_spacing = spacing;
    intent::writeHighway(tmp + "/data", h);
    const intent::HighdData data = intent::readHighd({tmp + "/data"});
    long frames = 0;
    for (const auto& t : data.tracks) frames += static_cast<long>(t.size());
    std::printf("recording: %d vehicles (seed %llu, entries %.1f s apart), %ld vehicle-frames at %.0f Hz; models N = %d, dt = %g s\n\n",
                vehicles, static_cast<unsigned long long>(seed), spacing, frames, data.tracks.front().frame_rate, set.regions,
                set.dt);

    std::printf("| W (steps) | domain status | threads | vehicle-steps | wall s | CPU s | steps/s wall | steps per CPU s | invalidated checks | same verdicts |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    Timing reference;  // per W: the first configuration's verdicts
    for (int W : windows)
      for (bool lazy : {true, false})
        for (int threads : thread_counts) {
          if (!lazy && threads != thread_counts.front()) continue;
          identify::IdentifyOptions o;
          o.window = W;
          o.lazy_domain = lazy;
          std::vector<double> wall, cpu;
          Timing first;
          bool same = true;
          for (int r = 0; r < repeats; ++r) {
            Timing t = runOnce(set, o, data.tracks, threads);
            wall.push_back(t.wall);
            cpu.push_back(t.cpu);
            if (r == 0) first = std::move(t);
            else same = same && sameVerdicts(first, t);
          }
          if (lazy && threads == thread_counts.front()) reference = first;
          else same = same && sameVerdicts(reference, first);
          const double w = median(wall), c = median(cpu);
          std::printf("| %d | %s | %d | %ld | %.3f | %.3f | %.0f | %.0f | %.1f %% | %s |\n", W, lazy ? "lazy" : "every model",
                      threads, first.steps, w, c, first.steps / w, first.steps / c,
                      100.0 * first.invalidated / std::max<long>(1, first.checks), same ? "yes" : "NO");
        }

    // The live feed: the recording in frame order, per-frame latency.
    const intent::HighdRecording rec = intent::generateHighway(h, 1);
    std::vector<intent::HighdTrackRow> rows = rec.rows;
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; });
    std::string feed_text = "frame,id,x,y,width,height,xVelocity,yVelocity,laneId\n";
    for (const intent::HighdTrackRow& r : rows)
      feed_text += fmt::format("{},{},{},{},{},{},{},{},{}\n", r.frame, r.id, r.x, r.y, r.width, r.height, r.x_velocity,
                               r.y_velocity, r.lane);
    std::printf("\n| --follow, W = %d | threads | frames | vehicles in view (mean / max) | latency median ms | p99 ms | max ms | CPU median ms | p99 ms | max ms |\n",
                set.windowSteps());
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (int threads : thread_counts) {
      identify::FollowOptions fo;
      fo.threads = threads;
      std::istringstream feed(feed_text);
      const identify::FollowResult fr = identify::followFeed(set, fo, feed, "feed", [](const std::string&) {});
      std::vector<double> ms = fr.frame_ms, cpu = fr.frame_cpu_ms;
      std::sort(ms.begin(), ms.end());
      std::sort(cpu.begin(), cpu.end());
      double mean_view = 0;
      for (int v : fr.in_view) mean_view += v;
      mean_view /= std::max<std::size_t>(1, fr.in_view.size());
      std::printf("| | %d | %ld | %.1f / %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", threads, fr.frames, mean_view,
                  *std::max_element(fr.in_view.begin(), fr.in_view.end()), identify::quantile(ms, 0.5),
                  identify::quantile(ms, 0.99), ms.back(), identify::quantile(cpu, 0.5), identify::quantile(cpu, 0.99),
                  cpu.back());
    }
    fs::remove_all(tmp);
  } catch (const discern::core::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
