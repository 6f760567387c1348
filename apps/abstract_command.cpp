#include "apps/abstract_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "abstraction/abstraction_builder.hpp"
#include "abstraction/csv.hpp"
#include "abstraction/informativeness.hpp"
#include "abstraction/local_lipschitz.hpp"
#include "apps/abstraction_json.hpp"
#include "apps/abstraction_plot.hpp"
#include "apps/cli_options.hpp"
#include "apps/exit_codes.hpp"
#include "apps/gnuplot.hpp"
#include "apps/json_number.hpp"
#include "apps/json_output.hpp"
#include "apps/progress_lines.hpp"
#include "apps/text_file.hpp"
#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "core/stopwatch.hpp"

namespace discern::apps {
namespace {

using namespace discern::abstraction;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double x) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  std::string str() const { return lo > hi ? "-" : fmt::format("[{:.6g}, {:.6g}]", lo, hi); }
};

/// "--slice v_x=30,v_y=0": the raw point of the slices (unnamed inputs at the data median).
std::vector<double> slicePoint(const std::string& text, const std::vector<std::string>& inputs, const SampleSet& raw) {
  std::vector<double> point = medianInputs(raw);
  std::size_t start = 0;
  while (!text.empty() && start <= text.size()) {
    const std::size_t pos = text.find(',', start);
    const std::string item = text.substr(start, pos == std::string::npos ? std::string::npos : pos - start);
    const std::size_t eq = item.find('=');
    const auto it = eq == std::string::npos ? inputs.end() : std::find(inputs.begin(), inputs.end(), item.substr(0, eq));
    char* end = nullptr;
    const double v = it == inputs.end() ? 0.0 : std::strtod(item.c_str() + eq + 1, &end);
    if (it == inputs.end() || end == item.c_str() + eq + 1 || *end != '\0' || !std::isfinite(v))
      throw core::InputError("abstract: --slice expects NAME=VALUE items with NAME one of --inputs, got '" + item + "'");
    point[static_cast<std::size_t>(it - inputs.begin())] = v;
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return point;
}

/// One Fig. 1-style picture per input (--plot); returns the pictures written. A missing gnuplot
/// is a warning (the data files and scripts are written, `why` says so); a failing gnuplot is
/// an error (exit 1).
std::vector<std::string> drawSlices(const AbstractSettings& s, const SampleSet& raw, const PwaAbstraction& pwa,
                                    const DataDrivenBounds& bounds, std::string& why) {
  const std::vector<std::string>& inputs = s.columns.inputs;
  const std::string& output = s.columns.output;
  const std::vector<double> fixed = slicePoint(s.slice, inputs, raw);
  std::vector<double> lo, hi;
  raw.inputRange(lo, hi);
  std::vector<std::string> pictures;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const SliceCurve c = evaluateSlice(pwa, bounds, static_cast<int>(k), fixed, lo[k], hi[k], 500);
    std::string where;
    for (std::size_t j = 0; j < inputs.size(); ++j)
      if (j != k) where += fmt::format(", {} = {:.4g}", inputs[j], fixed[j]);
    const GnuplotFigure f =
        sliceFigure("slice_" + inputs[k], output + " along " + inputs[k] + where, inputs[k], output, c, raw);
    try {
      for (const std::string& p : renderFigure(f, s.plot_dir)) pictures.push_back(p);
    } catch (const GnuplotMissing& e) {
      why = e.what();
    }
  }
  if (!why.empty()) warning("abstract", "figures skipped: " + why);
  return pictures;
}

/// The builder's options from the command line (CLI11 has checked every choice and number).
BuildOptions buildOptions(const AbstractSettings& s) {
  BuildOptions o = s.build;
  o.scaling = s.scaling == "raw" ? ScalingMode::Raw : s.scaling == "user" ? ScalingMode::User : ScalingMode::DataRange;
  if (o.scaling == ScalingMode::User && o.scales.size() != s.columns.inputs.size())
    throw core::InputError({}, 0, "--scales",
                           fmt::format("--scaling user needs one scale per input: {} given for {} inputs",
                                       o.scales.size(), s.columns.inputs.size()));
  o.norm = parseNorm(s.norm);
  if (s.lipschitz >= 0) o.lipschitz = s.lipschitz;
  o.shrink_to_data = !s.no_shrink;
  o.mode = s.one_shot ? AbstractionMode::OneShot : AbstractionMode::Incremental;
  o.shift = s.shift == "prop2" ? ShiftRule::Proposition2 : ShiftRule::Certified;
  o.source = s.samples;
  return o;
}

