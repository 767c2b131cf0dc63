#include "io/wire/json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace hoop::io {
namespace {

Json parse_ok(std::string_view text) {
  auto r = parse_json(text);
  EXPECT_TRUE(r.ok()) << text << ": " << (r.ok() ? "" : r.error().to_string());
  return r.ok() ? *r : Json();
}

JsonError parse_error(std::string_view text, JsonLimits limits = {}) {
  auto r = parse_json(text, limits);
  EXPECT_FALSE(r.ok()) << text << " parsed as " << (r.ok() ? r->dump() : "");
  return r.ok() ? JsonError{} : r.error();
}

TEST(Json, ParsesEveryKindOfValue) {
  const Json v = parse_ok(R"( {"a": [1, -2.5, 3e2, true, false, null], "b": {"c": "d"}} )");
  ASSERT_TRUE(v.is_object());
  const Json* a = v.find("a");
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->as_array().size(), 6u);
  EXPECT_EQ(a->as_array()[0].as_number(), 1);
  EXPECT_EQ(a->as_array()[1].as_number(), -2.5);
  EXPECT_EQ(a->as_array()[2].as_number(), 300);
  EXPECT_TRUE(a->as_array()[3].as_bool());
  EXPECT_FALSE(a->as_array()[4].as_bool());
  EXPECT_TRUE(a->as_array()[5].is_null());
  EXPECT_EQ(v.find("b")->find("c")->as_string(), "d");
  EXPECT_EQ(v.find("missing"), nullptr);
  EXPECT_EQ(a->find("a"), nullptr);  // not an object
}

TEST(Json, KeepsMembersInInsertionOrder) {
  EXPECT_EQ(parse_ok(R"({"z":1,"a":2,"m":3})").dump(), R"({"z":1,"a":2,"m":3})");
  Json o = Json::object();
  o.set("state", "Armed").set("ok", true).set("state", "Hovering");
  EXPECT_EQ(o.dump(), R"({"state":"Hovering","ok":true})");
}

TEST(Json, BuildsArraysAndNestedValues) {
  Json position = Json::array();
  position.push(1).push(2.5).push(-3);
  Json o = Json::object();
  o.set("position", position).set("name", std::string("quad")).set("none", nullptr);
  EXPECT_EQ(o.dump(), R"({"position":[1,2.5,-3],"name":"quad","none":null})");
  EXPECT_EQ(parse_ok(o.dump()), o);
}

TEST(Json, DecodesEveryEscape) {
  EXPECT_EQ(parse_ok(R"("\" \\ \/ \b \f \n \r \t")").as_string(), "\" \\ / \b \f \n \r \t");
  EXPECT_EQ(parse_ok(R"("\u0041\u00e9\u20AC")").as_string(), "A\xC3\xA9\xE2\x82\xAC");
  EXPECT_EQ(parse_ok(R"("\ud83d\ude00")").as_string(), "\xF0\x9F\x98\x80");  // U+1F600
  EXPECT_EQ(parse_ok(R"("a\u0000b")").as_string(), std::string("a\0b", 3));
  EXPECT_EQ(parse_ok("\"h\xC3\xA9llo\"").as_string(), "h\xC3\xA9llo");  // raw UTF-8 passes
}

TEST(Json, WritesStringsThatReadBack) {
  const std::string nasty =
      std::string("quote\" back\\ nl\n tab\t bell\x07 nul") + '\0' + " del\x7f euro\xE2\x82\xAC";
  const std::string text = Json(nasty).dump();
  EXPECT_EQ(text.find('\n'), std::string::npos);  // one line, whatever the content
  EXPECT_EQ(parse_ok(text).as_string(), nasty);
  EXPECT_EQ(Json("a\x01").dump(), R"("a\u0001")");
}

TEST(Json, WritesInvalidUtf8AsReplacementCharacters) {
  const std::string text = Json(std::string("ok\xFF\xC3")).dump();
  EXPECT_EQ(text, "\"ok\xEF\xBF\xBD\xEF\xBF\xBD\"");
  EXPECT_TRUE(parse_json(text).ok());
}

TEST(Json, NumbersRoundTrip) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-300, 300);
  for (int i = 0; i < 2000; ++i) {
    const double x = std::pow(10.0, exponent(rng)) * (i % 2 ? -1 : 1) *
                     std::uniform_real_distribution<double>(1, 10)(rng);
    const Json back = parse_ok(Json(x).dump());
    ASSERT_EQ(back.as_number(), x) << Json(x).dump();
  }
  EXPECT_EQ(Json(7).dump(), "7");
  EXPECT_EQ(Json(0.1).dump(), "0.1");
  EXPECT_EQ(Json(std::uint64_t{9007199254740992}).dump(), "9007199254740992");
  EXPECT_EQ(Json(std::numeric_limits<double>::max()).dump(), "1.7976931348623157e+308");
  EXPECT_TRUE(std::signbit(parse_ok(Json(-0.0).dump()).as_number()));
}

TEST(Json, NonFiniteNumbersWriteAsNull) {
  EXPECT_EQ(Json(std::nan("")).dump(), "null");
  EXPECT_EQ(Json(std::numeric_limits<double>::infinity()).dump(), "null");
  EXPECT_EQ(Json(-std::numeric_limits<double>::infinity()).dump(), "null");
}

