#pragma once
/// \file atomic_file.hpp
/// Output files written whole or not at all, safe when several processes or threads write into
/// one folder: the text goes to a temporary file with a name no other writer uses
/// (`path.tmp.<pid>.<counter>`), which is renamed to `path` once complete. A rename within one
/// file system is atomic (POSIX rename(2)): a reader sees the old file or the new one, never a
/// part.
///
/// \code
///   writeFileAtomically("out/summary.json", text);  // throws core::InputError naming the file
/// \endcode
#include <string>

namespace discern::apps::identify {

/// Writes `text` to `path` through a uniquely named temporary file and a rename. Throws
/// core::InputError naming the file on failure (the temporary file is removed).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace discern::apps::identify
