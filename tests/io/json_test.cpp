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
  EXPECT_FALSE(r.ok()) << text << " parsed as " << (r.ok() ? dump_json(*r) : "");
  return r.ok() ? JsonError{} : r.error();
}

TEST(Json, ParsesEveryKindOfValue) {
  const Json v = parse_ok(R"( {"a": [1, -2.5, 3e2, true, false, null], "b": {"c": "d"}} )");
  ASSERT_TRUE(v.is_object());
  const Json* a = find_member(v, "a");
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->size(), 6u);
  EXPECT_EQ((*a)[0].get<double>(), 1);
  EXPECT_EQ((*a)[1].get<double>(), -2.5);
  EXPECT_EQ((*a)[2].get<double>(), 300);
  EXPECT_TRUE((*a)[3].get<bool>());
  EXPECT_FALSE((*a)[4].get<bool>());
  EXPECT_TRUE((*a)[5].is_null());
  EXPECT_EQ(find_member(*find_member(v, "b"), "c")->get<std::string>(), "d");
  EXPECT_EQ(find_member(v, "missing"), nullptr);
  EXPECT_EQ(find_member(*a, "a"), nullptr);  // not an object
}

TEST(Json, KeepsMembersInInsertionOrder) {
  EXPECT_EQ(dump_json(parse_ok(R"({"z":1,"a":2,"m":3})")), R"({"z":1,"a":2,"m":3})");
  Json o = Json::object();
  o["state"] = "Armed";
  o["ok"] = true;
  o["state"] = "Hovering";
  EXPECT_EQ(dump_json(o), R"({"state":"Hovering","ok":true})");
}

TEST(Json, DecodesEveryEscape) {
  EXPECT_EQ(parse_ok(R"("\" \\ \/ \b \f \n \r \t")"), "\" \\ / \b \f \n \r \t");
  EXPECT_EQ(parse_ok(R"("\u0041\u00e9\u20AC")"), "A\xC3\xA9\xE2\x82\xAC");
  EXPECT_EQ(parse_ok(R"("\ud83d\ude00")"), "\xF0\x9F\x98\x80");  // U+1F600
  EXPECT_EQ(parse_ok(R"("a\u0000b")"), std::string("a\0b", 3));
  EXPECT_EQ(parse_ok("\"h\xC3\xA9llo\""), "h\xC3\xA9llo");  // raw UTF-8 passes
}

TEST(Json, WritesStringsThatReadBack) {
  const std::string nasty =
      std::string("quote\" back\\ nl\n tab\t bell\x07 nul") + '\0' + " del\x7f euro\xE2\x82\xAC";
  const std::string text = dump_json(nasty);
  EXPECT_EQ(text.find('\n'), std::string::npos);  // one line, whatever the content
  EXPECT_EQ(parse_ok(text), nasty);
  EXPECT_EQ(dump_json("a\x01"), R"("a\u0001")");
}

// A string may hold a client's bytes: the writer must neither throw nor write invalid JSON.
TEST(Json, WritesInvalidUtf8AsReplacementCharacters) {
  const std::string text = dump_json(std::string("ok\xFF\xC3"));
  EXPECT_EQ(text, "\"ok\xEF\xBF\xBD\xEF\xBF\xBD\"");
  EXPECT_TRUE(parse_json(text).ok());
  const Json nested{{"log", Json::array({std::string("\xC0\xAF")})}};
  EXPECT_TRUE(parse_json(dump_json(nested)).ok()) << dump_json(nested);
}

