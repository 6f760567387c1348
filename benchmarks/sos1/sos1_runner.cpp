// discern_sos1_runner: SOS-1 feasibility instances (pwa_feasibility.hpp) written as MPS with an
// SOS section, solved by discern (feasibility mode, forked child) and by CBC (its SOS support,
// `cbc FILE -sec T -solve`) on the same file. First a tiny instance whose answer is known
// (x + y >= 1.5, x, y in [0, 1], SOS-1 {x, y}: infeasible; without the set feasible) shows that
// CBC reads the SOS section. One row per instance: both answers (they must agree), times; then
// the shifted geometric mean of the times (shift 1 s) and the ratio discern / CBC.
//
// Usage: discern_sos1_runner [--time-limit 60] [--seeds 2] [--out DIR] [--sizes R:T,...]
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "benchmarks/miplib/mip_peers.hpp"
#include "benchmarks/netlib/process_runner.hpp"
#include "benchmarks/sos1/pwa_feasibility.hpp"
#include "benchmarks/support/forked_milp_run.hpp"
#include "benchmarks/support/shifted_geomean.hpp"
#include "core/mps.hpp"
#include "milp/branch_and_bound.hpp"

using namespace discern;

namespace {

constexpr double kGrace = 30.0;
constexpr double kShift = 1.0;

/// "feasible", "infeasible" or the solver's status when it decided nothing.
std::string answerOf(const std::string& status) {
  if (status == "optimal" || status == "feasible") return "feasible";
  if (status == "infeasible") return "infeasible";
  return status;
}

/// discern in feasibility mode on the file, in a forked child.
bench::MipRun runDiscern(const std::string& file, double time_limit) {
  milp::Options o;
  o.time_limit = time_limit;
  o.feasibility_mode = true;
  return bench::runMilpForked(file, o, kGrace);
}

struct Size {
  int regions, steps;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"SOS-1 feasibility (PWA switching systems): discern vs CBC"};
  double tl = 60;
  int seeds = 2;
  std::string out = (std::filesystem::temp_directory_path() / "discern_sos1").string();
  std::string sizes_text = "3:10,4:25,4:75,5:200,6:400";
  app.add_option("--time-limit", tl, "seconds per instance and solver");
  app.add_option("--seeds", seeds, "instances per size and target kind");
  app.add_option("--out", out, "folder for the MPS files");
  app.add_option("--sizes", sizes_text, "regions:steps pairs (binaries = regions * steps)");
  CLI11_PARSE(app, argc, argv);
  std::filesystem::create_directories(out);
  const bool have_cbc = bench::programExists("cbc");

  // 1. does CBC read our SOS section? A tiny instance with a known answer.
  {
    core::Model tiny;
    // (CBC's MPS reader misreads one-letter names in free MPS: longer names here)
    const int x = tiny.addColumn("xvar", 0, 1, 0.0), y = tiny.addColumn("yvar", 0, 1, 0.0);
    tiny.addRow("cons", 1.5, core::kInf, {x, y}, {1.0, 1.0});
    tiny.addSos(core::SosType::One, "sos", {x, y}, {1.0, 2.0});
    const std::string file = out + "/tiny_sos.mps";
    core::writeMps(tiny, file);
    const std::string d = answerOf(runDiscern(file, tl).status);
    const std::string c = have_cbc ? answerOf(bench::runCbc(file, tl, false, kGrace).status) : "-";
    // the same file without the SOS section must be feasible for CBC
    tiny = core::Model();
    const int x2 = tiny.addColumn("xvar", 0, 1, 0.0), y2 = tiny.addColumn("yvar", 0, 1, 0.0);
    tiny.addRow("cons", 1.5, core::kInf, {x2, y2}, {1.0, 1.0});
    const std::string plain = out + "/tiny_nosos.mps";
    core::writeMps(tiny, plain);
    const std::string c2 = have_cbc ? answerOf(bench::runCbc(plain, tl, false, kGrace).status) : "-";
    fmt::print("# tiny check (x + y >= 1.5, x, y in [0,1], SOS-1 {{x, y}}; known: infeasible, "
               "feasible without the set): discern {}, cbc {} (without the set: {}) -> CBC {} the "
               "SOS section\n",
               d, c, c2, c == "infeasible" && c2 == "feasible" ? "reads" : "does NOT read");
  }

  std::vector<Size> sizes;
  {
    std::istringstream in(sizes_text);
    for (std::string item; std::getline(in, item, ',');) {
      const auto colon = item.find(':');
      sizes.push_back({std::stoi(item.substr(0, colon)), std::stoi(item.substr(colon + 1))});
    }
  }
  fmt::print("# time limit {} s; discern in feasibility mode; answers must agree\n", tl);
  fmt::print("{:<26} {:>8} {:>8} {:>11} {:>9} {:>8} {:>11} {:>9} {:>8} {}\n", "instance", "binaries",
             "sos", "discern", "nodes", "seconds", "cbc", "nodes", "seconds", "agree");
  bench::ShiftedGeometricMean sgm_d(kShift), sgm_c(kShift);
  int count = 0, agree = 0, decided_both = 0;
  for (const Size& s : sizes)
    for (bench::PwaTarget target :
         {bench::PwaTarget::Reach, bench::PwaTarget::Random, bench::PwaTarget::Unreachable})
      for (int seed = 1; seed <= seeds; ++seed) {
        bench::PwaSpec spec;
        spec.regions = s.regions;
        spec.steps = s.steps;
        spec.target = target;
        spec.seed = static_cast<std::uint64_t>(1000 * s.regions + 7 * s.steps + seed);
        const core::Model m = bench::pwaFeasibility(spec);
        const std::string file = out + "/" + m.name() + ".mps";
        core::writeMps(m, file);
        const bench::MipRun d = runDiscern(file, tl);
        const bench::MipRun c = have_cbc ? bench::runCbc(file, tl, false, kGrace) : bench::MipRun{};
        const std::string ad = answerOf(d.status), ac = answerOf(c.status);
        const bool decided = (ad == "feasible" || ad == "infeasible") &&
                             (ac == "feasible" || ac == "infeasible");
        decided_both += decided;
        agree += decided && ad == ac;
        const auto cap = [&](const bench::MipRun& r, const std::string& a) {
          return (a == "feasible" || a == "infeasible") ? std::min(r.seconds, tl) : tl;
        };
        sgm_d.add(cap(d, ad));
        sgm_c.add(cap(c, ac));
        ++count;
        fmt::print("{:<26} {:>8} {:>8} {:>11} {:>9} {:>8.2f} {:>11} {:>9} {:>8.2f} {}\n", m.name(),
                   m.numIntegers(), m.sosSets().size(), ad, d.nodes, d.seconds, ac, c.nodes,
                   c.seconds, decided ? (ad == ac ? "yes" : "NO") : "-");
        std::fflush(stdout);
      }
  const double sd = sgm_d.value(), sc = sgm_c.value();
  fmt::print("\n# {} instances, both decided {}, answers agree {}; shifted geometric mean "
             "(shift {:g} s, undecided = time limit): discern {:.2f} s, cbc {:.2f} s, "
             "discern/cbc = {:.2f}\n",
             count, decided_both, agree, kShift, sd, sc, (sd + kShift) / (sc + kShift));
  return 0;
}
