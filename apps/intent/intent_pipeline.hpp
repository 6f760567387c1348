#pragma once
/// \file intent_pipeline.hpp
/// The driver intent identification pipeline of the paper's case study (Sec. V), stage by stage:
///   data (highD files, or the built-in synthetic highway) -> windows aligned on the lane change
///   -> per-intent sample sets, train/test split by vehicle -> abstractions of f^x, f^y, f^c
///   (intent_abstraction.hpp) for each number of regions N -> inclusion models (18)-(21)
///   -> T-detectability of every pair with its domain transit time (Table I)
///   -> invalidation of one held-out trajectory per intent over time (Table II, Fig. 2)
///   -> identification of every held-out trajectory (correct / ambiguous / outside / wrong), with
///      the domain status of every step (discrimination/domain_check.hpp) and the coverage.
/// `runIntentPipeline` returns every number; intent_report.hpp writes the report folder.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "apps/intent/highway_generator.hpp"
#include "apps/intent/intent_abstraction.hpp"
#include "apps/intent/intent_samples.hpp"
#include "apps/intent/intent_windows.hpp"
#include "core/model.hpp"
#include "discrimination/detectability.hpp"
#include "discrimination/inclusion_model.hpp"
#include "discrimination/invalidation.hpp"
#include "discrimination/witness_analysis.hpp"

