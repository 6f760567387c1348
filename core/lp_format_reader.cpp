/// \file lp_format_reader.cpp
/// CPLEX LP format reader (see lp_format_reader.hpp for the format). The text is read line by
/// line; a line holding only a section keyword switches the section, every other line is cut
/// into tokens that are appended to the current section. A section's tokens are interpreted when
/// the next section starts.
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

struct Token {
  enum Kind { Name, Number, Less, Greater, Equal, Colon, DoubleColon, Plus, Minus } kind;
  std::string text;
  double value = 0.0;
  long line = 0;
};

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

bool isNameEnd(char c) {
  return c == ' ' || c == '\t' || c == ':' || c == '<' || c == '>' || c == '=' || c == '+' ||
         c == '-';
}

class LpParser {
 public:
  explicit LpParser(LineReader& in) : in_(in) {}
  Model parse();

 private:
  [[noreturn]] void fail(long line, const std::string& field, const std::string& message) const {
    throw InputError(in_.sourceName(), line, field, message);
  }
  void tokenize(std::string_view line);
  void finishSection();

  // Token access within the current section.
  bool atEnd() const { return pos_ >= tokens_.size(); }
  bool is(std::size_t k, Token::Kind kind) const {
    return pos_ + k < tokens_.size() && tokens_[pos_ + k].kind == kind;
  }
  const Token& take(Token::Kind kind, const std::string& field, const char* what);
  long here() const { return atEnd() ? in_.lineNumber() : tokens_[pos_].line; }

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
    long line = 0;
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
        fail(in_.lineNumber(), e.field(), e.what());  // raised by Model: say where
      }
      section_ = *s;
      sense_ = sense;
      continue;
    }
    if (key.rfind("semi", 0) == 0)
      fail(in_.lineNumber(), "section", "semi-continuous variables are not supported");
    if (section_ == Section::None)
      fail(in_.lineNumber(), "section", "text before the objective section (Minimize/Maximize)");
    tokenize(text);
  }
  if (section_ != Section::End) fail(in_.lineNumber(), "End", "file ends before End");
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
    if (!z) fail(p.line, field, "unknown indicator column '" + p.binary + "'");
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
      fail(p.line, field, e.what());
    }
  }
}

// Tokens: numbers (start with a digit or '.'), names (up to a blank or one of : < > = + -),
// the comparisons <, <=, =<, >, >=, =>, =, and ':', '::', '+', '-'. "inf"/"infinity" are numbers.
void LpParser::tokenize(std::string_view s) {
  const long line = in_.lineNumber();
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '<' || c == '>' || c == '=') {
      const bool two = i + 1 < s.size() &&
                       (s[i + 1] == '=' || (c == '=' && (s[i + 1] == '<' || s[i + 1] == '>')));
      const char op = (c == '=' && two) ? s[i + 1] : c;
      tokens_.push_back({op == '<'   ? Token::Less
                         : op == '>' ? Token::Greater
                                     : Token::Equal,
                         std::string(1, op), 0, line});
      i += two ? 2 : 1;
    } else if (c == ':') {
      const bool two = i + 1 < s.size() && s[i + 1] == ':';
      tokens_.push_back({two ? Token::DoubleColon : Token::Colon, two ? "::" : ":", 0, line});
      i += two ? 2 : 1;
    } else if (c == '+' || c == '-') {
      tokens_.push_back({c == '+' ? Token::Plus : Token::Minus, std::string(1, c), 0, line});
      ++i;
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && i + 1 < s.size() &&
                std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      double v = 0;
      const auto [ptr, ec] = std::from_chars(s.data() + i, s.data() + s.size(), v);
      if (ec != std::errc())
        fail(line, "number", "bad number near '" + std::string(s.substr(i, 20)) + "'");
      const std::size_t end = ptr - s.data();
      tokens_.push_back({Token::Number, std::string(s.substr(i, end - i)), v, line});
      i = end;
    } else {
      std::size_t end = i;
      while (end < s.size() && !isNameEnd(s[end])) ++end;
      const std::string name(s.substr(i, end - i));
      const std::string l = lower(name);
      if (l == "inf" || l == "infinity")
        tokens_.push_back({Token::Number, name, kInf, line});
      else
        tokens_.push_back({Token::Name, name, 0, line});
      i = end;
    }
  }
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
// finite 1e119 there could not be written to MPS and read back (fuzz finding, issue 3).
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

