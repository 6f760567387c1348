#include "apps/cli_options.hpp"

#include <cmath>
#include <filesystem>
#include <system_error>

#include <CLI/CLI.hpp>

#include "core/error.hpp"

namespace discern::apps {

CLI::Option* addTimeLimitOption(CLI::App& sub, double& seconds, const std::string& description,
                                const std::string& name) {
  // CLI11's NonNegativeNumber lets NaN through (every comparison with NaN is false) and refuses
  // inf; a time limit takes any number in [0, inf].
  const CLI::Validator seconds_check(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || std::isnan(v) || v < 0.0)
          return "a time limit is a number of seconds >= 0 (inf: none), got '" + text + "'";
        return {};
      },
      "SECONDS>=0");
  return sub.add_option(name, seconds, description)->check(seconds_check);
}

void checkInputPath(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st))
    throw core::InputError(path, 0, {}, "cannot open file: No such file or directory");
  if (std::filesystem::is_directory(st))
    throw core::InputError(path, 0, {}, "cannot open file: is a directory");
}

}  // namespace discern::apps
