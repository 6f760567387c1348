#include "discrimination/horizon_milp.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/mps.hpp"
#include "core/stopwatch.hpp"
#include "discrimination/horizon_builder.hpp"
#include "discrimination/region_rows.hpp"
#include "milp/branch_and_bound.hpp"

namespace discern::discrimination {

const char* toString(Formulation f) {
  switch (f) {
    case Formulation::Sos1: return "sos1";
    case Formulation::BigM: return "bigm";
    case Formulation::Hull: return "hull";
    case Formulation::Auto: return "auto";
  }
  return "unknown";
}

Formulation parseFormulation(const std::string& text) {
  if (text == "sos1") return Formulation::Sos1;
  if (text == "bigm") return Formulation::BigM;
  if (text == "hull") return Formulation::Hull;
  if (text == "auto") return Formulation::Auto;
  throw core::InputError({}, 0, "formulation",
                         "unknown formulation '" + text + "' (sos1|bigm|hull|auto)");
}

const char* toString(Feasibility f) {
  switch (f) {
    case Feasibility::Feasible: return "feasible";
    case Feasibility::Infeasible: return "infeasible";
    case Feasibility::Unknown: return "unknown";
  }
  return "unknown";
}

HorizonBuilder::HorizonBuilder(const HorizonOptions& opt, SolveRecord& record, std::string name)
    : opt_(opt), record_(record) {
  model_.setName(std::move(name));
}

Box HorizonBuilder::columnBox(const std::vector<int>& cols) const {
  Box box{Vector(cols.size()), Vector(cols.size())};
  for (std::size_t k = 0; k < cols.size(); ++k) {
    box.lo[k] = model_.colLower()[cols[k]];
    box.hi[k] = model_.colUpper()[cols[k]];
  }
  return box;
}

namespace {

/// The name `<letter><k>_<t>` of row k at step t, built by appending: the same text as
/// "y" + std::to_string(k) + ..., without the temporaries on which GCC 12 reports a false
/// -Wrestrict.
std::string indexedName(char letter, int k, int t) {
  std::string name(1, letter);
  name += std::to_string(k);
  name += '_';
  name += std::to_string(t);
  return name;
}

/// A row of a region kept for the MILP: its index in the RowSet and big-M = max(row) - rhs.
struct KeptRow {
  int row;
  double big_m;
};

void addSparseRow(core::Model& model, const std::string& name, double lower, double upper,
                  const Eigen::Ref<const Vector>& a, const std::vector<int>& cols,
                  int extra_col = -1, double extra_value = 0.0) {
  std::vector<int> idx;
  std::vector<double> val;
  for (long k = 0; k < a.size(); ++k)
    if (a[k] != 0.0) {
      idx.push_back(cols[k]);
      val.push_back(a[k]);
    }
  if (extra_col >= 0) {
    idx.push_back(extra_col);
    val.push_back(extra_value);
  }
  model.addRow(name, lower, upper, idx, val);
}

/// The row indices of the kept rows of each set.
std::vector<std::vector<int>> kept_rows(const std::vector<std::vector<KeptRow>>& kept) {
  std::vector<std::vector<int>> rows(kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (const KeptRow& k : kept[i]) rows[i].push_back(k.row);
  return rows;
}
}  // namespace

// One mode selection (22c)/(22a)/(22b) or (22d)/(22e) at one step. Rows that hold on the whole
// box are dropped (M <= 0). One possible mode: plain rows. A possible mode with no row left:
// it can always be chosen, so the step imposes nothing. Otherwise binaries with sum 1 (22i) and
// per mode SOS-1 slacks (22h) or big-M rows.
void HorizonBuilder::addModeBlock(const std::vector<const RowSet*>& sets,
                                  const std::vector<std::vector<int>>& zcols,
                                  const std::string& prefix, int total_modes) {
  if (sets.empty()) {  // no mode possible (only without propagation): 0 >= 1
    model_.addRow(prefix + "_none", 1.0, core::kInf);
    return;
  }
  std::vector<std::vector<KeptRow>> kept(sets.size());
  bool vacuous = false;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const Box box = columnBox(zcols[i]);
    for (int r = 0; r < sets[i]->A.rows(); ++r) {
      const double rhs = sets[i]->b[r];
      const double m = maxActivity(sets[i]->A.row(r).transpose(), box) - rhs;
      if (m > opt_.redundancy_tol * (1.0 + std::abs(rhs))) kept[i].push_back({r, m});
    }
    if (kept[i].empty()) vacuous = true;
  }
  const int used = (vacuous || sets.size() == 1) ? 0 : static_cast<int>(sets.size());
  record_.binaries_fixed += total_modes - used;
  if (vacuous) return;
  const double inf = core::kInf;
  if (sets.size() == 1) {
    for (const KeptRow& k : kept[0])
      addSparseRow(model_, prefix + "_r" + std::to_string(k.row), -inf, sets[0]->b[k.row],
                   sets[0]->A.row(k.row).transpose(), zcols[0]);
    return;
  }
  if (opt_.formulation == Formulation::Hull) {
    addHullBlock(sets, zcols, kept_rows(kept), prefix);
    return;
  }
  std::vector<int> binaries;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const std::string mode = prefix + "_m" + std::to_string(i);
    const int a = model_.addColumn(mode + "_a", 0.0, 1.0, 0.0, core::VarType::Integer);
    binaries.push_back(a);
    if (opt_.formulation == Formulation::BigM || opt_.formulation == Formulation::Auto) {
      // row <= rhs + M (1 - a)  <=>  row + M a <= rhs + M
      for (const KeptRow& k : kept[i])
        addSparseRow(model_, mode + "_r" + std::to_string(k.row), -inf, sets[i]->b[k.row] + k.big_m,
                     sets[i]->A.row(k.row).transpose(), zcols[i], a, k.big_m);
    } else {
      // row - s <= rhs, s >= 0, SOS-1 {a, s}; s never needs to exceed the largest M.
      double s_max = 0.0;
      for (const KeptRow& k : kept[i]) s_max = std::max(s_max, k.big_m);
      const int s = model_.addColumn(mode + "_s", 0.0, s_max, 0.0);
      for (const KeptRow& k : kept[i])
        addSparseRow(model_, mode + "_r" + std::to_string(k.row), -inf, sets[i]->b[k.row],
                     sets[i]->A.row(k.row).transpose(), zcols[i], s, -1.0);
      model_.addSos(core::SosType::One, mode + "_sos", {a, s}, {1.0, 2.0});
    }
  }
  const std::vector<double> ones(binaries.size(), 1.0);
  model_.addRow(prefix + "_one", 1.0, 1.0, binaries, ones);
}


