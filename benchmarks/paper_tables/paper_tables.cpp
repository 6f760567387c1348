// discern_paper_tables: reproduces Tables I and II of the paper end to end on the built-in data
// (or on highD files with --data), the same pipeline as `discern intent`, and prints them beside
// the paper's numbers, the identification counts and the wall time of each stage.
//
//   discern_paper_tables [--regions 2,3,4] [--seed S] [--vehicles N] [--data DIR] [--out DIR]
#include <cstdio>
#include <filesystem>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/intent/intent_pipeline.hpp"
#include "apps/intent/intent_report.hpp"
#include "core/error.hpp"
#include "core/stopwatch.hpp"

using namespace discern::apps::intent;

int main(int argc, char** argv) {
  CLI::App app{"Tables I and II of the paper, end to end, beside the paper's values"};
  IntentOptions o;
  o.out = (std::filesystem::temp_directory_path() / "discern_paper_tables").string();
  int vehicles = 0;
  bool figures = false;
  app.add_option("--regions", o.regions, "numbers of regions N")->delimiter(',')->capture_default_str();
  app.add_option("--seed", o.seed, "seed")->capture_default_str();
  app.add_option("--vehicles", vehicles, "vehicles of the built-in data (default 150)");
  app.add_option("--data", o.data, "highD folders/files instead of the built-in data");
  app.add_option("--out", o.out, "report folder")->capture_default_str();
  app.add_option("--threads", o.threads, "threads")->capture_default_str();
  app.add_flag("--figures", figures, "also draw Fig. 1 and 2");
  CLI11_PARSE(app, argc, argv);
  if (vehicles > 0) o.highway.vehicles = vehicles;
  o.figures = figures;
  o.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  try {
    const discern::core::Stopwatch watch;
    IntentRun run = runIntentPipeline(o);
    const ReportSummary s = writeIntentReport(run);
    const double total = watch.seconds();
    std::printf("%s\n", run.data_source.c_str());
    std::printf("%s\n", s.text.c_str());
    std::printf("stage wall times\n");
    for (const StageTime& st : run.stages) std::printf("  %-55s %8.2f s\n", st.stage.c_str(), st.seconds);
    std::printf("  %-55s %8.2f s\n", "total (with the report)", total);
    return s.sound ? 0 : 1;
  } catch (const discern::core::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
