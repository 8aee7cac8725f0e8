#include "retarget/scene/json_source.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "retarget/scene/input_error.h"
#include "retarget/scene/physical_limits.h"

namespace crowd::retarget {
namespace {

// A forgiving scanner over JSON text. It only walks text that nlohmann::json has already
// accepted, so it does not validate; it just has to find where a value starts without ever
// reading past the end.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // nlohmann skips a UTF-8 BOM too
  }

  std::size_t pos() const { return pos_; }
  void seek(std::size_t pos) { pos_ = pos; }
  bool at(char c) const { return pos_ < text_.size() && text_[pos_] == c; }
  void advance() { ++pos_; }

  void skip_whitespace() {
    while (pos_ < text_.size() &&
           (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' || text_[pos_] == '\r'))
      ++pos_;
  }

  // Reads the string starting at the current '"' and returns its decoded contents (escapes
  // resolved, \u sequences as UTF-8) so keys compare equal to the pointer's tokens.
  std::optional<std::string> read_string() {
    if (!at('"')) return std::nullopt;
    ++pos_;
    std::string out;
    while (pos_ < text_.size()) {
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= text_.size()) return std::nullopt;
      const char e = text_[pos_++];
      if (e == 'u') {
        append_utf8(out, read_code_point());
        continue;
      }
      constexpr std::string_view kEscaped = "bfnrt", kMeant = "\b\f\n\r\t";
      const auto k = kEscaped.find(e);
      out += k == std::string_view::npos ? e : kMeant[k];  // '"', '\\' and '/' stand for themselves
    }
    return std::nullopt;
  }

  // Skips one value of any kind; false when the text ends first.
  bool skip_value() {
    if (at('"')) return read_string().has_value();
    if (at('{') || at('[')) {
      int depth = 0;
      while (pos_ < text_.size()) {
        const char c = text_[pos_];
        if (c == '"') {
          if (!read_string()) return false;
          continue;
        }
        ++pos_;
        if (c == '{' || c == '[') ++depth;
        if ((c == '}' || c == ']') && --depth == 0) return true;
      }
      return false;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && std::string_view(",]}: \t\r\n").find(text_[pos_]) == std::string_view::npos)
      ++pos_;
    return pos_ > start;
  }

 private:
  unsigned read_hex4() {
    unsigned value = 0;
    for (int i = 0; i < 4 && pos_ < text_.size(); ++i) {
      const char h = text_[pos_++];
      const unsigned digit = h >= '0' && h <= '9'   ? unsigned(h - '0')
                             : h >= 'a' && h <= 'f' ? unsigned(h - 'a' + 10)
                             : h >= 'A' && h <= 'F' ? unsigned(h - 'A' + 10)
                                                    : 0u;
      value = value * 16 + digit;
    }
    return value;
  }

  // After "\u": one code point, joining a UTF-16 surrogate pair when the text has one.
  unsigned read_code_point() {
    const unsigned first = read_hex4();
    if (first >= 0xD800 && first <= 0xDBFF && text_.substr(pos_, 2) == "\\u") {
      pos_ += 2;
      const unsigned second = read_hex4();
      return 0x10000 + ((first - 0xD800) << 10) + (second - 0xDC00);
    }
    return first;
  }

  static void append_utf8(std::string& out, unsigned cp) {
    const auto byte = [&out](unsigned b) { out += static_cast<char>(b); };
    if (cp < 0x80) {
      byte(cp);
    } else if (cp < 0x800) {
      byte(0xC0 | (cp >> 6));
      byte(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      byte(0xE0 | (cp >> 12));
      byte(0x80 | ((cp >> 6) & 0x3F));
      byte(0x80 | (cp & 0x3F));
    } else {
      byte(0xF0 | (cp >> 18));
      byte(0x80 | ((cp >> 12) & 0x3F));
      byte(0x80 | ((cp >> 6) & 0x3F));
      byte(0x80 | (cp & 0x3F));
    }
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

// RFC 6901 tokens of a pointer; nullopt when it is not a pointer.
std::optional<std::vector<std::string>> pointer_tokens(std::string_view pointer) {
  std::vector<std::string> tokens;
  if (pointer.empty()) return tokens;
  if (pointer.front() != '/') return std::nullopt;
  std::string token;
  for (std::size_t i = 1; i <= pointer.size(); ++i) {
    if (i == pointer.size() || pointer[i] == '/') {
      tokens.push_back(std::move(token));
      token.clear();
    } else if (pointer[i] == '~' && i + 1 < pointer.size() &&
               (pointer[i + 1] == '0' || pointer[i + 1] == '1')) {
      token += pointer[++i] == '0' ? '~' : '/';
    } else {
      token += pointer[i];
    }
  }
  return tokens;
}

std::optional<std::size_t> array_index(std::string_view token) {
  if (token.empty() || token.size() > 18 || (token.size() > 1 && token.front() == '0')) return std::nullopt;
  std::size_t value = 0;
  for (const char c : token) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + std::size_t(c - '0');
  }
  return value;
}

// Moves `scanner` from the '{' of an object to the value of its last member called `key`.
bool enter_member(Scanner& scanner, const std::string& key) {
  scanner.advance();
  std::optional<std::size_t> found;
  while (true) {
    scanner.skip_whitespace();
    if (scanner.at('}')) break;
    const auto name = scanner.read_string();
    if (!name) return false;
    scanner.skip_whitespace();
    if (!scanner.at(':')) return false;
    scanner.advance();
    scanner.skip_whitespace();
    if (*name == key) found = scanner.pos();
    if (!scanner.skip_value()) return false;
    scanner.skip_whitespace();
    if (scanner.at(',')) {
      scanner.advance();
      continue;
    }
    if (!scanner.at('}')) return false;
    break;
  }
  if (!found) return false;
  scanner.seek(*found);
  return true;
}

// Moves `scanner` from the '[' of an array to its element `index`.
bool enter_element(Scanner& scanner, std::size_t index) {
  scanner.advance();
  for (std::size_t i = 0;; ++i) {
    scanner.skip_whitespace();
    if (scanner.at(']')) return false;
    if (i == index) return true;
    if (!scanner.skip_value()) return false;
    scanner.skip_whitespace();
    if (!scanner.at(',')) return false;
    scanner.advance();
  }
}

// nlohmann's what() is "[json.exception.parse_error.101] parse error at line 2, column 6: <why>".
// The position is reported separately, so only <why> is kept, with its "last read: '...'" excerpt
// cut to its end: an unterminated string would otherwise quote the rest of the file.
std::string parse_error_reason(const std::string& what) {
  std::string reason = what;
  if (const auto prefix = reason.find("parse error"); prefix != std::string::npos) {
    if (const auto colon = reason.find(": ", prefix); colon != std::string::npos)
      reason = reason.substr(colon + 2);
  }
  constexpr std::string_view kLastRead = "last read: '";
  constexpr std::size_t kMaxExcerpt = 40;
  const auto start = reason.find(kLastRead);
  if (start == std::string::npos) return reason;
  const std::size_t excerpt_begin = start + kLastRead.size();
  auto excerpt_end = reason.find("'; expected", excerpt_begin);
  if (excerpt_end == std::string::npos) excerpt_end = reason.rfind('\'');
  if (excerpt_end == std::string::npos || excerpt_end < excerpt_begin) return reason;
  if (excerpt_end - excerpt_begin > kMaxExcerpt)
    reason.replace(excerpt_begin, excerpt_end - excerpt_begin,
                   "..." + reason.substr(excerpt_end - kMaxExcerpt, kMaxExcerpt));
  return reason;
}

// nlohmann reports a number too large for a double ("number overflow parsing '1e999'") without
// a position; the offending token is found in the text instead.
std::optional<std::size_t> find_number_token(std::string_view text, const std::string& what) {
  const auto open = what.find('\'');
  const auto close = what.rfind('\'');
  if (open == std::string::npos || close <= open + 1) return std::nullopt;
  const std::string token = what.substr(open + 1, close - open - 1);
  const auto is_number_char = [](char c) {
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
  };
  for (auto at = text.find(token); at != std::string_view::npos; at = text.find(token, at + 1)) {
    const bool starts = at == 0 || !is_number_char(text[at - 1]);
    const bool ends = at + token.size() == text.size() || !is_number_char(text[at + token.size()]);
    if (starts && ends) return at;
  }
  return std::nullopt;
}

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string joined(std::initializer_list<std::string_view> names) {
  std::string out;
  for (const auto name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

}  // namespace

TextPosition position_of_offset(std::string_view text, std::size_t byte_offset) {
  TextPosition position;
  const std::size_t end = std::min(byte_offset, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++position.line;
      position.column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++position.column;  // continuation bytes belong to the code point before them
    }
  }
  return position;
}

std::optional<TextPosition> locate_json_value(std::string_view json_text, std::string_view pointer) {
  const auto tokens = pointer_tokens(pointer);
  if (!tokens) return std::nullopt;
  Scanner scanner(json_text);
  scanner.skip_whitespace();
  for (const auto& token : *tokens) {
    if (scanner.at('{')) {
      if (!enter_member(scanner, token)) return std::nullopt;
    } else if (scanner.at('[')) {
      const auto index = array_index(token);
      if (!index || !enter_element(scanner, *index)) return std::nullopt;
    } else {
      return std::nullopt;
    }
  }
  if (scanner.pos() >= json_text.size()) return std::nullopt;
  return position_of_offset(json_text, scanner.pos());
}

JsonPath JsonPath::key(std::string name) const {
  JsonPath path = *this;
  path.segments_.emplace_back(std::move(name));
  return path;
}

JsonPath JsonPath::index(std::size_t i) const {
  JsonPath path = *this;
  path.segments_.emplace_back(i);
  return path;
}

std::string JsonPath::pointer() const {
  std::string out;
  for (const auto& segment : segments_) {
    out += '/';
    if (const auto* name = std::get_if<std::string>(&segment)) {
      for (const char c : *name) {
        if (c == '~')
          out += "~0";
        else if (c == '/')
          out += "~1";
        else
          out += c;
      }
    } else {
      out += std::to_string(std::get<std::size_t>(segment));
    }
  }
  return out;
}

std::string JsonPath::dotted() const {
  std::string out;
  for (const auto& segment : segments_) {
    if (const auto* name = std::get_if<std::string>(&segment)) {
      if (!out.empty()) out += '.';
      out += *name;
    } else {
      out += '[' + std::to_string(std::get<std::size_t>(segment)) + ']';
    }
  }
  return out;
}

namespace {

// Deeper than any scene, skeleton or curve file nests (they nest four or five levels); the
// readers that walk a document recurse per level, so a hostile depth must stop here.
constexpr int kMaxJsonDepth = 128;

// The offset of the bracket that opens level kMaxJsonDepth + 1, outside strings, if any.
std::optional<std::size_t> too_deep(std::string_view text) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::nullopt;
}

}  // namespace

JsonSource::JsonSource(std::string_view text, std::string source_name)
    : text_(text), source_name_(std::move(source_name)) {
  if (const auto at = too_deep(text_)) {
    const TextPosition where = position_of_offset(text_, *at);
    throw InputError(source_name_ + ':' + std::to_string(where.line) + ':' + std::to_string(where.column) +
                     ": expected arrays and objects nested at most " + std::to_string(kMaxJsonDepth) +
                     " deep, got deeper");
  }
  try {
    root_ = nlohmann::json::parse(text_);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;  // e.byte is 1-based
    const TextPosition at = position_of_offset(text_, offset);
    throw InputError(source_name_ + ':' + std::to_string(at.line) + ':' + std::to_string(at.column) +
                     ": malformed JSON: " + parse_error_reason(e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    std::string where = source_name_ + ": ";
    if (const auto offset = find_number_token(text_, e.what())) {
      const TextPosition at = position_of_offset(text_, *offset);
      where = source_name_ + ':' + std::to_string(at.line) + ':' + std::to_string(at.column) + ": ";
    }
    const std::string what = e.what();
    const auto bracket = what.find("] ");
    throw InputError(
        where + "number out of range: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)));
  }
}

std::string JsonSource::where(const JsonPath& path) const {
  const auto at = locate_json_value(text_, path.pointer());
  if (!at) return source_name_ + ": ";
  return source_name_ + ':' + std::to_string(at->line) + ':' + std::to_string(at->column) + ": ";
}

void JsonSource::fail(const JsonPath& path, const std::string& what) const {
  throw InputError(where(path) + (path.empty() ? what : path.dotted() + ": " + what));
}

JsonField::JsonField(const JsonSource& source, const nlohmann::json& value, JsonPath path)
    : source_(&source), value_(&value), path_(std::move(path)) {}

void JsonField::fail(const std::string& what) const { source_->fail(path_, what); }

std::string JsonField::shown() const {
  constexpr std::size_t kMaxShown = 48;
  if (value_->is_number_float() && !std::isfinite(value_->get<double>()))
    return value_->get<double>() > 0 ? "inf" : "-inf";
  std::string text = value_->dump();
  if (text.size() > kMaxShown) text = text.substr(0, kMaxShown - 3) + "...";
  return text;
}

void JsonField::expect_object(std::initializer_list<std::string_view> allowed) const {
  if (!value_->is_object()) fail("expected an object, got " + shown());
  for (const auto& [key, member] : value_->items()) {
    bool known = false;
    for (const auto name : allowed) known = known || name == key;
    if (!known) source_->fail(path_.key(key), "unknown field; allowed fields: " + joined(allowed));
  }
}

std::optional<JsonField> JsonField::member(std::string_view name) const {
  const auto it = value_->find(name);
  if (it == value_->end()) return std::nullopt;
  return JsonField(*source_, *it, path_.key(std::string(name)));
}

JsonField JsonField::required(std::string_view name) const {
  auto field = member(name);
  if (!field) fail("missing required field \"" + std::string(name) + '"');
  return *std::move(field);
}

std::vector<JsonField> JsonField::elements() const {
  if (!value_->is_array()) fail("expected an array, got " + shown());
  std::vector<JsonField> out;
  out.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i) out.emplace_back(*source_, (*value_)[i], path_.index(i));
  return out;
}

std::string JsonField::as_string() const {
  if (!value_->is_string()) fail("expected a string, got " + shown());
  return value_->get<std::string>();
}

bool JsonField::as_bool() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + shown());
  return value_->get<bool>();
}

float JsonField::as_float() const {
  if (!value_->is_number()) fail("expected a number, got " + shown());
  const double value = value_->get<double>();
  if (!std::isfinite(value) || std::abs(value) > double(kMaxMagnitude))
    fail("expected a finite number of magnitude at most " + format_number(kMaxMagnitude) + ", got " + shown());
  return static_cast<float>(value);
}

float JsonField::as_float_in(float min, float max) const {
  const float value = as_float();
  if (value < min || value > max)
    fail("expected a number in [" + format_number(min) + ", " + format_number(max) + "], got " + shown());
  return value;
}

float JsonField::as_positive_float() const {
  const float value = as_float();
  if (value <= 0.0f) fail("expected a positive number, got " + shown());
  return value;
}

float JsonField::as_non_negative_float() const {
  const float value = as_float();
  if (value < 0.0f) fail("expected a non-negative number, got " + shown());
  return value;
}

std::int64_t JsonField::as_integer(std::int64_t min, std::int64_t max, std::string_view expected) const {
  std::optional<std::int64_t> value;
  if (value_->is_number_unsigned()) {
    const auto u = value_->get<std::uint64_t>();
    value = u > std::uint64_t(std::numeric_limits<std::int64_t>::max())
                ? std::numeric_limits<std::int64_t>::max()
                : std::int64_t(u);
  } else if (value_->is_number_integer()) {
    value = value_->get<std::int64_t>();
  } else if (value_->is_number_float()) {
    // 1e3 and 300.0 are integers written as floats; beyond ±2^62 the answer is "too large" anyway.
    const double d = value_->get<double>();
    if (std::isfinite(d) && d == std::floor(d))
      value = std::abs(d) < 0x1p62 ? std::int64_t(d)
                                   : (d > 0 ? std::numeric_limits<std::int64_t>::max()
                                            : std::numeric_limits<std::int64_t>::min());
  }
  if (!value || *value < min) fail("expected " + std::string(expected) + ", got " + shown());
  if (*value > max) fail("expected at most " + std::to_string(max) + ", got " + shown());
  return *value;
}

std::uint64_t JsonField::as_unsigned() const {
  if (value_->is_number_unsigned()) return value_->get<std::uint64_t>();
  if (value_->is_number_float()) {
    const double d = value_->get<double>();
    if (std::isfinite(d) && d >= 0.0 && d == std::floor(d) && d < 0x1p64) return std::uint64_t(d);
  }
  fail("expected a non-negative integer, got " + shown());
}

glm::vec3 JsonField::as_vec3() const {
  if (!value_->is_array() || value_->size() != 3)
    fail("expected an array of 3 numbers [x, y, z], got " + shown());
  const auto xyz = elements();
  return {xyz[0].as_float(), xyz[1].as_float(), xyz[2].as_float()};
}

glm::vec3 JsonField::as_color() const {
  if (!value_->is_array() || value_->size() != 3)
    fail("expected an array of 3 numbers [r, g, b] in [0, 1], got " + shown());
  const auto rgb = elements();
  return {rgb[0].as_float_in(0.0f, 1.0f), rgb[1].as_float_in(0.0f, 1.0f), rgb[2].as_float_in(0.0f, 1.0f)};
}

}  // namespace crowd::retarget