/// The names of the columns go into the model file, where JSON needs UTF-8 (json_output.hpp):
/// a name in another encoding is refused rather than changed.
void checkColumnNames(const CsvColumns& c) {
  std::vector<std::pair<std::string, std::string>> names;
  for (const std::string& n : c.inputs) names.push_back({"--inputs", n});
  names.push_back({"--output", c.output});
  names.push_back({"--eps-q-column", c.eps_q_column});
  names.push_back({"--eps-p-column", c.eps_p_column});
  for (const auto& [option, name] : names)
    if (!isValidUtf8(name))
      throw core::InputError({}, 0, option,
                             "the column name '" + name + "' is not UTF-8, which the model file (JSON) "
                             "needs; re-encode the CSV file (e.g. iconv -f latin1 -t utf8)");
}

/// The grid points of the abstraction from the options and the data's ranges, before the build
/// (abstraction_size.hpp).
void checkSize(const AbstractSettings& s, const BuildOptions& o, const SampleSet& raw) {
  const InputScaling scaling = InputScaling::fromData(raw, o.scaling, o.scales);
  std::vector<double> lo, hi, widths;
  raw.inputRange(lo, hi);
  for (int k = 0; k < raw.dim(); ++k) widths.push_back((hi[k] - lo[k]) / scaling.scale[k]);
  checkGridPoints(gridPointsBound(widths, o.pieces, o.resolution), s.max_grid_points,
                  fmt::format("--resolution {:g} on {} inputs", o.resolution, raw.dim()), raw.dim());
}

/// A Lemma 1 LP that failed numerically: the row of the CSV file with the value of largest
/// magnitude in the columns used, the likely cause (double precision spans about 16 digits).
[[noreturn]] void rethrowWithRow(const AbstractSettings& s, const core::NumericalError& e) {
  core::CsvReader rows(s.samples);
  std::vector<std::string> names = s.columns.inputs;
  names.push_back(s.columns.output);
  std::vector<int> cols;
  for (const std::string& n : names) cols.push_back(rows.column(n));
  double largest = -1.0;
  long line = 0;
  std::string field;
  while (rows.next())
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double v = std::fabs(rows.number(cols[k]));
      if (v > largest) largest = v, line = rows.line(), field = names[k];
    }
  throw core::NumericalError(fmt::format(
      "{}:{}: field '{}': {}; the value of largest magnitude in the data, {:g}, is here: values "
      "that span more orders of magnitude than double precision holds (about 15) make the LP "
      "ill-conditioned; rescale the column",
      s.samples, line, field, e.what(), largest));
}

/// What a run reports (text summary and --json).
struct Summary {
  Range theta, sigma, shift, band;
  double band_mean = 0.0;
  std::string pieces;
};

Summary summarize(const Abstraction& a) {
  Summary m;
  double band_sum = 0.0;
  std::size_t band_n = 0;
  for (const PwaRegion& r : a.pwa.regions) {
    m.theta.add(r.theta);
    m.sigma.add(r.sigma);
    m.shift.add(r.shift_up);
    m.shift.add(r.shift_lo);
    if (r.stats.data_points > 0) m.band.add(r.stats.band_max);
    band_sum += r.stats.band_mean * static_cast<double>(r.stats.data_points);
    band_n += r.stats.data_points;
  }
  m.band_mean = band_n ? band_sum / static_cast<double>(band_n) : 0.0;
  for (std::size_t k = 0; k < a.pwa.pieces.size(); ++k) m.pieces += (k ? "x" : "") + std::to_string(a.pwa.pieces[k]);
  return m;
}

/// The informativeness (informativeness.hpp) at the raw samples and in their box.
Informativeness informativeness(const Abstraction& a, const SampleSet& raw) {
  std::vector<double> pts(raw.size() * static_cast<std::size_t>(raw.dim()));
  for (std::size_t j = 0; j < raw.size(); ++j) a.scaling.toScaled(raw.q(j), pts.data() + j * raw.dim());
  return assessInformativeness(a.pwa, *a.bounds, pts.data(), raw.size());
}

