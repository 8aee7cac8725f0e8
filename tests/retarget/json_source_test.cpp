#include "retarget/scene/json_source.h"

#include <cstddef>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"

namespace crowd::retarget {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::Optional;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

TextPosition at(int line, int column) { return {line, column}; }

TEST(PositionOfOffset, CountsLinesAndColumnsFromOne) {
  const std::string_view text = "ab\ncd\n\nx";
  EXPECT_EQ(position_of_offset(text, 0), at(1, 1));
  EXPECT_EQ(position_of_offset(text, 1), at(1, 2));
  EXPECT_EQ(position_of_offset(text, 2), at(1, 3));  // the newline itself ends line 1
  EXPECT_EQ(position_of_offset(text, 3), at(2, 1));
  EXPECT_EQ(position_of_offset(text, 6), at(3, 1));
  EXPECT_EQ(position_of_offset(text, 7), at(4, 1));
}

TEST(PositionOfOffset, PastTheEndIsJustAfterTheLastCharacter) {
  EXPECT_EQ(position_of_offset("ab\nc", 4), at(2, 2));
  EXPECT_EQ(position_of_offset("ab\nc", 100), at(2, 2));
  EXPECT_EQ(position_of_offset("", 0), at(1, 1));
}

TEST(PositionOfOffset, ColumnsCountCodePointsNotBytes) {
  const std::string_view text = "\"\xC3\xA9\xE2\x82\xAC\" x";  // "é€" x
  EXPECT_EQ(position_of_offset(text, text.find('x')), at(1, 6));
}

constexpr std::string_view kDocument = R"({
  "name": "demo",
  "characters": {
    "count": 3,
    "palette": [[1, 0, 0],
                [0, 1, 0], [0, 0, 1]],
    "a/b": {"~k": true},
    "text": "with \"quotes\" and } ] braces",
    "after": 5
  },
  "list": [{"x": 1}, {"x": 2}]
})";

TEST(LocateJsonValue, FindsNestedMembersAndArrayElements) {
  EXPECT_THAT(locate_json_value(kDocument, ""), Optional(at(1, 1)));
  EXPECT_THAT(locate_json_value(kDocument, "/name"), Optional(at(2, 11)));
  EXPECT_THAT(locate_json_value(kDocument, "/characters"), Optional(at(3, 17)));
  EXPECT_THAT(locate_json_value(kDocument, "/characters/count"), Optional(at(4, 14)));
  EXPECT_THAT(locate_json_value(kDocument, "/characters/palette"), Optional(at(5, 16)));
  EXPECT_THAT(locate_json_value(kDocument, "/characters/palette/0/1"), Optional(at(5, 21)));
  EXPECT_THAT(locate_json_value(kDocument, "/characters/palette/1"), Optional(at(6, 17)));
  EXPECT_THAT(locate_json_value(kDocument, "/characters/palette/2/2"), Optional(at(6, 35)));
  EXPECT_THAT(locate_json_value(kDocument, "/list/1/x"), Optional(at(11, 28)));
}

TEST(LocateJsonValue, SkipsStringsWithEscapesAndBrackets) {
  EXPECT_THAT(locate_json_value(kDocument, "/characters/text"), Optional(at(8, 13)));
  EXPECT_THAT(locate_json_value(kDocument, "/characters/after"), Optional(at(9, 14)));
}

TEST(LocateJsonValue, UnescapesPointerTokens) {
  EXPECT_THAT(locate_json_value(kDocument, "/characters/a~1b/~0k"), Optional(at(7, 19)));
}

TEST(LocateJsonValue, MatchesKeysWrittenWithEscapes) {
  EXPECT_THAT(locate_json_value(R"({"\u0063ount": 4, "t\tab": 5})", "/count"), Optional(at(1, 16)));
  EXPECT_THAT(locate_json_value(R"({"\u0063ount": 4, "t\tab": 5})", "/t\tab"), Optional(at(1, 28)));
  EXPECT_THAT(locate_json_value(R"({"\ud83d\ude00": 1})", "/\xF0\x9F\x98\x80"), Optional(at(1, 18)));
}

TEST(LocateJsonValue, LastOfRepeatedKeysWinsAsInNlohmann) {
  EXPECT_THAT(locate_json_value(R"({"a": 1, "a": 2})", "/a"), Optional(at(1, 15)));
}

TEST(LocateJsonValue, AbsentPathsGiveNothing) {
  EXPECT_EQ(locate_json_value(kDocument, "/missing"), std::nullopt);
  EXPECT_EQ(locate_json_value(kDocument, "/characters/palette/3"), std::nullopt);
  EXPECT_EQ(locate_json_value(kDocument, "/characters/palette/01"), std::nullopt);
  EXPECT_EQ(locate_json_value(kDocument, "/characters/palette/x"), std::nullopt);
  EXPECT_EQ(locate_json_value(kDocument, "/name/deeper"), std::nullopt);
  EXPECT_EQ(locate_json_value(kDocument, "no-leading-slash"), std::nullopt);
}

