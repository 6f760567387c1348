#include "apps/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/error.hpp"

namespace discern::apps {
namespace fs = std::filesystem;
namespace {

/// 0666 minus the process umask: the mode open(2) would give a new file. mkstemp creates 0600.
mode_t newFileMode() {
  static const mode_t mode = [] {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return static_cast<mode_t>(0666 & ~mask);
  }();
  return mode;
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int error) {
  throw core::InputError(path, 0, {}, what + ": " + std::strerror(error));
}

/// mkstemps on `prefix` + "XXXXXX" + `suffix`; returns the descriptor and sets `name`.
int makeUnique(const std::string& prefix, const std::string& suffix, std::string& name) {
  std::vector<char> buf(prefix.begin(), prefix.end());
  for (char c : std::string("XXXXXX") + suffix) buf.push_back(c);
  buf.push_back('\0');
  const int fd = ::mkstemps(buf.data(), static_cast<int>(suffix.size()));
  if (fd >= 0) name = buf.data();
  return fd;
}

}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  fd_ = makeUnique(path_ + ".tmp-", "", tmp_);
  if (fd_ < 0) fail(path_, "cannot write file", errno);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !tmp_.empty()) std::remove(tmp_.c_str());
}

void OutputFile::write(std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd_, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(path_, "cannot write file", n < 0 ? errno : EIO);
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

void OutputFile::commit() {
  if (::fchmod(fd_, newFileMode()) != 0) fail(path_, "cannot write file", errno);
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) fail(path_, "cannot write file", errno);
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail(path_, "cannot write file", errno);
  committed_ = true;
}

void writeTextFile(const std::string& path, const std::string& text) {
  OutputFile out(path);
  out.write(text);
  out.commit();
}

std::string reserveTemporaryFile(const std::string& dir, const std::string& stem,
                                 const std::string& suffix) {
  std::string name;
  const int fd = makeUnique((fs::path(dir) / (stem + ".tmp-")).string(), suffix, name);
  if (fd < 0) fail(dir, "cannot create a file in the folder", errno);
  ::close(fd);
  return name;
}

void renameOnto(const std::string& tmp, const std::string& path) {
  if (::chmod(tmp.c_str(), newFileMode()) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    fail(path, "cannot write file", error);
  }
}

}  // namespace discern::apps
