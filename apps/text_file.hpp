#pragma once
/// \file text_file.hpp
/// Output files of the program are written whole or not at all: the text goes to `path.tmp`,
/// which is renamed to `path` once complete, so an error never leaves a half-written file.
#include <string>

namespace discern::apps {

/// Writes text to a file through a temporary file and a rename. Throws core::InputError
/// naming the file on failure (the temporary file is removed).
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace discern::apps