/// The informativeness lines of the summary.
void printInformativeness(const Abstraction& a, const Informativeness& info) {
  auto line = [](const char* where, const BandComparison& c) {
    std::printf("%s band mean %.6g, max %.6g; f_D band mean %.6g, max %.6g; ratio %.4g (%zu points inside, "
                "%zu outside)\n",
                where, c.band.mean, c.band.max, c.fd_band.mean, c.fd_band.max, c.ratio, c.inside, c.outside);
  };
  line("informative   at the samples:", info.at_points);
  line("              in the data box:", info.in_box);
  std::printf("              regions %zu, largest shift %.6g (largest sigma %.6g), domain covers %.1f %% of the "
              "data box\n",
              info.regions, info.largest_shift, info.largest_sigma, 100.0 * info.coverage);
  if (a.pwa.local_lipschitz)
    std::printf("              local L of the regions %.6g to %.6g (global L %.6g)\n", info.lipschitz_min,
                info.lipschitz_max, a.lipschitz);
}

nlohmann::json bandJson(const BandComparison& c) {
  return {{"band_mean", jsonNumber(c.band.mean)},       {"band_max", jsonNumber(c.band.max)},
          {"f_d_band_mean", jsonNumber(c.fd_band.mean)}, {"f_d_band_max", jsonNumber(c.fd_band.max)},
          {"ratio", jsonNumber(c.ratio)},                {"inside", c.inside},
          {"outside", c.outside}};
}

nlohmann::json informativenessJson(const Informativeness& info) {
  return {{"at_samples", bandJson(info.at_points)}, {"in_data_box", bandJson(info.in_box)},
          {"largest_shift", jsonNumber(info.largest_shift)}, {"largest_sigma", jsonNumber(info.largest_sigma)},
          {"domain_coverage", jsonNumber(info.coverage)}};
}

/// The summary lines of a built abstraction (before the model is written).
void printSummary(const AbstractSettings& s, const Abstraction& a) {
  const Summary m = summarize(a);
  std::printf("samples       %s: %zu points, %zu inputs\n", s.samples.c_str(), a.raw_points, s.columns.inputs.size());
  std::printf("preprocessed  %zu points (delta_q = %g, %s-norm)\n", a.merged_points, s.build.delta_q,
              std::string(toString(a.pwa.norm)).c_str());
  std::printf("lipschitz     %.9g (%s, scaled inputs)\n", a.lipschitz, a.lipschitz_estimated ? "estimated" : "given");
  if (a.pwa.max_regions > 0)
    std::printf("regions       %zu (refined from pieces %s up to %d, band ratio %g, data margin %g, r = %g, %s)\n",
                a.pwa.regions.size(), m.pieces.c_str(), a.pwa.max_regions, a.pwa.band_ratio, a.pwa.margin,
                s.build.resolution, s.one_shot ? "one-shot" : "incremental");
  else
    std::printf("regions       %zu (pieces %s, r = %g, %s)\n", a.pwa.regions.size(), m.pieces.c_str(),
                s.build.resolution, s.one_shot ? "one-shot" : "incremental");
  std::printf("theta         %s\n", m.theta.str().c_str());
  std::printf("sigma         %s (Prop. 2)\n", m.sigma.str().c_str());
  std::printf("shift         %s (%s)\n", m.shift.str().c_str(),
              a.pwa.shift == ShiftRule::Certified ? "certified" : "sigma of Prop. 2");
  std::printf("band          mean %.6g, max %.6g at the data (output range %.6g)\n", m.band_mean,
              m.band.hi < m.band.lo ? 0.0 : m.band.hi, a.pwa.output_range);
  const SoundnessReport& rep = a.soundness;
  std::printf("soundness     largest violation %.3g over %zu points and %zu samples: %s\n", rep.max_violation,
              rep.points_checked, rep.data_checked, rep.ok ? "ok" : "VIOLATED");
}

nlohmann::json rangeJson(const Range& r) {
  if (r.lo > r.hi) return nullptr;
  return {{"min", jsonNumber(r.lo)}, {"max", jsonNumber(r.hi)}};
}

/// The --json object (docs/cli.md, "discern abstract").
struct RunRecord {
  double read = 0.0, write = 0.0, total = 0.0;
  bool written = false;
  std::vector<std::string> plots;
  std::string plot_warning;
  nlohmann::json informativeness;  ///< informativenessJson
  int exit_code = kExitSolved;
};

