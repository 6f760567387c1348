#pragma once
/// \file error.hpp
/// Errors raised on bad input: they name the file, the line and the field.
#include <stdexcept>
#include <string>

namespace discern::core {

/// Bad input data (a malformed file, NaN, inconsistent bounds, an unknown name).
/// what() reads "FILE:LINE: field FIELD: MESSAGE" with the parts that are known.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, long line, std::string field, const std::string& message);
  explicit InputError(const std::string& message) : InputError({}, 0, {}, message) {}

  const std::string& file() const { return file_; }
  long line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  long line_;
  std::string field_;
};

}  // namespace discern::core
