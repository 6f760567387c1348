#pragma once
/// \file generate_command.hpp
/// `discern generate-highway --out DIR [--seed S] [--vehicles N] [--recordings R] ...`: writes
/// the built-in synthetic highway (apps/intent/highway_generator.hpp) as highD files
/// DIR/NN_tracks.csv, NN_tracksMeta.csv, NN_recordingMeta.csv.
#include <string>

#include "apps/intent/highway_generator.hpp"

namespace CLI {
class App;
}

namespace discern::apps {

class GenerateCommand {
 public:
  CLI::App* attach(CLI::App& app);
  int run() const;

 private:
  std::string out_;
  intent::HighwayOptions options_;
};

}  // namespace discern::apps