nlohmann::json summaryJson(const AbstractSettings& s, const Abstraction& a, const RunRecord& run) {
  const Summary m = summarize(a);
  const SoundnessReport& rep = a.soundness;
  nlohmann::json j;
  j["samples"] = s.samples;
  j["points"] = a.raw_points;
  j["inputs"] = s.columns.inputs;
  j["output"] = s.columns.output;
  j["merged_points"] = a.merged_points;
  j["delta_q"] = s.build.delta_q;
  j["norm"] = std::string(toString(a.pwa.norm));
  j["lipschitz"] = jsonNumber(a.lipschitz);
  j["lipschitz_estimated"] = a.lipschitz_estimated;
  j["regions"] = a.pwa.regions.size();
  j["pieces"] = a.pwa.pieces;
  j["resolution"] = s.build.resolution;
  j["mode"] = s.one_shot ? "one-shot" : "incremental";
  j["theta"] = rangeJson(m.theta);
  j["sigma"] = rangeJson(m.sigma);
  j["shift"] = rangeJson(m.shift);
  j["shift_rule"] = a.pwa.shift == ShiftRule::Certified ? "certified" : "prop2";
  j["max_regions"] = a.pwa.max_regions;
  j["band"] = {{"mean", jsonNumber(m.band_mean)}, {"max", jsonNumber(m.band.hi < m.band.lo ? 0.0 : m.band.hi)}};
  j["output_range"] = jsonNumber(a.pwa.output_range);
  j["soundness"] = {{"ok", rep.ok}, {"max_violation", jsonNumber(rep.max_violation)},
                    {"points_checked", rep.points_checked}, {"data_checked", rep.data_checked},
                    {"worst", rep.worst}};
  j["seconds"] = {{"read", run.read}, {"preprocess", a.seconds.preprocess}, {"lipschitz", a.seconds.lipschitz},
                  {"abstraction", a.seconds.bounds + a.seconds.partition}, {"check", a.seconds.soundness},
                  {"write", run.write}, {"total", run.total}};
  j["model"] = run.written ? nlohmann::json(s.model_path) : nlohmann::json(nullptr);
  j["plots"] = run.plots;
  j["plot_warning"] = run.plot_warning.empty() ? nlohmann::json(nullptr) : nlohmann::json(run.plot_warning);
  j["informativeness"] = run.informativeness;
  j["exit_code"] = run.exit_code;
  return j;
}

/// Steps 1-6 of abstraction_builder.hpp, with a progress line every 5 s while they run.
Abstraction buildWithProgress(const AbstractSettings& s, const BuildOptions& options, const SampleSet& raw) {
  try {
    Heartbeat beat("abstract", fmt::format("scaling, Alg. 1, eq. (3), Prop. 1 on {} samples", raw.size()),
                   s.log.progress_seconds);
    Abstraction a = buildBounds(raw, options);
    std::size_t cells = 1;
    for (int p : options.pieces) cells *= static_cast<std::size_t>(p);
    beat.set(fmt::format("Alg. 3 with Alg. 2 (r = {:g}) on {} cell(s) of {} merged points, then the soundness check",
                         options.resolution, cells, a.merged_points));
    buildPwa(a, options);
    return a;
  } catch (const core::NumericalError& e) {
    rethrowWithRow(s, e);
  }
}

}  // namespace

