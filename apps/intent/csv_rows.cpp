#include "apps/intent/csv_rows.hpp"

#include <charconv>
#include <cmath>

#include "core/error.hpp"

namespace discern::apps::intent {
namespace {

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  std::string t = s.substr(b, e - b);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  return t;
}

bool blank(const std::string& s) { return trim(s).empty(); }

}  // namespace

CsvRows::CsvRows(const std::string& path, char delimiter) : file_(path) {
  in_ = std::make_unique<core::FileLineReader>(path);
  std::string line;
  while (in_->next(line)) {
    if (blank(line)) continue;
    header_line_ = in_->lineNumber();
    if (delimiter != 0) {
      delimiter_ = delimiter;
    } else if (line.find(',') == std::string::npos &&
               line.find_first_of(" \t") != std::string::npos) {
      whitespace_ = true;
    }
    split(line, header_);
    return;
  }
  throw core::InputError(path, 0, {}, "empty file: no header line");
}

void CsvRows::split(const std::string& line, std::vector<std::string>& out) const {
  out.clear();
  if (whitespace_) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      out.push_back(line.substr(i, j - i));
      i = j;
    }
    return;
  }
  std::size_t start = 0;
  for (;;) {
    const std::size_t pos = line.find(delimiter_, start);
    out.push_back(trim(line.substr(start, pos == std::string::npos ? std::string::npos : pos - start)));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
}

int CsvRows::findColumn(const std::string& name) const {
  for (std::size_t c = 0; c < header_.size(); ++c)
    if (header_[c] == name) return static_cast<int>(c);
  return -1;
}

int CsvRows::column(const std::string& name) const {
  const int c = findColumn(name);
  if (c < 0) throw core::InputError(file_, header_line_, name, "column not found in the header");
  return c;
}

long CsvRows::line() const { return in_->lineNumber(); }

bool CsvRows::next() {
  std::string line;
  while (in_->next(line)) {
    if (blank(line)) continue;
    split(line, fields_);
    if (fields_.size() < header_.size())
      throw core::InputError(file_, in_->lineNumber(), header_[fields_.size()],
                             "row has " + std::to_string(fields_.size()) + " fields, the header " +
                                 std::to_string(header_.size()));
    return true;
  }
  return false;
}

const std::string& CsvRows::text(int col) const { return fields_.at(static_cast<std::size_t>(col)); }

double CsvRows::number(int col) const {
  const std::string& t = text(col);
  double v = 0.0;
  const char* b = t.data();
  const char* e = b + t.size();
  if (b != e && *b == '+') ++b;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (t.empty() || ec != std::errc() || ptr != e)
    throw core::InputError(file_, line(), header_[col], "not a number: '" + t + "'");
  if (!std::isfinite(v))
    throw core::InputError(file_, line(), header_[col], "value must be finite, got '" + t + "'");
  return v;
}

long CsvRows::integer(int col) const {
  const double v = number(col);
  if (v != std::floor(v) || std::fabs(v) > 9.0e15)
    throw core::InputError(file_, line(), header_[col], "not an integer: '" + text(col) + "'");
  return static_cast<long>(v);
}

}  // namespace discern::apps::intent
