#include "benchmarks/netlib/reference_optima.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace discern::bench {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::optional<double> parseValue(const std::string& token) {
  if (token.empty() || token == "NA" || token == "na") return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

ReferenceOptima ReferenceOptima::read(const std::string& path) {
  ReferenceOptima optima;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::string name, exact, clp;
    fields >> name >> exact >> clp;
    if (name.empty()) continue;
    optima.table_[lower(name)] = ReferenceOptimum{parseValue(exact), parseValue(clp), std::nullopt};
  }
  return optima;
}

ReferenceOptima ReferenceOptima::readRelaxations(const std::string& path) {
  ReferenceOptima optima;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string token; fields >> token;) f.push_back(token);
    if (f.size() < 7) continue;
    const std::string& value = f.back();
    const auto dot = value.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(value.size() - dot - 1);
    ReferenceOptimum ref{parseValue(value), std::nullopt, std::pow(10.0, -decimals)};
    optima.table_[lower(f.front())] = ref;
  }
  return optima;
}

std::optional<ReferenceOptimum> ReferenceOptima::find(const std::string& name) const {
  const auto it = table_.find(lower(name));
  if (it == table_.end()) return std::nullopt;
  return it->second;
}

std::optional<double> ReferenceOptima::referenceFor(const std::string& name,
                                                    double objective_constant) const {
  const auto ref = find(name);
  if (!ref) return std::nullopt;
  if (ref->exact) return *ref->exact + objective_constant;
  return ref->clp;
}

double relativeError(double value, double reference) {
  return std::abs(value - reference) / std::max(1.0, std::abs(reference));
}

}  // namespace discern::bench
