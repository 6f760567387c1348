#pragma once
/// \file cli_options.hpp
/// Command-line pieces every `discern` subcommand shares: the time-limit option (one "no limit"
/// convention: an absent option is +infinity; a negative or NaN value is rejected with the
/// option named, exit 2) and the early check of an input path.
///
/// \code
///   double time_limit = core::kInf;
///   addTimeLimitOption(*sub, time_limit, "seconds per MILP");   // --time-limit S
///   checkInputPath(file);   // core::InputError naming the file if it is missing or a folder
/// \endcode
#include <string>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace discern::apps {

/// Adds `--time-limit S` (or `name`) to `sub`, storing seconds in `seconds`; S >= 0, inf
/// allowed. The caller's initial value (+infinity) stands for no limit.
CLI::Option* addTimeLimitOption(CLI::App& sub, double& seconds, const std::string& description,
                                const std::string& name = "--time-limit");

/// Throws core::InputError naming `path` when it does not exist or is a folder, before a reader
/// opens it.
void checkInputPath(const std::string& path);

}  // namespace discern::apps
