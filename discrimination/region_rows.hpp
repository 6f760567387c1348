#pragma once
/// \file region_rows.hpp
/// The rows of each region of an inclusion model, written once as A z <= b and shared by the
/// interval propagation (bound_tightening.cpp) and the MILP builder (horizon_milp.cpp):
///   state region i, step with a successor, z = (x_t, x_{t+1}):
///       [S_i 0] z <= beta_i                                   (22c)
///       [-A_up,i  I] z <= h_up,i + w_up                       (22a) with (19)'s noise box
///       [ A_lo,i -I] z <= -(h_lo,i + w_lo)                    (22b), (23b) corrected
///   state region i, last step (no successor), z = x_t: S_i z <= beta_i
///   constraint region j, z = x_t: [G_j; B_j] z <= [g_j; b_j]  (22e), (22d)
/// ((23b) takes the sign of (22b): docs/paper-reading.md, (23b).)
#include <vector>

#include "discrimination/inclusion_model.hpp"
#include "discrimination/interval_rows.hpp"

namespace discern::discrimination {

struct ModelRows {
  std::vector<RowSet> transition;  ///< per state region, over (x_t, x_{t+1})
  std::vector<RowSet> last;        ///< per state region, over x_t
  std::vector<RowSet> constraint;  ///< per constraint region, over x_t
};

ModelRows regionRows(const InclusionModel& m);

}  // namespace discern::discrimination
