#include "apps/intent/intent_report.hpp"

#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/gnuplot.hpp"
#include "apps/intent/intent_figures.hpp"
#include "apps/json_number.hpp"
#include "apps/json_output.hpp"
#include "apps/text_file.hpp"
#include "apps/intent/intent_tradeoff.hpp"
#include "core/error.hpp"

namespace discern::apps::intent {
namespace fs = std::filesystem;
namespace {

const char* kPairNames[3] = {"(i) Model I & Model II", "(ii) Model II & Model III", "(iii) Model I & Model III"};
const char* kModelNames[3] = {"(i) Model I", "(ii) Model II", "(iii) Model III"};

/// Index of N in the paper's columns (-1 if the paper has no such column).
int paperColumn(int regions) {
  for (int k = 0; k < 3; ++k)
    if (PaperTables::kRegions[k] == regions) return k;
  return -1;
}

/// The delimiter row of a Markdown (GFM) table: one "---|" per column after the leading '|'.
std::string separatorRow(std::size_t columns) {
  std::string s = "|";
  for (std::size_t c = 0; c < columns; ++c) s += "---|";
  return s + "\n";
}

/// What N means under the abstraction used, and the regions each function got.
std::string regionsNote(const IntentRun& run) {
  const AbstractionStageOptions& a = run.options.abstraction;
  std::string s = a.refine
                      ? fmt::format("N: the pieces along the split states the refinement starts from; each function is "
                                    "refined up to {} regions (band ratio target {:g}), shifts {}.",
                                    a.max_regions, a.band_ratio,
                                    a.shift == abstraction::ShiftRule::Certified ? "certified" : "sigma of Prop. 2")
                      : fmt::format("N: fixed pieces along the split states, shifts {}.",
                                    a.shift == abstraction::ShiftRule::Certified ? "certified" : "sigma of Prop. 2");
  if (!run.pairs.empty() && !run.pairs[0].paper_detect.empty())
    s += " The paper's variant: sigma of Prop. 2 and N fixed pieces (`--shift prop2 --pieces`).";
  s += " Regions per N (f^x / f^y / f^c of models I, II, III):";
  for (std::size_t n = 0; n < run.options.regions.size(); ++n) {
    s += fmt::format(" N = {}:", run.options.regions[n]);
    for (int i = 0; i < kIntents; ++i) {
      const IntentFunctions& f = run.functions[i];
      s += fmt::format(" {}/{}/{}", f.a_x.pwa[n].regions.size(), f.a_y.pwa[n].regions.size(), f.p_y.pwa[n].regions.size());
    }
    s += n + 1 < run.options.regions.size() ? ";" : ".";
  }
  return s + "\n";
}

double cpuSum(const IntentRun& run) {
  double s = 0;
  for (const PairTable& p : run.pairs)
    for (const auto& d : p.detect) s += d.seconds;
  return s;
}

std::string tString(const discrimination::PairResult& d) {
  return d.detected ? std::to_string(d.T) + (d.minimal ? "" : "*") : fmt::format("> {}", d.t_max);
}

/// The transit time: exact, an upper bound ("<= T": some smaller T was unknown), or a lower bound
/// (">= T": no T up to t_max was proven without a behaviour).
std::string transitString(const discrimination::TransitResult& t) {
  if (!t.bounded) return fmt::format(">= {}", t.T);
  return t.exact ? std::to_string(t.T) : fmt::format("<= {}", t.T);
}

/// "set by" of Table I: the families tight at the witness of T - 1 (witness_analysis.hpp).
std::string setByText(const PairTable& pt, std::size_t n) {
  if (n >= pt.witness.size() || !pt.detect[n].detected) return "-";
  const discrimination::WitnessAnalysis& w = pt.witness[n];
  if (!w.found) return pt.detect[n].T <= 1 ? "T = 1" : "no witness";
  return w.set_by;
}

std::string modelList(const std::vector<int>& valid) {
  std::string s;
  for (int l : valid) s += std::string(s.empty() ? "" : "+") + intentModel(static_cast<Intent>(l));
  return s.empty() ? "none" : s;
}

}  // namespace

std::string tableOneText(const IntentRun& run) {
  const auto& R = run.options.regions;
  std::string s = "TABLE I: guaranteed detection time T (steps of dt = " + fmt::format("{:g}", run.dt) +
                  " s), domain transit time, CPU time; paper's values in brackets\n\n";
  s += "| pair | | " ;
  for (int n : R) s += fmt::format("N = {} | ", n);
  s += "\n" + separatorRow(2 + R.size());
  for (std::size_t p = 0; p < run.pairs.size(); ++p) {
    const PairTable& pt = run.pairs[p];
    std::string rowT = fmt::format("| {} | T (steps) [paper] | ", kPairNames[p]);
    std::string rowS = "| | T (s) | ", rowX = "| | transit time (steps) | ", rowC = "| | CPU time (s) [paper] | ";
    std::string rowB = "| | set by (T - 1 witness) | ", rowP = "| | T, paper's variant (steps) | ";
    for (std::size_t n = 0; n < R.size(); ++n) {
      const int c = paperColumn(R[n]);
      const auto& d = pt.detect[n];
      rowT += tString(d) + (discrimination::vacuousDetection(d, pt.transit[n]) ? " (vacuous: domain exhausted)" : "") +
              (c >= 0 ? fmt::format(" [{}]", PaperTables::kT[p][c]) : "") + " | ";
      rowS += (d.detected ? fmt::format("{:.2f}", d.T * run.dt) : "-") + " | ";
      rowX += transitString(pt.transit[n]) + " | ";
      rowC += fmt::format("{:.2f}", d.seconds) + (c >= 0 ? fmt::format(" [{}]", PaperTables::kTCpu[p][c]) : "") + " | ";
      rowB += setByText(pt, n) + " | ";
      if (n < pt.paper_detect.size()) rowP += tString(pt.paper_detect[n]) + " | ";
    }
    s += rowT + "\n" + rowS + "\n" + rowX + "\n" + rowC + "\n" + rowB + "\n";
    if (!pt.paper_detect.empty()) s += rowP + "\n";
  }
  s += fmt::format("\nTable I CPU time, all {} searches: {:.2f} s. (* = an unknown answer left T not proven minimal; "
                   "transit \"<= T\": an upper bound for the same reason)\n",
                   run.pairs.size() * R.size(), cpuSum(run));
  s += regionsNote(run);
  return s;
}

std::string tableTwoText(const IntentRun& run) {
  const auto& R = run.options.regions;
  std::string s = "TABLE II: invalidation of one held-out test trajectory per model: t_max = the step at which every "
                  "other model is invalidated (Alg. 4, " +
                  std::string(run.options.online_window == discrimination::Window::AllData ? "all data so far" : "sliding window") +
                  "); paper's values in brackets\n\n| model | | ";
  for (int n : R) s += fmt::format("N = {} | ", n);
  s += "\n" + separatorRow(2 + R.size());
  for (int i = 0; i < kIntents; ++i) {
    const OnlineTrace& tr = run.online[i];
    std::string rowT = fmt::format("| {} | t_max (steps) [paper] | ", kModelNames[i]);
    std::string rowS = "| | t_max (s) | ", rowO = "| | own model | ", rowC = "| | CPU time (s) [paper] | ";
    std::string rowR = "| | others invalidated by | ";
    for (std::size_t n = 0; n < R.size(); ++n) {
      const int c = paperColumn(R[n]);
      const int at = tr.identified_at[n];
      rowT += (at >= 0 ? std::to_string(at) : "not identified") + (c >= 0 ? fmt::format(" [{}]", PaperTables::kTmax[i][c]) : "") + " | ";
      rowS += (at >= 0 ? fmt::format("{:.2f}", at * run.dt) : "-") + " | ";
      rowO += (tr.result[n].t_max[i] < 0 ? std::string("consistent")
                                          : fmt::format("invalidated at {} ({})", tr.result[n].t_max[i],
                                                        discrimination::toString(tr.result[n].reason[i]))) +
              " | ";
      std::string others;
      for (int l = 0; l < kIntents; ++l)
        if (l != i)
          others += fmt::format("{}{}: {}", others.empty() ? "" : ", ", intentModel(static_cast<Intent>(l)),
                                tr.result[n].t_max[l] < 0 ? "consistent"
                                                          : discrimination::shortName(tr.result[n].reason[l]));
      rowR += others + " | ";
      rowC += fmt::format("{:.2f}", tr.seconds[n]) + (c >= 0 ? fmt::format(" [{}]", PaperTables::kTmaxCpu[i][c]) : "") + " | ";
    }
    s += rowT + "\n" + rowS + "\n" + rowO + "\n" + rowR + "\n" + rowC + "\n";
  }
  s += "\n(dynamics: the data contradict the model inside its domain; domain: the data leave the model's domain, "
       "where Theorem 2 makes no claim)\n";
  return s;
}

std::string identificationText(const IntentRun& run, ReportSummary* sum) {
  const auto& R = run.options.regions;
  std::string s = "IDENTIFICATION of every held-out test trajectory (Thm 2 on the whole trajectory, each model)\n\n"
                  "| N | model | trajectories | correct | ambiguous | outside | wrong |\n" + separatorRow(7);
  for (std::size_t n = 0; n < R.size(); ++n)
    for (int i = 0; i < kIntents; ++i) {
      int c = 0, a = 0, out = 0, w = 0;
      for (const Identification& id : run.identification) {
        if (static_cast<int>(id.intent) != i) continue;
        const std::string& v = id.verdict[n];
        (v == "correct" ? c : v == "ambiguous" ? a : v == "outside" ? out : w)++;
        if (v == "wrong" && sum) {
          const IntentWindow& win = run.windows[id.window];
          sum->failures.push_back(fmt::format(
              "N={}: the held-out trajectory of vehicle {} (first frame {}, model {}) invalidates its own model at "
              "step {} while every step lies inside that model's domain: the guarantee of Theorem 2 failed",
              R[n], win.vehicle, win.first_frame, intentModel(id.intent), id.failure_step[n]));
        }
      }
      if (sum) sum->correct += c, sum->ambiguous += a, sum->outside += out, sum->wrong += w;
      s += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", R[n], intentModel(static_cast<Intent>(i)),
                       c + a + out + w, c, a, out, w);
    }
  s += "\n(outside: the own model is invalidated and the trajectory leaves its domain, within the noise: no model "
       "covers it, unknown; wrong: the own model is invalidated inside its domain)\n";
  return s;
}

