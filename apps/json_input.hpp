#pragma once
/// \file json_input.hpp
/// Strict reading of discern's JSON files (inclusion models, abstraction models). Beyond the
/// JSON grammar (RFC 8259) a file is refused, with core::InputError naming the file, when
///   - it is missing or a folder;
///   - a number does not fit a double (1e400: RFC 8259, Sec. 6, leaves the range to the
///     reader; a silent infinity would change the model), with the line of the number;
///   - an object holds the same key twice (RFC 8259, Sec. 4: "names SHOULD be unique"; the
///     last one would win silently), naming the key with its path ("models[0].regions[1].S");
///   - an object holds a key the format does not know (checkKeysLike): a misspelt optional
///     field would otherwise be ignored. The known keys are those the writer of the format
///     writes, taken from a complete example object (`schema`), so a field added to the writer
///     is known to the reader at once.
///
/// \code
///   const nlohmann::json j = readJsonFile("models.json");
///   checkKeysLike(j, toJson(exampleWithEveryField()), "models.json");
/// \endcode
#include <string>

#include <nlohmann/json.hpp>

namespace discern::apps {

/// The JSON value of a file; throws core::InputError (file, line, field) as described above.
nlohmann::json readJsonFile(const std::string& path);
/// The same for text in memory; `source` names it in errors.
nlohmann::json parseJsonText(const std::string& text, const std::string& source);

/// Throws core::InputError(source, 0, field, "unknown field ...") for the first key of `j` that
/// `schema` has not at the same place: objects are compared key by key, recursively, and each
/// element of an array against the schema array's first element (an empty schema array, or a
/// value that is no object or array, is not looked into).
void checkKeysLike(const nlohmann::json& j, const nlohmann::json& schema, const std::string& source,
                   const std::string& path = {});

}  // namespace discern::apps
