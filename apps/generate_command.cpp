#include "apps/generate_command.hpp"

#include <cstdio>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/exit_codes.hpp"
#include "apps/json_output.hpp"
#include "apps/progress_lines.hpp"
#include "core/error.hpp"

namespace discern::apps {

CLI::App* GenerateCommand::attach(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("generate-highway",
                                     "Write the built-in synthetic highway data set as highD files (NN_tracks.csv, ...)");
  intent::HighwayOptions& o = options_;
  const CLI::Validator positive = numberAtLeast(0.0, true), non_negative = numberAtLeast(0.0);
  addOutOption(*sub, out_, "folder to write into (created)")->required();
  sub->add_option("--seed", o.seed, "random seed")->capture_default_str();
  sub->add_option("--vehicles", o.vehicles, "vehicles per recording (a third each: left, right, keep)")
      ->transform(integerAtLeast(1))
      ->capture_default_str();
  sub->add_option("--recordings", o.recordings, "number of recordings")->transform(integerAtLeast(1))->capture_default_str();
  sub->add_option("--frame-rate", o.frame_rate, "frames per second")->check(positive)->capture_default_str();
  sub->add_option("--lanes", o.lanes, "lanes per direction")->transform(integerAtLeast(2))->capture_default_str();
  sub->add_option("--road-length", o.road_length, "visible road length (m)")->check(positive)->capture_default_str();
  sub->add_option("--v-min", o.v_min, "smallest initial speed (m/s)")->check(positive)->capture_default_str();
  sub->add_option("--v-max", o.v_max, "largest initial speed (m/s)")->check(positive)->capture_default_str();
  sub->add_option("--duration-min", o.duration_min, "shortest lane change (s)")->check(positive)->capture_default_str();
  sub->add_option("--duration-max", o.duration_max, "longest lane change (s)")->check(positive)->capture_default_str();
  sub->add_option("--pos-noise", o.pos_noise, "position noise bound (m)")->check(non_negative)->capture_default_str();
  sub->add_option("--vel-noise", o.vel_noise, "velocity noise bound (m/s)")->check(non_negative)->capture_default_str();
  sub->add_option("--max-memory", max_memory_gb_,
                  "refuse a data set whose recording needs more than this many GB of memory (estimated)")
      ->check(positive)
      ->capture_default_str();
  sub->add_flag("--json", json_, "print one JSON object (folder, files, rows, estimated sizes)");
  addLogOptions(*sub, log_, true);
  sub->footer(exitCodeHelp({{kExitSolved, "the files are written"},
                            {kExitFailure, "a file could not be written"},
                            {kExitBadInput, "a bad command line, an unwritable folder, or a data set "
                                            "above --max-memory"}}));
  return sub;
}

int GenerateCommand::run() const {
  applyLogSettings(log_);
  intent::checkHighwayOptions(options_);
  const intent::HighwaySize size = intent::estimateHighwaySize(options_);
  if (size.memory_bytes > max_memory_gb_ * 1e9)
    throw core::InputError({}, 0, "--vehicles",
                           fmt::format("{} vehicles per recording need about {:.3g} rows and {:.3g} GB of memory "
                                       "per recording ({:.3g} GB of files in all), above the cap of {:g} GB "
                                       "(raise it with --max-memory, or use more --recordings with fewer "
                                       "--vehicles each)",
                                       options_.vehicles, size.rows_per_recording, size.memory_bytes / 1e9,
                                       size.disk_bytes / 1e9, max_memory_gb_));
  prepareOutputFolder(out_, "--out");
  int files = 0;
  {
    // The generator reports each thousand vehicles; a line every 5 s shows the latest report.
    Heartbeat beat("generate-highway", "recording 1: simulating the vehicles", log_.progress_seconds);
    files = intent::writeHighway(out_, options_, [&](const std::string& line) { beat.set(line); });
  }
  if (json_) {
    nlohmann::json names = nlohmann::json::array();
    for (int r = 1; r <= options_.recordings; ++r)
      for (const char* f : {"tracks.csv", "tracksMeta.csv", "recordingMeta.csv"})
        names.push_back(fmt::format("{:02d}_{}", r, f));
    const nlohmann::json j{{"folder", out_}, {"files", names}, {"recordings", options_.recordings},
                           {"vehicles", options_.vehicles}, {"seed", options_.seed},
                           {"estimated_rows_per_recording", size.rows_per_recording},
                           {"estimated_memory_gb", size.memory_bytes / 1e9}, {"exit_code", kExitSolved}};
    std::printf("%s\n", dumpJson(j).c_str());
    return kExitSolved;
  }
  std::printf("wrote %d files (%d recording(s), %d vehicles each) to %s\n", files, options_.recordings,
              options_.vehicles, out_.c_str());
  return kExitSolved;
}

}  // namespace discern::apps
