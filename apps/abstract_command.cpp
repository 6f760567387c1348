#include "apps/abstract_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "abstraction/abstraction_builder.hpp"
#include "abstraction/csv.hpp"
#include "abstraction/informativeness.hpp"
#include "abstraction/local_lipschitz.hpp"
#include "apps/abstraction_json.hpp"
#include "apps/abstraction_plot.hpp"
#include "apps/cli_options.hpp"
#include "apps/exit_codes.hpp"
#include "apps/gnuplot.hpp"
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

/// One Fig. 1-style picture per input (--plot).
int drawSlices(const AbstractSettings& s, const SampleSet& raw, const PwaAbstraction& pwa, const DataDrivenBounds& bounds) {
  const std::vector<std::string>& inputs = s.columns.inputs;
  const std::string& output = s.columns.output;
  const std::vector<double> fixed = slicePoint(s.slice, inputs, raw);
  std::vector<double> lo, hi;
  raw.inputRange(lo, hi);
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const SliceCurve c = evaluateSlice(pwa, bounds, static_cast<int>(k), fixed, lo[k], hi[k], 500);
    std::string where;
    for (std::size_t j = 0; j < inputs.size(); ++j)
      if (j != k) where += fmt::format(", {} = {:.4g}", inputs[j], fixed[j]);
    const GnuplotFigure f =
        sliceFigure("slice_" + inputs[k], output + " along " + inputs[k] + where, inputs[k], output, c, raw);
    try {
      for (const std::string& p : renderFigure(f, s.plot_dir)) std::printf("plot          %s\n", p.c_str());
    } catch (const GnuplotMissing& e) {
      std::fprintf(stderr, "discern: error: %s\n", e.what());
      return kExitFailure;
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "discern: error: %s\n", e.what());
      return kExitFailure;
    }
  }
  return kExitSolved;
}

/// The builder's options from the command line (CLI11 has checked every choice).
BuildOptions buildOptions(const AbstractSettings& s) {
  BuildOptions o = s.build;
  o.scaling = s.scaling == "raw" ? ScalingMode::Raw : s.scaling == "user" ? ScalingMode::User : ScalingMode::DataRange;
  if (o.scaling == ScalingMode::User && o.scales.size() != s.columns.inputs.size())
    throw core::InputError("abstract: --scaling user needs --scales with one value per input");
  o.norm = parseNorm(s.norm);
  if (s.lipschitz >= 0) o.lipschitz = s.lipschitz;
  o.shrink_to_data = !s.no_shrink;
  o.mode = s.one_shot ? AbstractionMode::OneShot : AbstractionMode::Incremental;
  o.shift = s.shift == "prop2" ? ShiftRule::Proposition2 : ShiftRule::Certified;
  o.source = s.samples;
  return o;
}

/// The informativeness lines (informativeness.hpp) at the raw samples and in their box.
void printInformativeness(const Abstraction& a, const SampleSet& raw) {
  std::vector<double> pts(raw.size() * static_cast<std::size_t>(raw.dim()));
  for (std::size_t j = 0; j < raw.size(); ++j) a.scaling.toScaled(raw.q(j), pts.data() + j * raw.dim());
  const Informativeness info = assessInformativeness(a.pwa, *a.bounds, pts.data(), raw.size());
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

/// The summary lines of a built abstraction (before the model is written).
void printSummary(const AbstractSettings& s, const Abstraction& a) {
  Range theta, sigma, shift, band;
  double band_sum = 0.0;
  std::size_t band_n = 0;
  for (const PwaRegion& r : a.pwa.regions) {
    theta.add(r.theta);
    sigma.add(r.sigma);
    shift.add(r.shift_up);
    shift.add(r.shift_lo);
    if (r.stats.data_points > 0) band.add(r.stats.band_max);
    band_sum += r.stats.band_mean * static_cast<double>(r.stats.data_points);
    band_n += r.stats.data_points;
  }
  const double band_mean = band_n ? band_sum / static_cast<double>(band_n) : 0.0;
  std::printf("samples       %s: %zu points, %zu inputs\n", s.samples.c_str(), a.raw_points, s.columns.inputs.size());
  std::printf("preprocessed  %zu points (delta_q = %g, %s-norm)\n", a.merged_points, s.build.delta_q,
              std::string(toString(a.pwa.norm)).c_str());
  std::printf("lipschitz     %.9g (%s, scaled inputs)\n", a.lipschitz, a.lipschitz_estimated ? "estimated" : "given");
  std::string pieces;
  for (std::size_t k = 0; k < a.pwa.pieces.size(); ++k) pieces += (k ? "x" : "") + std::to_string(a.pwa.pieces[k]);
  if (a.pwa.max_regions > 0)
    std::printf("regions       %zu (refined from pieces %s up to %d, band ratio %g, data margin %g, r = %g, %s)\n",
                a.pwa.regions.size(), pieces.c_str(), a.pwa.max_regions, a.pwa.band_ratio, a.pwa.margin,
                s.build.resolution, s.one_shot ? "one-shot" : "incremental");
  else
    std::printf("regions       %zu (pieces %s, r = %g, %s)\n", a.pwa.regions.size(), pieces.c_str(), s.build.resolution,
                s.one_shot ? "one-shot" : "incremental");
  std::printf("theta         %s\n", theta.str().c_str());
  std::printf("sigma         %s (Prop. 2)\n", sigma.str().c_str());
  std::printf("shift         %s (%s)\n", shift.str().c_str(),
              a.pwa.shift == ShiftRule::Certified ? "certified" : "sigma of Prop. 2");
  std::printf("band          mean %.6g, max %.6g at the data (output range %.6g)\n", band_mean,
              band.hi < band.lo ? 0.0 : band.hi, a.pwa.output_range);
  const SoundnessReport& rep = a.soundness;
  std::printf("soundness     largest violation %.3g over %zu points and %zu samples: %s\n", rep.max_violation,
              rep.points_checked, rep.data_checked, rep.ok ? "ok" : "VIOLATED");
}

}  // namespace

