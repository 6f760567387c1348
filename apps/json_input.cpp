#include "apps/json_input.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>
#include <vector>

#include "apps/cli_options.hpp"
#include "core/error.hpp"

namespace discern::apps {
namespace {

using nlohmann::json;

/// 1-based line of a byte offset in `text`.
long lineOf(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(byte, text.size());
  return 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
}

/// Builds the DOM as nlohmann's own SAX DOM builder does, and refuses duplicate keys (with the
/// path of the key) and numbers out of range (with their line).
class StrictDomBuilder : public nlohmann::json_sax<json> {
 public:
  StrictDomBuilder(json& root, const std::string& text, const std::string& source)
      : root_(root), text_(text), source_(source) {}

  bool null() override { value(nullptr); return true; }
  bool boolean(bool v) override { value(v); return true; }
  bool number_integer(number_integer_t v) override { value(v); return true; }
  bool number_unsigned(number_unsigned_t v) override { value(v); return true; }
  bool number_float(number_float_t v, const string_t&) override { value(v); return true; }
  bool string(string_t& v) override { value(v); return true; }
  bool binary(binary_t& v) override { value(json::binary(v)); return true; }

  bool start_object(std::size_t) override { open(json::object()); return true; }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second)
      throw core::InputError(source_, 0, join(f.path, k), "duplicate key (each key once per object)");
    f.key = k;
    element_ = &(*f.value)[k];
    return true;
  }
  bool end_object() override { frames_.pop_back(); return true; }
  bool start_array(std::size_t) override { open(json::array()); return true; }
  bool end_array() override { frames_.pop_back(); return true; }

  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 3, column 7: ..." -> the part after
    // the id; the line is given separately.
    if (const std::size_t close = what.find("] "); close != std::string::npos) what = what.substr(close + 2);
    if (e.id == 406) what = "a number out of the range of a double (" + what + ")";
    throw core::InputError(source_, lineOf(text_, position), {}, "not valid JSON: " + what);
  }

 private:
  struct Frame {
    json* value = nullptr;
    std::string path;  ///< "models[0].regions"
    std::string key;   ///< the current key of an object
    std::set<std::string> keys;
  };

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  /// The path of the next value in the current container.
  std::string childPath() const {
    if (frames_.empty()) return {};
    const Frame& f = frames_.back();
    if (f.value->is_array()) return f.path + "[" + std::to_string(f.value->size()) + "]";
    return join(f.path, f.key);
  }
  json* value(json v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    json& parent = *frames_.back().value;
    if (parent.is_array()) {
      parent.push_back(std::move(v));
      return &parent.back();
    }
    *element_ = std::move(v);
    return element_;
  }
  void open(json container) {
    std::string path = childPath();
    json* at = value(std::move(container));
    frames_.push_back(Frame{at, std::move(path), {}, {}});
  }

  json& root_;
  const std::string& text_;
  const std::string& source_;
  std::vector<Frame> frames_;
  json* element_ = nullptr;
};

}  // namespace

json parseJsonText(const std::string& text, const std::string& source) {
  json root;
  StrictDomBuilder builder(root, text, source);
  json::sax_parse(text, &builder);
  return root;
}

json readJsonFile(const std::string& path) {
  checkInputPath(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path, 0, {}, "cannot open file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw core::InputError(path, 0, {}, "cannot read file");
  return parseJsonText(text, path);
}

void checkKeysLike(const json& j, const json& schema, const std::string& source, const std::string& path) {
  if (j.is_array() && schema.is_array() && !schema.empty()) {
    for (std::size_t k = 0; k < j.size(); ++k)
      checkKeysLike(j[k], schema[0], source, path + "[" + std::to_string(k) + "]");
    return;
  }
  if (!j.is_object() || !schema.is_object()) return;
  for (const auto& item : j.items()) {
    const std::string field = path.empty() ? item.key() : path + "." + item.key();
    if (!schema.contains(item.key())) {
      std::string known;
      for (const auto& k : schema.items()) known += (known.empty() ? "" : ", ") + k.key();
      throw core::InputError(source, 0, field, "unknown field (the fields here: " + known + ")");
    }
    checkKeysLike(item.value(), schema.at(item.key()), source, field);
  }
}

}  // namespace discern::apps
