#pragma once
/// \file error.hpp
/// Errors raised on bad input: they name the file, the line (and column) and the field.
///
/// \code
///   throw discern::core::InputError("model.lp", 12, 7, "objective", "bad number '3.0.1'");
///   // what(): "model.lp:12:7: field 'objective': bad number '3.0.1'"
/// \endcode
/// Input text quoted in a message may hold any bytes: what() shows every byte that is not part
/// of printable UTF-8 (control characters, DEL, C1 controls, invalid or overlong sequences,
/// surrogates) as \xHH (printableText), so binary garbage never reaches a terminal or a JSON
/// report raw. file(), field() and message() keep the text as given.
#include <stdexcept>
#include <string>
#include <string_view>

namespace discern::core {

/// Bad input data (a malformed file, NaN, inconsistent bounds, an unknown name).
/// what() reads "FILE:LINE:COLUMN: field 'FIELD': MESSAGE" with the parts that are known
/// (a line or column of 0 is left out).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, long line, std::string field, const std::string& message)
      : InputError(std::move(file), line, 0, std::move(field), message) {}
  InputError(std::string file, long line, long column, std::string field,
             const std::string& message);
  explicit InputError(const std::string& message) : InputError({}, 0, {}, message) {}

  const std::string& file() const { return file_; }
  long line() const { return line_; }
  /// 1-based byte position in the line; 0 when not known.
  long column() const { return column_; }
  const std::string& field() const { return field_; }
  /// The message alone, without file, line and field.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  long line_;
  long column_;
  std::string field_;
  std::string message_;
};

/// `text` with every byte outside printable UTF-8 written as \xHH: C0 controls and DEL, the
/// C1 controls U+0080..U+009F, and each byte of an invalid, truncated or overlong sequence, of
/// a surrogate (U+D800..U+DFFF) or of a code point above U+10FFFF (RFC 3629, section 4).
std::string printableText(std::string_view text);

}  // namespace discern::core