std::string coverageText(const IntentRun& run, std::vector<std::string>* warnings) {
  const auto& R = run.options.regions;
  std::string s = "COVERAGE: held-out steps inside each model's domain (every state consistent with the measurement "
                  "lies in the domain)\n\n| N | model | own steps | inside | edge | outside | inside share | "
                  "all test steps inside |\n" + separatorRow(8);
  for (std::size_t n = 0; n < R.size(); ++n)
    for (int i = 0; i < kIntents; ++i) {
      const Coverage& c = run.coverage[n][i];
      s += fmt::format("| {} | {} | {} | {} | {} | {} | {:.1f} % | {:.1f} % |\n", R[n], intentModel(static_cast<Intent>(i)),
                       c.own_steps, c.own_inside, c.own_edge, c.own_outside, 100.0 * c.ownShare(), 100.0 * c.allShare());
      if (warnings && c.ownShare() < run.options.coverage_warning)
        warnings->push_back(fmt::format("warning: N={}: only {:.1f} % of the held-out steps of model {} lie inside its "
                                        "domain (below {:.0f} %): its verdicts there carry no guarantee",
                                        R[n], 100.0 * c.ownShare(), intentModel(static_cast<Intent>(i)),
                                        100.0 * run.options.coverage_warning));
    }
  return s;
}

