#pragma once
/// \file horizon_builder.hpp
/// Builds the MILP of horizon_milp.hpp column by column (internal to discrimination/).
#include <functional>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "discrimination/bound_tightening.hpp"
#include "discrimination/horizon_milp.hpp"
#include "discrimination/interval_rows.hpp"

namespace discern::discrimination {

/// x columns of one model copy: [t][k].
using StateColumns = std::vector<std::vector<int>>;

class HorizonBuilder {
 public:
  HorizonBuilder(const HorizonOptions& opt, SolveRecord& record, std::string name);

  /// State columns (bounds = propagated boxes) and the mode blocks of every step.
  StateColumns addCopy(const InclusionModel& m, const HorizonBoxes& boxes, const std::string& prefix);
  /// (23h): y_t - v_up <= C x_t <= y_t - v_lo for every measured (non-NaN) output.
  void addMeasuredOutputs(const InclusionModel& m, const StateColumns& x, const Matrix& y);
  /// (22f) without y, v: v^b_lo - v^a_up <= C^a x^a_t - C^b x^b_t <= v^b_up - v^a_lo.
  void addCoupling(const InclusionModel& a, const StateColumns& xa, const InclusionModel& b,
                   const StateColumns& xb);
  /// The finished model (record's size fields filled in).
  core::Model finish();

 private:
  /// One mode selection at one step: `sets[i]` over columns `zcols[i]`, only the possible ones.
  void addModeBlock(const std::vector<const RowSet*>& sets,
                    const std::vector<std::vector<int>>& zcols, const std::string& prefix,
                    int total_modes);
  /// The hull variant of a mode block (`kept[i]`: rows of set i that are not redundant).
  void addHullBlock(const std::vector<const RowSet*>& sets,
                    const std::vector<std::vector<int>>& zcols,
                    const std::vector<std::vector<int>>& kept, const std::string& prefix);
  Box columnBox(const std::vector<int>& cols) const;

  const HorizonOptions& opt_;
  SolveRecord& record_;
  core::Model model_;
};

/// A model with one row 1 <= 0 (no columns): the placeholder when propagation proved emptiness.
core::Model infeasiblePlaceholder(const std::string& name);

/// Solves a built horizon MILP in feasibility mode and fills the record (answer, status, nodes,
/// solve time); writes it as `<export_mps_dir>/<file_stem>.mps` first when asked.
void solveHorizon(const core::Model& model, const HorizonOptions& opt, const std::string& file_stem,
                  SolveRecord& record);

/// Builds a horizon MILP for the given options (formulation), filling the record's sizes.
using BuildFn = std::function<core::Model(const HorizonOptions&, SolveRecord&)>;
/// Builds and solves with opt.formulation; Auto runs big-M with a node budget, then hull.
/// MPS files are named `<stem>_<formulation>.mps`. A horizon that propagation decides is
/// exported as the MILP built without propagation (the domain boxes, every region possible), so
/// that a solver outside discern can confirm the answer.
SolveRecord buildAndSolve(const BuildFn& build, const HorizonOptions& opt, const std::string& stem);

/// Writes `model` as `<dir>/<file_stem>.mps` (creating the folder); returns the path.
std::string exportMps(const core::Model& model, const std::string& dir, const std::string& file_stem);

/// Record of a propagation-proved emptiness.
void markPropagationInfeasible(SolveRecord& record);

}  // namespace discern::discrimination
