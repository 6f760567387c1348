#pragma once
/// \file probing.hpp
/// Probing on binary columns (Savelsbergh 1994, "Preprocessing and probing techniques for mixed
/// integer programming problems"; Achterberg 2007, thesis Sec. 10.6): tentatively fix a binary
/// x_j to 0 and to 1, propagate each side (domain_propagation.hpp), and learn from the two
/// outcomes:
///   - both sides empty:  the node is infeasible;
///   - one side empty:    x_j takes the other value;
///   - both feasible:     every column c lies in the union of its two sides' domains,
///                            min(l0_c, l1_c) <= x_c <= max(u0_c, u1_c),
///                        and, as the two sides are x_j = 0 and x_j = 1, the implied bound cuts
///                            x_c <= u0_c + (u1_c - u0_c) x_j,   x_c >= l0_c + (l1_c - l0_c) x_j
///                        hold for every point of the node (at x_j = 0 and 1 they are the
///                        sides' bounds). Where a big-M row only says "x_c <= u_c unless the
///                        mode is on", the cut says what the mode's own rows imply for x_c.
/// The cuts are valid wherever the bounds probed on are: at the root, globally.
///
/// Usage:
/// \code
///   Prober prober(propagator, is_int);
///   ProbingOutcome o = prober.probe(lo, up, prober.binariesToProbe(x, lo, up, tol, 500, true),
///                                   &x, 1e-4, &cuts);
///   if (o.infeasible) ...;  // lo, up now hold the fixings and tightenings
/// \endcode
#include <vector>

#include "milp/cut.hpp"
#include "milp/domain_propagation.hpp"

namespace discern::milp {

struct ProbingOutcome {
  bool infeasible = false;  ///< some binary has no value left: the node is empty
  int probed = 0;           ///< binaries probed
  int fixed = 0;            ///< binaries fixed because one side was empty
  int tightened = 0;        ///< bounds tightened to the union of the two sides
  int cuts = 0;             ///< implied bound cuts appended
};

class Prober {
 public:
  /// A continuous bound moves only by more than min_tightening * max(1, u - l): smaller steps
  /// would make rounds of probing creep along a chain of rows.
  Prober(DomainPropagator& propagator, const std::vector<char>& is_int, double min_tightening);

  /// The unfixed binaries (integer, bounds [0, 1]), at most `limit` of them: those fractional
  /// in x, most fractional first, then (with_integral) those integral in x. Probing the latter
  /// finds fixings too: on mode-selection MILPs most of the region binaries with one side
  /// empty sit at 0 or 1 in the LP point.
  std::vector<int> binariesToProbe(const std::vector<double>& x, const std::vector<double>& lo,
                                      const std::vector<double>& up, double integrality_tol,
                                      int limit, bool with_integral) const;

  /// Probes `cols` one after the other on [lo, up] (which should be propagated already), and
  /// writes the fixings and tightenings into lo, up. With x and cuts given, appends the implied
  /// bound cuts that x violates by more than min_violation * (1 + |rhs|).
  ProbingOutcome probe(std::vector<double>& lo, std::vector<double>& up,
                       const std::vector<int>& cols, const std::vector<double>* x,
                       double min_violation, std::vector<Cut>* cuts);

 private:
  /// The domains of the columns one side changed, read off before the side is undone.
  struct Side {
    bool feasible = false;
    std::vector<int> cols;
    std::vector<double> lo, up;
  };
  Side probeSide(int j, double value, std::vector<double>& lo, std::vector<double>& up);
  /// x_j := value for good, propagated on [lo, up]; false if the node becomes empty.
  bool fix(int j, double value, std::vector<double>& lo, std::vector<double>& up);
  void learn(int j, const Side& s0, const Side& s1, std::vector<double>& lo,
             std::vector<double>& up, const std::vector<double>* x, double min_violation,
             std::vector<Cut>* cuts, ProbingOutcome& out);

  DomainPropagator& propagator_;
  const std::vector<char>& is_int_;
  double min_tightening_;
  std::vector<double> work_lo_, work_up_;  ///< lo, up with one side applied
  std::vector<int> changed_;
  std::vector<int> side_index_[2];  ///< position of column c in side k's lists, or -1
};

}  // namespace discern::milp
