#include "apps/solution_writer.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

namespace discern::apps {

void writeSolutionFile(const std::string& path, const std::string& source,
                       const core::Model& model, core::Status status, double objective,
                       std::span<const double> x) {
  if (x.size() != static_cast<std::size_t>(model.numColumns()))
    throw std::runtime_error(fmt::format("{}: no column values to write", path));

  const std::string tmp = fmt::format("{}.tmp.{}", path, static_cast<long>(::getpid()));
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f)
    throw std::runtime_error(fmt::format("{}: cannot write ({})", path, std::strerror(errno)));

  bool ok = true;
  auto put = [&](const std::string& s) {
    if (ok && std::fwrite(s.data(), 1, s.size(), f) != s.size()) ok = false;
  };
  put(fmt::format("# discern solution\n# source: {}\n# status: {}\n# objective: {}\n# columns: {}\n",
                  source, core::toString(status), objective, model.numColumns()));
  const auto& names = model.columnNames();
  std::string buffer;
  for (int j = 0; j < model.numColumns(); ++j) {
    const std::string name = j < static_cast<int>(names.size()) && !names[j].empty()
                                 ? names[j]
                                 : fmt::format("C{}", j);
    buffer += fmt::format("{} {}\n", name, x[j]);
    if (buffer.size() > (1u << 16)) {
      put(buffer);
      buffer.clear();
    }
  }
  put(buffer);
  const int saved_errno = errno;
  if (std::fflush(f) != 0) ok = false;
  if (std::fclose(f) != 0) ok = false;
  if (!ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error(
        fmt::format("{}: write failed ({})", path, std::strerror(saved_errno ? saved_errno : EIO)));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: cannot rename temporary file ({})", path, ec.message()));
  }
}

}  // namespace discern::apps