CLI::App* AbstractCommand::attach(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "abstract", "Data-driven Lipschitz bounds and their piecewise-affine abstraction of samples in a CSV file");
  AbstractSettings& s = settings_;
  const CLI::Validator non_negative = numberAtLeast(0.0);
  sub->add_option("SAMPLES", s.samples, "CSV file with a header line (plain or gzip'd)");
  sub->add_option("--inputs", s.columns.inputs, "input columns, comma-separated")->delimiter(',');
  sub->add_option("--output", s.columns.output, "output column");
  addOutOption(*sub, s.model_path, "the model JSON to write");
  sub->add_option("--norm", s.norm, "norm of the Lipschitz cones: inf, 1 or 2")
      ->check(CLI::IsMember({"inf", "1", "2"}))
      ->capture_default_str();
  sub->add_option("--lipschitz", s.lipschitz, "Lipschitz constant (scaled inputs; default: estimated, eq. 3)")
      ->check(non_negative);
  sub->add_option("--delta-q", s.build.delta_q, "merge radius of the pre-processing (Alg. 1, scaled inputs)")
      ->check(non_negative)
      ->capture_default_str();
  sub->add_option("--pieces", s.build.pieces, "partition pieces per input, comma-separated (default 1 each)")
      ->delimiter(',')
      ->transform(integerAtLeast(1));
  sub->add_option("--resolution", s.build.resolution, "grid resolution r of Alg. 2 (scaled inputs)")
      ->check(numberAtLeast(0.0, true))
      ->capture_default_str();
  sub->add_option("--max-grid-points", s.max_grid_points,
                  "refuse a --resolution whose grids (Alg. 2) may exceed this many points in all")
      ->transform(integerAtLeast(1, std::numeric_limits<std::int64_t>::max()))
      ->capture_default_str();
  CLI::Option* inc = sub->add_flag("--incremental", s.incremental, "Alg. 2, incremental (default)");
  CLI::Option* one = sub->add_flag("--one-shot", s.one_shot, "one LP over all grid points of a region");
  inc->excludes(one);
  handles_.eps_q = sub->add_option("--eps-q", s.columns.eps_q, "input noise bound of every sample (raw units)")
                       ->check(non_negative);
  handles_.eps_p = sub->add_option("--eps-p", s.columns.eps_p, "output noise bound of every sample")
                       ->check(non_negative);
  sub->add_option("--eps-q-column", s.columns.eps_q_column, "column with per-sample input noise bounds");
  sub->add_option("--eps-p-column", s.columns.eps_p_column, "column with per-sample output noise bounds");
  sub->add_option("--scaling", s.scaling, "input scaling: data-range (default), raw, or user (with --scales)")
      ->check(CLI::IsMember({"data-range", "raw", "user"}));
  handles_.scales = sub->add_option("--scales", s.build.scales, "user scales, one per input, comma-separated")
                        ->delimiter(',')
                        ->check(numberAtLeast(0.0, true));
  sub->add_option("--min-points", s.build.min_points, "cells with fewer samples are dropped")
      ->transform(integerAtLeast(0))
      ->capture_default_str();
  handles_.margin = sub->add_option("--margin", s.build.margin, "margin around the data of a region (scaled units)")
                        ->check(non_negative)
                        ->capture_default_str();
  sub->add_flag("--no-shrink", s.no_shrink, "keep whole partition cells (do not shrink to the data)");
  sub->add_option("--shift", s.shift,
                  "step 5 of Alg. 2: certified (a proven shift per side, default) or prop2 (sigma of Prop. 2, the paper)")
      ->check(CLI::IsMember({"certified", "prop2"}))
      ->capture_default_str();
  sub->add_option("--max-regions", s.build.max_regions,
                  "adaptive refinement from --pieces up to K regions that follow the data (0: the fixed partition)")
      ->transform(integerAtLeast(0))
      ->capture_default_str();
  sub->add_option("--band-ratio", s.build.band_ratio,
                  "refinement target: a region is done when its band is at most R x its f_D band at its samples")
      ->check(numberAtLeast(0.0, true))
      ->capture_default_str();
  sub->add_flag("--local-lipschitz", s.build.local_lipschitz,
                "each region's own Lipschitz constant: eq. (3) over the samples within one grid cell of it (an "
                "assumption of the same kind as eq. (3), on less data)");
  sub->add_option("--data-margin", s.build.data_margin,
                  "refinement: margin of a region's outer faces around its samples (scaled; default delta_q + input "
                  "noise)")
      ->check(non_negative);
  addThreadsOption(*sub, s.build.threads, "threads");
  sub->add_option("--plot", s.plot_dir,
                  "draw Fig. 1-style pictures into DIR: per input, the data, f_lo_D/f_up_D and the piecewise-affine "
                  "band along it (gnuplot, PNG and SVG)");
  handles_.slice = sub->add_option(
      "--slice", s.slice,
      "with --plot: fix the other inputs at these raw values, e.g. v_x=30,v_y=0 (default: the data median)");
  sub->add_flag("--json", s.json, "print one JSON object instead of the summary (docs/cli.md)");
  addLogOptions(*sub, s.log, true);
  sub->footer(exitCodeHelp(
      {{kExitSolved, "the abstraction is built, checked sound and written"},
       {kExitFailure, "the soundness check failed (nothing written), the model could not be "
                      "written, or gnuplot failed on --plot"},
       {kExitBadInput, "bad input: a malformed or missing CSV file (the message names file, line, "
                       "column), a bad command line, or a grid above --max-grid-points"},
       {kExitNumerical, "a Lemma 1 LP failed numerically (the message names the CSV row of the "
                        "largest value)"}}));

  eval_app_ = sub->add_subcommand("eval", "Evaluate a saved abstraction at the points of a CSV file");
  eval_app_->add_option("MODEL", eval_.model, "model JSON written by `discern abstract`")->required();
  eval_app_->add_option("POINTS", eval_.points, "CSV file with the model's input columns")->required();
  addOutOption(*eval_app_, eval_.out, "output CSV (default: stdout)");
  addLogOptions(*eval_app_, eval_.log);
  eval_app_->footer(exitCodeHelp(
      {{kExitSolved, "every point evaluated"},
       {kExitFailure, "the output file could not be written"},
       {kExitBadInput, "bad input: a malformed or missing model or CSV file, or a bad command line"}}));
  return sub;
}

