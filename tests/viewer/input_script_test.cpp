// The input script format: every event, and errors naming the file and line.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "engine/viewer/input_script.h"
#include "retarget/scene/input_error.h"

namespace {

using namespace crowd::engine::viewer;

TEST(InputScript, ReadsEveryEvent) {
  const auto events = parse_input_script(
      "# a comment\n"
      "\n"
      "0 move 10 20.5\n"
      "0 press left shift   # trailing comment\n"
      "3 release right\n"
      "3 scroll -2\n"
      "4 key F\n"
      "4 key period shift\n"
      "9 key ]\n"
      "10 resize 800 450\r\n"
      "11 plane 0.25 -0.1\n",
      "s.txt");
  ASSERT_EQ(events.size(), 9u);
  EXPECT_EQ(events[8].event.kind, InputKind::PlaneMove);
  EXPECT_FLOAT_EQ(events[8].event.position.x, 0.25f);
  EXPECT_EQ(events[0].frame, 0);
  EXPECT_EQ(events[0].event.kind, InputKind::Move);
  EXPECT_FLOAT_EQ(events[0].event.position.y, 20.5f);
  EXPECT_EQ(events[1].event.kind, InputKind::Press);
  EXPECT_EQ(events[1].event.button, kMouseLeft);
  EXPECT_TRUE(events[1].event.shift);
  EXPECT_EQ(events[2].event.kind, InputKind::Release);
  EXPECT_EQ(events[2].event.button, kMouseRight);
  EXPECT_FLOAT_EQ(events[3].event.scroll, -2.0f);
  EXPECT_EQ(events[4].event.key, GLFW_KEY_F);
  EXPECT_EQ(events[5].event.key, GLFW_KEY_PERIOD);
  EXPECT_TRUE(events[5].event.shift);
  EXPECT_EQ(events[6].event.key, GLFW_KEY_RIGHT_BRACKET);
  EXPECT_EQ(events[7].event.kind, InputKind::Resize);
  EXPECT_EQ(events[7].event.width, 800);
  EXPECT_EQ(events[7].frame, 10);
}

void expect_error(const char* text, const char* where, const char* what) {
  try {
    parse_input_script(text, "s.txt");
    FAIL() << "accepted: " << text;
  } catch (const crowd::retarget::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(where), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST(InputScript, NamesTheLineOfEveryMistake) {
  expect_error("0 move 1 2\n0 jump\n", "s.txt:2:", "unknown event \"jump\"");
  expect_error("5 move 1 2\n4 move 1 2\n", "s.txt:2:", "comes before");
  expect_error("x move 1 2\n", "s.txt:1:", "a frame number");
  expect_error("-1 move 1 2\n", "s.txt:1:", ">= 0");
  expect_error("0 move 1\n", "s.txt:1:", "FRAME move X Y");
  expect_error("0 move 1 y\n", "s.txt:1:", "a pixel y");
  expect_error("0 press thumb\n", "s.txt:1:", "a mouse button");
  expect_error("0 key hyper\n", "s.txt:1:", "unknown key \"hyper\"");
  expect_error("0 resize 0 10\n", "s.txt:1:", "1 … 16384");
  expect_error("7\n", "s.txt:1:", "FRAME EVENT");
}

TEST(InputScript, KeyNames) {
  EXPECT_EQ(key_from_name("a"), GLFW_KEY_A);
  EXPECT_EQ(key_from_name("R"), GLFW_KEY_R);
  EXPECT_EQ(key_from_name("7"), GLFW_KEY_7);
  EXPECT_EQ(key_from_name("space"), GLFW_KEY_SPACE);
  EXPECT_EQ(key_from_name("escape"), GLFW_KEY_ESCAPE);
  EXPECT_EQ(key_from_name("["), GLFW_KEY_LEFT_BRACKET);
  EXPECT_EQ(key_from_name("Space"), -1) << "names are lower case";
}

}  // namespace
