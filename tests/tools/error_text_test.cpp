// The one-line error: control characters escaped, and CLI11's parse errors in the user's terms.
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include "tools/error_text.h"

namespace {

using crowd::tools::parse_error_line;
using crowd::tools::printable;
using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(Printable, EscapesEveryControlCharacterAndKeepsTheRest) {
  EXPECT_EQ(printable("plain text, é ü"), "plain text, é ü");
  EXPECT_EQ(printable("\x1b[31mred\x07\n"), "\\x1b[31mred\\x07\\x0a");
  EXPECT_EQ(printable(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(printable("\x1f\x20\x7e\x7f"), "\\x1f ~\\x7f");  // the boundaries of the printable range
}

// A small `crowd`: a subcommand with an integer option, a text option with a short name, and a
// required positional, like the real ones.
struct MiniCrowd {
  CLI::App app{"test", "crowd"};
  CLI::App* curve = nullptr;
  int k = 2;
  std::string path, output;
  MiniCrowd() {
    app.require_subcommand(1);
    curve = app.add_subcommand("curve", "curves");
    curve->add_option("input", path, "the curve")->required();
    curve->add_option("--k", k, "neighbours");
    curve->add_option("-o,--output", output, "where");
    app.add_subcommand("render", "frames");
  }
  std::string error_for(std::vector<std::string> args) {
    std::vector<const char*> argv = {"crowd"};
    for (const auto& a : args) argv.push_back(a.c_str());
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& error) {
      return parse_error_line(app, error);
    }
    return "parsed";
  }
};

TEST(ParseErrorLine, NamesTheOptionAsTypedAndWhatWasExpected) {
  EXPECT_EQ(MiniCrowd().error_for({"curve", "c.csv", "--k", "abc"}), "crowd: --k: expected an integer, got abc");
  EXPECT_EQ(MiniCrowd().error_for({"curve", "c.csv", "--k"}), "crowd: --k: expected an integer after it, got none");
  EXPECT_EQ(MiniCrowd().error_for({"curve", "c.csv", "-o", "a", "-o", "b"}),
            "crowd: -o/--output: expected once, given more than once");
}

TEST(ParseErrorLine, SaysWhichCommandsHelpListsWhatItTakes) {
  EXPECT_EQ(MiniCrowd().error_for({"curve", "c.csv", "--bogus"}),
            "crowd: --bogus: not an option or argument of crowd curve; `crowd curve --help` lists what it takes");
  EXPECT_EQ(MiniCrowd().error_for({"curve"}), "crowd: input: required, got none; `crowd curve --help` lists what it takes");
  EXPECT_THAT(MiniCrowd().error_for({}), StartsWith("crowd: expected a command (curve, render)"));
  EXPECT_THAT(MiniCrowd().error_for({"frobnicate"}), StartsWith("crowd: frobnicate: expected a command (curve, render)"));
}

TEST(ParseErrorLine, IsOneLineWithControlCharactersEscaped) {
  const std::string line = MiniCrowd().error_for({"curve", "c.csv", "--k", "1\x1b[2J\n2"});
  EXPECT_THAT(line, HasSubstr("got 1\\x1b[2J\\x0a2"));
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(line.find('\x1b'), std::string::npos);
}

}  // namespace
