#pragma once
/// \file reference_optima.hpp
/// The reference optima of the shared test sets, read from their OPTIMA.txt (tests and
/// benchmarks). Each table has one line per instance, the name first, then fields separated by
/// blanks; '#' starts a comment line. The sets differ in the fields after the name:
///
///   netlib/OPTIMA.txt    name  exact_optimum  clp_value         ("NA": not listed)
///   miplib3/OPTIMA.txt   name  status  optimum  rows  cols  int  lp
///   sos/OPTIMA.txt       name  sense  optimum  type  notes...
///
/// (MIPLIB 3 status "opt": proven optimal; "best": the best known value.)
///
/// Netlib's exact optimum ignores the objective constant c0 (the RHS entry of the objective row;
/// only e226 has one) while the CLP value includes it, so a Netlib reference is taken with the
/// constant of the model read from the file: `optimum.of(model.objectiveConstant())`.
///
/// \code
///   const test::OptimaTable optima = test::readMiplibOptima(dir + "/OPTIMA.txt");
///   const test::ReferenceOptimum& ref = optima.at("p0033");
///   if (ref.proven) CHECK(test::relativeError(result.objective, ref.value) <= 1e-6);
/// \endcode
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace discern::test {

inline constexpr double kNoOptimum = std::numeric_limits<double>::quiet_NaN();

struct ReferenceOptimum {
  double value = kNoOptimum;       ///< NaN: the table lists none
  bool proven = true;              ///< false for a best known value (MIPLIB 3 status "best")
  bool includes_constant = true;   ///< false for Netlib's exact value, which leaves out c0

  /// The optimum of the model whose objective constant is `objective_constant`.
  double of(double objective_constant) const {
    return includes_constant ? value : value + objective_constant;
  }
};

using OptimaTable = std::map<std::string, ReferenceOptimum>;

/// A field as a number; NaN for "NA" or anything that is not a whole finite number.
inline double parseOptimum(const std::string& field) {
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (field.empty() || *end != '\0' || !std::isfinite(v)) return kNoOptimum;
  return v;
}

/// name -> the fields after the name, one entry per line that is neither blank nor a comment.
/// Throws std::runtime_error naming the file if it cannot be read.
inline std::map<std::string, std::vector<std::string>> readOptimaFields(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::map<std::string, std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string name;
    if (!(fields >> name) || name[0] == '#') continue;
    std::vector<std::string>& row = rows[name];
    for (std::string f; fields >> f;) row.push_back(f);
  }
  return rows;
}

/// Netlib: the exact optimum (without c0), or the CLP value (with c0) where the exact one is NA.
inline OptimaTable readNetlibOptima(const std::string& path) {
  OptimaTable table;
  for (const auto& [name, f] : readOptimaFields(path)) {
    const double exact = f.size() > 0 ? parseOptimum(f[0]) : kNoOptimum;
    const double clp = f.size() > 1 ? parseOptimum(f[1]) : kNoOptimum;
    table[name] = std::isnan(exact) ? ReferenceOptimum{clp, true, true}
                                    : ReferenceOptimum{exact, true, false};
  }
  return table;
}

/// MIPLIB 3: the optimum (third field) and whether the status (second field) says proven.
inline OptimaTable readMiplibOptima(const std::string& path) {
  OptimaTable table;
  for (const auto& [name, f] : readOptimaFields(path))
    table[name] = ReferenceOptimum{f.size() > 1 ? parseOptimum(f[1]) : kNoOptimum,
                                   !f.empty() && f[0] == "opt", true};
  return table;
}

/// The SOS set: the optimum is the field after the sense; every value is proven.
inline OptimaTable readSosOptima(const std::string& path) {
  OptimaTable table;
  for (const auto& [name, f] : readOptimaFields(path))
    table[name] = ReferenceOptimum{f.size() > 1 ? parseOptimum(f[1]) : kNoOptimum, true, true};
  return table;
}

/// |value - reference| / max(1, |reference|), the error the benchmarks and tests bound.
inline double relativeError(double value, double reference) {
  return std::abs(value - reference) / std::max(1.0, std::abs(reference));
}

}  // namespace discern::test