TEST(LocateJsonValue, TruncatedTextIsSafe) {
  // Every prefix of the document leaves its outer object open, so no key can be known to be the
  // last of its name (the one that counts): nothing is located, whatever the prefix holds. Each
  // prefix is a heap copy of exactly its length, so that reading past its end is an error that
  // the AddressSanitizer build reports.
  const std::string_view document = kDocument;
  const auto prefix = [](std::string_view whole, std::size_t length) {
    return std::vector<char>(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(length));
  };
  for (std::size_t length = 0; length < document.size(); ++length) {
    const std::vector<char> copy = prefix(document, length);
    const std::string_view text(copy.data(), copy.size());
    EXPECT_EQ(locate_json_value(text, "/characters/after"), std::nullopt) << "prefix of " << length;
    EXPECT_EQ(locate_json_value(text, "/list/1/x"), std::nullopt) << "prefix of " << length;
    EXPECT_EQ(locate_json_value(text, "/name"), std::nullopt) << "prefix of " << length;
  }
  EXPECT_THAT(locate_json_value(document, "/characters/after"), Optional(at(9, 14)));
  EXPECT_THAT(locate_json_value(document, "/list/1/x"), Optional(at(11, 28)));

  // An array's element needs no closing bracket after it: a prefix that holds the first character
  // of the value locates it where the whole text does; a shorter one locates nothing.
  constexpr std::string_view kArrays = "[10, [20, 30], \"x\"]";
  for (const auto& [pointer, offset] : {std::pair{"/0", 1}, std::pair{"/1/1", 10}, std::pair{"/2", 15}}) {
    ASSERT_THAT(locate_json_value(kArrays, pointer), Optional(at(1, offset + 1))) << pointer;
    for (std::size_t length = 0; length < kArrays.size(); ++length) {
      const std::vector<char> copy = prefix(kArrays, length);
      const auto located = locate_json_value(std::string_view(copy.data(), copy.size()), pointer);
      if (length > static_cast<std::size_t>(offset))
        EXPECT_THAT(located, Optional(at(1, offset + 1))) << pointer << " in a prefix of " << length;
      else
        EXPECT_EQ(located, std::nullopt) << pointer << " in a prefix of " << length;
    }
  }
}

TEST(JsonPath, SpellsPointersAndDottedNames) {
  const JsonPath path = JsonPath().key("characters").key("palette").index(2);
  EXPECT_EQ(path.pointer(), "/characters/palette/2");
  EXPECT_EQ(path.dotted(), "characters.palette[2]");
  EXPECT_EQ(JsonPath().key("a/b").key("~").pointer(), "/a~1b/~0");
  EXPECT_EQ(JsonPath().index(0).key("x").dotted(), "[0].x");
  EXPECT_TRUE(JsonPath().empty());
}

TEST(JsonSource, MalformedJsonNamesFileLineAndColumn) {
  EXPECT_THAT([] { JsonSource("{\n  \"a\": 1,\n  \"b\": tru\n}", "s.json"); },
              ThrowsMessage<InputError>(StartsWith("s.json:3:11: malformed JSON: ")));
  EXPECT_THAT([] { JsonSource("{\n  \"a\": 1,\n}", "s.json"); },
              ThrowsMessage<InputError>(StartsWith("s.json:3:1: malformed JSON: syntax error")));
  EXPECT_THAT([] { JsonSource("", "empty.json"); },
              ThrowsMessage<InputError>(StartsWith("empty.json:1:1: malformed JSON: ")));
}

TEST(JsonSource, MalformedJsonMessageDropsNlohmannsPrefixAndLongExcerpts) {
  const std::string unterminated = "{\"a\": \"" + std::string(500, 'x');
  EXPECT_THAT([&] { JsonSource(unterminated, "s.json"); },
              ThrowsMessage<InputError>(AllOf(StartsWith("s.json:1:508: malformed JSON: "),
                                              Not(HasSubstr("json.exception")), Not(HasSubstr("at line")),
                                              Not(HasSubstr(std::string(41, 'x'))))));
}

TEST(JsonSource, NumberTooLargeForADoubleIsLocated) {
  EXPECT_THAT(
      [] { JsonSource("{\n  \"a\": 1e999\n}", "big.json"); },
      ThrowsMessage<InputError>(AllOf(StartsWith("big.json:2:8: number out of range"), HasSubstr("1e999"))));
}

// Each case reads field "v" of {"v": ...} as the reader named in the message.
void read_as(const JsonField& v, std::string_view reader) {
  if (reader == "string") (void)v.as_string();
  if (reader == "float") (void)v.as_float();
  if (reader == "unit") (void)v.as_float_in(0.0f, 1.0f);
  if (reader == "positive") (void)v.as_positive_float();
  if (reader == "non-negative") (void)v.as_non_negative_float();
  if (reader == "count") (void)v.as_integer(1, 100, "a positive integer");
  if (reader == "unsigned") (void)v.as_unsigned();
  if (reader == "vec3") (void)v.as_vec3();
  if (reader == "color") (void)v.as_color();
  if (reader == "object") v.expect_object({"x", "y"});
  if (reader == "required") (void)v.required("x");
  if (reader == "array") (void)v.elements();
}