CLI::App* AbstractCommand::attach(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "abstract", "Data-driven Lipschitz bounds and their piecewise-affine abstraction of samples in a CSV file");
  AbstractSettings& s = settings_;
  sub->add_option("SAMPLES", s.samples, "CSV file with a header line (plain or gzip'd)");
  sub->add_option("--inputs", s.columns.inputs, "input columns, comma-separated")->delimiter(',');
  sub->add_option("--output", s.columns.output, "output column");
  sub->add_option("--norm", s.norm, "norm of the Lipschitz cones: inf, 1 or 2")
      ->check(CLI::IsMember({"inf", "1", "2"}))
      ->capture_default_str();
  sub->add_option("--lipschitz", s.lipschitz, "Lipschitz constant (scaled inputs; default: estimated, eq. 3)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--delta-q", s.build.delta_q, "merge radius of the pre-processing (Alg. 1, scaled inputs)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--pieces", s.build.pieces, "partition pieces per input, comma-separated (default 1 each)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  sub->add_option("--resolution", s.build.resolution, "grid resolution r of Alg. 2 (scaled inputs)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI::Option* inc = sub->add_flag("--incremental", s.incremental, "Alg. 2, incremental (default)");
  CLI::Option* one = sub->add_flag("--one-shot", s.one_shot, "one LP over all grid points of a region");
  inc->excludes(one);
  sub->add_option("-o,--model", s.model_path, "the model JSON to write");
  sub->add_option("--eps-q", s.columns.eps_q, "input noise bound of every sample (raw units)")->check(CLI::NonNegativeNumber);
  sub->add_option("--eps-p", s.columns.eps_p, "output noise bound of every sample")->check(CLI::NonNegativeNumber);
  sub->add_option("--eps-q-column", s.columns.eps_q_column, "column with per-sample input noise bounds");
  sub->add_option("--eps-p-column", s.columns.eps_p_column, "column with per-sample output noise bounds");
  sub->add_option("--scaling", s.scaling, "input scaling: data-range (default), raw, or user (with --scales)")
      ->check(CLI::IsMember({"data-range", "raw", "user"}));
  sub->add_option("--scales", s.build.scales, "user scales, one per input, comma-separated")->delimiter(',');
  sub->add_option("--min-points", s.build.min_points, "cells with fewer samples are dropped")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--margin", s.build.margin, "margin around the data of a region (scaled units)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_flag("--no-shrink", s.no_shrink, "keep whole partition cells (do not shrink to the data)");
  sub->add_option("--shift", s.shift,
                  "step 5 of Alg. 2: certified (a proven shift per side, default) or prop2 (sigma of Prop. 2, the paper)")
      ->check(CLI::IsMember({"certified", "prop2"}))
      ->capture_default_str();
  sub->add_option("--max-regions", s.build.max_regions,
                  "adaptive refinement from --pieces up to K regions that follow the data (0: the fixed partition)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--band-ratio", s.build.band_ratio,
                  "refinement target: a region is done when its band is at most R x its f_D band at its samples")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_flag("--local-lipschitz", s.build.local_lipschitz,
                "each region's own Lipschitz constant: eq. (3) over the samples within one grid cell of it (an "
                "assumption of the same kind as eq. (3), on less data)");
  sub->add_option("--data-margin", s.build.data_margin,
                  "refinement: margin of a region's outer faces around its samples (scaled; default delta_q + input "
                  "noise)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--threads", s.build.threads, "threads (0 = all cores)")->check(CLI::NonNegativeNumber);
  sub->add_option("--plot", s.plot_dir,
                  "draw Fig. 1-style pictures into DIR: per input, the data, f_lo_D/f_up_D and the piecewise-affine "
                  "band along it (gnuplot, PNG and SVG)");
  sub->add_option("--slice", s.slice,
                  "with --plot: fix the other inputs at these raw values, e.g. v_x=30,v_y=0 (default: the data median)");
  sub->footer(std::string(kExitCodeHelp));

  eval_app_ = sub->add_subcommand("eval", "Evaluate a saved abstraction at the points of a CSV file");
  eval_app_->add_option("MODEL", eval_.model, "model JSON written by `discern abstract`")->required();
  eval_app_->add_option("POINTS", eval_.points, "CSV file with the model's input columns")->required();
  eval_app_->add_option("-o,--out", eval_.out, "output CSV (default: stdout)");
  return sub;
}

