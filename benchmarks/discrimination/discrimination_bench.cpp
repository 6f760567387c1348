// discern_discrimination_bench: solve time of the detection MILP (Theorem 1) against T, the
// number of regions and the formulation, on seeded 4-D piecewise-affine model pairs resembling
// the vehicle model (state [p_x, v_x, p_y, v_y], regions along p_x), and CBC on the same MPS files
// (`cbc FILE -sec S -solve`). Both solvers are timed the same way, as a process that reads the
// MPS file and solves it (discern: forked, feasibility mode); the build time of the model
// (propagation and rows) is a column of its own. Prints one row per instance and formulation, then shifted
// geometric means and ratios discern / CBC; then full T searches per pair (discern only).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "benchmarks/miplib/mip_peers.hpp"
#include "benchmarks/netlib/process_runner.hpp"
#include "benchmarks/support/shifted_geomean.hpp"
#include "core/mps.hpp"
#include "discrimination/discrimination.hpp"
#include "milp/branch_and_bound.hpp"

namespace dd = discern::discrimination;
using discern::bench::shiftedGeometricMean;
using dd::Box;
using dd::InclusionModel;
using dd::Matrix;
using dd::Vector;

namespace {

struct Settings {
  std::vector<int> regions{1, 2, 4};
  std::vector<int> horizons{25, 50, 100, 200};
  std::vector<std::string> formulations{"sos1", "bigm", "hull"};
  double time_limit = 60.0;
  /// discern's LU update (lp::BasisUpdate): "forrest-tomlin" (the default) or "product-form"
  std::string basis_update = "forrest-tomlin";
  unsigned seed = 1;
  bool cbc = true;
  bool search = true;
  std::string dir = "discrimination_bench_mps";
  std::string search_formulation = "hull";
  /// +- lateral acceleration of the two intents, one model pair per value: 0.05 keeps the pair
  /// indistinguishable over these horizons (every MILP feasible), 0.6 makes it distinguishable
  /// within a few dozen steps (infeasible MILPs: proofs)
  std::vector<double> laterals{0.05, 0.6};
  double band = 0.3;      ///< half width of the acceleration bounds
  double length = 300.0;  ///< p_x domain [0, length]
  double dt = 0.04;
  /// Runs under kRepeatBelow seconds are repeated until this many were made, and the fastest
  /// counts (for both solvers alike): a 0.1 s run varies by 10-20 % between runs on this VM.
  int repeat = 1;
};

constexpr double kRepeatBelow = 1.0;

/// The fastest of up to `repeat` runs of `solve` while they stay under kRepeatBelow seconds; the
/// status and nodes are those of the first run.
template <class Solve>
discern::bench::MipRun fastestOf(int repeat, Solve&& solve) {
  discern::bench::MipRun first = solve();
  for (int k = 1; k < repeat && first.seconds < kRepeatBelow; ++k)
    first.seconds = std::min(first.seconds, solve().seconds);
  return first;
}

// A vehicle-like model: p_x+ = p_x + dt v_x, v_x+ = v_x + dt (e_x v_x + [a_lo, a_up]),
// p_y+ = p_y + dt v_y, v_y+ = v_y + dt (e_y p_y + [b_lo, b_up]) + w, per region along p_x;
// `lateral` shifts the lateral acceleration (the intent). Seeded.
InclusionModel vehicleLike(const std::string& name, int regions, double lateral, unsigned seed,
                           const Settings& s) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  InclusionModel m;
  m.name = name;
  m.state_names = {"p_x", "v_x", "p_y", "v_y"};
  m.output_names = m.state_names;
  m.C = Matrix::Identity(4, 4);
  m.W = Box::uniform(4, -1e-3, 1e-3);
  m.V = Box{Vector(4), Vector(4)};
  m.V.hi << 0.5, 0.2, 0.1, 0.05;
  m.V.lo = -m.V.hi;
  for (int i = 0; i < regions; ++i) {
    dd::StateRegion r;
    r.S = Matrix::Zero(8, 4);
    r.beta = Vector(8);
    for (int k = 0; k < 4; ++k) {
      r.S(2 * k, k) = 1.0;
      r.S(2 * k + 1, k) = -1.0;
    }
    r.beta << s.length * (i + 1) / regions, -s.length * i / regions, 30.0, -20.0, 4.0, 4.0, 2.0, 2.0;
    Matrix A = Matrix::Identity(4, 4);
    A(0, 1) = A(2, 3) = s.dt;
    A(1, 1) += s.dt * 0.01 * u(rng);
    A(3, 2) += s.dt * (-0.05 + 0.01 * u(rng));
    r.A_lo = r.A_up = A;
    const double ax = 0.2 * u(rng), ay = lateral + 0.05 * u(rng), band = s.band;
    r.h_lo = Vector::Zero(4);
    r.h_up = Vector::Zero(4);
    r.h_lo[1] = s.dt * (ax - band);
    r.h_up[1] = s.dt * (ax + band);
    r.h_lo[3] = s.dt * (ay - band);
    r.h_up[3] = s.dt * (ay + band);
    m.regions.push_back(r);
  }
  m.finalize();
  return m;
}

