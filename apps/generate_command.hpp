#pragma once
/// \file generate_command.hpp
/// `discern generate-highway -o DIR [--seed S] [--vehicles N] [--recordings R] ...`: writes
/// the built-in synthetic highway (apps/intent/highway_generator.hpp) as highD files
/// DIR/NN_tracks.csv, NN_tracksMeta.csv, NN_recordingMeta.csv. A data set whose estimated
/// memory exceeds --max-memory is refused before any work; large ones print progress.
#include <string>

#include "apps/cli_options.hpp"
#include "apps/intent/highway_generator.hpp"

namespace CLI {
class App;
}

namespace discern::apps {

/// The default of --max-memory (GB): a recording of about 20000 vehicles at the defaults.
inline constexpr double kDefaultHighwayMemoryGb = 4.0;

class GenerateCommand {
 public:
  CLI::App* attach(CLI::App& app);
  int run() const;

 private:
  std::string out_;
  intent::HighwayOptions options_;
  double max_memory_gb_ = kDefaultHighwayMemoryGb;
  bool json_ = false;
  LogSettings log_;
};

}  // namespace discern::apps
