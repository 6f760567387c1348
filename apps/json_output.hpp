#pragma once
/// \file json_output.hpp
/// The JSON text of discern's reports (`--json`) and files. JSON is UTF-8 (RFC 8259, Sec. 8.1),
/// while the names and paths in a report come from the user's files as bytes (a Latin-1 NAME
/// card, a path): each byte that is not part of valid UTF-8 is written as U+FFFD, the
/// replacement character, so the report (a solve's status and answer) is printed whatever the
/// bytes. Fields whose exact bytes matter (column names that a later run must match) are
/// checked by the commands before anything is written (isValidUtf8).
///
/// \code
///   std::printf("%s\n", dumpJson(report).c_str());     // indent 2
///   writeTextFile(path, dumpJson(model, 1) + "\n");
/// \endcode
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace discern::apps {

inline std::string dumpJson(const nlohmann::json& j, int indent = 2) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// True if `text` is valid UTF-8 (RFC 3629: no overlong forms, surrogates or code points above
/// U+10FFFF), i.e. a JSON string holds it byte for byte: nlohmann::json's strict dump decodes it.
inline bool isValidUtf8(std::string_view text) {
  try {
    (void)nlohmann::json(std::string(text)).dump();
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

}  // namespace discern::apps