// Hull (Balas 1979, disjunctive programming): z = sum_i u_i, a_i lo_i <= u_i <= a_i hi_i with
// [lo_i, hi_i] the box tightened by region i's rows, A_i u_i <= b_i a_i, sum_i a_i = 1. Its LP
// relaxation at one step is the convex hull of the union of the regions' sets (within the box).
void HorizonBuilder::addHullBlock(const std::vector<const RowSet*>& sets,
                                  const std::vector<std::vector<int>>& zcols,
                                  const std::vector<std::vector<int>>& kept,
                                  const std::string& prefix) {
  const double inf = core::kInf;
  const std::size_t d = zcols[0].size();
  std::vector<int> binaries;
  std::vector<std::vector<int>> copies;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const std::string mode = prefix + "_m" + std::to_string(i);
    Box box = columnBox(zcols[i]);
    tightenByRows(*sets[i], box, opt_.tightening.fbbt_rounds, opt_.tightening.feasibility_tol);
    const int a = model_.addColumn(mode + "_a", 0.0, 1.0, 0.0, core::VarType::Integer);
    binaries.push_back(a);
    std::vector<int> u(d);
    for (std::size_t k = 0; k < d; ++k) {
      const double lo = std::min(0.0, box.lo[k]), hi = std::max(0.0, box.hi[k]);
      u[k] = model_.addColumn(mode + "_u" + std::to_string(k), lo, hi, 0.0);
      // a lo <= u <= a hi
      model_.addRow(mode + "_ul" + std::to_string(k), 0.0, inf, {u[k], a}, {1.0, -box.lo[k]});
      model_.addRow(mode + "_uh" + std::to_string(k), -inf, 0.0, {u[k], a}, {1.0, -box.hi[k]});
    }
    for (int r : kept[i])
      addSparseRow(model_, mode + "_r" + std::to_string(r), -inf, 0.0,
                   sets[i]->A.row(r).transpose(), u, a, -sets[i]->b[r]);
    copies.push_back(std::move(u));
  }
  for (std::size_t k = 0; k < d; ++k) {
    std::vector<int> idx{zcols[0][k]};
    std::vector<double> val{-1.0};
    for (const std::vector<int>& u : copies) {
      idx.push_back(u[k]);
      val.push_back(1.0);
    }
    model_.addRow(prefix + "_z" + std::to_string(k), 0.0, 0.0, idx, val);
  }
  const std::vector<double> ones(binaries.size(), 1.0);
  model_.addRow(prefix + "_one", 1.0, 1.0, binaries, ones);
}

