#pragma once
/// \file mip_peers.hpp
/// Peer MILP solvers run as programs on the same files, and the parsing of their output:
///   CBC   `cbc FILE [-maximize] -sec T -solve`  (CBC ignores an MPS OBJSENSE section, so a
///         maximisation is passed as -maximize); parses "Result - ...", "Objective value:",
///         "Enumerated nodes:".
///   GLPK  `glpsol --mps FILE [--max] --tmlim T` (again with --freemps if glpsol rejects the
///         file as fixed MPS; that run counts); parses the final "INTEGER OPTIMAL SOLUTION
///         FOUND" / "TIME LIMIT EXCEEDED" / "PROBLEM HAS NO ... FEASIBLE SOLUTION", the last
///         incumbent ("mip = X" or ">>>>> X") and the node counts "(active; done)".
///   HiGHS `highs --model_file FILE --time_limit T --options_file O`, run in a directory of its
///         own (it writes Highs.log into the current one); O sets `mip_rel_gap = 1e-6`, the
///         stopping rule of discern (HiGHS's default is 1e-4); parses its "Solving report"
///         ("Status", "Primal bound", "Nodes") or, for an LP, "Model status" and "Objective
///         value". HiGHS rejects MPS files with an SOS section: give it the big-M form.
/// The time is the wall-clock time of the whole process (reading included).
#include <optional>
#include <string>

namespace discern::bench {

struct MipRun {
  std::string status = "not_run";  ///< optimal, infeasible, time_limit, failed, ...
  std::optional<double> objective;
  long long nodes = -1;
  double seconds = 0.0;
};

/// Parses CBC's terminal output.
MipRun parseCbcOutput(const std::string& output);
/// Parses glpsol's terminal output.
MipRun parseGlpkOutput(const std::string& output);
/// Parses the HiGHS program's terminal output.
MipRun parseHighsOutput(const std::string& output);

/// Runs the program on `file` with the time limit (killed after limit + grace seconds).
MipRun runCbc(const std::string& file, double time_limit, bool maximize, double grace);
MipRun runGlpk(const std::string& file, double time_limit, bool maximize, double grace);
/// `highs` is the program's path; the model's own sense is used (HiGHS reads OBJSENSE).
MipRun runHighs(const std::string& highs, const std::string& file, double time_limit, double grace);

}  // namespace discern::bench