struct Row {
  double lateral;
  int regions, T;
  std::string form;
  dd::SolveRecord rec;
  discern::bench::MipRun cbc;
};

/// `discern`'s MILP engine on an MPS file in a forked child (reading included, as for CBC):
/// status (feasible / infeasible / a limit), nodes, wall-clock seconds of the child.
discern::bench::MipRun solveFileForked(const std::string& file, double time_limit,
                                       const std::string& basis_update) {
  const discern::bench::ProcessResult p = discern::bench::runForked(
      [&]() {
        const discern::core::Model m = discern::core::readMps(file);
        dd::HorizonOptions h;
        h.time_limit = time_limit;
        discern::milp::Options mo = dd::horizonSolveOptions(h);  // as discern detect solves it
        mo.lp.basis_update = basis_update == "product-form"
                                 ? discern::lp::BasisUpdate::ProductForm
                                 : discern::lp::BasisUpdate::ForrestTomlin;
        const discern::milp::Result r = discern::milp::solve(m, mo);
        const bool has_point = r.has_solution && (r.status == discern::core::Status::Feasible ||
                                                  r.status == discern::core::Status::Optimal);
        std::printf("%s %lld\n", has_point ? "feasible" : std::string(discern::core::toString(r.status)).c_str(),
                    static_cast<long long>(r.nodes));
        std::fflush(stdout);
      },
      time_limit + 10.0);
  discern::bench::MipRun run;
  run.seconds = p.seconds;
  if (p.timed_out) {
    run.status = "killed";
    return run;
  }
  char status[64] = {0};
  long long nodes = -1;
  if (p.exit_code != 0 || std::sscanf(p.output.c_str(), "%63s %lld", status, &nodes) != 2) {
    run.status = "failed";
    return run;
  }
  run.status = status;
  run.nodes = nodes;
  return run;
}

bool proven(const std::string& status) {
  return status == "infeasible" || status == "optimal" || status == "feasible";
}

