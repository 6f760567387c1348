#include "apps/solution_writer.hpp"

#include <fmt/format.h>

#include "apps/text_file.hpp"
#include "core/error.hpp"

namespace discern::apps {

void writeSolutionFile(const std::string& path, const std::string& source,
                       const core::Model& model, core::Status status, double objective,
                       std::span<const double> x) {
  if (x.size() != static_cast<std::size_t>(model.numColumns()))
    throw core::InputError(path, 0, {}, "no column values to write");
  OutputFile out(path);
  out.write(fmt::format("# discern solution\n# source: {}\n# status: {}\n# objective: {}\n# columns: {}\n",
                        source, core::toString(status), objective, model.numColumns()));
  const auto& names = model.columnNames();
  std::string buffer;
  for (int j = 0; j < model.numColumns(); ++j) {
    const std::string name = j < static_cast<int>(names.size()) && !names[j].empty()
                                 ? names[j]
                                 : fmt::format("C{}", j);
    buffer += fmt::format("{} {}\n", name, x[j]);
    if (buffer.size() > (1u << 16)) {
      out.write(buffer);
      buffer.clear();
    }
  }
  out.write(buffer);
  out.commit();
}

}  // namespace discern::apps