namespace {

std::string abstractionText(const IntentRun& run) {
  const auto& R = run.options.regions;
  std::string s = "| model | function | samples | after Alg. 1 | L (scaled) | eps_q (scaled) |";
  for (int n : R) s += fmt::format(" band N={} (mean / max) |", n);
  s += " largest soundness violation |\n" + separatorRow(7 + R.size());
  for (int i = 0; i < kIntents; ++i)
    for (const FunctionModel* g : run.functions[i].all()) {
      const FunctionModel& f = *g;
      s += fmt::format("| {} | {} | {} | {} | {:.4g} | {:.3g} |", intentModel(static_cast<Intent>(i)), f.name, f.raw.size(),
                       f.data.merged_points, f.data.lipschitz, f.data.eps_q_scaled);
      double worst = -1e300;
      for (std::size_t n = 0; n < R.size(); ++n) {
        s += fmt::format(" {:.3g} / {:.3g} |", f.band_mean[n], f.band_max[n]);
        worst = std::max(worst, f.soundness[n].max_violation);
      }
      s += fmt::format(" {:.3g} |\n", worst);
    }
  return s;
}

/// The informativeness table (abstraction/informativeness.hpp): per function and N, the band
/// against the data-driven band at the training points, the shifts, the domain's share of the
/// data box, and the paper's variant's band beside.
std::string informativenessText(const IntentRun& run) {
  const auto& R = run.options.regions;
  const bool paper = run.options.compare_paper;
  std::string s = "| model | function | N | regions | band mean / max | f_D band mean / max | ratio | largest shift "
                  "(sigma) | data box covered | L (scaled; regions) |";
  if (paper) s += " band, paper's variant (mean) | ratio, paper's variant |";
  s += "\n|---|---|---|---|---|---|---|---|---|---|" + std::string(paper ? "---|---|" : "") + "\n";
  for (int i = 0; i < kIntents; ++i)
    for (int g = 0; g < 3; ++g) {
      const FunctionModel& f = *run.functions[i].all()[g];
      for (std::size_t n = 0; n < R.size(); ++n) {
        const abstraction::Informativeness& in = f.info[n];
        const abstraction::BandComparison& c = in.at_points;
        s += fmt::format("| {} | {} | {} | {} | {:.3g} / {:.3g} | {:.3g} / {:.3g} | {:.3g} | {:.3g} ({:.3g}) | {:.1f} % | "
                         "{:.4g}{} |",
                         intentModel(static_cast<Intent>(i)), f.name, R[n], in.regions, c.band.mean, c.band.max,
                         c.fd_band.mean, c.fd_band.max, c.ratio, in.largest_shift, in.largest_sigma,
                         100.0 * in.coverage, f.data.lipschitz,
                         in.lipschitz_min < in.lipschitz_max
                             ? fmt::format(" ({:.3g}-{:.3g})", in.lipschitz_min, in.lipschitz_max)
                             : std::string());
        if (paper) {
          const abstraction::BandComparison& pc = run.paper_functions[i].all()[g]->info[n].at_points;
          s += fmt::format(" {:.3g} | {:.3g} |", pc.band.mean, pc.ratio);
        }
        s += "\n";
      }
    }
  return s;
}

nlohmann::json parametersJson(const IntentRun& run) {
  const IntentOptions& o = run.options;
  nlohmann::json j;
  j["data"] = run.data_source;
  j["seed"] = o.seed;
  j["regions"] = o.regions;
  j["split_states"] = o.abstraction.split_states;
  j["split_states_names"] = nlohmann::json::array();
  for (int k : o.abstraction.split_states) j["split_states_names"].push_back(kStateNames[k]);
  j["dt"] = run.dt;
  j["window"] = {{"before_s", o.windows.before}, {"length_s", o.windows.length}, {"dt_s", o.windows.dt}};
  j["noise"] = {{"pos_m", o.noise.pos}, {"vel_mps", o.noise.vel}};
  if (o.data.empty())  // the built-in recording holds every double exactly (highd_writer.cpp)
    j["noise"]["recording_rounding"] = "none: values written exactly, V = the generator's bounds";
  j["split"] = {{"test_fraction", o.split.test_fraction}, {"max_train", o.split.max_train}, {"max_test", o.split.max_test}};
  j["abstraction"] = {{"norm", std::string(abstraction::toString(o.abstraction.norm))},
                      {"delta_q", o.abstraction.delta_q},
                      {"resolution", o.abstraction.resolution},
                      {"margin", o.abstraction.margin},
                      {"margin_rule", "max(margin, the largest eps_q after Alg. 1: input noise + merge spread)"},
                      {"lipschitz_factor", o.abstraction.lipschitz_factor},
                      {"shift", o.abstraction.shift == abstraction::ShiftRule::Certified ? "certified" : "prop2"},
                      {"refine", o.abstraction.refine},
                      {"max_regions", o.abstraction.max_regions},
                      {"band_ratio", o.abstraction.band_ratio},
                      {"data_margin", o.abstraction.data_margin},
                      {"local_lipschitz", o.abstraction.local_lipschitz},
                      {"compare_paper", o.compare_paper}};
  j["t_max"] = o.t_max;
  j["formulation"] = discrimination::toString(o.formulation);
  j["milp_time_limit_s"] = jsonNumber(o.milp_time_limit);  // "inf": none
  j["online_window"] = o.online_window == discrimination::Window::AllData ? "all" : "sliding";
  j["threads"] = o.threads;
  if (o.data.empty()) {
    const HighwayOptions& h = o.highway;
    j["highway"] = {{"vehicles", h.vehicles}, {"recordings", h.recordings}, {"frame_rate", h.frame_rate},
                    {"lanes", h.lanes}, {"lane_width", h.lane_width}, {"road_length", h.road_length},
                    {"v_min", h.v_min}, {"v_max", h.v_max}, {"v_pref", h.v_pref}, {"k_x", h.k_x},
                    {"ax_amplitude", h.ax_amplitude}, {"ax_left", h.ax_left}, {"ax_right", h.ax_right},
                    {"offset_max", h.offset_max}, {"drift_max", h.drift_max},
                    {"duration_min", h.duration_min}, {"duration_max", h.duration_max},
                    {"crossing_min", h.crossing_min}, {"crossing_max", h.crossing_max},
                    {"pos_noise", h.pos_noise}, {"vel_noise", h.vel_noise}, {"acc_noise", h.acc_noise}};
  }
  for (int i = 0; i < kIntents; ++i) {
    nlohmann::json m;
    m["W_hi"] = std::vector<double>(run.W[i].hi.data(), run.W[i].hi.data() + 4);
    m["V_hi"] = std::vector<double>(run.V[i].hi.data(), run.V[i].hi.data() + 4);
    m["margin_used_fx_fy"] = run.functions[i].a_x.margin_used;
    m["margin_data_fx_fy"] = run.functions[i].a_x.margin_data;
    m["margin_used_fc"] = run.functions[i].p_y.margin_used;
    m["margin_data_fc"] = run.functions[i].p_y.margin_data;
    m["train_windows"] = run.split.train[i].size();
    m["test_windows"] = run.split.test[i].size();
    for (const FunctionModel* f : run.functions[i].all())
      m["functions"][f->name] = {{"samples", f->raw.size()},
                                 {"merged", f->data.merged_points},
                                 {"lipschitz", f->data.lipschitz},
                                 {"lipschitz_estimate", f->data.lipschitz_estimate},
                                 {"eps_q_scaled", f->data.eps_q_scaled},
                                 {"band_mean", f->band_mean},
                                 {"band_max", f->band_max}};
    j["models"][intentModel(static_cast<Intent>(i))] = m;
  }
  return j;
}

std::string table1Csv(const IntentRun& run) {
  std::string s = "pair,regions,T,T_seconds,detected,minimal,transit_steps,transit_bounded,vacuous,cpu_seconds,milps,"
                  "paper_T,paper_cpu_seconds,set_by,paper_variant_T\n";
  for (std::size_t p = 0; p < run.pairs.size(); ++p)
    for (std::size_t n = 0; n < run.options.regions.size(); ++n) {
      const auto& d = run.pairs[p].detect[n];
      const auto& t = run.pairs[p].transit[n];
      const int c = paperColumn(run.options.regions[n]);
      const PairTable& pt = run.pairs[p];
      const std::string paper_t = n < pt.paper_detect.size() && pt.paper_detect[n].detected
                                      ? std::to_string(pt.paper_detect[n].T)
                                      : n < pt.paper_detect.size() ? "-1" : "";
      s += fmt::format("{}&{},{},{},{:.6g},{},{},{},{},{},{:.4f},{},{},{},{},{}\n", intentModel(static_cast<Intent>(pt.a)),
                       intentModel(static_cast<Intent>(pt.b)), run.options.regions[n], d.detected ? d.T : -1,
                       d.detected ? d.T * run.dt : -1.0, d.detected, d.minimal, t.T, t.bounded,
                       discrimination::vacuousDetection(d, t), d.seconds, d.tries.size(),
                       c >= 0 ? std::to_string(PaperTables::kT[p][c]) : "", c >= 0 ? fmt::format("{}", PaperTables::kTCpu[p][c]) : "",
                       setByText(pt, n), paper_t);
    }
  return s;
}

std::string table2Csv(const IntentRun& run) {
  std::string s = "model,regions,t_max,t_max_seconds,own_model_consistent,cpu_seconds,paper_t_max,paper_cpu_seconds\n";
  for (int i = 0; i < kIntents; ++i)
    for (std::size_t n = 0; n < run.options.regions.size(); ++n) {
      const OnlineTrace& tr = run.online[i];
      const int c = paperColumn(run.options.regions[n]);
      const int at = tr.identified_at[n];
      s += fmt::format("{},{},{},{:.6g},{},{:.4f},{},{}\n", intentModel(tr.intent), run.options.regions[n], at,
                       at >= 0 ? at * run.dt : -1.0, tr.result[n].t_max[i] < 0, tr.seconds[n],
                       c >= 0 ? std::to_string(PaperTables::kTmax[i][c]) : "", c >= 0 ? fmt::format("{}", PaperTables::kTmaxCpu[i][c]) : "");
    }
  return s;
}

std::string identificationCsv(const IntentRun& run) {
  std::string s = "vehicle,first_frame,true_model,regions,valid_models,verdict,own_model_reason,steps,"
                  "steps_inside_own_domain,steps_edge_own_domain,steps_outside_own_domain,models_covering,"
                  "reason_I,reason_II,reason_III,failure_step\n";
  for (const Identification& id : run.identification)
    for (std::size_t n = 0; n < run.options.regions.size(); ++n) {
      const IntentWindow& w = run.windows[id.window];
      const int own = static_cast<int>(id.intent);
      s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", w.vehicle, w.first_frame,
                       intentModel(id.intent), run.options.regions[n], modelList(id.valid[n]), id.verdict[n],
                       discrimination::shortName(id.reasons[n][own]), w.x.size(), id.inside[n][own], id.edge[n][own],
                       id.outside[n][own], id.covering[n], discrimination::shortName(id.reasons[n][0]),
                       discrimination::shortName(id.reasons[n][1]), discrimination::shortName(id.reasons[n][2]),
                       id.failure_step[n]);
    }
  return s;
}

}  // namespace

