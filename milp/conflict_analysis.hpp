#pragma once
/// \file conflict_analysis.hpp
/// Conflict analysis of an infeasible node LP by its dual proof (Witzig, Berthold & Heinz 2017,
/// "Experiments with conflict analysis in mixed integer programming", CPAIOR; Achterberg 2007,
/// Ch. 11). The LP's Farkas multipliers y (lp::Result::farkas_row) aggregate its rows, each
/// globally valid (the model's rows and the root's cuts), into
///     z^T x >= beta,   z = A^T y,   beta = sum_i (y_i > 0 ? y_i rl_i : y_i ru_i),
/// which every point satisfying the rows meets, whatever its bounds; at the node it cannot be
/// met: max_{x in box} z^T x < beta. Where the bound that maximises z_j x_j (u_j for z_j > 0,
/// l_j for z_j < 0) is the same at the node as globally, the term is moved to the right-hand
/// side at that bound: the constraint stays globally valid (the term is at most that much
/// everywhere) and still empties the node. What is left involves only the columns whose bounds
/// the node's path tightened: a conflict that prunes every other node whose box leaves those
/// columns where this one left them (conflict_pool.hpp).
///
/// The aggregation in floating point errs by about eps sum |y_i| |a_i| |x|: the right-hand side
/// is lowered by a relative safety, and the conflict is kept only if the node still violates it
/// by a clear margin.
///
/// \code
///   ConflictAnalysis analysis(model.numColumns(), options);
///   if (auto c = analysis.dualProof(rows, r.farkas_row, lo, up, root_lo, root_up))
///     pool.add(c->cols, c->values, c->lower);
/// \endcode
#include <optional>
#include <vector>

#include "milp/cut_rows.hpp"
#include "milp/milp_options.hpp"

namespace discern::milp {

struct Conflict {
  std::vector<int> cols;
  std::vector<double> values;
  double lower = 0.0;  ///< the conflict is  values . x[cols] >= lower
};

/// Work arrays sized once; one analysis per infeasible node LP.
class ConflictAnalysis {
 public:
  ConflictAnalysis(int num_columns, const Options& options);

  /// The conflict of the dual proof of an infeasible LP over `rows` (model rows, then cuts)
  /// at the node bounds [lo, up], reduced against the global bounds [global_lo, global_up];
  /// nothing if the proof is unusable (a multiplier on an infinite row bound), the node no
  /// longer violates the reduced constraint, or it keeps more than
  /// conflict_max_density n + conflict_extra_columns columns.
  std::optional<Conflict> dualProof(const CutRows& rows, const std::vector<double>& farkas,
                                    const std::vector<double>& lo, const std::vector<double>& up,
                                    const std::vector<double>& global_lo,
                                    const std::vector<double>& global_up);

 private:
  const Options& options_;
  std::vector<double> z_;
  std::vector<char> in_support_;
  std::vector<int> support_;
};

}  // namespace discern::milp