// A term is "[signs] [number] name" or "[signs] number" (a constant). A name followed by ':'
// starts the next row, so it ends the expression.
void LpParser::expression(const std::string& field, std::vector<int>& cols,
                          std::vector<double>& vals, double& constant) {
  while (!atEnd() && !is(0, Token::Less) && !is(0, Token::Greater) && !is(0, Token::Equal)) {
    if (is(0, Token::Name) && is(1, Token::Colon)) break;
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
  if (is(0, Token::Less) || is(0, Token::Greater) || is(0, Token::Equal)) {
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
void LpParser::readConstraints() {
  while (!atEnd()) {
    std::string name;
    if (is(0, Token::Name) && is(1, Token::Colon)) {
      name = tokens_[pos_].text;
      pos_ += 2;
    }
    const std::string field =
        "constraint '" + (name.empty() ? "R" + std::to_string(model_.numRows()) : name) + "'";
    const long line = here();
    // Indicator: "z = 0|1 -> row" ('->' arrives as the tokens '-' '>').
    std::optional<PendingIndicator> indicator;
    if (is(0, Token::Name) && is(1, Token::Equal) && is(2, Token::Number) && is(3, Token::Minus) &&
        is(4, Token::Greater)) {
      const double v = tokens_[pos_ + 2].value;
      if (v != 0.0 && v != 1.0) fail(line, field, "indicator value must be 0 or 1");
      indicator.emplace();
      indicator->name = name;
      indicator->binary = tokens_[pos_].text;
      indicator->active_value = static_cast<int>(v);
      indicator->line = line;
      pos_ += 5;
    }
    std::vector<int> cols;
    std::vector<double> vals;
    double constant = 0.0;
    expression(field, cols, vals, constant);
    const char op = comparison(field);
    const double rhs = lpInfinity(signedNumber(field) - constant);
    if (std::isnan(rhs)) fail(line, field, "right-hand side is NaN");
    const double lo = op == '<' ? -kInf : rhs, up = op == '>' ? kInf : rhs;
    if (!name.empty() && model_.findRow(name))
      fail(line, field, "duplicate row name '" + name + "'");
    if (lo == kInf || up == -kInf) fail(line, field, "infinite right-hand side on the wrong side");
    if (indicator) {
      indicator->lower = lo;
      indicator->upper = up;
      indicator->cols = std::move(cols);
      indicator->vals = std::move(vals);
      if (!name.empty()) {
        for (const PendingIndicator& p : indicators_)
          if (p.name == name) fail(line, field, "duplicate row name '" + name + "'");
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
    const long line = here();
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
      if (lo > up || std::isnan(v)) fail(line, field, "lower bound exceeds upper bound");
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
    if (is(0, Token::Less) || is(0, Token::Greater) || is(0, Token::Equal)) {
      const char op2 = comparison(field);
      const double second = lpInfinity(signedNumber(field));
      if (op2 != '<') lo = second;
      if (op2 != '>') up = second;
    }
    if (lo > up || lo == kInf || up == -kInf)
      fail(line, field, "lower bound exceeds upper bound or is infinite on the wrong side");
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
    const long line = here();
    std::string name;
    if (is(0, Token::Name) && is(1, Token::Colon)) {
      name = tokens_[pos_].text;
      pos_ += 2;
    }
    const std::string type = take(Token::Name, "SOS", "S1 or S2").text;
    if (type != "S1" && type != "S2" && type != "s1" && type != "s2")
      fail(line, "SOS", "expected S1 or S2, got '" + type + "'");
    take(Token::DoubleColon, "SOS", "'::'");
    std::vector<int> cols;
    std::vector<double> weights;
    while (is(0, Token::Name) && is(1, Token::Colon) && is(2, Token::Number)) {
      const std::string member = tokens_[pos_].text;
      auto j = model_.findColumn(member);
      if (!j) fail(tokens_[pos_].line, "SOS", "unknown column '" + member + "'");
      cols.push_back(*j);
      weights.push_back(tokens_[pos_ + 2].value);
      pos_ += 3;
    }
    try {
      model_.addSos(type == "S1" || type == "s1" ? SosType::One : SosType::Two, name, cols,
                    weights);
    } catch (const InputError& e) {
      fail(line, "SOS", e.what());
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
