#pragma once
/// \file json_number.hpp
/// Numbers in the JSON files of discern (abstraction_json.hpp, inclusion_model_json.hpp). JSON
/// has no infinity or NaN, so those travel as the strings "inf", "-inf" and "nan"; every finite
/// double is written with round-trip precision (nlohmann::json's default).
///
/// \code
///   j["L"] = jsonNumber(L);                          // 3.5, or "inf"
///   const std::optional<double> v = numberFromJson(j["L"]);   // nullopt: not a number
/// \endcode
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace discern::apps {

inline nlohmann::json jsonNumber(double x) {
  if (std::isfinite(x)) return x;
  if (std::isnan(x)) return "nan";
  return x > 0 ? "inf" : "-inf";
}

/// A JSON number, or one of the strings "inf", "-inf", "nan"; nullopt for anything else.
inline std::optional<double> numberFromJson(const nlohmann::json& v) {
  if (v.is_number()) return v.get<double>();
  if (!v.is_string()) return std::nullopt;
  const std::string& s = v.get_ref<const std::string&>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  return std::nullopt;
}

}  // namespace discern::apps
