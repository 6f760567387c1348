/// \file lp_format_reader.cpp
/// CPLEX LP format reader (see lp_format_reader.hpp for the format). The text is read line by
/// line; a line holding only a section keyword switches the section, every other line is cut
/// into tokens that are appended to the current section. A section's tokens are interpreted when
/// the next section starts. Tokens keep their line and column, so that every error points at
/// the place in the file.
#include "core/lp_format_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/line_reader.hpp"

namespace discern::core {
namespace {

enum class Section { None, Objective, Constraints, Bounds, Integers, Binaries, Sos, End };

/// Where a token stands: line and column (1-based; a column of 0 means "at the end").
struct Where {
  long line = 0;
  long column = 0;
};

struct Token {
  enum Kind { Name, Number, Less, Greater, Equal, Colon, DoubleColon, Plus, Minus } kind;
  std::string text;
  double value = 0.0;
  Where where;
};

/// The longest name the format allows (CPLEX LP format, "Variable names in LP file format").
constexpr std::size_t kMaxNameLength = 255;
/// The characters of a name besides the letters and digits (same reference; '[' ']' '^' '*'
/// belong to quadratic terms, ':' '<' '>' '=' '+' '-' and blanks end a name).
constexpr std::string_view kNameSymbols = "!\"#$%&()/,.;?@_`'{}|~";

bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
bool isNameChar(char c) {
  return isLetter(c) || isDigit(c) || (c != '\0' && kNameSymbols.find(c) != std::string_view::npos);
}
/// Characters that end a name: blanks, the comparisons, ':' and the signs.
bool endsName(char c) {
  return isBlank(c) || c == ':' || c == '<' || c == '>' || c == '=' || c == '+' || c == '-';
}
/// Characters of the quadratic syntax "[ x ^ 2 + 2 x * y ] / 2".
bool isQuadratic(char c) { return c == '[' || c == ']' || c == '^' || c == '*'; }

/// The word of `s` starting at `i`: up to a blank, a comparison, ':' or a sign.
std::string_view wordAt(std::string_view s, std::size_t i) {
  std::size_t end = i;
  while (end < s.size() && !endsName(s[end])) ++end;
  return s.substr(i, std::max<std::size_t>(end - i, 1));
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// The section a keyword line opens, if the (trimmed, lower-case, blank-collapsed) line is one.
std::optional<Section> sectionKeyword(const std::string& key, ObjectiveSense& sense) {
  for (const char* k : {"maximize", "maximise", "maximum", "max"}) {
    if (key == k) {
      sense = ObjectiveSense::Maximize;
      return Section::Objective;
    }
  }
  for (const char* k : {"minimize", "minimise", "minimum", "min"}) {
    if (key == k) {
      sense = ObjectiveSense::Minimize;
      return Section::Objective;
    }
  }
  for (const char* k : {"subject to", "such that", "st", "s.t.", "st."})
    if (key == k) return Section::Constraints;
  if (key == "bounds" || key == "bound") return Section::Bounds;
  for (const char* k : {"general", "generals", "gen", "integer", "integers"})
    if (key == k) return Section::Integers;
  for (const char* k : {"binary", "binaries", "bin"})
    if (key == k) return Section::Binaries;
  if (key == "sos") return Section::Sos;
  if (key == "end") return Section::End;
  return std::nullopt;
}

/// Why a keyword line opens a section this reader does not support, if it does: semi-continuous
/// variables (CPLEX, Gurobi), lazy constraints and user cuts (CPLEX), general constraints and
/// piecewise-linear objectives (Gurobi).
std::optional<std::string> unsupportedSection(const std::string& key) {
  if (key.rfind("semi", 0) == 0) return "semi-continuous variables are not supported";
  if (key == "lazy constraints" || key == "user cuts" || key == "general constraints" ||
      key == "pwlobj")
    return "'" + key + "' sections are not supported";
  return std::nullopt;
}

class LpParser {
 public:
  explicit LpParser(LineReader& in) : in_(in) {}
  Model parse();

 private:
  [[noreturn]] void fail(Where at, const std::string& field, const std::string& message) const {
    throw InputError(in_.sourceName(), at.line, at.column, field, message);
  }
  void tokenize(std::string_view line);
  std::size_t readNumberToken(std::string_view s, std::size_t i, long line);
  std::size_t readNameToken(std::string_view s, std::size_t i, long line);
  [[noreturn]] void failCharacter(std::string_view s, std::size_t start, std::size_t bad,
                                  long line) const;
  void checkNameBeforeColon(long line) const;
  std::string sectionField() const;
  void finishSection();

  // Token access within the current section.
  bool atEnd() const { return pos_ >= tokens_.size(); }
  bool is(std::size_t k, Token::Kind kind) const {
    return pos_ + k < tokens_.size() && tokens_[pos_ + k].kind == kind;
  }
  bool isComparison() const {
    return is(0, Token::Less) || is(0, Token::Greater) || is(0, Token::Equal);
  }
  const Token& take(Token::Kind kind, const std::string& field, const char* what);
  Where here() const { return atEnd() ? Where{in_.lineNumber(), 0} : tokens_[pos_].where; }

  int column(const std::string& name);
  /// Reads "[sign] number" (the sign tokens are separate).
  double signedNumber(const std::string& field);
  /// Reads a linear expression up to a comparison, the start of a named row, or the end.
  void expression(const std::string& field, std::vector<int>& cols, std::vector<double>& vals,
                  double& constant);
  /// Reads "<=", ">=" or "=" (in any spelling); returns '<', '>' or '='.
  char comparison(const std::string& field);

  void readObjective();
  void readConstraints();
  void readBounds();
  void readIntegers(bool binary);
  void readSos();

  /// Indicators are added after all sections: their binary is declared in Binaries later.
  struct PendingIndicator {
    std::string name;
    std::string binary;
    int active_value = 1;
    Where where;
    double lower = -kInf, upper = kInf;
    std::vector<int> cols;
    std::vector<double> vals;
  };
  void addIndicators();

  LineReader& in_;
  Model model_;
  std::vector<PendingIndicator> indicators_;
  ObjectiveSense sense_ = ObjectiveSense::Minimize;
  Section section_ = Section::None;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

Model LpParser::parse() {
  std::string line;
  while (section_ != Section::End && in_.next(line)) {
    std::string_view text = line;
    if (auto cut = text.find('\\'); cut != std::string_view::npos) text = text.substr(0, cut);
    // Collapse blanks to test for a keyword line ("Subject   To").
    std::string key;
    for (char c : lower(text)) {
      const bool blank = c == ' ' || c == '\t';
      if (blank && (key.empty() || key.back() == ' ')) continue;
      key += blank ? ' ' : c;
    }
    if (!key.empty() && key.back() == ' ') key.pop_back();
    if (key.empty()) continue;
    ObjectiveSense sense = sense_;
    if (auto s = sectionKeyword(key, sense)) {
      try {
        finishSection();
      } catch (const InputError& e) {
        if (!e.file().empty()) throw;
        fail({in_.lineNumber(), 0}, e.field(), e.message());  // raised by Model: say where
      }
      section_ = *s;
      sense_ = sense;
      continue;
    }
    if (auto why = unsupportedSection(key)) fail({in_.lineNumber(), 0}, "section", *why);
    if (section_ == Section::None)
      fail({in_.lineNumber(), 0}, "section",
           "text before the objective section (Minimize/Maximize)");
    tokenize(text);
  }
  if (section_ != Section::End) fail({in_.lineNumber(), 0}, "End", "file ends before End");
  addIndicators();
  model_.setSense(sense_);
  return std::move(model_);
}

// Each indicator "name: z = v -> a x op rhs": z must be a binary column by now; repeated
// columns in the row are summed.
void LpParser::addIndicators() {
  for (PendingIndicator& p : indicators_) {
    const std::string field = "indicator '" + p.name + "'";
    const auto z = model_.findColumn(p.binary);
    if (!z) fail(p.where, field, "unknown indicator column '" + p.binary + "'");
    std::vector<int> cols;
    std::vector<double> vals;
    for (std::size_t k = 0; k < p.cols.size(); ++k) {
      auto it = std::find(cols.begin(), cols.end(), p.cols[k]);
      if (it == cols.end()) {
        cols.push_back(p.cols[k]);
        vals.push_back(p.vals[k]);
      } else {
        vals[it - cols.begin()] += p.vals[k];
      }
    }
    try {
      model_.addIndicator(p.name, *z, p.active_value, p.lower, p.upper, cols, vals);
    } catch (const InputError& e) {
      fail(p.where, field, e.what());
    }
  }
}

// ---- tokens -------------------------------------------------------------------------------

// Tokens: numbers (start with a digit, or '.' and a digit), names (a letter or one of
// kNameSymbols other than '.', then letters, digits and kNameSymbols), the comparisons <, <=,
// =<, >, >=, =>, =, and ':', '::', '+', '-'. "inf"/"infinity" are numbers. A number may be
// followed by a name without a blank ("2x" is 2 x). Anything else is an error: the quadratic
// syntax ([ ] ^ *) and characters no name may hold.
void LpParser::tokenize(std::string_view s) {
  const long line = in_.lineNumber();
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    const Where at{line, static_cast<long>(i) + 1};
    if (isBlank(c)) {
      ++i;
    } else if (c == '<' || c == '>' || c == '=') {
      const bool two = i + 1 < s.size() &&
                       (s[i + 1] == '=' || (c == '=' && (s[i + 1] == '<' || s[i + 1] == '>')));
      const char op = (c == '=' && two) ? s[i + 1] : c;
      tokens_.push_back({op == '<'   ? Token::Less
                         : op == '>' ? Token::Greater
                                     : Token::Equal,
                         std::string(1, op), 0, at});
      i += two ? 2 : 1;
    } else if (c == ':') {
      const bool two = i + 1 < s.size() && s[i + 1] == ':';
      checkNameBeforeColon(line);
      tokens_.push_back({two ? Token::DoubleColon : Token::Colon, two ? "::" : ":", 0, at});
      i += two ? 2 : 1;
    } else if (c == '+' || c == '-') {
      tokens_.push_back({c == '+' ? Token::Plus : Token::Minus, std::string(1, c), 0, at});
      ++i;
    } else if (isDigit(c) || (c == '.' && i + 1 < s.size() && isDigit(s[i + 1]))) {
      i = readNumberToken(s, i, line);
    } else if (isQuadratic(c)) {
      const std::string what = section_ == Section::Objective     ? "quadratic objectives"
                               : section_ == Section::Constraints ? "quadratic constraints"
                                                                  : "quadratic terms";
      fail(at, sectionField(), what + " are not supported (found '" + std::string(1, c) + "')");
    } else {
      i = readNameToken(s, i, line);
    }
  }
}

// std::from_chars reads the number; the whole word must be that number ("3.0.1" and "1.5.x"
// are errors, "2x" is the number 2 and the name x), and a value out of the range of double
// ("1e400") is an error, never infinity or a shorter number.
std::size_t LpParser::readNumberToken(std::string_view s, std::size_t i, long line) {
  const Where at{line, static_cast<long>(i) + 1};
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data() + i, s.data() + s.size(), v);
  const std::size_t end = ptr - s.data();
  const std::string word(wordAt(s, i));
  if (ec == std::errc::result_out_of_range)
    fail(at, sectionField(), "bad number '" + word + "' (out of the range of double)");
  if (ec != std::errc() || (end < s.size() && (isDigit(s[end]) || s[end] == '.')))
    fail(at, sectionField(), "bad number '" + word + "'");
  tokens_.push_back({Token::Number, std::string(s.substr(i, end - i)), v, at});
  return end;
}

std::size_t LpParser::readNameToken(std::string_view s, std::size_t i, long line) {
  std::size_t end = i;
  while (end < s.size() && isNameChar(s[end])) ++end;
  if (end == i || (end < s.size() && !endsName(s[end]) && !isQuadratic(s[end])))
    failCharacter(s, i, end, line);
  const std::string_view name = s.substr(i, end - i);
  const Where at{line, static_cast<long>(i) + 1};
  if (name.front() == '.')
    fail(at, sectionField(),
         "'" + std::string(name) + "' is not a name: a name must not start with a period");
  if (name.size() > kMaxNameLength)
    fail(at, sectionField(),
         "name of " + std::to_string(name.size()) + " characters (at most " +
             std::to_string(kMaxNameLength) + "): '" + std::string(name.substr(0, 40)) + "...'");
  const std::string l = lower(name);
  if (l == "inf" || l == "infinity")
    tokens_.push_back({Token::Number, std::string(name), kInf, at});
  else
    tokens_.push_back({Token::Name, std::string(name), 0, at});
  return end;
}

// The character at `bad` may not stand in a name: the message quotes the word it is in (from
// `start`) and the character (with the continuation bytes of its UTF-8 sequence, if any), and
// points at it.
void LpParser::failCharacter(std::string_view s, std::size_t start, std::size_t bad,
                             long line) const {
  std::size_t end = bad + 1;
  if (static_cast<unsigned char>(s[bad]) >= 0xC0)
    while (end < s.size() && (static_cast<unsigned char>(s[end]) & 0xC0) == 0x80) ++end;
  fail({line, static_cast<long>(bad) + 1}, sectionField(),
       "'" + std::string(wordAt(s, start)) + "' is not a name: character '" +
           std::string(s.substr(bad, end - bad)) + "' (names hold letters, digits and " +
           std::string(kNameSymbols) + ")");
}

// Before ':' stands a name. A number there ("2: x >= 1"), or a number touching a name ("2c:",
// read as 2 c), is a name that starts with a digit; "inf:" is the number infinity.
void LpParser::checkNameBeforeColon(long line) const {
  const std::size_t n = tokens_.size();
  if (n == 0 || tokens_[n - 1].where.line != line) return;
  const Token& last = tokens_[n - 1];
  if (last.kind == Token::Number)
    fail(last.where, sectionField(),
         "'" + last.text + "' is not a name: " +
             (std::isinf(last.value) ? "it is the number infinity"
                                     : "a name must not start with a digit"));
  if (last.kind != Token::Name || n < 2) return;
  const Token& before = tokens_[n - 2];
  if (before.kind == Token::Number && before.where.line == line &&
      before.where.column + static_cast<long>(before.text.size()) == last.where.column)
    fail(before.where, sectionField(),
         "'" + before.text + last.text + "' is not a name: a name must not start with a digit");
}

std::string LpParser::sectionField() const {
  switch (section_) {
    case Section::Objective:
      return "objective";
    case Section::Constraints:
      return "Subject To";
    case Section::Bounds:
      return "Bounds";
    case Section::Integers:
      return "General";
    case Section::Binaries:
      return "Binary";
    case Section::Sos:
      return "SOS";
    case Section::None:
    case Section::End:
      break;
  }
  return "section";
}

void LpParser::finishSection() {
  pos_ = 0;
  switch (section_) {
    case Section::Objective:
      readObjective();
      break;
    case Section::Constraints:
      readConstraints();
      break;
    case Section::Bounds:
      readBounds();
      break;
    case Section::Integers:
      readIntegers(false);
      break;
    case Section::Binaries:
      readIntegers(true);
      break;
    case Section::Sos:
      readSos();
      break;
    case Section::None:
    case Section::End:
      break;
  }
  tokens_.clear();
}

// ---- sections -----------------------------------------------------------------------------

const Token& LpParser::take(Token::Kind kind, const std::string& field, const char* what) {
  if (!is(0, kind))
    fail(here(), field,
         std::string("expected ") + what +
             (atEnd() ? " at the end of the section" : ", got '" + tokens_[pos_].text + "'"));
  return tokens_[pos_++];
}

int LpParser::column(const std::string& name) {
  if (auto j = model_.findColumn(name)) return *j;
  return model_.addColumn(name, 0.0, kInf, 0.0);
}

// |v| >= 1e30 in a right-hand side or a bound means infinity, as in MPS (core/mps.hpp): a
// finite 1e119 there could not be written to MPS and read back.
constexpr double kLpInfinity = 1e30;
double lpInfinity(double v) {
  if (v >= kLpInfinity) return kInf;
  if (v <= -kLpInfinity) return -kInf;
  return v;
}

double LpParser::signedNumber(const std::string& field) {
  double sign = 1.0;
  while (is(0, Token::Plus) || is(0, Token::Minus))
    sign *= tokens_[pos_++].kind == Token::Minus ? -1.0 : 1.0;
  return sign * take(Token::Number, field, "a number").value;
}

// A term is "[signs] [number] name" or "[signs] number" (a constant); every term after the
// first starts with a sign ("x1 x2" is two terms without an operator, an error). A name
// followed by ':' starts the next row, so it ends the expression.
void LpParser::expression(const std::string& field, std::vector<int>& cols,
                          std::vector<double>& vals, double& constant) {
  bool first = true;
  while (!atEnd() && !isComparison()) {
    if (is(0, Token::Name) && is(1, Token::Colon)) break;
    if (!first && !is(0, Token::Plus) && !is(0, Token::Minus))
      fail(here(), field,
           "two terms without an operator: '" + tokens_[pos_].text + "' follows '" +
               tokens_[pos_ - 1].text + "' (terms are joined by + or -)");
    first = false;
    double sign = 1.0;
    while (is(0, Token::Plus) || is(0, Token::Minus))
      sign *= tokens_[pos_++].kind == Token::Minus ? -1.0 : 1.0;
    double coef = 1.0;
    bool has_number = false;
    if (is(0, Token::Number)) {
      coef = tokens_[pos_++].value;
      has_number = true;
      if (std::isinf(coef)) fail(here(), field, "infinite coefficient");
    }
    if (is(0, Token::Name) && !is(1, Token::Colon)) {
      cols.push_back(column(tokens_[pos_++].text));
      vals.push_back(sign * coef);
    } else if (has_number) {
      constant += sign * coef;
    } else {
      fail(here(), field,
           atEnd() ? "expression ends after a sign" : "unexpected '" + tokens_[pos_].text + "'");
    }
  }
}

char LpParser::comparison(const std::string& field) {
  if (isComparison()) {
    const Token::Kind k = tokens_[pos_++].kind;
    return k == Token::Less ? '<' : k == Token::Greater ? '>' : '=';
  }
  fail(here(), field,
       atEnd() ? "missing comparison (<=, >=, =)"
               : "expected <=, >= or =, got '" + tokens_[pos_].text + "'");
}

void LpParser::readObjective() {
  if (is(0, Token::Name) && is(1, Token::Colon)) {
    model_.setObjectiveName(tokens_[pos_].text);
    pos_ += 2;
  }
  std::vector<int> cols;
  std::vector<double> vals;
  double constant = 0.0;
  expression("objective", cols, vals, constant);
  if (!atEnd())
    fail(here(), "objective", "unexpected '" + tokens_[pos_].text + "' in the objective");
  std::vector<double> cost(model_.numColumns(), 0.0);
  for (std::size_t k = 0; k < cols.size(); ++k) cost[cols[k]] += vals[k];
  for (int j = 0; j < model_.numColumns(); ++j) model_.setCost(j, cost[j]);
  model_.setObjectiveConstant(constant);
}

// Row: "[name:] expression op [signs] number"; constants on the left move to the right side.
// A row ends with its right-hand side: the next one starts on a new line (CPLEX LP format,
// "Constraints in LP file format").
void LpParser::readConstraints() {
  while (!atEnd()) {
    const Where start = here();
    std::string name;
    if (is(0, Token::Name) && is(1, Token::Colon)) {
      name = tokens_[pos_].text;
      pos_ += 2;
    }
    const std::string field =
        "constraint '" + (name.empty() ? "R" + std::to_string(model_.numRows()) : name) + "'";
    // Indicator: "z = 0|1 -> row" ('->' arrives as the tokens '-' '>').
    std::optional<PendingIndicator> indicator;
    if (is(0, Token::Name) && is(1, Token::Equal) && is(2, Token::Number) && is(3, Token::Minus) &&
        is(4, Token::Greater)) {
      const double v = tokens_[pos_ + 2].value;
      if (v != 0.0 && v != 1.0)
        fail(tokens_[pos_ + 2].where, field, "indicator value must be 0 or 1");
      indicator.emplace();
      indicator->name = name;
      indicator->binary = tokens_[pos_].text;
      indicator->active_value = static_cast<int>(v);
      indicator->where = start;
      pos_ += 5;
    }
    std::vector<int> cols;
    std::vector<double> vals;
    double constant = 0.0;
    expression(field, cols, vals, constant);
    const char op = comparison(field);
    const double rhs = lpInfinity(signedNumber(field) - constant);
    if (!atEnd() && tokens_[pos_].where.line == tokens_[pos_ - 1].where.line)
      fail(here(), field,
           "unexpected '" + tokens_[pos_].text +
               "' after the right-hand side (a constraint ends there; the next starts on a new "
               "line)");
    if (std::isnan(rhs)) fail(start, field, "right-hand side is NaN");
    const double lo = op == '<' ? -kInf : rhs, up = op == '>' ? kInf : rhs;
    if (!name.empty() && model_.findRow(name))
      fail(start, field, "duplicate row name '" + name + "'");
    if (lo == kInf || up == -kInf) fail(start, field, "infinite right-hand side on the wrong side");
    if (indicator) {
      indicator->lower = lo;
      indicator->upper = up;
      indicator->cols = std::move(cols);
      indicator->vals = std::move(vals);
      if (!name.empty()) {
        for (const PendingIndicator& p : indicators_)
          if (p.name == name) fail(start, field, "duplicate row name '" + name + "'");
      }
      indicators_.push_back(std::move(*indicator));
      continue;
    }
    model_.addRow(name, lo, up, cols, vals);
  }
}

// Bound statements: "name op value", "value op name [op value]", "name free".
void LpParser::readBounds() {
  while (!atEnd()) {
    const Where start = here();
    if (is(0, Token::Name)) {
      const int j = column(tokens_[pos_++].text);
      const std::string field = "bounds of '" + model_.columnNames()[j] + "'";
      if (is(0, Token::Name) && lower(tokens_[pos_].text) == "free") {
        ++pos_;
        model_.setColumnBounds(j, -kInf, kInf);
        continue;
      }
      const char op = comparison(field);
      const double v = lpInfinity(signedNumber(field));
      double lo = model_.colLower()[j], up = model_.colUpper()[j];
      if (op != '<') lo = v;
      if (op != '>') up = v;
      if (lo > up || std::isnan(v)) fail(start, field, "lower bound exceeds upper bound");
      model_.setColumnBounds(j, lo, up);
      continue;
    }
    const double first = lpInfinity(signedNumber("bounds"));
    const char op1 = comparison("bounds");
    const int j = column(take(Token::Name, "bounds", "a column name").text);
    const std::string field = "bounds of '" + model_.columnNames()[j] + "'";
    double lo = model_.colLower()[j], up = model_.colUpper()[j];
    // "first op1 x": <= gives a lower bound, >= an upper bound, = both.
    if (op1 != '>') lo = first;
    if (op1 != '<') up = first;
    if (isComparison()) {
      const char op2 = comparison(field);
      const double second = lpInfinity(signedNumber(field));
      if (op2 != '<') lo = second;
      if (op2 != '>') up = second;
    }
    if (lo > up || lo == kInf || up == -kInf)
      fail(start, field, "lower bound exceeds upper bound or is infinite on the wrong side");
    model_.setColumnBounds(j, lo, up);
  }
}

void LpParser::readIntegers(bool binary) {
  while (!atEnd()) {
    const int j = column(take(Token::Name, binary ? "Binary" : "General", "a column name").text);
    model_.setType(j, VarType::Integer);
    if (binary) model_.setColumnBounds(j, 0.0, 1.0);
  }
}

// Sets: "[name:] S1:: member:weight member:weight ..." (S2 likewise).
void LpParser::readSos() {
  while (!atEnd()) {
    const Where start = here();
    std::string name;
    if (is(0, Token::Name) && is(1, Token::Colon)) {
      name = tokens_[pos_].text;
      pos_ += 2;
    }
    const std::string type = take(Token::Name, "SOS", "S1 or S2").text;
    if (type != "S1" && type != "S2" && type != "s1" && type != "s2")
      fail(start, "SOS", "expected S1 or S2, got '" + type + "'");
    take(Token::DoubleColon, "SOS", "'::'");
    std::vector<int> cols;
    std::vector<double> weights;
    while (is(0, Token::Name) && is(1, Token::Colon) && is(2, Token::Number)) {
      const std::string member = tokens_[pos_].text;
      auto j = model_.findColumn(member);
      if (!j) fail(tokens_[pos_].where, "SOS", "unknown column '" + member + "'");
      cols.push_back(*j);
      weights.push_back(tokens_[pos_ + 2].value);
      pos_ += 3;
    }
    try {
      model_.addSos(type == "S1" || type == "s1" ? SosType::One : SosType::Two, name, cols,
                    weights);
    } catch (const InputError& e) {
      fail(start, "SOS", e.what());
    }
  }
}

}  // namespace

Model readLp(const std::string& path) {
  FileLineReader in(path);
  return LpParser(in).parse();
}

Model readLpString(const std::string& text, const std::string& source_name) {
  StringLineReader in(text, source_name);
  return LpParser(in).parse();
}

}  // namespace discern::core
