#include "core/line_reader.hpp"

#include <zlib.h>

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
}

FileLineReader::~FileLineReader() {
  if (file_ != nullptr) gzclose(static_cast<gzFile>(file_));
}

// gzgets stops at a newline or when the buffer is full, so a long line takes several calls.
bool FileLineReader::next(std::string& line) {
  gzFile f = static_cast<gzFile>(file_);
  line.clear();
  char buffer[4096];
  bool got_any = false;
  while (gzgets(f, buffer, sizeof buffer) != nullptr) {
    got_any = true;
    const std::size_t n = std::strlen(buffer);
    if (n > 0 && buffer[n - 1] == '\n') {
      line.append(buffer, n - 1);
      break;
    }
    line.append(buffer, n);
  }
  if (!got_any) {
    int code = Z_OK;
    const char* message = gzerror(f, &code);
    if (code != Z_OK && code != Z_STREAM_END)
      throw InputError(source_name_, line_number_ + 1, "file",
                       std::string("read error: ") + message);
    return false;
  }
  stripCarriageReturn(line);
  ++line_number_;
  return true;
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