TEST(JsonField, ReadersRejectWithFieldAndValue) {
  struct Case {
    const char* json;
    const char* reader_and_message;  // "reader|message"
  };
  const Case cases[] = {
      {R"({"v": 3})", "string|s:1:7: v: expected a string, got 3"},
      {R"({"v": "3"})", "float|s:1:7: v: expected a number, got \"3\""},
      {R"({"v": 1e300})", "float|s:1:7: v: expected a finite number of magnitude at most 1e+06, got 1e+300"},
      {R"({"v": 1.5})", "unit|s:1:7: v: expected a number in [0, 1], got 1.5"},
      {R"({"v": 0})", "positive|s:1:7: v: expected a positive number, got 0"},
      {R"({"v": -0.5})", "non-negative|s:1:7: v: expected a non-negative number, got -0.5"},
      {R"({"v": -3})", "count|s:1:7: v: expected a positive integer, got -3"},
      {R"({"v": 2.5})", "count|s:1:7: v: expected a positive integer, got 2.5"},
      {R"({"v": 101})", "count|s:1:7: v: expected at most 100, got 101"},
      {R"({"v": 18446744073709551615})", "count|s:1:7: v: expected at most 100, got 18446744073709551615"},
      {R"({"v": true})", "count|s:1:7: v: expected a positive integer, got true"},
      {R"({"v": -1})", "unsigned|s:1:7: v: expected a non-negative integer, got -1"},
      {R"({"v": [1, 2]})", "vec3|s:1:7: v: expected an array of 3 numbers [x, y, z], got [1,2]"},
      {R"({"v": [1, null, 2]})", "vec3|s:1:11: v[1]: expected a number, got null"},
      {R"({"v": [0.5, 0.5, 2]})", "color|s:1:18: v[2]: expected a number in [0, 1], got 2"},
      {R"({"v": {"x": 1, "z": 2}})", "object|s:1:21: v.z: unknown field; allowed fields: x, y"},
      {R"({"v": []})", "object|s:1:7: v: expected an object, got []"},
      {R"({"v": {"y": 1}})", "required|s:1:7: v: missing required field \"x\""},
      {R"({"v": {}})", "array|s:1:7: v: expected an array, got {}"},
  };
  for (const auto& [json, expected] : cases) {
    const std::string_view spec = expected;
    const auto bar = spec.find('|');
    const JsonSource source(json, "s");
    const JsonField root(source, source.root(), JsonPath());
    EXPECT_THAT([&] { read_as(root.required("v"), spec.substr(0, bar)); },
                ThrowsMessage<InputError>(std::string(spec.substr(bar + 1))))
        << json;
  }
}

TEST(JsonField, ReadersAcceptGoodValues) {
  const JsonSource source(R"({"s": "x", "f": -2.5, "i": 1e1, "u": 18446744073709551615,
                              "v": [1, 2, 3], "c": [0, 0.5, 1]})",
                          "s");
  const JsonField root(source, source.root(), JsonPath());
  EXPECT_EQ(root.required("s").as_string(), "x");
  EXPECT_EQ(root.required("f").as_float(), -2.5f);
  EXPECT_EQ(root.required("i").as_integer(1, 100, "a positive integer"), 10);
  EXPECT_EQ(root.required("u").as_unsigned(), 18446744073709551615u);
  EXPECT_EQ(root.required("v").as_vec3(), glm::vec3(1, 2, 3));
  EXPECT_EQ(root.required("c").as_color(), glm::vec3(0, 0.5f, 1));
  EXPECT_FALSE(root.member("absent").has_value());
}

TEST(JsonField, LongValuesAreShortenedInMessages) {
  const JsonSource source(R"({"v": ")" + std::string(200, 'q') + R"("})", "s");
  const JsonField root(source, source.root(), JsonPath());
  const std::string shown = root.required("v").shown();
  EXPECT_LE(shown.size(), 48u);
  EXPECT_THAT(shown, testing::EndsWith("..."));
}

}  // namespace
}  // namespace crowd::retarget

namespace crowd::retarget {
namespace {

TEST(JsonSourceDepth, NestingPastTheLimitIsRefusedWithItsPositionNotAStackOverflow) {
  const std::string deep = "{\"a\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  EXPECT_THAT([&] { JsonSource source(deep, "deep.json"); },
              ThrowsMessage<InputError>(HasSubstr("deep.json:1:134: expected arrays and objects nested at most 128 deep, got deeper")));
  // Exactly at the limit is read; brackets inside strings do not count.
  const std::string at_limit = "{\"a\": " + std::string(127, '[') + std::string(127, ']') + ", \"s\": \"[[[[\\\"{{{{\"}";
  EXPECT_NO_THROW(JsonSource(at_limit, "limit.json"));
  const std::string one_more = "{\"a\": " + std::string(128, '[') + std::string(128, ']') + "}";
  EXPECT_THROW(JsonSource(one_more, "over.json"), InputError);
}

}  // namespace
}  // namespace crowd::retarget
