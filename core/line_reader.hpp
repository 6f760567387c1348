#pragma once
/// \file line_reader.hpp
/// Line-by-line input from a file (plain or gzip'd: zlib's gzopen reads both) or from a string.
///
/// \code
///   discern::core::FileLineReader in("afiro.mps.gz");   // throws InputError if it cannot open
///   std::string line;
///   while (in.next(line)) { /* in.lineNumber() is 1 for the first line */ }
/// \endcode
/// Lines are handed out without the trailing "\n" or "\r\n".
#include <string>

namespace discern::core {

class LineReader {
 public:
  virtual ~LineReader() = default;
  /// Reads the next line into `line`; false at the end of the input.
  virtual bool next(std::string& line) = 0;
  /// Number of the line last returned (1-based); 0 before the first.
  long lineNumber() const { return line_number_; }
  /// Name used in error messages (the path, or a given label for strings).
  const std::string& sourceName() const { return source_name_; }

 protected:
  explicit LineReader(std::string source_name) : source_name_(std::move(source_name)) {}
  long line_number_ = 0;
  std::string source_name_;
};

/// Reads a plain or gzip-compressed file.
class FileLineReader : public LineReader {
 public:
  explicit FileLineReader(const std::string& path);
  ~FileLineReader() override;
  FileLineReader(const FileLineReader&) = delete;
  FileLineReader& operator=(const FileLineReader&) = delete;
  bool next(std::string& line) override;

 private:
  void* file_ = nullptr;  // gzFile, kept opaque so that users need not include zlib.h
};

/// Reads lines out of a string held by the caller (it must outlive the reader).
class StringLineReader : public LineReader {
 public:
  StringLineReader(const std::string& text, std::string source_name)
      : LineReader(std::move(source_name)), text_(text) {}
  bool next(std::string& line) override;

 private:
  const std::string& text_;
  std::size_t pos_ = 0;
};

}  // namespace discern::core
