#include "abstraction/norm.hpp"

#include "core/error.hpp"

namespace discern::abstraction {

std::string_view toString(Norm norm) {
  switch (norm) {
    case Norm::One: return "1";
    case Norm::Two: return "2";
    case Norm::Inf: return "inf";
  }
  return "?";
}

Norm parseNorm(std::string_view text) {
  if (text == "1" || text == "one") return Norm::One;
  if (text == "2" || text == "two") return Norm::Two;
  if (text == "inf" || text == "infinity" || text == "Inf") return Norm::Inf;
  throw core::InputError({}, 0, "norm", "unknown norm '" + std::string(text) + "' (use 1, 2 or inf)");
}

}  // namespace discern::abstraction
