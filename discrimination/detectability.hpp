#pragma once
/// \file detectability.hpp
/// T-detectability (Theorem 1, eq. (22) with the corrections of docs/paper-reading.md, (22)) of model
/// pairs, the smallest detection time T, and the domain transit time.
///
/// A pair (H^a, H^b) is T-distinguishable iff no common behaviour of length T exists: T states
/// x^a_t, x^b_t (t = 0..T-1) with T-1 transitions each, every state in a region of its model,
/// and common outputs y_t = C^a x^a_t + v^a_t = C^b x^b_t + v^b_t. The MILP is horizon_milp.hpp.
///   Infeasible (whole tree explored, or propagation proved it)  => T-distinguishable;
///   Feasible                                                    => a common behaviour exists;
///   any limit / numerical trouble                               => unknown (never a proof).
/// Monotone in T (docs/paper-reading.md, Theorem 1): a common behaviour of length T+1 contains one of
/// length T, so the smallest T is found by doubling (1, 2, 4, ...) and then bisection;
/// `Search::Linear` tries T = 1, 2, 3, ... for checking.
///
/// Domain transit time of a model: the largest T for which the model alone has a behaviour of
/// length T (dynamics, regions, noise, no outputs); of a pair: the smaller of the two. Same
/// search, monotone the same way. A detection time above the pair's transit time is vacuous
/// (`vacuousDetection`): the pair is T-distinguishable because one model runs out of domain.
///
/// \code
///   DetectOptions opt;  opt.t_max = 512;  opt.threads = 2;
///   std::vector<PairResult> pairs = detectAllPairs(models, opt);
///   for (const PairResult& p : pairs)
///     if (p.detected) std::printf("%s/%s: T = %d\n", ..., p.T);
///   TransitResult tr = pairTransitTime(models[0], models[1], opt);
/// \endcode
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "discrimination/horizon_milp.hpp"
#include "discrimination/inclusion_model.hpp"

namespace discern::discrimination {

enum class Search { Bisect, Linear };
const char* toString(Search s);
Search parseSearch(const std::string& text);  ///< "bisect" / "linear"; InputError otherwise

struct DetectOptions {
  HorizonOptions horizon;
  Search search = Search::Bisect;
  int t_max = 256;   ///< largest T tried
  int threads = 0;   ///< detectAllPairs: worker threads (0 = hardware concurrency)
  /// Called (from worker threads, serialized by the library) after every solve: a line of
  /// progress such as "pair left/right T=64 infeasible nodes=12 0.35 s". Empty = silent.
  std::function<void(const std::string&)> progress;
};

/// The MILP of Theorem 1 for pair (a, b) and horizon T (after propagation). `record` (optional)
/// receives the size statistics; `*decided` (optional) is set to Infeasible when propagation
/// alone proves it (the model returned is then an empty infeasible placeholder: one row 1 <= 0).
core::Model buildDetectionMilp(const InclusionModel& a, const InclusionModel& b, int T,
                               const HorizonOptions& opt, SolveRecord* record = nullptr);

/// The name of the detection MILP and its MPS file (without the formulation):
/// detect_<A>_<B>_<tag>_T<T>, tag = opt.export_tag or N<regions> (horizon_milp.hpp).
std::string detectionStem(const InclusionModel& a, const InclusionModel& b, int T, const HorizonOptions& opt);
/// The tag of detectionStem alone.
std::string detectionTag(const InclusionModel& a, const InclusionModel& b, const HorizonOptions& opt);

/// Writes the MILP of Theorem 1 for (a, b, T) to opt.export_mps_dir as
/// `<detectionStem>_<formulation>.mps` without solving it (Auto: the big-M form); a horizon that
/// propagation decides is written as its MILP before propagation. The record holds the sizes,
/// `by_propagation` and the file.
SolveRecord exportDetectionMilp(const InclusionModel& a, const InclusionModel& b, int T,
                                const HorizonOptions& opt);

/// Builds and solves the MILP of Theorem 1 for one T.
SolveRecord checkDistinguishable(const InclusionModel& a, const InclusionModel& b, int T,
                                 const HorizonOptions& opt);

struct PairResult {
  int a = 0, b = 0;          ///< indices into the model list
  std::string name_a, name_b;
  bool detected = false;     ///< some T <= t_max was proven distinguishable
  int T = 0;                 ///< the smallest such T found (valid if detected)
  /// True if every T' < T is known not distinguishable (some T'' >= T' proved Feasible): T is
  /// then the smallest detection time; false if an Unknown answer left a gap.
  bool minimal = false;
  int t_max = 0;             ///< the limit used
  std::vector<SolveRecord> tries;  ///< every T tried, in the order tried
  double seconds = 0.0;
};

/// Smallest T of Theorem 1 for one pair (doubling + bisection, or linear).
PairResult detectionTime(const InclusionModel& a, const InclusionModel& b,
                         const DetectOptions& opt);

/// All pairs i < j of `models`, in parallel across pairs (`opt.threads` workers). Result in the
/// order (0,1), (0,2), ..., (1,2), ...
std::vector<PairResult> detectAllPairs(const std::vector<InclusionModel>& models,
                                       const DetectOptions& opt);
/// Only the listed pairs (indices into `models`), in parallel.
std::vector<PairResult> detectPairs(const std::vector<InclusionModel>& models,
                                    const std::vector<std::pair<int, int>>& pairs,
                                    const DetectOptions& opt);

struct TransitResult {
  bool bounded = false;  ///< some T <= t_max has no behaviour (proven)
  /// bounded: (smallest T proven to have no behaviour) - 1, the transit time (exact if `exact`,
  /// else an upper bound: some smaller T was unknown); !bounded: the largest T proven to have a
  /// behaviour (every T <= t_max tried had one or was unknown).
  int T = 0;
  bool exact = false;    ///< T proven feasible and T+1 proven infeasible
  std::vector<SolveRecord> tries;
  double seconds = 0.0;
};

/// The single-model MILP (dynamics, regions, noise; no outputs) for horizon T.
core::Model buildBehaviourMilp(const InclusionModel& m, int T, const HorizonOptions& opt,
                               SolveRecord* record = nullptr);
/// Longest T for which `m` has a behaviour of length T.
TransitResult domainTransitTime(const InclusionModel& m, const DetectOptions& opt);
/// min of the two models' transit times (`bounded`/`exact` of the smaller one; tries of both).
TransitResult pairTransitTime(const InclusionModel& a, const InclusionModel& b,
                              const DetectOptions& opt);
/// The shorter of two transit times (an unbounded one is longer than any bounded one).
TransitResult shorterTransit(const TransitResult& a, const TransitResult& b);
/// A detection time T is vacuous when T exceeds the pair's transit time: one model has no
/// behaviour of length T at all, so the MILP of Theorem 1 is infeasible by the domain alone and
/// T says nothing about how the dynamics differ ("domain exhausted").
bool vacuousDetection(const PairResult& p, const TransitResult& pair_transit);

}  // namespace discern::discrimination