TEST(Json, NumbersRoundTrip) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-300, 300);
  for (int i = 0; i < 2000; ++i) {
    const double x = std::pow(10.0, exponent(rng)) * (i % 2 ? -1 : 1) *
                     std::uniform_real_distribution<double>(1, 10)(rng);
    const Json back = parse_ok(dump_json(x));
    ASSERT_EQ(back.get<double>(), x) << dump_json(x);
  }
  EXPECT_EQ(dump_json(7), "7");
  EXPECT_EQ(dump_json(0.1), "0.1");
  EXPECT_EQ(dump_json(std::uint64_t{9007199254740993}), "9007199254740993");  // exact
  EXPECT_EQ(dump_json(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
  EXPECT_TRUE(std::signbit(parse_ok(dump_json(-0.0)).get<double>()));
}

// Where the library reads or writes otherwise than the hand-written code it replaced, and that
// is accepted: an underflow reads as 0 (the old parser refused it), and a whole double keeps
// its ".0" (integers are written as integers).
TEST(Json, TheLibrarysOwnChoicesOnNumbers) {
  EXPECT_EQ(parse_ok("1e-400").get<double>(), 0.0);
  EXPECT_EQ(dump_json(12.0), "12.0");
  EXPECT_EQ(dump_json(12), "12");
}

TEST(Json, NonFiniteNumbersWriteAsNull) {
  EXPECT_EQ(dump_json(std::nan("")), "null");
  EXPECT_EQ(dump_json(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(dump_json(Json::array({-std::numeric_limits<double>::infinity()})), "[null]");
}

// Where the library finds the text malformed, the error says at which byte; its own words
// say what (they are nlohmann-json's, without the exception's id).
TEST(Json, ErrorsSayWhere) {
  struct Case {
    const char* text;
    std::size_t offset;
  };
  const Case cases[] = {
      {"", 0},          {"   ", 3},          {"{\"a\":1} x", 8},
      {"{\"a\" 1}", 5}, {"{\"a\":1,}", 7},   {"{a:1}", 1},
      {"[1 2]", 3},     {"[1,]", 3},         {"[1", 2},
      {"{\"a\":1", 6},  {"+1", 0},           {"\"a\nb\"", 2},
      {"\"\xFF\"", 1},  {"\"\xC0\xAF\"", 1}, {"\"\xED\xA0\x80\"", 2},
  };
  for (const auto& c : cases) {
    const JsonError e = parse_error(c.text);
    EXPECT_EQ(e.offset, c.offset) << c.text << ": " << e.message;
    EXPECT_FALSE(e.message.empty()) << c.text;
    EXPECT_EQ(e.message.find("json.exception"), std::string::npos) << e.message;
  }
  // Everything else malformed is refused too, somewhere inside the text.
  for (const char* text : {"tru", "nul", "01", "-", "1.", "1e+", "\"abc", "\"a\\x\"", "\"\\u12G4\"",
                           "\"\\ud800\"", "\"\\udc00\"", "\"\\ud800\\u0041\"",
                           "\"\xF4\x90\x80\x80\"", "\"\xE2\x82\"", "[1]/**/", "{\"a\":1}//"}) {
    const JsonError e = parse_error(text);
    EXPECT_LE(e.offset, std::string_view(text).size()) << text;
  }
  const JsonError e = parse_error("[1 2]");
  EXPECT_EQ(e.to_string(), "at byte 3: " + e.message);
}

// The rules the library does not enforce by itself, each with its own message.
TEST(Json, RefusesWhatTheLibraryWouldAccept) {
  struct Case {
    const char* text;
    std::size_t offset;
    const char* message;
  };
  const Case cases[] = {
      {"{\"cmd\":\"arm\",\"cmd\":\"kill\"}", 13, "duplicate key 'cmd' in an object"},
      {"[{\"a\":1},{\"b\":{\"x\\\"\":1,\"x\\\"\":2}}]", 23, "duplicate key 'x\"' in an object"},
      {"\xEF\xBB\xBF{}", 0, "a byte-order mark before the JSON value"},
      {"1e999", 0, "number out of range"},
      {"[0, -1e400]", 4, "number out of range"},
  };
  for (const auto& c : cases) {
    const JsonError e = parse_error(c.text);
    EXPECT_EQ(e.message, c.message) << c.text;
    EXPECT_EQ(e.offset, c.offset) << c.text;
  }
  // The key of a duplicate is quoted as the log may carry it.
  EXPECT_EQ(parse_error("{\"a\\nb\":1,\"a\\nb\":2}").message, "duplicate key 'a\\nb' in an object");
  // The library's words never carry the client's token into the log.
  const JsonError token = parse_error("[tru\x7f\x01]");
  EXPECT_EQ(token.message.find("last read"), std::string::npos) << token.message;
  EXPECT_EQ(token.message.find('\x7f'), std::string::npos) << token.message;
  // The same key in two objects is no duplicate.
  EXPECT_TRUE(parse_json(R"({"a":{"x":1},"b":{"x":2},"c":[{"x":3}]})").ok());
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
      const auto again = parse_json(dump_json(*r));
      ASSERT_TRUE(again.ok()) << dump_json(*r);
      ASSERT_EQ(dump_json(*again), dump_json(*r));
    } else {
      ASSERT_LE(r.error().offset, text.size());
    }
  }
}

}  // namespace
}  // namespace hoop::io
