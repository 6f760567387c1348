#pragma once
/// \file invalidation.hpp
/// Model invalidation (Theorem 2, eq. (23) with (23b) corrected as in docs/paper-reading.md, (23b)),
/// Algorithm 4 over a model set, and the online mode over a streaming output trajectory.
///
/// A model is invalidated by a window y_{t_c-T+1..t_c} iff the MILP of (23) is infeasible (no
/// behaviour of the model produces these outputs). As in detectability.hpp: Infeasible => 0
/// (invalidated), Feasible => 1 (consistent), Unknown (a limit) => 1 (never invalidated
/// without a proof).
///
/// Online (`runOnline`): at every step t_c = 0..N-1 each model gets the flag of the window
///   Window::Sliding:  y_{max(0, t_c-T+1) .. t_c}  (length T once t_c >= T-1)
///   Window::AllData:  y_{0 .. t_c}
/// and t_max[model] = the first step with flag 0 (or -1). With AllData an invalidated model stays
/// invalidated (a longer window only adds constraints) and is not solved again, and the
/// propagated boxes of step t_c start the propagation of step t_c+1 (valid supersets).
///
/// The verdict (Verdict) says why a model is dropped. Theorem 2 decides consistency for data
/// inside the model's domain (domain_check.hpp): an invalidation of a window whose every step is
/// Inside the domain is `InconsistentDynamics` (the data contradict (19)-(21): for a true model
/// that is a failure of the guarantee); one with some step not Inside is `OutsideDomain` (the
/// data left the domain, where the model makes no claim).
///
/// \code
///   OnlineOptions opt;  opt.window = Window::Sliding;  opt.T = 20;
///   OnlineResult r = runOnline(models, y, opt);   // y: N x p (rows = steps)
///   r.flags[l][t]  // 1 consistent, 0 invalidated;  r.t_max[l];  r.verdicts[l][t], r.domain[l][t]
///   std::vector<Judgement> j = judgeModels(models, y, HorizonOptions{}, DomainCheckOptions{});
/// \endcode
#include <functional>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "discrimination/domain_check.hpp"
#include "discrimination/horizon_milp.hpp"
#include "discrimination/inclusion_model.hpp"

namespace discern::discrimination {

/// The MILP of Theorem 2 for outputs `y` (T x p, one row per step).
core::Model buildInvalidationMilp(const InclusionModel& m, const Matrix& y,
                                  const HorizonOptions& opt, SolveRecord* record = nullptr);
/// Builds and solves it. `start` (optional): boxes per step known to contain every behaviour
/// consistent with y (reuse); `boxes_out` (optional) receives the propagated boxes.
SolveRecord checkConsistent(const InclusionModel& m, const Matrix& y, const HorizonOptions& opt,
                            const std::vector<Box>* start = nullptr,
                            std::vector<Box>* boxes_out = nullptr);

/// Algorithm 4: the indices of the models not invalidated by the window `y`.
std::vector<int> findModels(const std::vector<InclusionModel>& models, const Matrix& y,
                            const HorizonOptions& opt, std::vector<SolveRecord>* records = nullptr);

/// Why Algorithm 4 keeps or drops a model for a window (see the file comment).
enum class Verdict { Consistent, InconsistentDynamics, OutsideDomain };
/// "consistent", "inconsistent dynamics", "outside its domain".
const char* toString(Verdict v);
/// Short form for tables and CSV files: "consistent", "dynamics", "domain".
const char* shortName(Verdict v);

/// The verdict of an answer over the steps `steps[first..last]` of the window.
Verdict verdictOf(Feasibility answer, const std::vector<DomainStatus>& steps, int first, int last);

/// Theorem 2 on the whole of `y` for one model, with the domain status of every step.
struct Judgement {
  Verdict verdict = Verdict::Consistent;
  SolveRecord record;
  std::vector<DomainStatus> steps;  ///< per row of y
  int inside = 0, edge = 0, outside = 0;  ///< steps of each status
};
Judgement judgeModel(const InclusionModel& m, const Matrix& y, const HorizonOptions& opt,
                     const DomainCheckOptions& domain);
/// Algorithm 4 with verdicts: judgeModel for every model.
std::vector<Judgement> judgeModels(const std::vector<InclusionModel>& models, const Matrix& y,
                                   const HorizonOptions& opt, const DomainCheckOptions& domain);

/// The smallest t such that y_0..t invalidates `m` (longer prefixes only add constraints, so the
/// answer is monotone and bisection finds it), or -1 if y as a whole does not invalidate it.
int firstInvalidatingStep(const InclusionModel& m, const Matrix& y, const HorizonOptions& opt);

enum class Window { Sliding, AllData };

struct OnlineOptions {
  HorizonOptions horizon;
  Window window = Window::Sliding;
  int T = 10;  ///< sliding window length
  int threads = 0;  ///< models checked in parallel per step (0 = hardware concurrency)
  DomainCheckOptions domain;  ///< the domain status of each step (for the verdicts)
  /// Called after each step: "t=12 flags=1,0,1". Empty = silent.
  std::function<void(const std::string&)> progress;
};

struct OnlineResult {
  std::vector<std::vector<int>> flags;  ///< [model][t]: 1 consistent, 0 invalidated
  std::vector<int> t_max;               ///< [model]: first t with flag 0, -1 if never
  std::vector<std::vector<Verdict>> verdicts;     ///< [model][t]
  std::vector<std::vector<DomainStatus>> domain;  ///< [model][t]: step t against the domain
  std::vector<Verdict> reason;          ///< [model]: the verdict at t_max (Consistent if never)
  std::vector<std::vector<SolveRecord>> records;  ///< [model][t] (AllData: skipped steps absent)
  double seconds = 0.0;
};

/// Algorithm 4 at every step of a trajectory `y` (N x p rows = steps). Throws core::InputError if
/// the models' output dimensions differ from y's columns.
OnlineResult runOnline(const std::vector<InclusionModel>& models, const Matrix& y,
                       const OnlineOptions& opt);

}  // namespace discern::discrimination
