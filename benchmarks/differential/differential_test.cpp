// discern_differential: a differential test of the solvers. Seeded random LPs go to
// discern's lp::solve and to CLP (`clp FILE -dualsimplex`), seeded random MILPs with SOS-1 sets
// to discern's milp::solve and to CBC (`cbc FILE -solve -quit`); the peers read the same model,
// written as MPS by core::writeMps. Every case whose status (optimal / infeasible / unbounded)
// or optimal objective (relative 1e-6) differs is listed with the command that reruns it alone.
// A case where the peer disagrees or gives no answer (CBC 2.10 crashes on some SOS models, CLP
// stops on LPs without nonzeros) goes to a third solver: GLPK, on the same LP, or on the same
// MILP with each SOS-1 set written with binaries (big-M with the columns' finite bounds). It
// counts as a disagreement unless GLPK gives discern's answer; otherwise it is listed as a peer
// failure.
//
//   discern_differential [--lp N] [--milp N] [--seed S] [--work DIR]
//   discern_differential --case lp-123     (or milp-123): one case, its MPS kept in DIR, both
//                                          answers printed
//
// The problems are minimisations (CBC 2.10 ignores an OBJSENSE section). When a solver says
// "unbounded" (or discern says dual infeasible), the same model with zero costs decides between
// unbounded (it is feasible) and infeasible (it is not), for each solver on its own: an LP that
// is both primal and dual infeasible may be reported either way. Exit code: 0 when no case
// disagrees (peer failures confirmed by GLPK aside), 1 otherwise.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "benchmarks/netlib/process_runner.hpp"
#include "core/model.hpp"
#include "core/mps.hpp"
#include "lp/solver.hpp"
#include "milp/branch_and_bound.hpp"
#include "milp/point_check.hpp"

