#include "engine/viewer/input_script.h"

#include <GLFW/glfw3.h>

#include <cctype>
#include <charconv>
#include <sstream>

#include "retarget/scene/input_error.h"
#include "retarget/scene/text_file.h"

namespace crowd::engine::viewer {
namespace {

struct Line {
  const std::string& source;
  int number;
  [[noreturn]] void fail(const std::string& what) const {
    throw retarget::InputError(source + ":" + std::to_string(number) + ": " + what);
  }
};

template <typename T>
T number(const Line& line, const std::string& word, const char* what) {
  T value{};
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc() || end != word.data() + word.size())
    line.fail(std::string("expected ") + what + ", got \"" + word + "\"");
  return value;
}

int mouse_button(const Line& line, const std::string& word) {
  if (word == "left") return kMouseLeft;
  if (word == "right") return kMouseRight;
  if (word == "middle") return kMouseMiddle;
  line.fail("expected a mouse button (left, right or middle), got \"" + word + "\"");
}

}  // namespace

int key_from_name(std::string_view name) {
  if (name.size() == 1) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
    if (c >= 'A' && c <= 'Z') return GLFW_KEY_A + (c - 'A');
    if (c >= '0' && c <= '9') return GLFW_KEY_0 + (c - '0');
    if (c == '[') return GLFW_KEY_LEFT_BRACKET;
    if (c == ']') return GLFW_KEY_RIGHT_BRACKET;
  }
  struct Named {
    std::string_view name;
    int key;
  };
  static constexpr Named kNames[] = {
      {"space", GLFW_KEY_SPACE}, {"escape", GLFW_KEY_ESCAPE}, {"enter", GLFW_KEY_ENTER}, {"tab", GLFW_KEY_TAB},
      {"left", GLFW_KEY_LEFT},   {"right", GLFW_KEY_RIGHT},   {"up", GLFW_KEY_UP},       {"down", GLFW_KEY_DOWN},
      {"period", GLFW_KEY_PERIOD}, {"comma", GLFW_KEY_COMMA}, {"minus", GLFW_KEY_MINUS}, {"equal", GLFW_KEY_EQUAL},
  };
  for (const auto& n : kNames)
    if (n.name == name) return n.key;
  return -1;
}

std::vector<ScriptedEvent> parse_input_script(std::string_view text, const std::string& source) {
  std::vector<ScriptedEvent> events;
  std::istringstream in{std::string(text)};
  std::string raw;
  int number_of_line = 0;
  while (std::getline(in, raw)) {
    ++number_of_line;
    const Line line{source, number_of_line};
    if (const auto hash = raw.find('#'); hash != std::string::npos) raw.erase(hash);
    std::istringstream words(raw);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;
    if (w.size() < 2) line.fail("expected FRAME EVENT [ARGUMENTS], got \"" + w[0] + "\"");
    ScriptedEvent scripted;
    scripted.frame = number<int>(line, w[0], "a frame number");
    if (scripted.frame < 0) line.fail("expected a frame number >= 0, got " + w[0]);
    if (!events.empty() && scripted.frame < events.back().frame)
      line.fail("frame " + w[0] + " comes before the previous line's frame " + std::to_string(events.back().frame));
    InputEvent& e = scripted.event;
    const std::string& kind = w[1];
    const auto expect_arguments = [&](std::size_t low, std::size_t high, const char* usage) {
      if (w.size() - 2 < low || w.size() - 2 > high) line.fail(std::string("expected \"FRAME ") + usage + "\"");
    };
    // The optional fourth word of press, release and key.
    const auto optional_shift = [&](const char* after) {
      if (w.size() < 4) return false;
      if (w[3] != "shift") line.fail(std::string("expected \"shift\" or nothing after the ") + after + ", got \"" + w[3] + "\"");
      return true;
    };
    if (kind == "move") {
      expect_arguments(2, 2, "move X Y");
      e.kind = InputKind::Move;
      e.position = {number<float>(line, w[2], "a pixel x"), number<float>(line, w[3], "a pixel y")};
    } else if (kind == "plane") {
      expect_arguments(2, 2, "plane X Y");
      e.kind = InputKind::PlaneMove;
      e.position = {number<float>(line, w[2], "metres x"), number<float>(line, w[3], "metres y")};
    } else if (kind == "press" || kind == "release") {
      expect_arguments(1, 2, "press|release left|right|middle [shift]");
      e.kind = kind == "press" ? InputKind::Press : InputKind::Release;
      e.button = mouse_button(line, w[2]);
      e.shift = optional_shift("button");
    } else if (kind == "scroll") {
      expect_arguments(1, 1, "scroll STEPS");
      e.kind = InputKind::Scroll;
      e.scroll = number<float>(line, w[2], "wheel steps");
    } else if (kind == "key") {
      expect_arguments(1, 2, "key NAME [shift]");
      e.kind = InputKind::Key;
      e.key = key_from_name(w[2]);
      if (e.key < 0) line.fail("unknown key \"" + w[2] + "\" (a letter, digit, space, escape, enter, tab, arrows, period, comma, minus, equal, [ or ])");
      e.shift = optional_shift("key");
    } else if (kind == "resize") {
      expect_arguments(2, 2, "resize W H");
      e.kind = InputKind::Resize;
      e.width = number<int>(line, w[2], "a width in pixels");
      e.height = number<int>(line, w[3], "a height in pixels");
      if (e.width < 1 || e.height < 1 || e.width > 16384 || e.height > 16384)
        line.fail("expected a size in 1 … 16384 pixels, got " + w[2] + " x " + w[3]);
    } else {
      line.fail("unknown event \"" + kind + "\" (move, plane, press, release, scroll, key or resize)");
    }
    events.push_back(scripted);
  }
  return events;
}

std::vector<ScriptedEvent> load_input_script(const std::filesystem::path& path) {
  return parse_input_script(retarget::read_text_file(path, "input script"), path.string());
}

}  // namespace crowd::engine::viewer