StateColumns HorizonBuilder::addCopy(const InclusionModel& m, const HorizonBoxes& boxes,
                                     const std::string& prefix) {
  const int n = m.stateDim();
  const int T = static_cast<int>(boxes.x.size());
  const ModelRows rows = regionRows(m);
  StateColumns x(T, std::vector<int>(n));
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < n; ++k)
      x[t][k] = model_.addColumn(prefix + "x" + std::to_string(k) + "_" + std::to_string(t),
                                 boxes.x[t].lo[k], boxes.x[t].hi[k], 0.0);
  for (int t = 0; t < T; ++t) {
    std::string step = "_";
    step += std::to_string(t);
    std::vector<const RowSet*> sets;
    std::vector<std::vector<int>> zcols;
    std::vector<int> z = x[t];
    if (t + 1 < T) z.insert(z.end(), x[t + 1].begin(), x[t + 1].end());
    for (std::size_t i = 0; i < m.regions.size(); ++i) {
      if (!boxes.region_possible[t][i]) continue;
      sets.push_back(t + 1 < T ? &rows.transition[i] : &rows.last[i]);
      zcols.push_back(z);
    }
    addModeBlock(sets, zcols, prefix + "R" + step, static_cast<int>(m.regions.size()));
    if (m.constraint_regions.empty()) continue;
    sets.clear();
    zcols.clear();
    for (std::size_t j = 0; j < m.constraint_regions.size(); ++j) {
      if (!boxes.constraint_possible[t][j]) continue;
      sets.push_back(&rows.constraint[j]);
      zcols.push_back(x[t]);
    }
    addModeBlock(sets, zcols, prefix + "K" + step, static_cast<int>(m.constraint_regions.size()));
  }
  return x;
}

void HorizonBuilder::addMeasuredOutputs(const InclusionModel& m, const StateColumns& x,
                                        const Matrix& y) {
  for (int t = 0; t < static_cast<int>(x.size()); ++t)
    for (int k = 0; k < m.outputDim(); ++k) {
      if (std::isnan(y(t, k))) continue;
      addSparseRow(model_, indexedName('y', k, t), y(t, k) - m.V.hi[k],
                   y(t, k) - m.V.lo[k], m.C.row(k).transpose(), x[t]);
    }
}

void HorizonBuilder::addCoupling(const InclusionModel& a, const StateColumns& xa,
                                 const InclusionModel& b, const StateColumns& xb) {
  Vector row(a.stateDim() + b.stateDim());
  for (int t = 0; t < static_cast<int>(xa.size()); ++t) {
    std::vector<int> z = xa[t];
    z.insert(z.end(), xb[t].begin(), xb[t].end());
    for (int k = 0; k < a.outputDim(); ++k) {
      row << a.C.row(k).transpose(), -b.C.row(k).transpose();
      addSparseRow(model_, indexedName('y', k, t),
                   b.V.lo[k] - a.V.hi[k], b.V.hi[k] - a.V.lo[k], row, z);
    }
  }
}

