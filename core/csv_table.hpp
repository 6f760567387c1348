#pragma once
/// \file csv_table.hpp
/// `CsvReader`: row-by-row reading of a CSV file whose columns are found by their header names
/// (the sample sets of `discern abstract`, the trajectories of `discern invalidate`, the highD
/// and NGSIM files of the case study). Every error is a core::InputError naming the file, the
/// line and the column:
///   - the header: the first line that is not blank (nor a '#' comment, when those are skipped);
///     a UTF-8 byte order mark before it is dropped; two columns of the same name are an error;
///   - a row with fewer fields than the header (or, with `exact_fields`, more) is an error;
///   - number() / integer() name the column of a field that is not a finite number / an integer.
///
/// \code
///   core::CsvReader rows("01_tracks.csv");      // plain or gzip'd; reads the header line
///   const int x = rows.column("x");             // InputError (file, header line, "x") if absent
///   while (rows.next()) { double v = rows.number(x); }
/// \endcode
#include <memory>
#include <string>
#include <vector>

#include "core/line_reader.hpp"

namespace discern::core {

struct CsvOptions {
  /// Field separator. 0: ',' unless the header holds no ',' and some blank, then runs of blanks
  /// separate the fields (NGSIM text files).
  char delimiter = ',';
  bool skip_comments = true;  ///< lines whose first non-blank character is '#' are skipped
  bool exact_fields = true;   ///< a row has as many fields as the header (else at least as many)
};

class CsvReader {
 public:
  /// Opens `path` (plain or gzip'd) and reads the header.
  explicit CsvReader(const std::string& path, const CsvOptions& options = {});
  /// Reads from `in` (which must outlive the reader); its sourceName() appears in the errors.
  explicit CsvReader(LineReader& in, const CsvOptions& options = {});

  /// Index of a header column; InputError (file, header line, column) if absent.
  int column(const std::string& name) const;
  /// Index of a header column, -1 if absent.
  int findColumn(const std::string& name) const;
  /// Advances to the next row that is not blank (nor a comment); false at the end.
  bool next();

  /// The field of the current row as text (trimmed, surrounding double quotes removed).
  const std::string& text(int col) const;
  /// True if the field is empty.
  bool empty(int col) const { return text(col).empty(); }
  /// The field as a finite number (parseCsvNumber) / an integer.
  double number(int col) const;
  long integer(int col) const;
  /// Fields of the current row.
  std::size_t fields() const { return fields_.size(); }

  const std::string& file() const { return in_->sourceName(); }
  long line() const { return in_->lineNumber(); }
  long headerLine() const { return header_line_; }
  const std::vector<std::string>& header() const { return header_; }

 private:
  void readHeader();
  bool skipped(const std::string& line) const;
  void split(const std::string& line, std::vector<std::string>& out) const;

  std::unique_ptr<LineReader> owned_;
  LineReader* in_ = nullptr;
  CsvOptions options_;
  bool whitespace_ = false;
  long header_line_ = 0;
  std::vector<std::string> header_;
  std::vector<std::string> fields_;
  std::string line_;
};

/// Splits one CSV line at the delimiter, trims blanks and strips surrounding double quotes.
std::vector<std::string> splitCsvLine(const std::string& line, char delimiter);

/// A field without surrounding blanks (space, tab, CR) and double quotes.
std::string trimCsvField(const std::string& field);

/// A finite number (std::from_chars, an optional leading '+'), or core::InputError naming
/// source, line and column ("not a number" / "value must be finite").
double parseCsvNumber(const std::string& text, const std::string& source, long line,
                      const std::string& column);

}  // namespace discern::core
