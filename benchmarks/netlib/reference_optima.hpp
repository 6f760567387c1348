#pragma once
/// \file reference_optima.hpp
/// Reads OPTIMA.txt of the shared Netlib set: lines "name exact_optimum clp_value", '#' comments,
/// 'NA' for a value a source does not list.
///
/// The exact column ignores the objective constant (the RHS entry of the objective row; only
/// e226 has one), the CLP column includes it. referenceFor() therefore adds the model's constant
/// to the exact value, and falls back to the CLP value when the exact one is NA.
///
/// readRelaxations() reads the LP relaxation values of the shared MIPLIB 3 set instead: lines
/// "name status optimum rows cols int lp_relaxation" (the last from miplib3.cat). The catalogue
/// gives each value to a number of decimals; a value matches it within one unit of its last
/// decimal (some are truncated, e.g. rgn 48.7999 for 48.8): that unit is its `tolerance`.
#include <map>
#include <optional>
#include <string>

namespace discern::bench {

struct ReferenceOptimum {
  std::optional<double> exact;  ///< without the objective constant
  std::optional<double> clp;    ///< with the objective constant
  /// Absolute precision of the value (relaxations); none: the relative tolerance of the caller.
  std::optional<double> tolerance;
};

class ReferenceOptima {
 public:
  /// Reads the file; a missing file gives an empty table (every problem then has no reference).
  static ReferenceOptima read(const std::string& path);
  /// The lp_relaxation column of a MIPLIB 3 OPTIMA.txt, with its precision (file comment).
  static ReferenceOptima readRelaxations(const std::string& path);

  bool empty() const { return table_.empty(); }
  std::optional<ReferenceOptimum> find(const std::string& name) const;

  /// The reference objective including the constant c0 of the model read from the file.
  std::optional<double> referenceFor(const std::string& name, double objective_constant) const;

 private:
  std::map<std::string, ReferenceOptimum> table_;  // keys in lower case
};

/// |value - reference| / max(1, |reference|).
double relativeError(double value, double reference);

}  // namespace discern::bench
