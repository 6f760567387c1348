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
#include <string_view>
#include <vector>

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
///
/// Lines come out exactly as a loop over zlib's gzgets with a 4096-byte buffer would give them:
/// a line is taken in pieces of at most 4095 bytes, and a NUL byte ends its piece (the rest of
/// the piece is dropped, as strlen would drop it). Compressed files are read with gzgets, so a
/// damaged stream fails at the line where zlib detects it. Plain files, the large ones in
/// practice, are read in 64 KiB blocks and cut into pieces here: no library call and strlen per
/// line.
class FileLineReader : public LineReader {
 public:
  explicit FileLineReader(const std::string& path);
  ~FileLineReader() override;
  FileLineReader(const FileLineReader&) = delete;
  FileLineReader& operator=(const FileLineReader&) = delete;
  bool next(std::string& line) override;

 private:
  static constexpr std::size_t kPieceSize = 4095;       // gzgets with a 4096-byte buffer
  // Block size for plain files: big enough that the reads cost next to nothing, small enough
  // to stay in the cache (and fewer fresh pages: page faults are a large part of reading).
  static constexpr std::size_t kBlockSize = 64 * 1024;

  /// The next piece (see above, already cut at a NUL byte), pointing into block_; false at the
  /// end of the file or on a read error.
  bool nextPiece(std::string_view& piece);
  /// Unless `want` unread bytes are there already: moves the unread bytes to the front of
  /// block_ and reads until there are `want` of them or the file ends.
  void fill(std::size_t want);

  void* file_ = nullptr;  // gzFile, kept opaque so that users need not include zlib.h
  bool direct_ = false;      // a plain (not compressed) file: read in blocks, cut here
  std::vector<char> block_;  // plain files: the block read; compressed: gzgets' buffer
  std::size_t begin_ = 0, end_ = 0;  // unread bytes: block_[begin_, end_)
  bool at_end_ = false;              // gzread returned 0 (end of file) or -1 (error)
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