namespace {

/// Names longer than 8 characters: COIN-OR's MPS reader (CLP, CBC) takes files whose names all
/// fit 8 characters for fixed-format MPS and then misreads our free-format lines.
std::string longName(const char* stem, int index) {
  return std::string(stem) + "_" + std::string(8, '0').substr(0, 8 - std::min<std::size_t>(8, std::to_string(index).size())) +
         std::to_string(index);
}

using discern::core::kInf;
using discern::core::Model;
using discern::core::Status;
using discern::core::VarType;

/// One answer, reduced to what two solvers can agree on.
struct Answer {
  std::string status;  ///< optimal, infeasible, unbounded, or what went wrong
  std::optional<double> objective;
};

constexpr double kObjectiveTolerance = 1e-6;  ///< relative, over max(1, |objective|)
constexpr double kPeerTimeLimit = 60.0;       ///< seconds before a peer process is killed

int pick(std::mt19937_64& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
double real(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
bool chance(std::mt19937_64& rng, double p) { return real(rng, 0.0, 1.0) < p; }

/// Rows lo <= a x <= up around the activity at a random point x0 (so most cases are feasible;
/// a few rows are pushed past it, which makes some infeasible).
void addRows(Model& m, std::mt19937_64& rng, int rows, const std::vector<double>& x0) {
  const int n = m.numColumns();
  for (int i = 0; i < rows; ++i) {
    std::vector<int> cols;
    std::vector<double> vals;
    double act = 0.0;
    for (int j = 0; j < n; ++j)
      if (chance(rng, 0.4)) {
        const double v = pick(rng, -9, 9) + (chance(rng, 0.3) ? real(rng, -1.0, 1.0) : 0.0);
        if (v == 0.0) continue;
        cols.push_back(j);
        vals.push_back(v);
        act += v * x0[j];
      }
    const double shift = chance(rng, 0.05) ? real(rng, 1.0, 20.0) : 0.0;  // may cut x0 off
    const double kind = real(rng, 0.0, 1.0);
    double lo = -kInf, up = kInf;
    if (kind < 0.4) {
      up = std::round(act + real(rng, 0.0, 5.0)) - shift;
    } else if (kind < 0.75) {
      lo = std::round(act - real(rng, 0.0, 5.0)) + shift;
    } else if (kind < 0.9) {
      lo = std::round(act - real(rng, 0.0, 3.0)) + shift;
      up = lo + std::round(real(rng, 0.0, 6.0));
    } else {
      lo = up = act + shift;
    }
    m.addRow(longName("row", i), lo, up, cols, vals);
  }
}

/// A random LP: 2..25 columns with mixed bounds (some free or unbounded above), 1..20 rows.
Model randomLp(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Model m;
  m.setName(fmt::format("lp-{}", seed));
  const int n = pick(rng, 2, 25), rows = pick(rng, 1, 20);
  std::vector<double> x0(n);
  for (int j = 0; j < n; ++j) {
    const double kind = real(rng, 0.0, 1.0);
    double lo = 0.0, up = kInf;
    if (kind < 0.1) lo = -kInf;                                     // free or upper only
    else if (kind < 0.3) lo = -pick(rng, 1, 10);
    if (chance(rng, 0.5)) up = (std::isfinite(lo) ? lo : 0.0) + pick(rng, 0, 10);
    x0[j] = std::isfinite(lo) ? (std::isfinite(up) ? 0.5 * (lo + up) : lo + 1.0)
                              : (std::isfinite(up) ? up - 1.0 : 0.0);
    m.addColumn(longName("x", j), lo, up, pick(rng, -10, 10) + real(rng, -0.5, 0.5));
  }
  addRows(m, rng, rows, x0);
  m.setObjectiveConstant(chance(rng, 0.2) ? pick(rng, -50, 50) : 0.0);
  return m;
}

/// A random bounded MILP: 3..16 columns (binary, general integer in [-5, 10], continuous in
/// [0, u]), 1..10 rows, and with probability 1/2 one to three disjoint SOS-1 sets over 2..5
/// columns (weights 1, 2, ...).
/// With `sos_as_big_m`, the same MILP (same seed, same columns and rows) has each SOS-1 set
/// {x_j} written with binaries instead, exact because every column has finite bounds:
///     l_j z_j <= x_j <= u_j z_j,   sum_j z_j <= 1,   z_j in {0, 1}
/// (a solver without SOS support, GLPK, then solves it: the arbiter of a disagreement).
Model randomMilp(std::uint64_t seed, bool sos_as_big_m = false) {
  std::mt19937_64 rng(seed);
  Model m;
  m.setName(fmt::format("milp-{}", seed));
  const int n = pick(rng, 3, 16), rows = pick(rng, 1, 10);
  std::vector<double> x0(n);
  for (int j = 0; j < n; ++j) {
    const double kind = real(rng, 0.0, 1.0);
    if (kind < 0.4) {
      m.addColumn(longName("bin", j), 0.0, 1.0, pick(rng, -10, 10), VarType::Integer);
      x0[j] = pick(rng, 0, 1);
    } else if (kind < 0.65) {
      const double lo = chance(rng, 0.3) ? -5.0 : 0.0;
      m.addColumn(longName("int", j), lo, 10.0, pick(rng, -10, 10), VarType::Integer);
      x0[j] = pick(rng, static_cast<int>(lo), 10);
    } else {
      const double up = pick(rng, 1, 20);
      m.addColumn(longName("cont", j), 0.0, up, real(rng, -10.0, 10.0));
      x0[j] = real(rng, 0.0, up);
    }
  }
  std::vector<std::vector<int>> sos_members;  // the SOS-1 sets, for the big-M form
  if (chance(rng, 0.5)) {
    std::vector<int> order(n);
    for (int j = 0; j < n; ++j) order[j] = j;
    std::shuffle(order.begin(), order.end(), rng);
    const int sets = pick(rng, 1, 3);
    std::size_t next = 0;
    for (int s = 0; s < sets; ++s) {
      const int size = pick(rng, 2, 5);
      if (next + size > order.size()) break;
      std::vector<int> members(order.begin() + next, order.begin() + next + size);
      next += size;
      std::vector<double> weights;
      for (int k = 0; k < size; ++k) weights.push_back(k + 1.0);
      // x0 honours the set (one member nonzero), so it can still be feasible.
      for (int k = 1; k < size; ++k) x0[members[k]] = std::max(0.0, m.colLower()[members[k]]);
      if (sos_as_big_m) sos_members.push_back(members);
      else m.addSos(discern::core::SosType::One, "s" + std::to_string(s), members, weights);
    }
  }
  addRows(m, rng, rows, x0);
  for (std::size_t s = 0; s < sos_members.size(); ++s) {
    std::vector<int> selectors;
    for (const int j : sos_members[s]) {
      const int z = m.addColumn(longName(fmt::format("z{}_", s).c_str(), j), 0.0, 1.0,
                                0.0, VarType::Integer);
      selectors.push_back(z);
      m.addRow(longName(("up" + std::to_string(s) + "_").c_str(), j), -kInf, 0.0, {j, z},
               {1.0, -m.colUpper()[j]});
      m.addRow(longName(("lo" + std::to_string(s) + "_").c_str(), j), 0.0, kInf, {j, z},
               {1.0, -m.colLower()[j]});
    }
    m.addRow(longName("one", static_cast<int>(s)), -kInf, 1.0, selectors,
             std::vector<double>(selectors.size(), 1.0));
  }
  return m;
}

/// The same model with every cost and the constant zero: feasible or not.
Model zeroCosts(Model m) {
  for (int j = 0; j < m.numColumns(); ++j) m.setCost(j, 0.0);
  m.setObjectiveConstant(0.0);
  return m;
}

Answer fromStatus(Status s, double objective) {
  switch (s) {
    case Status::Optimal: return {"optimal", objective};
    case Status::Infeasible: return {"infeasible", std::nullopt};
    case Status::Unbounded:
    case Status::DualInfeasible: return {"unbounded", std::nullopt};
    default: return {std::string(discern::core::toString(s)), std::nullopt};
  }
}

Answer discernAnswer(const Model& m, bool milp) {
  if (milp) {
    const auto r = discern::milp::solve(m);
    return fromStatus(r.status, r.objective);
  }
  const auto r = discern::lp::solve(m);
  return fromStatus(r.status, r.objective);
}

std::optional<double> number(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str()) return std::nullopt;
  return v;
}

Answer peerAnswer(const std::string& mps, bool milp) {
  const auto p = milp ? discern::bench::runProgram({"cbc", mps, "-solve", "-quit"}, kPeerTimeLimit)
                      : discern::bench::runProgram({"clp", mps, "-dualsimplex"}, kPeerTimeLimit);
  if (!p.started) return {"peer_not_started", std::nullopt};
  if (p.timed_out) return {"peer_timeout", std::nullopt};
  if (p.signal != 0) return {"peer_crashed", std::nullopt};
  std::smatch mt;
  if (milp) {
    static const std::regex optimal(R"(Result - Optimal solution found)");
    static const std::regex objective(R"(Objective value:\s+([-+0-9.eE]+))");
    static const std::regex infeasible(
        R"((Result - (Problem proven infeasible|Linear relaxation infeasible))|Problem is infeasible|)"
        R"(Pre-processing says infeasible)");  // "... or unbounded": the generated MILPs are bounded
    static const std::regex unbounded(R"(Result - (Linear relaxation unbounded|Problem proven unbounded))");
    if (std::regex_search(p.output, optimal) && std::regex_search(p.output, mt, objective))
      return {"optimal", number(mt[1].str())};
    if (std::regex_search(p.output, infeasible)) return {"infeasible", std::nullopt};
    if (std::regex_search(p.output, unbounded)) return {"unbounded", std::nullopt};
    // A "MILP" without integer columns or SOS sets (it happens at random): CBC solves it as an
    // LP and answers like CLP.
  }
  {
    static const std::regex optimal(R"(Optimal objective\s+([-+0-9.eE]+))");
    static const std::regex infeasible(R"(Primal infeasible|PrimalInfeasible|Problem is infeasible)");
    static const std::regex unbounded(R"(Dual infeasible|DualInfeasible|Problem is unbounded)");
    if (std::regex_search(p.output, mt, optimal)) return {"optimal", number(mt[1].str())};
    if (std::regex_search(p.output, infeasible)) return {"infeasible", std::nullopt};
    if (std::regex_search(p.output, unbounded)) return {"unbounded", std::nullopt};
  }
  return {"peer_unparsed", std::nullopt};
}

/// GLPK on a model without SOS sets (an LP, or the big-M form of randomMilp). GLPK's MIP gap
/// tolerance is 0 by default, so a MIP "optimal" is proven. Its raw solution file (-w) holds
/// "s mip ROWS COLS STATUS OBJECTIVE" (STATUS o optimal, f feasible, n no feasible point,
/// u undefined) or, for an LP, "s bas ROWS COLS PRIMAL DUAL OBJECTIVE" (f feasible, n no
/// feasible point, u undefined), then "j COLUMN VALUE" lines; an unbounded LP is only named on
/// stdout. An "optimal" whose point violates `model` (GLPK 5.0 does this on a few ranged rows)
/// is reported as arbiter_infeasible_point.
Answer glpkAnswer(const Model& model, const std::string& mps, const std::string& solution,
                  bool milp) {
  std::vector<std::string> argv = {"glpsol", "--freemps", mps, "-w", solution, "--tmlim",
                                   fmt::format("{}", kPeerTimeLimit)};
  if (!milp) argv.push_back("--simplex");
  const auto p = discern::bench::runProgram(argv, kPeerTimeLimit + 5.0);
  if (!p.started) return {"arbiter_not_started", std::nullopt};
  if (p.timed_out) return {"arbiter_timeout", std::nullopt};
  if (p.signal != 0) return {"arbiter_crashed", std::nullopt};
  if (!milp && p.output.find("HAS UNBOUNDED SOLUTION") != std::string::npos)
    return {"unbounded", std::nullopt};
  std::ifstream in(solution);
  std::string line;
  std::optional<Answer> answer;
  std::vector<double> x(model.numColumns(), 0.0);
  static const std::regex column(R"(^j (\d+) (?:[a-z]+ )?([-+0-9.eE]+))");  // LP: "j k st x d"
  static const std::regex mip(R"(^s mip \d+ \d+ ([ofnu]) ([-+0-9.eE]+))");
  static const std::regex bas(R"(^s bas \d+ \d+ ([fnu]) ([fnu]) ([-+0-9.eE]+))");
  std::smatch mt;
  while (std::getline(in, line)) {
    if (std::regex_search(line, mt, column)) {
      const int j = std::stoi(mt[1].str()) - 1;
      if (j >= 0 && j < model.numColumns()) x[j] = number(mt[2].str()).value_or(0.0);
    } else if (std::regex_search(line, mt, mip)) {
      if (mt[1].str() == "o") answer = Answer{"optimal", number(mt[2].str())};
      else if (mt[1].str() == "n") return {"infeasible", std::nullopt};
      else return {"arbiter_undecided", std::nullopt};
    } else if (std::regex_search(line, mt, bas)) {
      if (mt[1].str() == "f" && mt[2].str() == "f") answer = Answer{"optimal", number(mt[3].str())};
      else if (mt[1].str() == "n") return {"infeasible", std::nullopt};
      else return {"arbiter_undecided", std::nullopt};
    }
  }
  // The point is checked on the model by the independent point check (milp/point_check.hpp:
  // bounds, rows, integrality, SOS sets, 1e-6 relative to 1 + |bound|): GLPK's answer, not
  // discern's, is under test here.
  if (answer && !discern::milp::checkPoint(model, x).ok)
    return {"arbiter_infeasible_point", std::nullopt};
  if (answer) return *answer;
  return {"arbiter_unparsed", std::nullopt};
}

struct Case {
  std::string id;
  Answer ours, peer;
  bool agree = false;
  /// Cases where discern and the peer do not agree (or the peer gave no answer): GLPK's answer
  /// (on the big-M form for a MILP), and whether it confirms discern's.
  std::optional<Answer> arbiter;
  bool confirmed = false;
};

bool agree(const Answer& a, const Answer& b) {
  if (a.status != b.status) return false;
  if (a.status != "optimal") return true;
  if (!a.objective || !b.objective) return false;
  const double scale = std::max({1.0, std::abs(*a.objective), std::abs(*b.objective)});
  return std::abs(*a.objective - *b.objective) <= kObjectiveTolerance * scale;
}

/// Runs one case: builds it from its seed, writes it as MPS into `work`, asks both solvers.
/// With `glpk_all`, every MILP case (not only the disagreements) also goes to GLPK on the big-M
/// form: a second comparison, and a check of the reformulation itself.
Case runCase(bool milp, std::uint64_t seed, const std::filesystem::path& work, bool keep,
             bool glpk_all = false) {
  Case c;
  c.id = fmt::format("{}-{}", milp ? "milp" : "lp", seed);
  const Model m = milp ? randomMilp(seed) : randomLp(seed);
  const std::string mps = (work / (c.id + ".mps")).string();
  const std::string zero_mps = (work / (c.id + "-zero-costs.mps")).string();
  discern::core::writeMps(m, mps);
  try {
    c.ours = discernAnswer(m, milp);
  } catch (const std::exception& e) {
    c.ours = {fmt::format("exception: {}", e.what()), std::nullopt};
  }
  c.peer = peerAnswer(mps, milp);
  // "unbounded" from either side: feasible (unbounded) or not (infeasible), by each solver.
  // CLP's presolve also answers "infeasible" for problems it only found infeasible *or*
  // unbounded ("Analysis indicates model infeasible or unbounded"); when we say unbounded, its
  // "infeasible" is checked the same way: a feasible zero-cost problem makes it "unbounded".
  if (c.ours.status == "unbounded" && c.peer.status == "infeasible") {
    discern::core::writeMps(zeroCosts(m), zero_mps);
    if (peerAnswer(zero_mps, milp).status == "optimal") c.peer = {"unbounded", std::nullopt};
    if (!keep) std::filesystem::remove(zero_mps);
  }
  if (c.ours.status == "unbounded" || c.peer.status == "unbounded") {
    const Model z = zeroCosts(m);
    discern::core::writeMps(z, zero_mps);
    if (c.ours.status == "unbounded") {
      const Answer f = discernAnswer(z, milp);
      if (f.status == "infeasible") c.ours = f;
    }
    if (c.peer.status == "unbounded") {
      const Answer f = peerAnswer(zero_mps, milp);
      if (f.status == "infeasible") c.peer = f;
    }
    if (!keep) std::filesystem::remove(zero_mps);
  }
  c.agree = agree(c.ours, c.peer);
  if (!c.agree || (milp && glpk_all)) {
    const std::string arbiter_mps = milp ? (work / (c.id + "-big-m.mps")).string() : mps;
    const std::string solution = (work / (c.id + ".glpk")).string();
    const Model arbiter_model = milp ? randomMilp(seed, /*sos_as_big_m=*/true) : m;
    if (milp) discern::core::writeMps(arbiter_model, arbiter_mps);
    c.arbiter = glpkAnswer(arbiter_model, arbiter_mps, solution, milp);
    c.confirmed = agree(c.ours, *c.arbiter);
    if (!keep) {
      if (milp) std::filesystem::remove(arbiter_mps);
      std::filesystem::remove(solution);
    }
  }
  if (!keep) std::filesystem::remove(mps);
  return c;
}

std::string show(const Answer& a) {
  return a.objective ? fmt::format("{} {:.10g}", a.status, *a.objective) : a.status;
}

std::string verdict(const Case& c) {
  if (c.agree) return "agree";
  if (c.confirmed) return "peer failed, discern confirmed by GLPK";
  return "DISAGREE";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Differential test: random LPs vs CLP and random MILPs with SOS-1 sets vs CBC"};
  int lp_cases = 2000, milp_cases = 2000;
  std::uint64_t seed = 1;
  std::string one_case;
  std::string work = (std::filesystem::temp_directory_path() / "discern-differential").string();
  app.add_option("--lp", lp_cases, "number of random LPs")->check(CLI::NonNegativeNumber);
  app.add_option("--milp", milp_cases, "number of random MILPs")->check(CLI::NonNegativeNumber);
  app.add_option("--seed", seed, "seed of the first case (case k has seed + k)");
  app.add_option("--case", one_case, "rerun one case, e.g. lp-17 or milp-42 (its MPS is kept)");
  app.add_option("--work", work, "directory for the MPS files handed to the peers");
  bool glpk_all = false;
  app.add_flag("--glpk-all", glpk_all,
               "also compare every MILP case with GLPK on its big-M form (not only disagreements)");
  CLI11_PARSE(app, argc, argv);
  std::filesystem::create_directories(work);

  if (!one_case.empty()) {
    static const std::regex id(R"((lp|milp)-([0-9]+))");
    std::smatch mt;
    if (!std::regex_match(one_case, mt, id)) {
      fmt::print(stderr, "--case: expected lp-N or milp-N, got '{}'\n", one_case);
      return 2;
    }
    const bool milp = mt[1].str() == "milp";
    const Case c = runCase(milp, std::stoull(mt[2].str()), work, /*keep=*/true, glpk_all);
    fmt::print("case      {}\nmodel     {}/{}.mps\ndiscern   {}\n{:<9} {}\n", c.id, work, c.id,
               show(c.ours), milp ? "cbc" : "clp", show(c.peer));
    if (c.arbiter) {
      fmt::print("glpk      {}{}\n", show(*c.arbiter),
                 milp ? fmt::format(" (on the big-M form {}/{}-big-m.mps)", work, c.id) : "");
    }
    fmt::print("verdict   {}\n", verdict(c));
    return c.agree || c.confirmed ? 0 : 1;
  }

  const bool have_clp = discern::bench::programExists("clp");
  const bool have_cbc = discern::bench::programExists("cbc");
  if ((lp_cases > 0 && !have_clp) || (milp_cases > 0 && !have_cbc)) {
    fmt::print(stderr, "needs clp and cbc in PATH (Debian: coinor-clp, coinor-cbc)\n");
    return 2;
  }
  int disagreements = 0;
  for (const bool milp : {false, true}) {
    const int count = milp ? milp_cases : lp_cases;
    std::map<std::string, int> statuses, peer_failures;
    int bad = 0, confirmed = 0, glpk_compared = 0, glpk_disagree = 0;
    for (int k = 0; k < count; ++k) {
      const Case c = runCase(milp, seed + static_cast<std::uint64_t>(k), work, false, glpk_all);
      ++statuses[c.ours.status];
      if (c.arbiter) {
        ++glpk_compared;
        if (!c.confirmed) ++glpk_disagree;
        if (c.agree && !c.confirmed) {
          fmt::print("GLPK DIFFERS {}: discern {}, cbc {}, glpk {}; rerun: discern_differential "
                     "--case {}\n", c.id, show(c.ours), show(c.peer), show(*c.arbiter), c.id);
        }
      }
      if (c.agree) continue;
      const std::string peer = milp ? "cbc" : "clp";
      const std::string glpk = c.arbiter ? fmt::format(", glpk {}", show(*c.arbiter)) : "";
      if (c.confirmed) {
        ++confirmed;
        ++peer_failures[c.peer.status.rfind("peer_", 0) == 0 ? c.peer.status : "wrong " + c.peer.status];
        fmt::print("PEER FAILED {}: discern {}, {} {}{}; rerun: discern_differential --case {}\n",
                   c.id, show(c.ours), peer, show(c.peer), glpk, c.id);
      } else {
        ++bad;
        fmt::print("DISAGREE {}: discern {}, {} {}{}; rerun: discern_differential --case {}\n", c.id,
                   show(c.ours), peer, show(c.peer), glpk, c.id);
      }
    }
    std::string mix, failures;
    for (const auto& [s, n] : statuses) mix += fmt::format("{}{} {}", mix.empty() ? "" : ", ", n, s);
    for (const auto& [s, n] : peer_failures)
      failures += fmt::format("{}{} {}", failures.empty() ? "" : ", ", n, s);
    fmt::print("{:<5} cases {:>6}   disagreements {:>4}   (discern: {})\n", milp ? "MILP" : "LP",
               count, bad, mix.empty() ? "-" : mix);
    if (confirmed > 0) {
      fmt::print("      {} more where {} failed (a crash, a timeout, or an answer GLPK refutes: {}) "
                 "and GLPK{} gives discern's answer\n",
                 confirmed, milp ? "CBC" : "CLP", failures, milp ? " on the big-M form" : "");
    }
    if (milp && glpk_all) {
      fmt::print("      GLPK on the big-M form: {} cases compared, {} differ from discern\n",
                 glpk_compared, glpk_disagree);
    }
    disagreements += bad;
  }
  fmt::print("seeds {}..{}; rerun one case: discern_differential --case lp-N | milp-N\n", seed,
             seed + static_cast<std::uint64_t>(std::max(lp_cases, milp_cases)) - 1);
  return disagreements == 0 ? 0 : 1;
}
