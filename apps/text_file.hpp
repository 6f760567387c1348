#pragma once
/// \file text_file.hpp
/// Output files of the program are written whole or not at all: the text goes to a temporary
/// file of a unique name beside the target (created by mkstemp, so it never replaces a file of
/// the user's nor collides with a second run writing the same target), which is renamed onto
/// the target once complete. An error removes the temporary file and leaves the target as it
/// was. The finished file gets the permissions 0666 minus the umask, as a plain open would.
///
/// \code
///   writeTextFile("report/table1.csv", text);        // core::InputError naming the file on failure
///
///   OutputFile out("model.sol");                      // for text written in pieces
///   out.write("# header\n");
///   out.write(rows);
///   out.commit();                                     // rename onto model.sol; without it the
///                                                     // destructor removes the temporary file
/// \endcode
#include <string>
#include <string_view>

namespace discern::apps {

/// A file under construction: a unique temporary file in the target's folder until commit().
class OutputFile {
 public:
  /// Creates the temporary file. Throws core::InputError naming `path` if its folder does not
  /// exist or is not writable.
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Appends text. Throws core::InputError naming the target on a write error (disk full, ...).
  void write(std::string_view text);
  /// Flushes, closes and renames the file onto the target. Throws core::InputError on failure.
  void commit();

  const std::string& path() const { return path_; }
  const std::string& temporaryPath() const { return tmp_; }

 private:
  std::string path_;
  std::string tmp_;
  int fd_ = -1;
  bool committed_ = false;
};

/// Writes text to a file through OutputFile. Throws core::InputError naming the file on failure.
void writeTextFile(const std::string& path, const std::string& text);

/// A fresh, empty file of a unique name in `dir` ending in `suffix` (for a program that writes
/// the output itself, such as gnuplot, before the rename). Returns its path. Throws
/// core::InputError naming `dir` if it cannot be created.
std::string reserveTemporaryFile(const std::string& dir, const std::string& stem,
                                 const std::string& suffix);

/// Renames a finished temporary file onto `path` (same folder), with the permissions of a newly
/// created file. Throws core::InputError naming `path` on failure (the temporary file is removed).
void renameOnto(const std::string& tmp, const std::string& path);

}  // namespace discern::apps
