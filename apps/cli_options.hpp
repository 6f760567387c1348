#pragma once
/// \file cli_options.hpp
/// Command-line pieces every `discern` subcommand shares, so that an option means the same and
/// is checked the same everywhere (docs/cli.md, "Common options"):
///   - checks of numbers with messages naming the option and a readable range ("--threads:
///     expected an integer >= 0 (0: all cores), got '-3'"); a count given as "1e8" is read as
///     the integer 100000000;
///   - `--time-limit S` (an absent option is +infinity; a negative or NaN value is refused),
///     `--threads N` (0: all cores), `-o/--out`, `--formulation` and `--t-max` of the MILP
///     commands with one set of choices and defaults;
///   - `--log-level L` and `--quiet` (the same as `--log-level error`): progress lines and
///     warnings show at the default level `warning`;
///   - warnings about options that have no effect in the given combination;
///   - the checks of input and output paths before any work: an input that is missing or a
///     folder, an output whose folder does not exist or is not writable, an output path that
///     names an input (refused, naming both).
///
/// \code
///   double time_limit = core::kInf;
///   addTimeLimitOption(*sub, time_limit, "seconds per MILP");   // --time-limit S
///   sub->add_option("--vehicles", n)->check(integerAtLeast(1));
///   LogSettings log;  addLogOptions(*sub, log);  ...  applyLogSettings(log);
///   checkInputPath(file);                     // core::InputError naming the file
///   checkOutputPath(out, {file});             // core::InputError naming both if out == file
///   warnIfGiven(scales_opt, "solve", "--scales has no effect without --scaling user");
/// \endcode
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
class Validator;
}  // namespace CLI

namespace discern::apps {

// ---- checks of numbers -------------------------------------------------------------------------

/// An integer in [min, max] (the largest int by default). Accepts a number written with an
/// exponent ("1e8") when its value is an integer, and rewrites it for the conversion. `note`
/// explains a special value, e.g. "0: all cores".
CLI::Validator integerAtLeast(std::int64_t min, std::int64_t max = std::numeric_limits<int>::max(),
                              const std::string& note = {});
/// A finite number >= min (or > min when `strict`), at most `max`; with min = -max double, any
/// finite number.
CLI::Validator numberAtLeast(double min, bool strict = false,
                             double max = std::numeric_limits<double>::max());

// ---- options with one meaning everywhere -------------------------------------------------------

/// Adds `--time-limit S` (or `name`) to `sub`, storing seconds in `seconds`; S >= 0, inf
/// allowed. The caller's initial value (+infinity) stands for no limit.
CLI::Option* addTimeLimitOption(CLI::App& sub, double& seconds, const std::string& description,
                                const std::string& name = "--time-limit");
/// `--threads N`, N >= 0, 0: all cores.
CLI::Option* addThreadsOption(CLI::App& sub, int& threads, const std::string& what);
/// `-o,--out PATH`: the output file or folder of the command.
CLI::Option* addOutOption(CLI::App& sub, std::string& path, const std::string& description);

/// The mode selection of the MILPs of Theorems 1 and 2: sos1, bigm, hull or auto (the default).
inline constexpr const char* kDefaultFormulation = "auto";
CLI::Option* addFormulationOption(CLI::App& sub, std::string& formulation);
/// The largest T of the detection searches (default 256).
inline constexpr int kDefaultTMax = 256;
CLI::Option* addTMaxOption(CLI::App& sub, int& t_max);

/// `--log-level` and `--quiet`; `--progress-seconds` for the commands whose long stages print a
/// line every few seconds (progress_lines.hpp).
struct LogSettings {
  std::string level = "warning";
  bool quiet = false;
  double progress_seconds = 5.0;
};
void addLogOptions(CLI::App& sub, LogSettings& settings, bool periodic_progress = false);
/// Sets core's log level from the settings (CLI11 has checked the word).
void applyLogSettings(const LogSettings& settings);
/// True when progress lines and warnings are shown (level warning or more verbose).
bool progressEnabled();

/// Prints "discern COMMAND: warning: TEXT" on stderr unless the level is below warning.
void warning(const std::string& command, const std::string& text);
/// warning() when `option` was given on the command line.
void warnIfGiven(const CLI::Option* option, const std::string& command, const std::string& text);
/// True if `option` was given on the command line.
bool given(const CLI::Option* option);

// ---- paths ---------------------------------------------------------------------------------------

/// Throws core::InputError naming `path` when it does not exist or is a folder, before a reader
/// opens it.
void checkInputPath(const std::string& path);
/// Throws core::InputError naming `path` when an output file cannot be written there: its
/// folder does not exist or is not writable, the path is a folder, or it names one of the
/// `inputs` (then both are named).
void checkOutputPath(const std::string& path, const std::vector<std::string>& inputs = {});
/// Creates the output folder `dir` (and its parents) and checks that files can be written in it;
/// core::InputError naming it otherwise.
void prepareOutputFolder(const std::string& dir, const std::string& option);
/// True if the two paths name the same file (after resolving links and "..", or the same
/// inode when both exist).
bool samePath(const std::string& a, const std::string& b);

}  // namespace discern::apps
