#include "apps/cli_options.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/text_file.hpp"
#include "core/error.hpp"
#include "core/log.hpp"

namespace discern::apps {
namespace fs = std::filesystem;
namespace {

/// "an integer >= 1", "an integer in [1, 100]", with the note in brackets.
std::string integerRange(std::int64_t min, std::int64_t max, const std::string& note) {
  const bool open_top = max == std::numeric_limits<int>::max() || max == std::numeric_limits<std::int64_t>::max();
  std::string s = open_top ? fmt::format("an integer >= {}", min) : fmt::format("an integer in [{}, {}]", min, max);
  return note.empty() ? s : s + " (" + note + ")";
}

/// The integer value of `text`: digits, or a finite number with an integral value ("1e8").
bool parseInteger(const std::string& text, std::int64_t& value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc() && ptr == end) return true;
  if (ec == std::errc::result_out_of_range) {
    value = begin != end && *begin == '-' ? std::numeric_limits<std::int64_t>::min()
                                          : std::numeric_limits<std::int64_t>::max();
    return true;
  }
  char* stop = nullptr;
  const double v = std::strtod(text.c_str(), &stop);
  if (text.empty() || stop != text.c_str() + text.size() || !std::isfinite(v) || v != std::floor(v))
    return false;
  if (v >= 9.2e18) value = std::numeric_limits<std::int64_t>::max();
  else if (v <= -9.2e18) value = std::numeric_limits<std::int64_t>::min();
  else value = static_cast<std::int64_t>(v);
  return true;
}

const std::map<std::string, core::LogLevel>& logLevels() {
  static const std::map<std::string, core::LogLevel> levels{
      {"quiet", core::LogLevel::Quiet}, {"error", core::LogLevel::Error},
      {"warning", core::LogLevel::Warning}, {"info", core::LogLevel::Info},
      {"debug", core::LogLevel::Debug}, {"0", core::LogLevel::Quiet},
      {"1", core::LogLevel::Error}, {"2", core::LogLevel::Warning},
      {"3", core::LogLevel::Info}, {"4", core::LogLevel::Debug}};
  return levels;
}

}  // namespace

CLI::Validator integerAtLeast(std::int64_t min, std::int64_t max, const std::string& note) {
  return CLI::Validator(
      [min, max, note](std::string& text) -> std::string {
        std::int64_t v = 0;
        if (!parseInteger(text, v) || v < min || v > max)
          return "expected " + integerRange(min, max, note) + ", got '" + core::printableText(text) + "'";
        text = std::to_string(v);
        return {};
      },
      fmt::format("INT>={}", min));
}

CLI::Validator numberAtLeast(double min, bool strict, double max) {
  const bool bounded = max < std::numeric_limits<double>::max();
  const bool any = !bounded && min <= -std::numeric_limits<double>::max();  // every finite number
  const std::string range = bounded ? fmt::format("a number in {}{:g}, {:g}]", strict ? "(" : "[", min, max)
                            : any   ? std::string("a finite number")
                                    : fmt::format("a finite number {} {:g}", strict ? ">" : ">=", min);
  return CLI::Validator(
      [min, strict, max, range](std::string& text) -> std::string {
        char* stop = nullptr;
        const double v = std::strtod(text.c_str(), &stop);
        const bool parsed = !text.empty() && stop == text.c_str() + text.size();
        if (!parsed || !std::isfinite(v) || (strict ? v <= min : v < min) || v > max)
          return "expected " + range + ", got '" + core::printableText(text) + "'";
        return {};
      },
      bounded ? fmt::format("NUMBER in {}{:g},{:g}]", strict ? "(" : "[", min, max)
      : any   ? std::string("NUMBER")
              : fmt::format("NUMBER{}{:g}", strict ? ">" : ">=", min));
}

CLI::Option* addTimeLimitOption(CLI::App& sub, double& seconds, const std::string& description,
                                const std::string& name) {
  // CLI11's NonNegativeNumber lets NaN through (every comparison with NaN is false) and refuses
  // inf; a time limit takes any number in [0, inf].
  const CLI::Validator seconds_check(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || std::isnan(v) || v < 0.0)
          return "expected a number of seconds >= 0 (inf: none), got '" + core::printableText(text) + "'";
        return {};
      },
      "SECONDS>=0");
  return sub.add_option(name, seconds, description)->check(seconds_check);
}