core::Model HorizonBuilder::finish() {
  record_.rows = model_.numRows();
  record_.cols = model_.numColumns();
  record_.binaries = model_.numIntegers();
  record_.sos_sets = static_cast<int>(model_.sosSets().size());
  return std::move(model_);
}

core::Model infeasiblePlaceholder(const std::string& name) {
  core::Model m;
  m.setName(name);
  m.addRow("propagation_proved_empty", 1.0, core::kInf);  // 0 >= 1
  return m;
}

void markPropagationInfeasible(SolveRecord& record) {
  record.by_propagation = true;
  record.answer = Feasibility::Infeasible;
  record.status = core::Status::Infeasible;
}

milp::Options horizonSolveOptions(const HorizonOptions& opt) {
  milp::Options mo;
  mo.feasibility_mode = true;
  mo.time_limit = opt.time_limit;
  mo.node_limit = opt.node_limit;
  return mo;
}

std::string exportMps(const core::Model& model, const std::string& dir, const std::string& file_stem) {
  std::filesystem::create_directories(dir);
  const std::string path = (std::filesystem::path(dir) / (file_stem + ".mps")).string();
  core::writeMps(model, path);
  return path;
}

void solveHorizon(const core::Model& model, const HorizonOptions& opt, const std::string& file_stem,
                  SolveRecord& record) {
  if (!opt.export_mps_dir.empty()) record.mps_file = exportMps(model, opt.export_mps_dir, file_stem);
  const milp::Options mo = horizonSolveOptions(opt);
  const core::Stopwatch watch;
  const milp::Result r = milp::solve(model, mo);
  record.solve_seconds = watch.seconds();
  record.status = r.status;
  record.nodes = r.nodes;
  if (r.status == core::Status::Infeasible) record.answer = Feasibility::Infeasible;
  else if ((r.status == core::Status::Feasible || r.status == core::Status::Optimal) &&
           r.has_solution)
    record.answer = Feasibility::Feasible;
  else record.answer = Feasibility::Unknown;
}

SolveRecord buildAndSolve(const BuildFn& build, const HorizonOptions& opt, const std::string& stem) {
  auto attempt = [&](const HorizonOptions& o) {
    SolveRecord rec;
    rec.formulation = o.formulation;
    const core::Model model = build(o, rec);
    const std::string file = stem + "_" + toString(o.formulation);
    if (!rec.by_propagation) {
      solveHorizon(model, o, file, rec);
    } else if (!o.export_mps_dir.empty()) {
      // Propagation proved it: export the MILP before propagation (same rows, the domain boxes).
      HorizonOptions raw = o;
      raw.tightening.enabled = false;
      SolveRecord scratch;
      rec.mps_file = exportMps(build(raw, scratch), o.export_mps_dir, file);
    }
    return rec;
  };
  if (opt.formulation != Formulation::Auto) return attempt(opt);
  HorizonOptions first = opt;
  first.formulation = Formulation::BigM;
  first.node_limit = std::min(opt.node_limit, opt.auto_bigm_node_limit);
  const SolveRecord a = attempt(first);
  const double left = opt.time_limit - a.build_seconds - a.solve_seconds;
  if (a.answer != Feasibility::Unknown || a.status == core::Status::TimeLimit || left <= 0.0)
    return a;
  HorizonOptions second = opt;
  second.formulation = Formulation::Hull;
  second.time_limit = left;
  SolveRecord b = attempt(second);
  b.nodes += a.nodes;
  b.build_seconds += a.build_seconds;
  b.solve_seconds += a.solve_seconds;
  return b;
}

}  // namespace discern::discrimination
