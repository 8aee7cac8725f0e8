// Reading BVH text into a BvhMotion. The hierarchy is read token by token (the dialects differ in
// layout, not in order), the motion line by line (a row is one frame, so a short row is caught on
// its own line rather than pulling values from the next).
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <unordered_map>

#include "assets/bvh.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/physical_limits.h"
#include "retarget/scene/text_file.h"

namespace crowd::assets {
namespace {

// More joints than any character has (a GPU kind holds 64): the reader's recursion stays shallow.
constexpr std::size_t kMaxJoints = 1024;


using retarget::InputError;

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
constexpr std::array<std::string_view, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                           "Xrotation", "Yrotation", "Zrotation"};

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

bool same_word(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

std::vector<std::string_view> words(std::string_view text) {
  std::vector<std::string_view> out;
  for (;;) {
    text = trimmed(text);
    if (text.empty()) return out;
    std::size_t end = 0;
    while (end < text.size() && !blank(text[end])) ++end;
    out.push_back(text.substr(0, end));
    text.remove_prefix(end);
  }
}

std::string shown(std::string_view token) {
  constexpr std::size_t kMaxShown = 32;
  std::string text = "\"";
  text.append(token.substr(0, kMaxShown));
  text.append(token.size() > kMaxShown ? "...\"" : "\"");
  return text;
}

std::optional<BvhChannel> channel_named(std::string_view name) {
  for (std::size_t i = 0; i < kChannelNames.size(); ++i)
    if (same_word(name, kChannelNames[i])) return static_cast<BvhChannel>(i);
  return std::nullopt;
}

// std::from_chars, plus the leading '+' that strtod-based writers may emit; nullopt unless the
// whole text is one finite float of magnitude at most kMaxMagnitude, the range of every input
// (retarget/scene/physical_limits.h): offsets in any mocap unit and angles in degrees are far inside it.
std::optional<float> finite_float(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  float value = 0.0f;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value) ||
      std::abs(value) > retarget::kMaxMagnitude)
    return std::nullopt;
  return value;
}