CLI::Option* addThreadsOption(CLI::App& sub, int& threads, const std::string& what) {
  return sub.add_option("--threads", threads, what + " (0: all cores)")
      ->transform(integerAtLeast(0, std::numeric_limits<int>::max(), "0: all cores"))
      ->capture_default_str();
}

CLI::Option* addOutOption(CLI::App& sub, std::string& path, const std::string& description) {
  return sub.add_option("-o,--out", path, description);
}

CLI::Option* addFormulationOption(CLI::App& sub, std::string& formulation) {
  formulation = kDefaultFormulation;
  return sub
      .add_option("--formulation", formulation,
                  "mode selection of the MILPs: sos1 (the paper's SOS-1 pairs), bigm (M from the "
                  "propagated bounds), hull (Balas' disjunctive form) or auto (big-M for a few "
                  "nodes, then hull)")
      ->check(CLI::IsMember({"sos1", "bigm", "hull", "auto"}))
      ->capture_default_str();
}

CLI::Option* addTMaxOption(CLI::App& sub, int& t_max) {
  t_max = kDefaultTMax;
  return sub.add_option("--t-max", t_max, "largest T of the detection searches")
      ->transform(integerAtLeast(1))
      ->capture_default_str();
}

void addLogOptions(CLI::App& sub, LogSettings& settings, bool periodic_progress) {
  CLI::Option* level = sub.add_option("--log-level", settings.level,
                                      "quiet, error, warning, info or debug (or 0-4); progress "
                                      "lines and warnings show from warning on; logs go to stderr")
                           ->check(CLI::IsMember(logLevels(), CLI::ignore_case))
                           ->capture_default_str();
  sub.add_flag("--quiet", settings.quiet, "no progress lines nor warnings (--log-level error)")
      ->excludes(level);
  if (periodic_progress)
    sub.add_option("--progress-seconds", settings.progress_seconds, "seconds between the progress lines of a long stage")
        ->check(numberAtLeast(0.0, true))
        ->capture_default_str();
}

void applyLogSettings(const LogSettings& settings) {
  std::string word = settings.level;
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  core::setLogLevel(settings.quiet ? core::LogLevel::Error : logLevels().at(word));
}

bool progressEnabled() { return core::logEnabled(core::LogLevel::Warning); }

void warning(const std::string& command, const std::string& text) {
  if (progressEnabled())
    std::fprintf(stderr, "discern %s: warning: %s\n", command.c_str(), core::printableText(text).c_str());
}

bool given(const CLI::Option* option) { return option != nullptr && option->count() > 0; }

void warnIfGiven(const CLI::Option* option, const std::string& command, const std::string& text) {
  if (given(option)) warning(command, text);
}

void checkInputPath(const std::string& path) {
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st))
    throw core::InputError(path, 0, {}, "cannot open file: No such file or directory");
  if (fs::is_directory(st))
    throw core::InputError(path, 0, {}, "cannot open file: is a directory");
}

bool samePath(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  const fs::path ca = fs::weakly_canonical(a, ec);
  if (ec) return false;
  const fs::path cb = fs::weakly_canonical(b, ec);
  return !ec && ca == cb;
}

void checkOutputPath(const std::string& path, const std::vector<std::string>& inputs) {
  if (path.empty()) return;
  for (const std::string& input : inputs)
    if (!input.empty() && samePath(path, input))
      throw core::InputError(path, 0, {},
                             "the output file is the input file '" + input +
                                 "': refusing to overwrite an input (choose another output name)");
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw core::InputError(path, 0, {}, "cannot write file: is a directory");
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  const auto st = fs::status(folder, ec);
  if (ec || !fs::exists(st))
    throw core::InputError(path, 0, {}, "cannot write file: the folder " + folder.string() + " does not exist");
  if (!fs::is_directory(st))
    throw core::InputError(path, 0, {}, "cannot write file: " + folder.string() + " is not a folder");
  if (::access(folder.c_str(), W_OK) != 0)
    throw core::InputError(path, 0, {}, "cannot write file: the folder " + folder.string() + " is not writable");
}

void prepareOutputFolder(const std::string& dir, const std::string& option) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw core::InputError(dir, 0, option, "cannot create folder: " + ec.message());
  if (!fs::is_directory(dir, ec)) throw core::InputError(dir, 0, option, "not a folder");
  try {
    const std::string probe = reserveTemporaryFile(dir, ".discern-probe", "");
    std::remove(probe.c_str());
  } catch (const core::InputError& e) {
    throw core::InputError(dir, 0, option, "cannot write into the folder: " + e.message());
  }
}

}  // namespace discern::apps
