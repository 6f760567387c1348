#pragma once
/// \file peer_solvers.hpp
/// Peer LP solvers run as programs on the same files: CLP (`clp FILE -dualsimplex`), GLPK
/// (`glpsol --mps FILE --simplex`) and HiGHS (`highs --model_file FILE --solver simplex`). Their
/// objective and status are parsed from their terminal output; the time is the wall-clock time
/// of the whole process (reading included). With `relaxation`, each solves the LP relaxation of
/// a MILP file (CLP always does; GLPK with --nomip; HiGHS with solve_relaxation).
#include <optional>
#include <string>

namespace discern::bench {

struct PeerRun {
  std::string status = "not_run";  ///< optimal, infeasible, unbounded, time_limit, failed, ...
  std::optional<double> objective;
  double seconds = 0.0;
};

class PeerSolver {
 public:
  virtual ~PeerSolver() = default;
  virtual std::string name() const = 0;
  /// True if the program is installed (found by `command -v`).
  virtual bool available() const = 0;
  virtual PeerRun solve(const std::string& file, double time_limit) const = 0;
};

/// CLP: `clp FILE -sec LIMIT -dualsimplex`; parses "Optimal objective X - N iterations ...".
/// (CLP is an LP solver: it solves the relaxation of a MILP file.)
class ClpPeer : public PeerSolver {
 public:
  std::string name() const override { return "clp"; }
  bool available() const override;
  PeerRun solve(const std::string& file, double time_limit) const override;
};

/// GLPK: `glpsol --mps FILE --simplex --tmlim LIMIT` (fixed MPS; glpsol reads .gz itself).
/// If glpsol rejects the file as fixed MPS it is run again with --freemps, and that run counts.
/// The objective is the last "obj = X" of the simplex log. Note: GLPK takes the objective-row RHS
/// as +constant (CLP and discern: -RHS), so its objective differs on e226.
class GlpkPeer : public PeerSolver {
 public:
  explicit GlpkPeer(bool relaxation = false) : relaxation_(relaxation) {}
  std::string name() const override { return "glpk"; }
  bool available() const override;
  PeerRun solve(const std::string& file, double time_limit) const override;

 private:
  bool relaxation_;
};

/// HiGHS: `PROGRAM --model_file FILE --solver simplex --time_limit LIMIT --options_file F`, where
/// F (in a temporary directory of its own, removed at the end) sends HiGHS's log file there and
/// sets solve_relaxation for a relaxation. Parses "Model status : X" and "Objective value : X".
class HighsPeer : public PeerSolver {
 public:
  HighsPeer(std::string program, bool relaxation);
  ~HighsPeer() override;
  HighsPeer(const HighsPeer&) = delete;
  HighsPeer& operator=(const HighsPeer&) = delete;
  std::string name() const override { return "highs"; }
  bool available() const override;
  PeerRun solve(const std::string& file, double time_limit) const override;

 private:
  std::string program_;
  std::string directory_;     ///< the temporary directory
  std::string options_file_;
};

}  // namespace discern::bench
