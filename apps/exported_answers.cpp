#include "apps/exported_answers.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "apps/text_file.hpp"

namespace discern::apps {

void writeExportedAnswers(const std::string& dir, const std::vector<ExportedAnswer>& rows) {
  std::string text = "file,pair,tag,T,formulation,answer,by_propagation\n";
  for (const ExportedAnswer& row : rows) {
    const discrimination::SolveRecord& r = row.record;
    if (r.mps_file.empty()) continue;
    text += fmt::format("{},{},{},{},{},{},{}\n", std::filesystem::path(r.mps_file).filename().string(), row.pair,
                        row.tag, r.T, discrimination::toString(r.formulation), discrimination::toString(r.answer),
                        r.by_propagation ? 1 : 0);
  }
  std::filesystem::create_directories(dir);
  writeTextFile((std::filesystem::path(dir) / "answers.csv").string(), text);
}

}  // namespace discern::apps
