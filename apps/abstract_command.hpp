#pragma once
/// \file abstract_command.hpp
/// `discern abstract SAMPLES.csv --inputs c1,c2 --output c -o MODEL.json`: the data-driven and
/// piecewise-affine abstraction (abstraction/abstraction_builder.hpp: scaling, Alg. 1, eq. (3),
/// Prop. 1, Alg. 3 with Alg. 2, soundness check), saved as JSON (abstraction_json.hpp) with a
/// printed summary (or one JSON object with --json, docs/cli.md). A grid that cannot fit is
/// refused before the build (abstraction_size.hpp).
/// The summary ends with the informativeness lines (abstraction/informativeness.hpp): the band
/// against the data-driven band at the samples and in their box, the regions, the largest shift,
/// the share of the data box the domain covers. Step 5 of Alg. 2 uses the certified shift
/// (abstraction/certified_shift.hpp) unless `--shift prop2` asks for Prop. 2's sigma;
/// `--max-regions K` refines adaptively (abstraction/refinement.hpp).
/// `discern abstract eval MODEL.json POINTS.csv [-o OUT.csv]`: the bounds at given points
/// (f_lo_d, f_up_d: the bounds of the point's region, its own L with --local-lipschitz).
///
/// \code
///   discern::apps::AbstractCommand abstract;
///   CLI::App* sub = abstract.attach(app);
///   app.parse(argc, argv);
///   if (sub->parsed()) return abstract.run();
/// \endcode
#include <cstdint>
#include <string>
#include <vector>

#include "abstraction/abstraction_builder.hpp"
#include "abstraction/csv.hpp"
#include "apps/abstraction_size.hpp"
#include "apps/cli_options.hpp"

namespace CLI {
class App;
class Option;
}

namespace discern::apps {

struct AbstractSettings {
  std::string samples;
  abstraction::CsvColumns columns;     ///< --inputs, --output, --eps-q/p, --eps-q/p-column
  /// --delta-q, --pieces, --resolution, --scales, --min-points, --margin, --threads,
  /// --max-regions, --band-ratio, --data-margin
  abstraction::BuildOptions build;
  // The options the command line gives as words or flags (CLI11 checks the words):
  std::string norm = "inf";
  double lipschitz = -1.0;  ///< negative: estimate from the data
  bool incremental = false, one_shot = false;
  std::string scaling = "data-range";
  bool no_shrink = false;
  std::string shift = "certified";  ///< step 5 of Alg. 2: certified or prop2 (sigma)
  std::string model_path;  ///< -o/--out
  std::string plot_dir;  ///< --plot: Fig. 1-style slices (gnuplot) into this folder
  std::string slice;     ///< --slice name=value,...: where the other inputs are fixed (default: median)
  std::int64_t max_grid_points = kDefaultMaxGridPoints;  ///< abstraction_size.hpp
  bool json = false;
  LogSettings log;
};

struct AbstractEvalSettings {
  std::string model;
  std::string points;
  std::string out;  ///< "" = stdout
  LogSettings log;
};

/// The options whose effect depends on others (warnings when they have none).
struct AbstractOptionHandles {
  const CLI::Option* scales = nullptr;
  const CLI::Option* slice = nullptr;
  const CLI::Option* margin = nullptr;
  const CLI::Option* eps_q = nullptr;
  const CLI::Option* eps_p = nullptr;
};

class AbstractCommand {
 public:
  /// Adds `abstract` (and its `eval` subcommand) to `app`; returns the `abstract` subcommand.
  CLI::App* attach(CLI::App& app);
  /// Runs whichever was chosen; returns the exit code (exit_codes.hpp). Errors in the input
  /// throw core::InputError (main reports them, exit 2).
  int run() const;

 private:
  int runAbstract() const;
  int runEval() const;
  void warnUnusedOptions() const;
  AbstractSettings settings_;
  AbstractEvalSettings eval_;
  AbstractOptionHandles handles_;
  CLI::App* eval_app_ = nullptr;
};

}  // namespace discern::apps
