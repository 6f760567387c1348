#pragma once
/// \file domain_check.hpp
/// Where the measured steps of an output trajectory stand with respect to a model's domain.
///
/// An inclusion model (inclusion_model.hpp) claims its dynamics (19) and constraints (21) only
/// on its domain
///     D = (R_1 u ... u R_q) n (K_1 u ... u K_r) n state_bounds,
///     R_i = {x : S_i x <= beta_i},  K_j = {x : G_j x <= g_j}
/// (no constraint regions: the K part is left out; docs/paper-reading.md, (22i)). Theorem 2 and
/// Algorithm 4 decide consistency for a trajectory whose states lie in D: a true model with such
/// a trajectory is never invalidated. A state outside D has no behaviour of the model, so an
/// invalidation there says only that the data left the domain, not that the dynamics are wrong.
///
/// The states are measured through y_t = C x_t + v_t, v_t in V, so each step has the set of
/// consistent states X(y_t) = {x : y_t - v_up <= C x <= y_t - v_lo}. A step is
///   Inside:  X(y_t) lies in D (the true state is in D, whatever the noise);
///   Outside: X(y_t) does not meet D (the true state is not in D);
///   Edge:    neither is proven (X(y_t) meets D, or D's test stopped at its budget).
/// Inside uses the box of X(y_t): x = C^+ z with z in [y - v_up, y - v_lo] (C^+ the
/// pseudo-inverse of the measured rows of C, which must have full column rank; otherwise X(y_t)
/// is unbounded and no step is Inside), and tests box in D by splitting the box at the faces of
/// the regions until every piece lies in one region (sufficient: a piece it cannot place within
/// `max_boxes` counts as not inside). Outside is the MILP of Theorem 2 with one step, without
/// the constraint rows B_j x <= b_j (those are the model's claims, not its domain): infeasible
/// means no consistent state lies in D.
///
/// \code
///   DomainCheckOptions dopt;
///   std::vector<DomainStatus> s = domainStatus(model, y, HorizonOptions{}, dopt);  // per row of y
///   if (s[t] == DomainStatus::Inside) ...   // Theorem 2 covers step t
/// \endcode
#include <optional>
#include <vector>

#include "discrimination/horizon_milp.hpp"
#include "discrimination/inclusion_model.hpp"

namespace discern::discrimination {

enum class DomainStatus { Inside, Edge, Outside };
const char* toString(DomainStatus s);  ///< "inside", "edge", "outside"

struct DomainCheckOptions {
  int max_boxes = 512;       ///< boxes examined by one covering test (more: not inside)
  double tol = 1e-9;         ///< relative slack of a row test a x <= b (1 + |b|)
  double rank_tol = 1e-10;   ///< relative singular-value threshold of the measured rows of C
};

/// The domain of `m` as sets only: the constraint rows B_j x <= b_j removed, the domain box
/// recomputed without them (the model whose one-step MILP decides Outside).
InclusionModel domainOnly(const InclusionModel& m);

/// The box of X(y) (see the file comment), or nullopt when the measured (non-NaN) rows of C do
/// not have full column rank.
std::optional<Box> consistentBox(const InclusionModel& m, const Vector& y, const DomainCheckOptions& opt);

/// True if every point of `box` lies in D (sufficient test, see the file comment).
bool boxInDomain(const InclusionModel& m, const Box& box, const DomainCheckOptions& opt);

/// The status of every step (row) of `y` (T x p, NaN = not measured). `horizon` gives the
/// limits of the one-step MILPs (its export folder is ignored); a MILP that stops at a limit
/// leaves the step Edge.
std::vector<DomainStatus> domainStatus(const InclusionModel& m, const Matrix& y, const HorizonOptions& horizon,
                                       const DomainCheckOptions& opt);

}  // namespace discern::discrimination