TEST(Json, ErrorsSayWhatAndWhere) {
  struct Case {
    const char* text;
    std::size_t offset;
    const char* message;
  };
  const Case cases[] = {
      {"", 0, "expected a JSON value, found end of input"},
      {"   ", 3, "expected a JSON value, found end of input"},
      {"{\"a\":1} x", 8, "unexpected 'x' after the JSON value"},
      {"{\"a\" 1}", 5, "expected ':' after an object key, found '1'"},
      {"{\"a\":1,}", 7, "expected a string key in an object, found '}'"},
      {"{a:1}", 1, "expected a string key in an object, found 'a'"},
      {"[1 2]", 3, "expected ',' or ']' in an array, found '2'"},
      {"[1,]", 3, "expected a JSON value, found ']'"},
      {"[1", 2, "expected ',' or ']' in an array, found end of input"},
      {"{\"a\":1", 6, "expected ',' or '}' in an object, found end of input"},
      {"tru", 0, "invalid literal: expected true, false or null"},
      {"nul", 0, "invalid literal: expected true, false or null"},
      {"01", 1, "a number must not have a leading zero"},
      {"-", 1, "expected a digit, found end of input"},
      {"1.", 2, "expected a digit after '.', found end of input"},
      {"1e+", 3, "expected a digit in the exponent, found end of input"},
      {"+1", 0, "expected a JSON value, found '+'"},
      {"1e999", 0, "number out of range"},
      {"\"abc", 0, "unterminated string"},
      {"\"a\\x\"", 2, "invalid escape \\x (valid: \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX)"},
      {"\"\\u12G4\"", 5, "expected 4 hex digits after \\u, found 'G'"},
      {"\"\\ud800\"", 1, "unpaired UTF-16 surrogate"},
      {"\"\\udc00\"", 1, "unpaired UTF-16 surrogate"},
      {"\"\\ud800\\u0041\"", 1, "unpaired UTF-16 surrogate"},
      {"\"a\nb\"", 2, "unescaped control character byte 0x0a in a string"},
      {"\"\xFF\"", 1, "invalid UTF-8 in a string"},
      {"\"\xC0\xAF\"", 1, "invalid UTF-8 in a string"},          // overlong '/'
      {"\"\xED\xA0\x80\"", 1, "invalid UTF-8 in a string"},      // encoded surrogate
      {"\"\xF4\x90\x80\x80\"", 1, "invalid UTF-8 in a string"},  // above U+10FFFF
      {"\"\xE2\x82\"", 1, "invalid UTF-8 in a string"},          // truncated
      {"{\"cmd\":\"arm\",\"cmd\":\"kill\"}", 0, "duplicate key 'cmd' in an object"},
      {"\xEF\xBB\xBF{}", 0, "expected a JSON value, found byte 0xef"},
  };
  for (const auto& c : cases) {
    const JsonError e = parse_error(c.text);
    EXPECT_EQ(e.message, c.message) << c.text;
    EXPECT_EQ(e.offset, c.offset) << c.text;
  }
  EXPECT_EQ(parse_error("[1 2]").to_string(),
            "at byte 3: expected ',' or ']' in an array, found '2'");
}

TEST(Json, EnforcesDepthLimit) {
  const auto nested = [](int depth) {
    return std::string(static_cast<std::size_t>(depth), '[') +
           std::string(static_cast<std::size_t>(depth), ']');
  };
  EXPECT_TRUE(parse_json(nested(16)).ok());
  const JsonError e = parse_error(nested(17));
  EXPECT_EQ(e.message, "nesting deeper than 16 levels");
  EXPECT_EQ(e.offset, 16u);
  EXPECT_TRUE(parse_json(nested(3), {.max_depth = 3}).ok());
  EXPECT_FALSE(parse_json(nested(4), {.max_depth = 3}).ok());
  // Deep enough to overflow the stack if the limit did not stop the recursion.
  EXPECT_FALSE(parse_json(nested(1'000'000), {.max_depth = 16, .max_bytes = 4'000'000}).ok());
}

TEST(Json, EnforcesSizeLimit) {
  const JsonError e = parse_error("[1,2,3]", {.max_depth = 16, .max_bytes = 6});
  EXPECT_EQ(e.message, "text of 7 bytes exceeds the limit of 6");
}

TEST(Json, RejectsDuplicateKeysInLargeObjectsQuickly) {
  std::string text = "{";
  for (int i = 0; i < 50000; ++i) text += "\"k" + std::to_string(i) + "\":0,";
  text += "\"k123\":1}";
  EXPECT_EQ(parse_error(text).message, "duplicate key 'k123' in an object");
}

TEST(Json, WrongTypeAccessIsAProgrammingError) {
  EXPECT_THROW((void)Json(1).as_string(), std::invalid_argument);
  EXPECT_THROW((void)Json("x").as_number(), std::invalid_argument);
  EXPECT_THROW(Json(1).set("a", 1), std::invalid_argument);
  EXPECT_THROW(Json::object().push(1), std::invalid_argument);
}

TEST(Json, SurvivesRandomBytes) {
  // A poor man's fuzz: random mutations of a valid request never crash and, when they parse,
  // write back to text that parses to the same value.
  const std::string seed = R"({"v":1,"id":7,"cmd":"arm","x":[1.5e3,"\u00e9",{"y":null}]})";
  std::mt19937 rng(3);
  for (int i = 0; i < 20000; ++i) {
    std::string text = seed;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) {
      text[rng() % text.size()] = static_cast<char>(rng() % 256);
    }
    const auto r = parse_json(text);
    if (r.ok()) {
      const auto again = parse_json(r->dump());
      ASSERT_TRUE(again.ok()) << r->dump();
      ASSERT_EQ(again->dump(), r->dump());
    } else {
      ASSERT_LE(r.error().offset, text.size());
    }
  }
}

}  // namespace
}  // namespace hoop::io