int AbstractCommand::run() const { return eval_app_ && eval_app_->parsed() ? runEval() : runAbstract(); }

int AbstractCommand::runAbstract() const {
  const AbstractSettings& s = settings_;
  if (s.samples.empty()) throw core::InputError("abstract: SAMPLES.csv is required");
  if (s.columns.inputs.empty()) throw core::InputError("abstract: --inputs is required");
  if (s.columns.output.empty()) throw core::InputError("abstract: --output is required");
  if (s.model_path.empty()) throw core::InputError("abstract: -o MODEL.json is required");
  const std::vector<int>& pieces = s.build.pieces;
  if (!pieces.empty() && pieces.size() != s.columns.inputs.size())
    throw core::InputError(
        fmt::format("abstract: --pieces has {} values for {} inputs", pieces.size(), s.columns.inputs.size()));
  const BuildOptions options = buildOptions(s);
  const core::Stopwatch whole;

  core::Stopwatch watch;
  checkInputPath(s.samples);
  const SampleSet raw = readSamplesCsv(s.samples, s.columns);
  if (!s.plot_dir.empty()) slicePoint(s.slice, s.columns.inputs, raw);  // a bad --slice fails before any work
  const double t_read = watch.seconds();

  const Abstraction a = build(raw, options);
  printSummary(s, a);
  printInformativeness(a, raw);
  if (!a.soundness.ok) {
    std::fprintf(stderr, "discern: error: the abstraction violates its guarantee (%s); no model written\n",
                 a.soundness.worst.c_str());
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
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "discern: error: %s\n", e.what());
    return kExitFailure;  // an I/O error, not bad input
  }
  const double t_write = watch.seconds();
  std::printf("time          read %.3f s, preprocess %.3f s, lipschitz %.3f s, abstraction %.3f s, "
              "check %.3f s, write %.3f s, total %.3f s\n",
              t_read, a.seconds.preprocess, a.seconds.lipschitz, a.seconds.bounds + a.seconds.partition,
              a.seconds.soundness, t_write, whole.seconds());
  std::printf("wrote         %s\n", s.model_path.c_str());
  if (!s.plot_dir.empty()) return drawSlices(s, raw, a.pwa, *a.bounds);
  return kExitSolved;
}

int AbstractCommand::runEval() const {
  checkInputPath(eval_.model);
  checkInputPath(eval_.points);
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
    const DataDrivenBounds& b = region && local[*region] ? *local[*region] : bounds;
    for (int k = 0; k < n; ++k) text += fmt::format("{},", pts.q(j)[k]);
    text += fmt::format("{},{},{},{}\n", lo_pwa, b.lower(q.data()), b.upper(q.data()), up_pwa);
  }
  if (outside)
    std::fprintf(stderr, "discern: %zu of %zu points lie outside the abstraction's domain (pwa bounds nan)\n",
                 outside, pts.size());
  if (eval_.out.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return kExitSolved;
  }
  const std::string tmp = eval_.out + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      std::fprintf(stderr, "discern: error: %s: cannot write\n", eval_.out.c_str());
      return kExitFailure;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, eval_.out, ec);
  if (ec) {
    std::remove(tmp.c_str());
    std::fprintf(stderr, "discern: error: %s: %s\n", eval_.out.c_str(), ec.message().c_str());
    return kExitFailure;
  }
  std::printf("wrote %zu points to %s\n", pts.size(), eval_.out.c_str());
  return kExitSolved;
}

}  // namespace discern::apps