int AbstractCommand::run() const { return eval_app_ && eval_app_->parsed() ? runEval() : runAbstract(); }

void AbstractCommand::warnUnusedOptions() const {
  const AbstractSettings& s = settings_;
  if (s.scaling != "user")
    warnIfGiven(handles_.scales, "abstract", "--scales has no effect without --scaling user");
  if (s.plot_dir.empty()) warnIfGiven(handles_.slice, "abstract", "--slice has no effect without --plot");
  if (s.no_shrink)
    warnIfGiven(handles_.margin, "abstract", "--margin has no effect with --no-shrink (whole cells are kept)");
  if (!s.columns.eps_q_column.empty())
    warnIfGiven(handles_.eps_q, "abstract", "--eps-q has no effect with --eps-q-column (the column gives the bounds)");
  if (!s.columns.eps_p_column.empty())
    warnIfGiven(handles_.eps_p, "abstract", "--eps-p has no effect with --eps-p-column (the column gives the bounds)");
}

int AbstractCommand::runAbstract() const {
  const AbstractSettings& s = settings_;
  applyLogSettings(s.log);
  if (s.samples.empty()) throw core::InputError("abstract: SAMPLES.csv is required");
  if (s.columns.inputs.empty()) throw core::InputError("abstract: --inputs is required");
  if (s.columns.output.empty()) throw core::InputError("abstract: --output is required");
  if (s.model_path.empty()) throw core::InputError("abstract: -o MODEL.json is required");
  const std::vector<int>& pieces = s.build.pieces;
  if (!pieces.empty() && pieces.size() != s.columns.inputs.size())
    throw core::InputError({}, 0, "--pieces",
                           fmt::format("{} values for {} inputs", pieces.size(), s.columns.inputs.size()));
  checkColumnNames(s.columns);
  warnUnusedOptions();
  const BuildOptions options = buildOptions(s);
  const core::Stopwatch whole;

  core::Stopwatch watch;
  checkInputPath(s.samples);
  checkOutputPath(s.model_path, {s.samples});
  if (!s.plot_dir.empty()) prepareOutputFolder(s.plot_dir, "--plot");
  const SampleSet raw = readSamplesCsv(s.samples, s.columns);
  if (!s.plot_dir.empty()) slicePoint(s.slice, s.columns.inputs, raw);  // a bad --slice fails before any work
  checkSize(s, options, raw);
  RunRecord run;
  run.read = watch.seconds();

  const Abstraction a = buildWithProgress(s, options, raw);
  const Informativeness info = informativeness(a, raw);
  run.informativeness = informativenessJson(info);
  if (!s.json) {
    printSummary(s, a);
    printInformativeness(a, info);
  }
  if (!a.soundness.ok) {
    std::fprintf(stderr, "discern abstract: error: the abstraction violates its guarantee (%s); no model written\n",
                 core::printableText(a.soundness.worst).c_str());
    run.exit_code = kExitFailure;
    run.total = whole.seconds();
    if (s.json) std::printf("%s\n", dumpJson(summaryJson(s, a, run)).c_str());
    return kExitFailure;
  }

  watch.restart();
  AbstractionModel model;
  model.pwa = a.pwa;
  model.samples = a.bounds->samples();
  model.columns = s.columns;
  model.source = s.samples;
  try {
    saveAbstractionJson(s.model_path, model);
    run.written = true;
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "discern abstract: error: %s\n", e.what());
    run.exit_code = kExitFailure;  // an I/O error, not bad input
  }
  run.write = watch.seconds();
  if (run.written && !s.plot_dir.empty()) {
    try {
      run.plots = drawSlices(s, raw, a.pwa, *a.bounds, run.plot_warning);
    } catch (const std::runtime_error& e) {  // gnuplot ran and failed
      std::fprintf(stderr, "discern abstract: error: %s\n", core::printableText(e.what()).c_str());
      run.exit_code = kExitFailure;
    }
  }
  run.total = whole.seconds();
  if (s.json) {
    std::printf("%s\n", dumpJson(summaryJson(s, a, run)).c_str());
    return run.exit_code;
  }
  std::printf("time          read %.3f s, preprocess %.3f s, lipschitz %.3f s, abstraction %.3f s, "
              "check %.3f s, write %.3f s, total %.3f s\n",
              run.read, a.seconds.preprocess, a.seconds.lipschitz, a.seconds.bounds + a.seconds.partition,
              a.seconds.soundness, run.write, run.total);
  if (run.written) std::printf("wrote         %s\n", s.model_path.c_str());
  for (const std::string& p : run.plots) std::printf("plot          %s\n", p.c_str());
  return run.exit_code;
}

