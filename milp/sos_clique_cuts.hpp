#pragma once
/// \file sos_clique_cuts.hpp
/// Bound (clique) cuts of the SOS-1 conflict graph (Fischer & Pfetsch 2018, "Branch-and-cut for
/// linear programs with overlapping SOS1 constraints", Math. Prog. Comp. 10, Sec. 4).
///
/// The conflict graph G has the SOS-1 members as vertices and an edge {i, j} whenever i and j
/// lie in one SOS-1 set (they may not both be nonzero). In a clique C of G at most one member is
/// nonzero. A member with bounds 0 <= x_j <= u_j (u_j > 0 finite) has x_j / u_j in [0, 1], one
/// with l_j <= x_j <= 0 (l_j < 0 finite) has x_j / l_j in [0, 1]; so for a clique C of such
/// members
///     sum_{j in C} x_j / b_j <= max_{j in C} x_j / b_j <= 1,    b_j = u_j or l_j,
/// is valid for every point of the box that satisfies the SOS-1 sets. (A member whose range
/// contains 0 strictly inside is not used: |x_j| is not linear.) For overlapping sets (pairs
/// sharing members, as in transportation problems with exclusionary side constraints) the
/// cliques of G are larger than any single set, and the cut is stronger than the sum of the
/// pair cuts.
///
/// Separation: with weights w_j = x*_j / b_j, for each vertex v (heaviest first) a clique is
/// grown greedily from v over its neighbours by decreasing weight, then completed to a maximal
/// clique with the remaining neighbours (weight 0 members lift the cut for the tree); it is a
/// cut when sum_C w_j > 1 + min_violation. Adjacency comes from sets with at most
/// `max_set_for_edges` members (a larger set is a clique on its own and is checked as one).
#include <vector>

#include "core/model.hpp"
#include "milp/cut.hpp"

namespace discern::milp {

class SosCliqueSeparator {
 public:
  SosCliqueSeparator(const core::Model& model, int max_set_for_edges);

  /// True if the model has an SOS-1 set (otherwise separate() never finds anything).
  bool active() const { return !large_sets_.empty() || has_edges_; }

  /// Appends violated clique cuts at x for the (global) bounds [lo, up]; at most max_cuts.
  void separate(const std::vector<double>& x, const std::vector<double>& lo,
                const std::vector<double>& up, double min_violation, int max_cuts,
                std::vector<Cut>& out) const;

  /// Neighbours of column j in the conflict graph (sorted; empty for non-members).
  const std::vector<int>& neighbours(int j) const { return adj_[j]; }
  bool adjacent(int i, int j) const;

 private:
  /// 1 / b_j for a member usable in a cut at [lo, up], 0 if it is not usable.
  static double scale(double lo, double up);
  bool addIfViolated(const std::vector<int>& clique, const std::vector<double>& x,
                     const std::vector<double>& lo, const std::vector<double>& up,
                     double min_violation, std::vector<Cut>& out) const;

  std::vector<std::vector<int>> adj_;         ///< conflict graph, sorted adjacency lists
  std::vector<std::vector<int>> large_sets_;  ///< SOS-1 sets too large for explicit edges
  bool has_edges_ = false;
};

}  // namespace discern::milp
