#include "core/line_reader.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace discern::core {
namespace {
/// Removes a trailing carriage return (files written on DOS/Windows end lines with "\r\n").
void stripCarriageReturn(std::string& line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
}
}  // namespace

FileLineReader::FileLineReader(const std::string& path) : LineReader(path) {
  errno = 0;
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) {
    const std::string why = errno != 0 ? std::strerror(errno) : "cannot open";
    throw InputError(path, 0, "file", "cannot open file: " + why);
  }
  gzbuffer(f, 1 << 17);
  file_ = f;
  // gzdirect looks at the first bytes (as the first gzgets would have): plain or compressed.
  direct_ = gzdirect(f) == 1;
  block_.resize(direct_ ? kBlockSize : kPieceSize + 1);
}

FileLineReader::~FileLineReader() {
  if (file_ != nullptr) gzclose(static_cast<gzFile>(file_));
}

// A line longer than a piece takes several pieces; the last one ends with '\n' (or the file ends).
bool FileLineReader::next(std::string& line) {
  line.clear();
  bool got_any = false;
  std::string_view piece;
  while (nextPiece(piece)) {
    got_any = true;
    if (!piece.empty() && piece.back() == '\n') {
      line.append(piece.data(), piece.size() - 1);
      break;
    }
    line.append(piece);
  }
  if (!got_any) {
    int code = Z_OK;
    const char* message = gzerror(static_cast<gzFile>(file_), &code);
    if (code != Z_OK && code != Z_STREAM_END)
      throw InputError(source_name_, line_number_ + 1, "file",
                       std::string("read error: ") + message);
    return false;
  }
  stripCarriageReturn(line);
  ++line_number_;
  return true;
}

// Compressed files: gzgets itself. Plain files: the same cut made on block_ (at most 4095
// bytes, through the first '\n'), then the same NUL rule.
bool FileLineReader::nextPiece(std::string_view& piece) {
  if (!direct_) {
    if (gzgets(static_cast<gzFile>(file_), block_.data(), kPieceSize + 1) == nullptr) return false;
    piece = std::string_view(block_.data());  // up to the terminating NUL, as strlen counts
    return true;
  }
  fill(kPieceSize);
  if (begin_ == end_) return false;
  const char* start = block_.data() + begin_;
  std::size_t n = std::min(kPieceSize, end_ - begin_);
  if (const void* newline = std::memchr(start, '\n', n))
    n = static_cast<std::size_t>(static_cast<const char*>(newline) - start) + 1;
  begin_ += n;
  piece = std::string_view(start, n);
  piece = piece.substr(0, piece.find('\0'));  // gzgets + strlen would stop at a NUL byte
  return true;
}

void FileLineReader::fill(std::size_t want) {
  if (end_ - begin_ >= want || at_end_) return;
  std::memmove(block_.data(), block_.data() + begin_, end_ - begin_);
  end_ -= begin_;
  begin_ = 0;
  while (end_ < want && !at_end_) {
    const int got = gzread(static_cast<gzFile>(file_), block_.data() + end_,
                           static_cast<unsigned>(block_.size() - end_));
    if (got <= 0)
      at_end_ = true;  // 0: end of file; -1: an error, which gzerror reports in next()
    else
      end_ += static_cast<std::size_t>(got);
  }
}

bool StringLineReader::next(std::string& line) {
  if (pos_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', pos_);
  if (end == std::string::npos) end = text_.size();
  line.assign(text_, pos_, end - pos_);
  pos_ = end + 1;
  stripCarriageReturn(line);
  ++line_number_;
  return true;
}

}  // namespace discern::core