int AbstractCommand::runEval() const {
  applyLogSettings(eval_.log);
  checkInputPath(eval_.model);
  checkInputPath(eval_.points);
  checkOutputPath(eval_.out, {eval_.model, eval_.points});
  const AbstractionModel model = loadAbstractionJson(eval_.model);
  const int n = model.pwa.dim();
  CsvColumns cols;
  cols.inputs = model.columns.inputs;
  cols.output = model.columns.inputs.at(0);  // points need no output column: read an input twice
  const SampleSet pts = readSamplesCsv(eval_.points, cols);
  const DataDrivenBounds bounds(model.samples, model.pwa.norm, model.pwa.lipschitz);
  // A region with its own Lipschitz constant sandwiches the bounds it was built for (its L over
  // the samples of its widened box, local_lipschitz.hpp): f_lo_d, f_up_d are those there.
  std::vector<std::shared_ptr<const DataDrivenBounds>> local(model.pwa.regions.size());
  for (std::size_t i = 0; i < local.size(); ++i) {
    const PwaRegion& r = model.pwa.regions[i];
    if (r.local_lipschitz) local[i] = rebuildLocalBounds(bounds, r.lipschitz_box, r.lipschitz);
  }

  std::string text;
  for (int k = 0; k < n; ++k) text += model.columns.inputs[k] + ",";
  text += "f_lo_pwa,f_lo_d,f_up_d,f_up_pwa\n";
  std::vector<double> q(n);
  std::size_t outside = 0;
  for (std::size_t j = 0; j < pts.size(); ++j) {
    model.pwa.scaling.toScaled(pts.q(j), q.data());
    double lo_pwa = 0.0, up_pwa = 0.0;
    const std::optional<std::size_t> region = model.pwa.findRegion(q.data());
    if (!model.pwa.evaluate(q.data(), lo_pwa, up_pwa)) {
      lo_pwa = up_pwa = std::numeric_limits<double>::quiet_NaN();
      ++outside;
    }
    for (int k = 0; k < n; ++k) text += fmt::format("{},", pts.q(j)[k]);
    const DataDrivenBounds& b = region && local[*region] ? *local[*region] : bounds;
    text += fmt::format("{},{},{},{}\n", lo_pwa, b.lower(q.data()), b.upper(q.data()), up_pwa);
  }
  if (outside)
    warning("abstract eval", fmt::format("{} of {} points lie outside the abstraction's domain (pwa bounds nan)",
                                         outside, pts.size()));
  if (eval_.out.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return kExitSolved;
  }
  try {
    writeTextFile(eval_.out, text);
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "discern abstract eval: error: %s\n", e.what());
    return kExitFailure;  // an I/O error after the work
  }
  std::printf("wrote %zu points to %s\n", pts.size(), eval_.out.c_str());
  return kExitSolved;
}

}  // namespace discern::apps
