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

/// The whitespace-separated fields of each line of `path` that is neither blank nor a comment
/// (`#`), handed to `row`.
template <class Row>
void forEachRow(const std::string& path, Row&& row) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string token; fields >> token;) f.push_back(token);
    if (!f.empty()) row(f);
  }
}

}  // namespace

ReferenceOptima ReferenceOptima::read(const std::string& path) {
  ReferenceOptima optima;
  forEachRow(path, [&](const std::vector<std::string>& f) {
    const std::string none;
    optima.table_[lower(f[0])] = ReferenceOptimum{parseValue(f.size() > 1 ? f[1] : none),
                                                  parseValue(f.size() > 2 ? f[2] : none), std::nullopt};
  });
  return optima;
}

ReferenceOptima ReferenceOptima::readRelaxations(const std::string& path) {
  ReferenceOptima optima;
  forEachRow(path, [&](const std::vector<std::string>& f) {
    if (f.size() < 7) return;
    const std::string& value = f.back();
    const auto dot = value.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(value.size() - dot - 1);
    optima.table_[lower(f.front())] = ReferenceOptimum{parseValue(value), std::nullopt, std::pow(10.0, -decimals)};
  });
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
