#pragma once
/// \file csv_rows.hpp
/// Row-by-row reading of a CSV file whose columns are found by their header names (the highD
/// and NGSIM readers). Every error names the file, the line and the column (core::InputError).
///
/// \code
///   CsvRows rows("01_tracks.csv");              // reads the header line
///   const int x = rows.column("x");             // InputError if "x" is not in the header
///   while (rows.next()) { double v = rows.number(x); }
/// \endcode
#include <memory>
#include <string>
#include <vector>

#include "core/line_reader.hpp"

namespace discern::apps::intent {

class CsvRows {
 public:
  /// Opens `path` (plain or gzip'd) and reads the header. `delimiter` 0: ',' unless the header
  /// holds no ',' and some whitespace (NGSIM text files), then runs of blanks separate fields.
  explicit CsvRows(const std::string& path, char delimiter = 0);

  /// Index of a header column; InputError (file, header line, column) if absent.
  int column(const std::string& name) const;
  /// Index of a header column, -1 if absent.
  int findColumn(const std::string& name) const;
  /// Advances to the next non-blank row; false at the end. InputError if the row has fewer
  /// fields than the header.
  bool next();

  /// The field of the current row as a finite number / an integer / text.
  double number(int col) const;
  long integer(int col) const;
  const std::string& text(int col) const;

  const std::string& file() const { return file_; }
  long line() const;
  const std::vector<std::string>& header() const { return header_; }

 private:
  void split(const std::string& line, std::vector<std::string>& out) const;
  std::string file_;
  std::unique_ptr<core::FileLineReader> in_;
  char delimiter_ = ',';
  bool whitespace_ = false;
  long header_line_ = 0;
  std::vector<std::string> header_;
  std::vector<std::string> fields_;
};

}  // namespace discern::apps::intent