namespace discern::apps::intent {

struct IntentOptions {
  std::vector<std::string> data;  ///< highD folders/files; empty: generate the built-in data
  std::string out = "intent_report";
  std::uint64_t seed = 1;
  std::vector<int> regions = {2, 3, 4};
  HighwayOptions highway;         ///< built-in data (its seed is `seed`)
  WindowOptions windows;
  NoiseBounds noise;              ///< measurement noise bounds (also V)
  SplitOptions split;
  AbstractionStageOptions abstraction;
  /// Process noise W = [w_px, w_vx, w_py, w_vy] (symmetric). w_pos < 0: automatic, the Euler
  /// residual bound 1/2 a_max dt^2 with a_max = w_pos_factor * the largest |a| of the training data.
  double w_pos = -1.0, w_pos_factor = 1.25;
  double w_vel = 0.02;
  int t_max = 256;                ///< largest T of the detection searches (as `discern detect`)
  discrimination::Formulation formulation = discrimination::Formulation::Auto;  ///< as `discern detect`
  double milp_time_limit = core::kInf;  ///< seconds per MILP; +infinity: none
  discrimination::Window online_window = discrimination::Window::AllData;
  int threads = 0;                ///< 0: all cores
  /// "" = none; else for every pair and N the detection MILPs at T and T - 1 (the MILP before
  /// propagation when propagation decided it), with answers.csv (apps/exported_answers.hpp)
  std::string export_mps_dir;
  /// Share of a model's own held-out steps inside its domain below which the report warns.
  double coverage_warning = 0.95;
  bool figures = true;
  /// Also the paper's variant of every abstraction (Prop. 2's sigma, N fixed pieces with the
  /// margin of the fixed partition), its inclusion models and its Table I T, shown beside.
  bool compare_paper = true;
  /// Region budgets of the trade-off study (intent_tradeoff.hpp); empty: none.
  std::vector<int> tradeoff;
  /// Progress lines (stage, how far, elapsed); empty = silent.
  std::function<void(const std::string&)> progress;
  /// Seconds between the lines of a stage that reports every MILP (the transit times).
  double progress_seconds = 5.0;
};

struct PairTable {
  int a = 0, b = 0;
  std::vector<discrimination::PairResult> detect;       ///< per N
  std::vector<discrimination::TransitResult> transit;   ///< per N
  std::vector<discrimination::PairResult> paper_detect; ///< per N, the paper's variant (compare_paper)
  /// per N: what sets T, the witness of T - 1 (discrimination/witness_analysis.hpp)
  std::vector<discrimination::WitnessAnalysis> witness;
};

struct OnlineTrace {
  Intent intent = Intent::Keep;
  std::size_t window = 0;  ///< index into IntentRun::windows
  std::vector<discrimination::OnlineResult> result;  ///< per N
  std::vector<int> identified_at;   ///< per N: max over the other models of t_max (-1: not all)
  std::vector<double> seconds;      ///< per N
};

/// The identification of one held-out trajectory, per N. Verdicts:
///   correct    its own model is the only one left;
///   ambiguous  its own model and others are left;
///   outside    its own model is invalidated and the trajectory leaves (or may leave, within
///              the noise) that model's domain: unknown, no guarantee covers it;
///   wrong      its own model is invalidated while every step is inside its domain: a failure of
///              the guarantee of Theorem 2 (or of the Lipschitz assumption (3)); `failure_step`
///              names the first step of the invalidation.
struct Identification {
  std::size_t window = 0;
  Intent intent = Intent::Keep;
  std::vector<std::vector<int>> valid;  ///< per N: models not invalidated by the whole trajectory
  std::vector<std::string> verdict;     ///< per N: correct, ambiguous, outside, wrong
  /// per N, per model: consistent, invalidated by its dynamics, or outside its domain
  std::vector<std::array<discrimination::Verdict, kIntents>> reasons;
  /// per N, per model: steps inside / at the edge of / outside that model's domain
  std::vector<std::array<int, kIntents>> inside, edge, outside;
  std::vector<int> covering;            ///< per N: models whose domain holds every step
  std::vector<int> failure_step;        ///< per N: first invalidating step of a wrong one (-1)
};

/// The share of the held-out steps inside a model's domain (domain_check.hpp), per N and model.
struct Coverage {
  long own_steps = 0, own_inside = 0, own_edge = 0, own_outside = 0;  ///< its own intent's test steps
  long all_steps = 0, all_inside = 0;                                 ///< every test step
  double ownShare() const { return own_steps ? static_cast<double>(own_inside) / own_steps : 1.0; }
  double allShare() const { return all_steps ? static_cast<double>(all_inside) / all_steps : 1.0; }
};

/// One budget of the trade-off study (intent_tradeoff.hpp).
struct TradeoffRow {
  int budget = 0;
  std::size_t regions = 0;        ///< over the nine functions
  double ratio_mean = 0.0;        ///< mean over the nine functions of band mean / f_D band mean
  double ratio_max = 0.0;
  double band_py = 0.0;           ///< mean f^c band of the lane changes (Models I, II), m
  double band_ay = 0.0;           ///< mean a_y band of the lane changes, m/s^2
  double abstraction_seconds = 0.0;
  std::array<discrimination::PairResult, 3> detect;  ///< I&II, II&III, I&III
  double detect_seconds = 0.0;    ///< sum of the three searches' CPU times
};

struct TradeoffPick {
  int budget = 0;
  std::string reason;
};

struct StageTime {
  std::string stage;
  double seconds = 0.0;
};

struct IntentRun {
  IntentOptions options;
  std::string data_source;  ///< "built-in synthetic highway (seed S)" or the paths
  std::size_t tracks = 0;
  std::vector<IntentWindow> windows;
  Split split;
  double dt = 0.0;
  std::array<IntentSamples, kIntents> samples;
  std::array<IntentFunctions, kIntents> functions;  ///< per intent: f^x, f^y, f^c
  std::array<IntentFunctions, kIntents> paper_functions;  ///< the paper's variant (compare_paper)
  std::array<discrimination::Box, kIntents> W, V;
  std::vector<std::array<discrimination::InclusionModel, kIntents>> models;  ///< per N
  std::vector<std::array<discrimination::InclusionModel, kIntents>> paper_models;  ///< per N (compare_paper)
  std::vector<PairTable> pairs;            ///< (I,II), (II,III), (I,III) as in Table I
  std::vector<OnlineTrace> online;         ///< one per intent (Table II, Fig. 2)
  std::vector<Identification> identification;
  std::vector<std::array<Coverage, kIntents>> coverage;  ///< per N, per model
  /// per intent: the domain margin grounded in the data (scaled inputs: the largest eps_q of
  /// the points after Alg. 1, i.e. the input noise plus the pre-processing spread), of f^x/f^y
  /// and of f^c, and the margin used (the larger of it and --margin)
  std::array<double, kIntents> margin_data_x{}, margin_data_c{}, margin_used_x{}, margin_used_c{};
  std::vector<std::string> exported;       ///< MPS files written by --export-mps
  std::vector<StageTime> stages;
  std::vector<std::string> figures;        ///< files written
  std::string figure_error;                ///< why figures are missing ("" if drawn)
  std::vector<TradeoffRow> tradeoff;       ///< per budget of options.tradeoff
  TradeoffPick tradeoff_pick;
};

/// Runs every stage; throws core::InputError on bad data or options.
IntentRun runIntentPipeline(const IntentOptions& options);

/// The vehicle inclusion model of intent i with the abstractions of regions index n (of the
/// paper's variant with `paper`).
discrimination::InclusionModel buildIntentModel(const IntentRun& run, int intent, std::size_t n, bool paper = false);

/// The same from the functions of one intent, the step and the noise boxes.
discrimination::InclusionModel buildIntentModel(const IntentFunctions& functions, int intent, std::size_t n, double dt,
                                                const discrimination::Box& W, const discrimination::Box& V);

/// The detection options of the pipeline's searches (Table I).
discrimination::DetectOptions detectOptions(const IntentOptions& options);

/// The measured output trajectory (N x 4) of a window: its normalized states.
discrimination::Matrix windowOutputs(const IntentWindow& w);

}  // namespace discern::apps::intent