std::string discernStatus(const dd::SolveRecord& r) {
  if (r.by_propagation) return "infeas(prop)";
  return dd::toString(r.answer);
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  CLI::App app{"discern_discrimination_bench: detection MILPs vs T, regions, formulation; CBC"};
  app.add_option("--regions", s.regions, "regions per model (list)")->delimiter(',');
  app.add_option("--T", s.horizons, "horizons (list)")->delimiter(',');
  app.add_option("--formulations", s.formulations, "sos1,bigm,hull")->delimiter(',');
  app.add_option("--time-limit", s.time_limit, "seconds per solve (discern and CBC)");
  app.add_option("--seed", s.seed, "generator seed");
  app.add_option("--basis-update", s.basis_update, "discern's LU update between refactorizations")
      ->check(CLI::IsMember({"forrest-tomlin", "product-form"}));
  app.add_option("--dir", s.dir, "directory for the MPS files");
  app.add_option("--length", s.length, "p_x domain length");
  app.add_option("--search-formulation", s.search_formulation, "formulation of the full searches");
  app.add_option("--lateral", s.laterals, "lateral accelerations of the intents (+-), one pair each (list)")
      ->delimiter(',');
  app.add_option("--band", s.band, "half width of the acceleration bounds");
  app.add_option("--repeat", s.repeat,
                 "runs per solve for runs under 1 s (both solvers); the fastest counts")
      ->check(CLI::PositiveNumber);
  bool no_cbc = false, no_search = false;
  app.add_flag("--no-cbc", no_cbc, "skip CBC");
  app.add_flag("--no-search", no_search, "skip the full T searches");
  CLI11_PARSE(app, argc, argv);
  s.cbc = !no_cbc && discern::bench::programExists("cbc");
  s.search = !no_search;
  std::filesystem::create_directories(s.dir);

  fmt::print("detection MILPs of seeded vehicle-like pairs (4 states, regions along p_x in [0, {}], "
             "dt {}), seed {}, time limit {} s, fastest of {} run(s) below {} s, discern's LU update {}\n",
             s.length, s.dt, s.seed, s.time_limit, s.repeat, kRepeatBelow, s.basis_update);
  fmt::print("{:>5} {:>3} {:>5} {:>5} {:>7} {:>7} {:>6} {:>6} {:>7} | {:>12} {:>8} {:>8} | {:>12} {:>8} {:>8} | {:>7}\n",
             "lat", "R", "T", "form", "rows", "cols", "bin", "fixed", "build s", "discern", "nodes", "time s",
             "cbc", "nodes", "time s", "ratio");
  std::vector<Row> rows;
  for (const double lat : s.laterals)
  for (int R : s.regions) {
    const InclusionModel a = vehicleLike("left", R, lat, s.seed * 100 + R, s);
    const InclusionModel b = vehicleLike("right", R, -lat, s.seed * 100 + R + 50, s);
    for (int T : s.horizons)
      for (const std::string& f : s.formulations) {
        dd::HorizonOptions h;
        h.formulation = dd::parseFormulation(f);
        h.time_limit = s.time_limit;
        Row row{lat, R, T, f, {}, {}};
        const discern::core::Model model = dd::buildDetectionMilp(a, b, T, h, &row.rec);
        if (!row.rec.by_propagation) {
          const std::string file = fmt::format("{}/L{}_R{}_T{}_{}.mps", s.dir, lat, R, T, f);
          discern::core::writeMps(model, file);
          // discern on the file CBC reads, timed the same way: a process of its own (forked)
          // that reads the MPS file and solves it in feasibility mode.
          const discern::bench::MipRun d =
              fastestOf(s.repeat, [&] { return solveFileForked(file, s.time_limit, s.basis_update); });
          row.rec.solve_seconds = d.seconds;
          row.rec.nodes = d.nodes;
          row.rec.answer = d.status == "infeasible" ? dd::Feasibility::Infeasible
                           : d.status == "feasible" || d.status == "optimal" ? dd::Feasibility::Feasible
                                                                             : dd::Feasibility::Unknown;
          if (s.cbc)
            row.cbc = fastestOf(s.repeat, [&] {
              return discern::bench::runCbc(file, s.time_limit, false, 10.0);
            });
        }
        const double t_discern = row.rec.solve_seconds;
        const std::string ratio = row.cbc.seconds > 0 ? fmt::format("{:.3f}", t_discern / row.cbc.seconds) : "-";
        fmt::print("{:>5} {:>3} {:>5} {:>5} {:>7} {:>7} {:>6} {:>6} {:>7.3f} | {:>12} {:>8} {:>8.3f} | {:>12} {:>8} {:>8.3f} | {:>7}\n",
                   lat, R, T, f, row.rec.rows, row.rec.cols, row.rec.binaries, row.rec.binaries_fixed,
                   row.rec.build_seconds,
                   discernStatus(row.rec), row.rec.nodes, t_discern, row.cbc.status, row.cbc.nodes,
                   row.cbc.seconds, ratio);
        std::fflush(stdout);
        rows.push_back(row);
      }
  }
  // Summary per formulation, over all pairs and per pair: instances with a MILP, shifted
  // geometric means (shift 1 s) of the time with an unsolved run counted at the time limit, and
  // the largest per-instance ratio among the instances with R >= 2 that both solved.
  const double shift = 1.0;
  fmt::print("\nsummary (shifted geometric mean of seconds, shift {} s; unsolved = time limit; "
             "max R>=2 = largest per-instance ratio with 2+ regions, both solved)\n", shift);
  fmt::print("{:>6} {:>5} {:>10} {:>10} {:>10} {:>10} {:>10} {:>12} {:>10}\n", "form", "lat",
             "instances", "discern", "cbc", "ratio", "solved d/c", "ratio R>=2", "max R>=2");
  auto summarize = [&](const std::string& f, const std::string& label, auto&& selected) {
    std::vector<double> td, tc, td2, tc2;
    int solved_d = 0, solved_c = 0;
    double worst = 0.0;
    for (const Row& r : rows) {
      if (r.form != f || r.rec.by_propagation || !s.cbc || !selected(r)) continue;
      const bool ok_d = r.rec.answer != dd::Feasibility::Unknown, ok_c = proven(r.cbc.status);
      solved_d += ok_d;
      solved_c += ok_c;
      const double d = ok_d ? r.rec.solve_seconds : s.time_limit;
      const double c = ok_c ? r.cbc.seconds : s.time_limit;
      td.push_back(d);
      tc.push_back(c);
      if (r.regions >= 2) {
        td2.push_back(d);
        tc2.push_back(c);
        if (ok_d && ok_c && c > 0.0) worst = std::max(worst, d / c);
      }
    }
    if (td.empty()) return;
    const double gd = shiftedGeometricMean(td, shift), gc = shiftedGeometricMean(tc, shift);
    const double r2 =
        td2.empty() ? 0.0 : shiftedGeometricMean(td2, shift) / shiftedGeometricMean(tc2, shift);
    fmt::print("{:>6} {:>5} {:>10} {:>10.3f} {:>10.3f} {:>10.3f} {:>5}/{:<4} {:>12.3f} {:>10.3f}\n", f,
               label, td.size(), gd, gc, gd / gc, solved_d, solved_c, r2, worst);
  };
  for (const std::string& f : s.formulations) {
    summarize(f, "all", [](const Row&) { return true; });
    if (s.laterals.size() < 2) continue;
    for (const double lat : s.laterals)
      summarize(f, fmt::format("{}", lat), [lat](const Row& r) { return r.lateral == lat; });
  }
  // Consistency: every proven discern answer agrees with a proven CBC answer.
  int disagree = 0;
  for (const Row& r : rows) {
    if (r.rec.by_propagation || !proven(r.cbc.status) || r.rec.answer == dd::Feasibility::Unknown) continue;
    const bool d_inf = r.rec.answer == dd::Feasibility::Infeasible, c_inf = r.cbc.status == "infeasible";
    if (d_inf != c_inf) {
      ++disagree;
      fmt::print("DISAGREEMENT lat={} R={} T={} {}: discern {} cbc {}\n", r.lateral, r.regions, r.T, r.form,
                 dd::toString(r.rec.answer), r.cbc.status);
    }
  }
  fmt::print("answers discern vs CBC: {} disagreements\n", disagree);

  if (s.search) {
    fmt::print("\nfull detection-time searches (doubling + bisection, {}, discern only)\n", s.search_formulation);
    fmt::print("{:>5} {:>3} {:>6} {:>8} {:>7} {:>10}\n", "lat", "R", "T", "minimal", "tries", "time s");
    for (const double lat : s.laterals)
    for (int R : s.regions) {
      const InclusionModel a = vehicleLike("left", R, lat, s.seed * 100 + R, s);
      const InclusionModel b = vehicleLike("right", R, -lat, s.seed * 100 + R + 50, s);
      dd::DetectOptions o;
      o.t_max = 512;
      o.horizon.formulation = dd::parseFormulation(s.search_formulation);
      o.horizon.time_limit = s.time_limit;
      const dd::PairResult p = dd::detectionTime(a, b, o);
      fmt::print("{:>5} {:>3} {:>6} {:>8} {:>7} {:>10.3f}\n", lat, R, p.detected ? std::to_string(p.T) : "none",
                 p.minimal ? "yes" : "no", p.tries.size(), p.seconds);
      std::string tries = "      tries (T:answer:binaries:nodes:seconds):";
      for (const dd::SolveRecord& r : p.tries)
        tries += fmt::format(" {}:{}:{}:{}:{:.2f}", r.T, r.by_propagation ? "prop" : dd::toString(r.answer),
                             r.binaries, r.nodes, r.build_seconds + r.solve_seconds);
      fmt::print("{}\n", tries);
    }
  }
  return 0;
}
