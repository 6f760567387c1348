#pragma once
/// \file witness_analysis.hpp
/// What sets the detection time T of a pair: the witness of the longest horizon that does not
/// distinguish the pair, and the constraints it meets with equality.
///
/// T is the smallest horizon whose MILP of Theorem 1 is infeasible, so horizon T - 1 has a common
/// behaviour: two state trajectories x^a_t, x^b_t (t = 0..T-2), the point the MILP returns
/// (checked against the MILP by the solver). At that witness every constraint family of (19),
/// (21), (22) is evaluated on the models themselves (not on the MILP's rows), per model and step,
/// with the first state region and constraint region whose rows hold there:
///   - domain:              S_i x_t <= beta_i of the state region, G_j x_t <= g_j of the
///                          constraint region (the regions' boxes, where the data was);
///   - dynamics:            the rows of (19), x_{t+1} between A_lo x_t + h_lo + w_lo and
///                          A_up x_t + h_up + w_up, of the states whose two bounds differ (an
///                          abstraction's band: f^x, f^y in the vehicle model);
///   - process noise:       the same rows of the states whose bounds coincide (exact up to W:
///                          the positions in the vehicle model);
///   - constraint function: B_j x_t <= b_j of (21), the band of f^c;
///   - measurement noise:   the coupling of the outputs (22f), v^b_lo - v^a_up <= C^a x^a_t -
///                          C^b x^b_t <= v^b_up - v^a_lo.
/// A row is tight when its slack is at most tolerance x max(1, |right-hand side|). "Set by" names
/// the families among dynamics, constraint function and domain with a tight row (in that order,
/// joined by " + "), or "noise" when only the noise bounds are tight. The witness is one point of
/// the common behaviours, so the families name constraints that bind there; a family that is
/// never tight does not hold the two models together at that point.
///
/// \code
///   const WitnessAnalysis w = explainDetection(a, b, pair.T, options.horizon);
///   if (w.found) std::printf("T = %d set by %s\n", pair.T, w.set_by.c_str());
///   writeText("witness.csv", witnessCsv(w, a, b));
/// \endcode
#include <array>
#include <string>
#include <vector>

#include "discrimination/horizon_milp.hpp"
#include "discrimination/inclusion_model.hpp"

namespace discern::discrimination {

enum class Family { Domain, Dynamics, ProcessNoise, ConstraintFunction, MeasurementNoise };
inline constexpr int kFamilies = 5;
const char* toString(Family f);

struct TightRow {
  int model = 0;     ///< 0: the pair's first model, 1: the second
  int t = 0;         ///< step
  Family family = Family::Domain;
  int index = -1;    ///< state (dynamics, box rows of the domain) or output (noise) it bounds; -1 otherwise
  bool upper = true; ///< the upper side of the bound
  double slack = 0.0;
};

struct WitnessAnalysis {
  bool found = false;  ///< horizon T - 1 >= 1 has a common behaviour and the MILP returned it
  int horizon = 0;     ///< T - 1
  std::array<Matrix, 2> x;                      ///< horizon x n states of each model
  std::array<std::vector<int>, 2> region;       ///< state region per step (-1: none holds)
  std::array<std::vector<int>, 2> constraint;   ///< constraint region per step (-1: none / no (21))
  std::vector<TightRow> tight;
  std::array<int, kFamilies> count{};           ///< tight rows per family
  std::string set_by;
  SolveRecord record;                           ///< the solve of horizon T - 1
};

/// Solves horizon T - 1 of Theorem 1 for (a, b) (formulation Auto builds big-M) and analyses
/// its witness. found = false when T <= 1 or no point was returned (a limit).
WitnessAnalysis explainDetection(const InclusionModel& a, const InclusionModel& b, int T,
                                 const HorizonOptions& options, double tolerance = 1e-6);

/// The analysis of given state trajectories (horizon x n each) of the pair.
WitnessAnalysis analyzeWitness(const InclusionModel& a, const InclusionModel& b, const Matrix& xa,
                               const Matrix& xb, double tolerance = 1e-6);

/// The witness as CSV: per step and model, the states, the regions and the tight families.
std::string witnessCsv(const WitnessAnalysis& w, const InclusionModel& a, const InclusionModel& b);

}  // namespace discern::discrimination
