#include "core/error.hpp"

namespace discern::core {
namespace {
std::string describe(const std::string& file, long line, const std::string& field,
                     const std::string& message) {
  std::string s;
  if (!file.empty()) s += file + ":";
  if (line > 0) s += std::to_string(line) + ":";
  if (!s.empty()) s += " ";
  if (!field.empty()) s += "field '" + field + "': ";
  return s + message;
}
}  // namespace

InputError::InputError(std::string file, long line, std::string field, const std::string& message)
    : std::runtime_error(describe(file, line, field, message)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)) {}

}  // namespace discern::core