ReportSummary writeIntentReport(IntentRun& run) {
  const IntentOptions& o = run.options;
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw core::InputError(o.out, 0, {}, "cannot create folder: " + ec.message());
  auto path = [&](const std::string& name) { return (fs::path(o.out) / name).string(); };

  if (o.figures) {
    const std::size_t n = o.regions.size() - 1;
    try {
      std::vector<GnuplotFigure> figures = {figureOne(run, n), figureTwo(run, n)};
      if (!run.tradeoff.empty()) figures.push_back(figureThree(run));
      for (const GnuplotFigure& f : figures)
        for (const std::string& p : renderFigure(f, o.out)) run.figures.push_back(p);
    } catch (const GnuplotMissing& e) {
      run.figure_error = e.what();
    } catch (const std::runtime_error& e) {
      run.figure_error = e.what();
    }
  }

  ReportSummary sum;
  const std::string t1 = tableOneText(run), t2 = tableTwoText(run), id = identificationText(run, &sum);
  const std::string cov = coverageText(run, &sum.warnings);
  sum.sound = sum.wrong == 0;
  std::string md = "# Driver intent identification\n\nData: " + run.data_source +
                   fmt::format("\n\n{} tracks, {} windows (aligned {:g} s before the lane-marking crossing, {:g} s long, "
                               "dt = {:g} s).\n\n",
                               run.tracks, run.windows.size(), o.windows.before, o.windows.length, run.dt);
  md += "## Table I\n\n" + t1 + "\n## Table II\n\n" + t2 + "\n## Identification\n\n" + id +
        fmt::format("\nTotal: {} correct, {} ambiguous, {} outside, {} wrong.\n", sum.correct, sum.ambiguous,
                    sum.outside, sum.wrong);
  for (const std::string& f : sum.failures) md += "\n**Soundness failure:** " + f + "\n";
  md += "\n## Coverage\n\n" + cov;
  for (const std::string& w : sum.warnings) md += "\n" + w + "\n";
  md += "\n## Abstractions\n\nBands are f_up_pwa - f_lo_pwa at the raw training points (output units: m/s^2 for "
        "a_x, a_y; m for p_y).\n\n" + abstractionText(run);
  md += "\n## Informativeness\n\nAt the raw training points inside the domain: the band f_up_pwa - f_lo_pwa against "
        "the data-driven band f_up_D - f_lo_D it must contain, their ratio (means), the largest shift of a plane "
        "(certified, or sigma of Prop. 2) with the largest sigma, and the share of the data box (3000 uniform "
        "points) the domain covers. A ratio near 1: the models are told apart by what the data say.\n\n" +
        informativenessText(run);
  if (!run.tradeoff.empty())
    md += "\n## Trade-off over region budgets\n\nEach function refined from one region up to the budget, then Table "
          "I's three searches (`--tradeoff`, `tradeoff.csv`, Fig. 3).\n\n" +
          tradeoffText(run.tradeoff, run.tradeoff_pick);
  md += "\n## Parameters\n\n```json\n" + dumpJson(parametersJson(run)) + "\n```\n";
  md += "\n## Stage times\n\n| stage | seconds |\n" + separatorRow(2);
  for (const StageTime& st : run.stages) md += fmt::format("| {} | {:.2f} |\n", st.stage, st.seconds);
  md += "\n## Figures\n\n";
  if (run.figure_error.empty() && o.figures)
    md += "![Fig. 1](fig1.png)\n\n![Fig. 2](fig2.png)\n" +
          std::string(run.tradeoff.empty() ? "" : "\n![Fig. 3](fig3.png)\n");
  else
    md += "Not drawn: " + (o.figures ? run.figure_error : std::string("--no-figures")) + "\n";

  writeTextFile(path("table1.csv"), table1Csv(run));
  for (std::size_t p = 0; p < run.pairs.size(); ++p)
    for (std::size_t n = 0; n < o.regions.size(); ++n) {
      const PairTable& pt = run.pairs[p];
      if (n >= pt.witness.size() || !pt.witness[n].found) continue;
      writeTextFile(path(fmt::format("witness_{}_{}_N{}.csv", intentModel(static_cast<Intent>(pt.a)),
                                     intentModel(static_cast<Intent>(pt.b)), o.regions[n])),
                    discrimination::witnessCsv(pt.witness[n], run.models[n][pt.a], run.models[n][pt.b]));
    }
  writeTextFile(path("table2.csv"), table2Csv(run));
  writeTextFile(path("identification.csv"), identificationCsv(run));
  if (!run.tradeoff.empty()) writeTextFile(path("tradeoff.csv"), tradeoffCsv(run.tradeoff));
  writeTextFile(path("parameters.json"), dumpJson(parametersJson(run)) + "\n");
  writeTextFile(path("report.md"), md);
  sum.text = t1 + "\n" + t2 + "\n" + id +
             fmt::format("\nidentified: {} correct, {} ambiguous, {} outside, {} wrong\n", sum.correct, sum.ambiguous,
                         sum.outside, sum.wrong) +
             "\n" + cov;
  for (const std::string& w : sum.warnings) sum.text += w + "\n";
  if (!run.exported.empty())
    sum.text += fmt::format("exported: {} MPS files and answers.csv to {}\n", run.exported.size(), o.export_mps_dir);
  if (!run.tradeoff.empty()) sum.text += "\nTRADE-OFF over region budgets\n\n" + tradeoffText(run.tradeoff, run.tradeoff_pick) + "\n";
  if (!run.figure_error.empty()) sum.text += "figures: " + run.figure_error + "\n";
  sum.text += "report: " + path("report.md") + "\n";
  return sum;
}

}  // namespace discern::apps::intent
