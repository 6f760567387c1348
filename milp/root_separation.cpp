#include <algorithm>
#include <cstdio>

#include "milp/branch_and_bound.hpp"
#include "milp/gomory_cuts.hpp"
#include "milp/mir_cuts.hpp"

// The root's separation rounds of the search (milp/branch_and_bound.hpp): root probing and the
// cut families, the pool's selection, the cuts added to the LP.
namespace discern::milp {

// Probing at the root: its fixings and tightenings hold globally, so they go into the root
// bounds every node starts from; its implied bound cuts join the pool. True if the root is
// empty (root_infeasible_) or its bounds moved, so the LP is re-solved before other cuts.
bool BranchAndBound::probeRoot(const lp::Result& r) {
  const std::vector<int> cols = prober_.binariesToProbe(r.x, lo_, up_, opt_.integrality_tol,
                                                        opt_.probing_max_columns, false);
  if (cols.empty()) return false;
  const ProbingOutcome o = prober_.probe(lo_, up_, cols, &r.x, opt_.cut_min_violation, &cuts_);
  ++res_.probing_rounds;
  res_.probing_fixed += o.fixed;
  if (opt_.verbosity > 1)
    std::fprintf(stderr, "milp: probing: %d binaries, %d fixed, %d bounds, %d cuts%s\n", o.probed,
                 o.fixed, o.tightened, o.cuts, o.infeasible ? ", root infeasible" : "");
  if (o.infeasible) {
    root_infeasible_ = true;
    return true;
  }
  if (o.fixed + o.tightened == 0) return false;
  probing_progress_ = true;
  root_lo_ = lo_;
  root_up_ = up_;
  lp_.syncBounds(lo_, up_);
  return true;
}

bool BranchAndBound::separateRootCuts(const lp::Result& r) {
  const std::int64_t budget = opt_.max_root_cuts +
      static_cast<std::int64_t>(opt_.cut_rows_factor * work_.numRows()) - res_.cuts_added;
  if (budget <= 0) return false;
  cuts_.clear();
  probing_progress_ = false;
  const bool bounds_moved = opt_.probing && probeRoot(r);
  if (root_infeasible_) return true;
  if (opt_.cover_cuts)
    covers_.separate(r.x, lo_, up_, opt_.cut_min_violation, opt_.max_cuts_per_round, cuts_);
  if (opt_.sos_clique_cuts && cliques_.active())
    cliques_.separate(r.x, lo_, up_, opt_.cut_min_violation, opt_.max_cuts_per_round, cuts_);
  const MirPoint point{r.x, lo_, up_};
  if (opt_.gomory_cuts)
    separateGomory(*cut_rows_, r.basis, point, opt_.integrality_tol, opt_.gomory_max_rows,
                   opt_.mir, cuts_);
  if (opt_.mir_cuts) separateCmir(*cut_rows_, point, opt_.integrality_tol, opt_.mir, cuts_);
  for (Cut& c : cuts_) pool_.add(std::move(c));
  const int take = static_cast<int>(std::min<std::int64_t>(opt_.max_cuts_per_round, budget));
  const std::vector<Cut> chosen =
      pool_.select(r.x, take, opt_.mir.min_efficacy, opt_.cut_max_parallelism);
  if (chosen.empty()) return bounds_moved;
  std::vector<lp::Solver::NewRow> rows;
  rows.reserve(chosen.size());
  for (const Cut& c : chosen) {
    rows.push_back({-core::kInf, c.upper, c.cols, c.values});
    cut_rows_->addCut(c);
    if (opt_.keep_root_cuts) res_.root_cuts.push_back(c);
  }
  lp_.addRows(rows);
  res_.cuts_added += static_cast<std::int64_t>(chosen.size());
  if (opt_.verbosity > 1)
    std::fprintf(stderr, "milp: root round %zu: z %.10g, %zu cuts (pool %zu)\n",
                 root_bounds_.size(), sigma_ * root_bounds_.back(), chosen.size(), pool_.size());
  return true;
}

}  // namespace discern::milp
