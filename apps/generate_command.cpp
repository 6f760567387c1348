#include "apps/generate_command.hpp"

#include <cstdio>

#include <CLI/CLI.hpp>

#include "apps/exit_codes.hpp"
#include "core/error.hpp"

namespace discern::apps {

CLI::App* GenerateCommand::attach(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("generate-highway",
                                     "Write the built-in synthetic highway data set as highD files (NN_tracks.csv, ...)");
  intent::HighwayOptions& o = options_;
  sub->add_option("--out", out_, "folder to write into (created)")->required();
  sub->add_option("--seed", o.seed, "random seed")->capture_default_str();
  sub->add_option("--vehicles", o.vehicles, "vehicles per recording (a third each: left, right, keep)")->capture_default_str();
  sub->add_option("--recordings", o.recordings, "number of recordings")->capture_default_str();
  sub->add_option("--frame-rate", o.frame_rate, "frames per second")->capture_default_str();
  sub->add_option("--lanes", o.lanes, "lanes per direction")->capture_default_str();
  sub->add_option("--road-length", o.road_length, "visible road length (m)")->capture_default_str();
  sub->add_option("--v-min", o.v_min, "smallest initial speed (m/s)")->capture_default_str();
  sub->add_option("--v-max", o.v_max, "largest initial speed (m/s)")->capture_default_str();
  sub->add_option("--duration-min", o.duration_min, "shortest lane change (s)")->capture_default_str();
  sub->add_option("--duration-max", o.duration_max, "longest lane change (s)")->capture_default_str();
  sub->add_option("--pos-noise", o.pos_noise, "position noise bound (m)")->capture_default_str();
  sub->add_option("--vel-noise", o.vel_noise, "velocity noise bound (m/s)")->capture_default_str();
  sub->footer(std::string(kExitCodeHelp));
  return sub;
}

int GenerateCommand::run() const {
  const int files = intent::writeHighway(out_, options_);
  std::printf("wrote %d files (%d recording(s), %d vehicles each) to %s\n", files, options_.recordings,
              options_.vehicles, out_.c_str());
  return kExitSolved;
}

}  // namespace discern::apps
