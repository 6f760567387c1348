#include "core/error.hpp"

#include <cstdio>

namespace discern::core {
namespace {

std::string describe(const std::string& file, long line, long column, const std::string& field,
                     const std::string& message) {
  std::string s;
  if (!file.empty()) s += file + ":";
  if (line > 0) s += std::to_string(line) + ":";
  if (line > 0 && column > 0) s += std::to_string(column) + ":";
  if (!s.empty()) s += " ";
  if (!field.empty()) s += "field '" + field + "': ";
  return printableText(s + message);
}

/// Length of the well-formed UTF-8 sequence of a printable character starting at text[i], or 0
/// (RFC 3629, section 4: the second byte's range depends on the first, to exclude overlong
/// forms, surrogates and code points above U+10FFFF).
std::size_t printableSequence(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i);
  if (b >= 0x20 && b < 0x7F) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // range of the second byte
  if (b >= 0xC2 && b <= 0xDF) {
    n = 2;
    if (b == 0xC2) lo = 0xA0;  // U+0080..U+009F are the C1 controls
  } else if (b >= 0xE0 && b <= 0xEF) {
    n = 3;
    if (b == 0xE0) lo = 0xA0;
    if (b == 0xED) hi = 0x9F;
  } else if (b >= 0xF0 && b <= 0xF4) {
    n = 4;
    if (b == 0xF0) lo = 0x90;
    if (b == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

}  // namespace

std::string printableText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    if (const std::size_t n = printableSequence(text, i); n > 0) {
      out.append(text.substr(i, n));
      i += n;
      continue;
    }
    char hex[5];
    std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(text[i]));
    out += hex;
    ++i;
  }
  return out;
}

InputError::InputError(std::string file, long line, long column, std::string field,
                       const std::string& message)
    : std::runtime_error(describe(file, line, column, field, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      field_(std::move(field)),
      message_(message) {}

}  // namespace discern::core
