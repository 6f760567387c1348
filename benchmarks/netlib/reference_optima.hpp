#pragma once
/// \file reference_optima.hpp
/// Reads OPTIMA.txt of the shared Netlib set: lines "name exact_optimum clp_value", '#' comments,
/// 'NA' for a value a source does not list.
///
/// The exact column ignores the objective constant (the RHS entry of the objective row; only
/// e226 has one), the CLP column includes it. referenceFor() therefore adds the model's constant
/// to the exact value, and falls back to the CLP value when the exact one is NA.
#include <map>
#include <optional>
#include <string>

namespace discern::bench {

struct ReferenceOptimum {
  std::optional<double> exact;  ///< without the objective constant
  std::optional<double> clp;    ///< with the objective constant
};

class ReferenceOptima {
 public:
  /// Reads the file; a missing file gives an empty table (every problem then has no reference).
  static ReferenceOptima read(const std::string& path);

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
