// A JSON document together with its text, so that every complaint about it can say where:
// "file:line:column: field.path: what was expected, got what". Used by the scene and skeleton
// parsers; errors are InputError (retarget/scene/input_error.h).
//
// Positions are 1-based; a column counts UTF-8 code points from the start of the line (a tab is
// one column).
#pragma once
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace crowd::retarget {

struct TextPosition {
  int line = 1;
  int column = 1;
  friend bool operator==(const TextPosition&, const TextPosition&) = default;
};

// Line and column of the byte at `byte_offset` (0-based) in `text`; an offset at or past the end
// gives the position just after the last character.
TextPosition position_of_offset(std::string_view text, std::size_t byte_offset);

// Where the value addressed by `pointer` (RFC 6901: "" is the whole document, "/characters/count",
// "/characters/palette/2", with "~1" for '/' and "~0" for '~' inside a key) starts in
// `json_text`. When a key repeats in an object, the last one counts, as in nlohmann::json.
// nullopt when the text holds no such value. The text is expected to be valid JSON; on invalid
// text the answer is a best effort or nullopt, never undefined behaviour.
std::optional<TextPosition> locate_json_value(std::string_view json_text, std::string_view pointer);

// The path to a value inside a document: object keys and array indices.
class JsonPath {
 public:
  JsonPath() = default;
  JsonPath key(std::string name) const;
  JsonPath index(std::size_t i) const;
  bool empty() const { return segments_.empty(); }
  std::string pointer() const;  // "/characters/palette/2"
  std::string dotted() const;   // "characters.palette[2]", as written in messages

 private:
  std::vector<std::variant<std::string, std::size_t>> segments_;
};

// The parsed document with its text and the name used in messages (a path or "builtin:...").
class JsonSource {
 public:
  // Parses `text`; malformed JSON throws InputError "source:LINE:COL: malformed JSON: <why>".
  JsonSource(std::string_view text, std::string source_name);
  JsonSource(const JsonSource&) = delete;
  JsonSource& operator=(const JsonSource&) = delete;

  const nlohmann::json& root() const { return root_; }
  const std::string& source_name() const { return source_name_; }
  // "source:LINE:COL: " for the value at `path` ("source: " when it cannot be located).
  std::string where(const JsonPath& path) const;
  // Throws InputError "source:LINE:COL: dotted.path: <what>" (no path part for the root).
  [[noreturn]] void fail(const JsonPath& path, const std::string& what) const;

 private:
  std::string text_;
  std::string source_name_;
  nlohmann::json root_;
};

// One value of a JsonSource and its path, with strict typed readers. Every reader throws
// InputError naming the file, line, column and field, what was expected and what was found.
// The referenced JsonSource must outlive the JsonField.
class JsonField {
 public:
  JsonField(const JsonSource& source, const nlohmann::json& value, JsonPath path);

  const nlohmann::json& value() const { return *value_; }
  const JsonPath& path() const { return path_; }
  [[noreturn]] void fail(const std::string& what) const;

  // Requires an object whose keys are all in `allowed`; an unknown key is rejected by name, with
  // the allowed names listed.
  void expect_object(std::initializer_list<std::string_view> allowed) const;
  // The member `name` of this object, or nullopt when absent.
  std::optional<JsonField> member(std::string_view name) const;
  // The member `name`; its absence is an error.
  JsonField required(std::string_view name) const;
  // Elements of an array (an error when not an array).
  std::vector<JsonField> elements() const;

  std::string as_string() const;
  bool as_bool() const;  // true or false, nothing else
  // A finite number that is still finite as a float.
  float as_float() const;
  // as_float(), required to lie in [min, max].
  float as_float_in(float min, float max) const;
  // as_float(), required to be > 0.
  float as_positive_float() const;
  // as_float(), required to be >= 0.
  float as_non_negative_float() const;
  // An integral number (1e3 and 300.0 count) in [min, max]; `expected` words the error, e.g.
  // "a positive integer" gives "expected a positive integer, got -3".
  std::int64_t as_integer(std::int64_t min, std::int64_t max, std::string_view expected) const;
  std::uint64_t as_unsigned() const;
  // [x, y, z], each finite.
  glm::vec3 as_vec3() const;
  // [r, g, b], each in [0, 1] (linear RGB).
  glm::vec3 as_color() const;

  // A compact, shortened rendering of the value for "got ..." in messages.
  std::string shown() const;

 private:
  const JsonSource* source_;
  const nlohmann::json* value_;
  JsonPath path_;
};

}  // namespace crowd::retarget
