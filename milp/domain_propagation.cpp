#include "milp/domain_propagation.hpp"

#include <algorithm>
#include <cmath>

#include "milp/incumbent_check.hpp"

namespace discern::milp {

DomainPropagator::DomainPropagator(const core::Model& model, const Options& options)
    : options_(options),
      rows_(model.matrix().transposed()),
      cols_(model.matrix()),
      row_lower_(model.rowLower()),
      row_upper_(model.rowUpper()),
      is_int_(model.numColumns(), 0),
      col_sos_(model.numColumns()),
      row_dirty_(model.numRows(), 0),
      sos_dirty_(model.sosSets().size(), 0) {
  for (int j = 0; j < model.numColumns(); ++j)
    is_int_[j] = model.types()[j] == core::VarType::Integer;
  for (const core::SosSet& s : model.sosSets()) {
    const int id = static_cast<int>(sos_members_.size());
    sos_type_.push_back(s.type);
    sos_members_.push_back(sosOrder(s));
    for (int j : s.columns) col_sos_[j].push_back(id);
  }
  row_queue_.reserve(model.numRows());
  sos_queue_.reserve(model.sosSets().size());
  row_work_.reserve(model.numRows());
  sos_work_.reserve(model.sosSets().size());
}

void DomainPropagator::attachConflicts(ConflictPool* pool) {
  pool_ = pool;
  const std::size_t slots = pool ? static_cast<std::size_t>(pool->capacity()) : 0;
  conflict_dirty_.assign(slots, 0);
  conflict_queue_.reserve(slots);
  conflict_work_.reserve(slots);
}

void DomainPropagator::markColumn(int col) {
  for (int k = cols_.start[col]; k < cols_.start[col + 1]; ++k) {
    const int i = cols_.index[k];
    if (!row_dirty_[i]) {
      row_dirty_[i] = 1;
      row_queue_.push_back(i);
    }
  }
  for (int s : col_sos_[col])
    if (!sos_dirty_[s]) {
      sos_dirty_[s] = 1;
      sos_queue_.push_back(s);
    }
  if (pool_)
    for (int c : pool_->conflictsOfColumn(col))
      if (!conflict_dirty_[c]) {
        conflict_dirty_[c] = 1;
        conflict_queue_.push_back(c);
      }
}

bool DomainPropagator::tightenUpper(int j, double v, std::vector<double>& lo,
                                    std::vector<double>& up, std::vector<int>& changed) {
  if (!(v < options_.max_derived_bound)) return true;
  if (is_int_[j]) {
    v = std::floor(v + options_.integrality_tol);
    if (v >= up[j]) return true;
  } else {
    const double range = std::isfinite(lo[j]) && std::isfinite(up[j]) ? up[j] - lo[j] : 1.0;
    if (up[j] - v <= options_.min_continuous_tightening * std::max(1.0, range)) return true;
  }
  if (v < lo[j]) {
    if (is_int_[j] || v < lo[j] - options_.feasibility_tol * (1.0 + std::abs(lo[j]))) return false;
    v = lo[j];
  }
  up[j] = v;
  changed.push_back(j);
  markColumn(j);
  return true;
}

bool DomainPropagator::tightenLower(int j, double v, std::vector<double>& lo,
                                    std::vector<double>& up, std::vector<int>& changed) {
  if (!(v > -options_.max_derived_bound)) return true;
  if (is_int_[j]) {
    v = std::ceil(v - options_.integrality_tol);
    if (v <= lo[j]) return true;
  } else {
    const double range = std::isfinite(lo[j]) && std::isfinite(up[j]) ? up[j] - lo[j] : 1.0;
    if (v - lo[j] <= options_.min_continuous_tightening * std::max(1.0, range)) return true;
  }
  if (v > up[j]) {
    if (is_int_[j] || v > up[j] + options_.feasibility_tol * (1.0 + std::abs(up[j]))) return false;
    v = up[j];
  }
  lo[j] = v;
  changed.push_back(j);
  markColumn(j);
  return true;
}

// One pass over a row: the activity bounds, the infeasibility test, then the tightening of
// every column of the row (formulas in the header), skipped for a side whose slack exceeds the
// largest |a_j| (u_j - l_j): from that side no column can move.
bool DomainPropagator::propagateLinear(std::span<const int> cols, std::span<const double> vals,
                                       double rl, double ru, std::vector<double>& lo,
                                       std::vector<double>& up, std::vector<int>& changed) {
  const std::size_t len = cols.size();
  work_ += static_cast<std::int64_t>(len);
  double minact = 0.0, maxact = 0.0, capacity = 0.0;
  int mininf = 0, maxinf = 0;
  for (std::size_t k = 0; k < len; ++k) {
    const int j = cols[k];
    const double a = vals[k];
    const double lmin = a > 0 ? lo[j] : up[j];  // the bound giving the smallest a * x_j
    const double lmax = a > 0 ? up[j] : lo[j];
    if (std::isfinite(lmin)) minact += a * lmin; else ++mininf;
    if (std::isfinite(lmax)) maxact += a * lmax; else ++maxinf;
    capacity = std::max(capacity, std::abs(a) * (up[j] - lo[j]));
  }
  const double ftol = options_.feasibility_tol;
  if (mininf == 0 && std::isfinite(ru) && minact > ru + ftol * (1.0 + std::abs(ru))) return false;
  if (maxinf == 0 && std::isfinite(rl) && maxact < rl - ftol * (1.0 + std::abs(rl))) return false;
  const bool use_up = std::isfinite(ru) && (mininf == 1 || (mininf == 0 && ru - minact < capacity));
  const bool use_lo = std::isfinite(rl) && (maxinf == 1 || (maxinf == 0 && maxact - rl < capacity));
  if (!use_up && !use_lo) return true;
  for (std::size_t k = 0; k < len; ++k) {
    const int j = cols[k];
    const double a = vals[k];
    const double lmin = a > 0 ? lo[j] : up[j];
    const double lmax = a > 0 ? up[j] : lo[j];
    if (use_up) {
      // residual minimal activity without x_j
      double rest;
      if (std::isfinite(lmin)) rest = mininf == 0 ? minact - a * lmin : -core::kInf;
      else rest = minact;  // x_j is the one infinite contribution
      if (std::isfinite(rest)) {
        const double v = (ru - rest) / a;
        if (a > 0 ? !tightenUpper(j, v, lo, up, changed) : !tightenLower(j, v, lo, up, changed))
          return false;
      }
    }
    if (use_lo) {
      double rest;
      if (std::isfinite(lmax)) rest = maxinf == 0 ? maxact - a * lmax : core::kInf;
      else rest = maxact;
      if (std::isfinite(rest)) {
        const double v = (rl - rest) / a;
        if (a > 0 ? !tightenLower(j, v, lo, up, changed) : !tightenUpper(j, v, lo, up, changed))
          return false;
      }
    }
  }
  return true;
}

bool DomainPropagator::propagateRow(int i, std::vector<double>& lo, std::vector<double>& up,
                                    std::vector<int>& changed) {
  const int begin = rows_.start[i], end = rows_.start[i + 1];
  const std::span<const int> cols(rows_.index.data() + begin, static_cast<std::size_t>(end - begin));
  const std::span<const double> vals(rows_.value.data() + begin, cols.size());
  if (propagateLinear(cols, vals, row_lower_[i], row_upper_[i], lo, up, changed)) return true;
  failed_row_ = i;
  return false;
}

bool DomainPropagator::propagateConflict(int slot, std::vector<double>& lo,
                                         std::vector<double>& up, std::vector<int>& changed) {
  if (!pool_->active(slot)) return true;
  const std::size_t before = changed.size();
  const bool ok = propagateLinear(pool_->cols(slot), pool_->values(slot), pool_->lower(slot),
                                  core::kInf, lo, up, changed);
  if (!ok || changed.size() > before) pool_->markUsed(slot);
  if (!ok) failed_conflict_ = slot;
  return ok;
}

DomainPropagator::Outcome DomainPropagator::propagateSos(int s, std::vector<double>& lo,
                                                         std::vector<double>& up,
                                                         std::vector<int>& changed) {
  const std::vector<int>& m = sos_members_[s];
  const int len = static_cast<int>(m.size());
  work_ += len;
  int first = -1, last = -1, count = 0;
  for (int k = 0; k < len; ++k) {
    const int j = m[k];
    if (lo[j] > 0.0 || up[j] < 0.0) {
      if (first < 0) first = k;
      last = k;
      ++count;
    }
  }
  if (count == 0) return Outcome::Feasible;
  int keep_from, keep_to;  // members allowed to be nonzero: [keep_from, keep_to]
  if (sos_type_[s] == core::SosType::One) {
    if (count > 1) return Outcome::InfeasibleSos;
    keep_from = keep_to = first;
  } else {
    if (last - first > 1) return Outcome::InfeasibleSos;
    keep_from = last == first ? first - 1 : first;
    keep_to = last == first ? first + 1 : last;
  }
  for (int k = 0; k < len; ++k) {
    if (k >= keep_from && k <= keep_to) continue;
    const int j = m[k];
    if (lo[j] == 0.0 && up[j] == 0.0) continue;
    if (lo[j] > 0.0 || up[j] < 0.0) return Outcome::InfeasibleSos;
    lo[j] = 0.0;
    up[j] = 0.0;
    changed.push_back(j);
    markColumn(j);
  }
  return Outcome::Feasible;
}

void DomainPropagator::clearQueues() {
  for (int i : row_queue_) row_dirty_[i] = 0;
  for (int s : sos_queue_) sos_dirty_[s] = 0;
  for (int c : conflict_queue_) conflict_dirty_[c] = 0;
  row_queue_.clear();
  sos_queue_.clear();
  conflict_queue_.clear();
}

namespace {

/// One round over a queue: its entries move to `work` (a buffer of the same capacity, so nothing
/// is allocated per round), their dirty marks are cleared, and each is propagated until one
/// proves the node infeasible (returns false).
template <class Propagate>
bool drain(std::vector<int>& work, std::vector<int>& queue, std::vector<char>& dirty, Propagate&& propagate) {
  work.clear();
  work.swap(queue);
  for (int k : work) dirty[k] = 0;
  for (int k : work)
    if (!propagate(k)) return false;
  return true;
}

}  // namespace

DomainPropagator::Outcome DomainPropagator::propagate(std::vector<double>& lo,
                                                      std::vector<double>& up,
                                                      std::span<const int> seeds, bool all,
                                                      std::vector<int>& changed) {
  failed_row_ = failed_conflict_ = -1;
  if (all) {
    for (int i = 0; i < static_cast<int>(row_dirty_.size()); ++i)
      if (!row_dirty_[i]) row_dirty_[i] = 1, row_queue_.push_back(i);
    for (int s = 0; s < static_cast<int>(sos_dirty_.size()); ++s)
      if (!sos_dirty_[s]) sos_dirty_[s] = 1, sos_queue_.push_back(s);
    for (int c = 0; c < static_cast<int>(conflict_dirty_.size()); ++c)
      if (!conflict_dirty_[c] && pool_->active(c)) conflict_dirty_[c] = 1, conflict_queue_.push_back(c);
  } else {
    for (int j : seeds) markColumn(j);
  }
  Outcome outcome = Outcome::Feasible;
  for (int round = 0; round < options_.propagation_rounds && outcome == Outcome::Feasible; ++round) {
    if (row_queue_.empty() && sos_queue_.empty() && conflict_queue_.empty()) break;
    // SOS sets first: their fixings are exact and cheap; then the rows, then the conflicts.
    if (!drain(sos_work_, sos_queue_, sos_dirty_,
               [&](int s) { return propagateSos(s, lo, up, changed) == Outcome::Feasible; })) {
      outcome = Outcome::InfeasibleSos;
      break;
    }
    if (!drain(row_work_, row_queue_, row_dirty_, [&](int i) { return propagateRow(i, lo, up, changed); }) ||
        !drain(conflict_work_, conflict_queue_, conflict_dirty_,
               [&](int c) { return propagateConflict(c, lo, up, changed); }))
      outcome = Outcome::Infeasible;
  }
  clearQueues();
  return outcome;
}

int reducedCostTightening(const std::vector<double>& x, const std::vector<double>& d,
                          double z, double cutoff, const std::vector<char>& is_int,
                          double integrality_tol, double reduced_cost_tol,
                          std::vector<double>& lo, std::vector<double>& up,
                          std::vector<int>& changed) {
  if (!std::isfinite(cutoff)) return 0;
  const double slack = cutoff - z;
  if (slack < 0) return 0;
  int count = 0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (!is_int[j] || lo[j] == up[j]) continue;
    const double dj = d[j];
    if (dj > reduced_cost_tol && std::isfinite(lo[j]) && x[j] <= lo[j] + integrality_tol) {
      const double v = std::floor(lo[j] + slack / dj + integrality_tol);
      if (v < up[j]) {
        up[j] = std::max(v, lo[j]);
        changed.push_back(static_cast<int>(j));
        ++count;
      }
    } else if (dj < -reduced_cost_tol && std::isfinite(up[j]) && x[j] >= up[j] - integrality_tol) {
      const double v = std::ceil(up[j] - slack / (-dj) - integrality_tol);
      if (v > lo[j]) {
        lo[j] = std::min(v, up[j]);
        changed.push_back(static_cast<int>(j));
        ++count;
      }
    }
  }
  return count;
}

}  // namespace discern::milp