std::optional<int> whole_number(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

struct Token {
  std::string_view text;  // empty at the end of the file
  int line = 0;
};

class BvhReader {
 public:
  BvhReader(std::string_view text, const std::string& source) : source_(source) {
    if (text.starts_with(kByteOrderMark)) text.remove_prefix(kByteOrderMark.size());
    while (!text.empty()) {
      const std::size_t newline = text.find('\n');
      lines_.push_back(text.substr(0, newline));
      if (newline == std::string_view::npos) break;
      text.remove_prefix(newline + 1);
    }
  }

  BvhMotion read() {
    expect_keyword("HIERARCHY", "at the start of the file");
    const Token root = next();
    if (same_word(root.text, "MOTION")) fail(root.line, "expected ROOT, got MOTION (an empty hierarchy)");
    if (!same_word(root.text, "ROOT")) fail(root.line, "expected ROOT after HIERARCHY, got " + shown_token(root));
    read_joint(-1, root);
    const Token after = next();
    if (same_word(after.text, "ROOT"))
      fail(after.line, "expected MOTION, got a second ROOT (a BVH here has one root; the first is \"" +
                           motion_.joints.front().name + "\")");
    if (!same_word(after.text, "MOTION"))
      fail(after.line, "expected MOTION after the hierarchy, got " + shown_token(after));
    if (const auto rest = trimmed(rest_of_line()); !rest.empty())
      fail(after.line, "expected nothing after MOTION on its line, got " + shown(rest));
    read_motion(after.line);
    return std::move(motion_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(source_ + ":" + std::to_string(line) + ": " + what);
  }

  int last_line() const { return std::max(1, static_cast<int>(lines_.size())); }

  std::string shown_token(const Token& token) const {
    return token.text.empty() ? "the end of the file" : shown(token.text);
  }

  // The next blank-separated token, crossing lines.
  Token next() {
    while (line_ < lines_.size()) {
      const std::string_view line = lines_[line_];
      while (column_ < line.size() && blank(line[column_])) ++column_;
      if (column_ == line.size()) {
        ++line_;
        column_ = 0;
        continue;
      }
      const std::size_t begin = column_;
      while (column_ < line.size() && !blank(line[column_])) ++column_;
      return {line.substr(begin, column_ - begin), static_cast<int>(line_) + 1};
    }
    return {{}, last_line()};
  }

  // What is left of the line the last token came from; the next token starts on the next line.
  std::string_view rest_of_line() {
    if (line_ >= lines_.size()) return {};
    const std::string_view rest = lines_[line_].substr(column_);
    ++line_;
    column_ = 0;
    return rest;
  }

  void expect_keyword(std::string_view keyword, const std::string& where) {
    const Token token = next();
    if (!same_word(token.text, keyword))
      fail(token.line, "expected " + std::string(keyword) + " " + where + ", got " + shown_token(token));
  }

  float read_offset_value(const std::string& owner) {
    const Token token = next();
    const auto value = finite_float(token.text);
    if (!value) fail(token.line, "OFFSET of " + owner + ": expected a finite number of magnitude at most 1e6, got " + shown_token(token));
    return *value;
  }

  void add_name(const std::string& name, int line, const std::string& what) {
    const auto [it, added] = name_lines_.emplace(name, line);
    if (!added)
      fail(line, what + " \"" + name + "\", repeats a name first given on line " + std::to_string(it->second) +
                     "; joint names must be unique (a joint has at most one End Site)");
  }

  // ROOT or JOINT `keyword` (its name is the rest of the line), or End Site, through its '}'.
  void read_joint(int parent, const Token& keyword) {
    // Each nesting level is a call: a hierarchy deeper or larger than any skeleton is refused
    // with its line instead of exhausting the stack (CMU's clips have 38 joints, 9 deep).
    if (motion_.joints.size() >= kMaxJoints)
      fail(keyword.line, "expected at most " + std::to_string(kMaxJoints) + " joints in the hierarchy, got more");
    BvhJoint joint;
    joint.parent = parent;
    bool brace_read = false;
    std::string owner;
    if (same_word(keyword.text, "End")) {
      const std::string& parent_name = motion_.joints[static_cast<std::size_t>(parent)].name;
      joint.end_site = true;
      joint.name = parent_name + "_end";
      owner = "the End Site of \"" + parent_name + "\"";
      add_name(joint.name, keyword.line, owner + ", named");
    } else {
      const std::string_view line = trimmed(rest_of_line());
      std::string_view name = line;
      if (name.ends_with('{')) {
        name = trimmed(name.substr(0, name.size() - 1));
        brace_read = true;
      }
      if (name.empty()) fail(keyword.line, "expected a joint name after " + std::string(keyword.text) + ", got none");
      // Written back, a name's own final '{' would open the block.
      if (name.ends_with('{'))
        fail(keyword.line, "expected a joint name and at most one '{' after " + std::string(keyword.text) + ", got " +
                               shown(line));
      joint.name = std::string(name);
      owner = "\"" + joint.name + "\"";
      add_name(joint.name, keyword.line, "the joint");
    }
    const std::string block = joint.end_site ? owner : std::string(keyword.text) + " " + owner;
    if (!brace_read) {
      const Token open = next();
      if (open.text != "{") fail(open.line, "expected '{' opening " + block + ", got " + shown_token(open));
    }
    expect_keyword("OFFSET", "in " + block);
    for (int axis = 0; axis < 3; ++axis) joint.offset[axis] = read_offset_value(owner);
    if (!joint.end_site) read_channels(joint, owner);

    const int index = static_cast<int>(motion_.joints.size());
    motion_.joints.push_back(std::move(joint));
    for (;;) {
      const Token token = next();
      if (token.text == "}") return;
      if (motion_.joints[static_cast<std::size_t>(index)].end_site)
        fail(token.line, "expected '}' closing " + block + " (line " + std::to_string(keyword.line) +
                             ", an End Site has only an OFFSET), got " + shown_token(token));
      if (same_word(token.text, "JOINT")) {
        read_joint(index, token);
      } else if (same_word(token.text, "End")) {
        const Token site = next();
        if (!same_word(site.text, "Site")) fail(site.line, "expected End Site, got End " + shown_token(site));
        read_joint(index, token);
      } else {
        fail(token.line, "expected JOINT, End Site or '}' closing " + block + " (line " +
                             std::to_string(keyword.line) + "), got " + shown_token(token));
      }
    }
  }

  void read_channels(BvhJoint& joint, const std::string& owner) {
    expect_keyword("CHANNELS", "after the OFFSET of " + owner);
    const int line = static_cast<int>(line_) + 1;
    const auto names = words(rest_of_line());
    const auto count = names.empty() ? std::nullopt : whole_number(names.front());
    if (!count)
      fail(line, "CHANNELS of " + owner + ": expected a channel count, got " +
                     (names.empty() ? std::string("none") : shown(names.front())));
    if (*count != 3 && *count != 6)
      fail(line, "CHANNELS of " + owner + ": expected 3 or 6 channels, got " + std::to_string(*count));
    if (names.size() - 1 != static_cast<std::size_t>(*count))
      fail(line, "CHANNELS " + std::to_string(*count) + " of " + owner + ": expected " + std::to_string(*count) +
                     " channel names on the line, got " + std::to_string(names.size() - 1));
    for (std::size_t i = 1; i < names.size(); ++i) {
      const auto channel = channel_named(names[i]);
      if (!channel)
        fail(line, "CHANNELS of " + owner + ": unknown channel " + shown(names[i]) +
                       "; expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation");
      if (std::find(joint.channels.begin(), joint.channels.end(), *channel) != joint.channels.end())
        fail(line, "CHANNELS of " + owner + ": channel " + shown(names[i]) + " given twice");
      joint.channels.push_back(*channel);
    }
    channel_count_ += joint.channels.size();
  }

  // The next line with something on it, or nullopt at the end of the file.
  std::optional<std::size_t> next_filled_line() {
    while (line_ < lines_.size() && trimmed(lines_[line_]).empty()) ++line_;
    if (line_ == lines_.size()) return std::nullopt;
    return line_++;
  }

  struct Labelled {
    std::string_view value;
    int line = 0;
  };

  // The next line, "LABEL WORDS: VALUE" (words in any case and spacing); `expected` describes it.
  Labelled labelled(std::initializer_list<std::string_view> label, const std::string& expected, int after_line) {
    const auto index = next_filled_line();
    if (!index) fail(last_line(), "expected " + expected + " after line " + std::to_string(after_line) +
                                      ", got the end of the file");
    const std::string_view line = lines_[*index];
    const std::size_t colon = line.find(':');
    const auto key = words(line.substr(0, colon));
    if (colon == std::string_view::npos || !std::equal(key.begin(), key.end(), label.begin(), label.end(), same_word))
      fail(static_cast<int>(*index) + 1, "expected " + expected + ", got " + shown(trimmed(line)));
    return {trimmed(line.substr(colon + 1)), static_cast<int>(*index) + 1};
  }

  void read_motion(int motion_line) {
    const auto [frames_text, frames_line] = labelled({"Frames"}, "\"Frames: COUNT\"", motion_line);
    const auto frames = whole_number(frames_text);
    if (!frames || *frames < 1)
      fail(frames_line, "Frames: expected a whole number of frames >= 1, got " + shown(frames_text));
    const auto [time_text, time_line] = labelled({"Frame", "Time"}, "\"Frame Time: SECONDS\"", frames_line);
    const auto frame_time = finite_float(time_text);
    if (!frame_time || !(*frame_time > 0.0f))
      fail(time_line, "Frame Time: expected a finite number of seconds > 0, got " + shown(time_text));
    motion_.frame_count = *frames;
    motion_.frame_time = *frame_time;

    const std::size_t width = channel_count_;
    motion_.values.reserve(std::min(static_cast<std::size_t>(*frames), lines_.size()) * width);
    for (int frame = 0; frame < *frames; ++frame) {
      const auto index = next_filled_line();
      if (!index)
        fail(last_line(), "expected " + std::to_string(*frames) + " rows of motion (Frames on line " +
                              std::to_string(frames_line) + "), got " + std::to_string(frame));
      const int line = static_cast<int>(*index) + 1;
      const auto cells = words(lines_[*index]);
      if (cells.size() != width)
        fail(line, "frame " + std::to_string(frame) + ": expected " + std::to_string(width) +
                       " values (one per channel), got " + std::to_string(cells.size()));
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const auto value = finite_float(cells[c]);
        if (!value)
          fail(line, "frame " + std::to_string(frame) + ", value " + std::to_string(c + 1) +
                         ": expected a finite number of magnitude at most 1e6, got " + shown(cells[c]));
        motion_.values.push_back(*value);
      }
    }
    if (const auto extra = next_filled_line())
      fail(static_cast<int>(*extra) + 1, "expected the end of the file after " + std::to_string(*frames) +
                                             " rows of motion (Frames on line " + std::to_string(frames_line) +
                                             "), got another row");
  }

  const std::string& source_;
  std::vector<std::string_view> lines_;  // without their '\n'; a '\r' before it is a blank
  std::size_t line_ = 0;
  std::size_t column_ = 0;
  std::size_t channel_count_ = 0;
  std::unordered_map<std::string, int> name_lines_;
  BvhMotion motion_;
};

}  // namespace

int BvhMotion::channel_count() const {
  std::size_t count = 0;
  for (const BvhJoint& joint : joints) count += joint.channels.size();
  return static_cast<int>(count);
}

std::span<const float> BvhMotion::frame(int index) const {
  if (index < 0 || index >= frame_count)
    throw std::out_of_range("BVH frame " + std::to_string(index) + " of " + std::to_string(frame_count));
  const auto width = static_cast<std::size_t>(channel_count());
  return std::span<const float>(values).subspan(static_cast<std::size_t>(index) * width, width);
}

int BvhMotion::find(std::string_view joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == joint_name) return static_cast<int>(i);
  return -1;
}

BvhMotion parse_bvh(std::string_view text, const std::string& source) { return BvhReader(text, source).read(); }

BvhMotion load_bvh(const std::filesystem::path& path) {
  return parse_bvh(retarget::read_text_file(path, "BVH file"), path.string());
}

}  // namespace crowd::assets
