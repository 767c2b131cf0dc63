// parse_json: recursive descent over RFC 8259, strict (no comments, no trailing commas, no
// leading zeros, no raw control characters or invalid UTF-8 in strings). Every error names the
// byte where the text stopped making sense, since the person reading it typed the line.

#include <algorithm>
#include <charconv>
#include <string>

#include "io/wire/json.hpp"
#include "io/wire/utf8.hpp"

namespace hoop::io {

namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

class Parser {
 public:
  Parser(std::string_view text, JsonLimits limits) : text_(text), limits_(limits) {}

  Result<Json, JsonError> run() {
    if (text_.size() > limits_.max_bytes) {
      return JsonError{"text of " + std::to_string(text_.size()) + " bytes exceeds the limit of " +
                           std::to_string(limits_.max_bytes),
                       limits_.max_bytes};
    }
    Json value;
    skip_whitespace();
    if (!parse_value(value, 0)) return error_;
    skip_whitespace();
    if (pos_ < text_.size()) {
      fail("unexpected " + describe(pos_) + " after the JSON value");
      return error_;
    }
    return value;
  }

 private:
  bool fail(std::string message) { return fail_at(std::move(message), pos_); }
  bool fail_at(std::string message, std::size_t at) {
    error_ = JsonError{std::move(message), at};
    return false;
  }

  // What is at `at`, for messages: 'x', byte 0xff, or end of input.
  std::string describe(std::size_t at) const {
    if (at >= text_.size()) return "end of input";
    const auto c = static_cast<unsigned char>(text_[at]);
    if (c >= 0x20 && c < 0x7f) return std::string("'") + static_cast<char>(c) + "'";
    static constexpr char kHex[] = "0123456789abcdef";
    return std::string("byte 0x") + kHex[c >> 4] + kHex[c & 0xf];
  }

  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }

  void skip_whitespace() {
    while (!at_end() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r')) {
      ++pos_;
    }
  }

  bool parse_value(Json& out, int depth) {
    if (at_end()) return fail("expected a JSON value, found end of input");
    switch (peek()) {
      case '{':
        return parse_object(out, depth + 1);
      case '[':
        return parse_array(out, depth + 1);
      case '"': {
        std::string s;
        if (!parse_string(s)) return false;
        out = Json(std::move(s));
        return true;
      }
      case 't':
        return parse_literal("true", Json(true), out);
      case 'f':
        return parse_literal("false", Json(false), out);
      case 'n':
        return parse_literal("null", Json(), out);
      default:
        if (peek() == '-' || is_digit(peek())) return parse_number(out);
        return fail("expected a JSON value, found " + describe(pos_));
    }
  }

  bool parse_literal(std::string_view word, Json value, Json& out) {
    if (text_.substr(pos_, word.size()) != word) {
      return fail("invalid literal: expected true, false or null");
    }
    pos_ += word.size();
    out = std::move(value);
    return true;
  }

  bool parse_number(Json& out) {
    const std::size_t start = pos_;
    if (peek() == '-') ++pos_;
    if (at_end() || !is_digit(peek())) return fail("expected a digit, found " + describe(pos_));
    if (peek() == '0') {
      ++pos_;
      if (!at_end() && is_digit(peek())) return fail("a number must not have a leading zero");
    } else {
      while (!at_end() && is_digit(peek())) ++pos_;
    }
    if (!at_end() && peek() == '.') {
      ++pos_;
      if (at_end() || !is_digit(peek())) {
        return fail("expected a digit after '.', found " + describe(pos_));
      }
      while (!at_end() && is_digit(peek())) ++pos_;
    }
    if (!at_end() && (peek() == 'e' || peek() == 'E')) {
      ++pos_;
      if (!at_end() && (peek() == '+' || peek() == '-')) ++pos_;
      if (at_end() || !is_digit(peek())) {
        return fail("expected a digit in the exponent, found " + describe(pos_));
      }
      while (!at_end() && is_digit(peek())) ++pos_;
    }
    double value = 0;
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    const auto [end, ec] = std::from_chars(first, last, value);
    if (ec != std::errc{} || end != last) return fail_at("number out of range", start);
    out = Json(value);
    return true;
  }

  // Four hex digits after "\u" at pos_; -1 (and an error) when they are not there.
  long parse_hex4() {
    long v = 0;
    for (int i = 0; i < 4; ++i) {
      const int d = pos_ < text_.size() ? hex_value(text_[pos_]) : -1;
      if (d < 0) {
        fail("expected 4 hex digits after \\u, found " + describe(pos_));
        return -1;
      }
      v = v * 16 + d;
      ++pos_;
    }
    return v;
  }

  bool parse_escape(std::string& out) {
    const std::size_t escape_at = pos_ - 1;  // the backslash
    if (at_end()) return fail("unterminated string");
    const char c = text_[pos_++];
    switch (c) {
      case '"':
      case '\\':
      case '/':
        out += c;
        return true;
      case 'b':
        out += '\b';
        return true;
      case 'f':
        out += '\f';
        return true;
      case 'n':
        out += '\n';
        return true;
      case 'r':
        out += '\r';
        return true;
      case 't':
        out += '\t';
        return true;
      case 'u':
        break;
      default:
        return fail_at("invalid escape \\" + std::string(1, c) +
                           " (valid: \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX)",
                       escape_at);
    }
    long cp = parse_hex4();
    if (cp < 0) return false;
    if (cp >= 0xDC00 && cp <= 0xDFFF) return fail_at("unpaired UTF-16 surrogate", escape_at);
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      // A high surrogate must be followed by an escaped low one; together they name one code
      // point above U+FFFF.
      if (text_.substr(pos_, 2) != "\\u") return fail_at("unpaired UTF-16 surrogate", escape_at);
      pos_ += 2;
      const long low = parse_hex4();
      if (low < 0) return false;
      if (low < 0xDC00 || low > 0xDFFF) return fail_at("unpaired UTF-16 surrogate", escape_at);
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    }
    append_utf8(out, static_cast<char32_t>(cp));
    return true;
  }

  bool parse_string(std::string& out) {
    const std::size_t open = pos_;
    ++pos_;  // the opening quote
    while (true) {
      if (at_end()) return fail_at("unterminated string", open);
      const auto c = static_cast<unsigned char>(peek());
      if (c == '"') {
        ++pos_;
        return true;
      }
      if (c == '\\') {
        ++pos_;
        if (!parse_escape(out)) return false;
      } else if (c < 0x20) {
        return fail("unescaped control character " + describe(pos_) + " in a string");
      } else if (c < 0x80) {
        out += static_cast<char>(c);
        ++pos_;
      } else {
        const std::size_t n = utf8_sequence_length(text_.substr(pos_));
        if (n == 0) return fail("invalid UTF-8 in a string");
        out.append(text_.substr(pos_, n));
        pos_ += n;
      }
    }
  }

  bool check_depth(int depth) {
    if (depth > limits_.max_depth) {
      return fail("nesting deeper than " + std::to_string(limits_.max_depth) + " levels");
    }
    return true;
  }

  bool parse_array(Json& out, int depth) {
    if (!check_depth(depth)) return false;
    ++pos_;  // '['
    Json::Array items;
    skip_whitespace();
    if (!at_end() && peek() == ']') {
      ++pos_;
      out = Json(std::move(items));
      return true;
    }
    while (true) {
      skip_whitespace();
      Json item;
      if (!parse_value(item, depth)) return false;
      items.push_back(std::move(item));
      skip_whitespace();
      if (at_end() || (peek() != ',' && peek() != ']')) {
        return fail("expected ',' or ']' in an array, found " + describe(pos_));
      }
      if (text_[pos_++] == ']') break;
    }
    out = Json(std::move(items));
    return true;
  }

  bool parse_object(Json& out, int depth) {
    if (!check_depth(depth)) return false;
    const std::size_t open = pos_;
    ++pos_;  // '{'
    Json::Object members;
    skip_whitespace();
    if (!at_end() && peek() == '}') {
      ++pos_;
      out = Json(std::move(members));
      return true;
    }
    while (true) {
      skip_whitespace();
      if (at_end() || peek() != '"') {
        return fail("expected a string key in an object, found " + describe(pos_));
      }
      std::string key;
      if (!parse_string(key)) return false;
      skip_whitespace();
      if (at_end() || peek() != ':') {
        return fail("expected ':' after an object key, found " + describe(pos_));
      }
      ++pos_;
      skip_whitespace();
      Json value;
      if (!parse_value(value, depth)) return false;
      members.emplace_back(std::move(key), std::move(value));
      skip_whitespace();
      if (at_end() || (peek() != ',' && peek() != '}')) {
        return fail("expected ',' or '}' in an object, found " + describe(pos_));
      }
      if (text_[pos_++] == '}') break;
    }
    if (const auto* dup = find_duplicate(members)) {
      return fail_at("duplicate key '" + *dup + "' in an object", open);
    }
    out = Json(std::move(members));
    return true;
  }

  // Sorting keeps a hostile object with many members from costing quadratic time.
  static const std::string* find_duplicate(const Json::Object& members) {
    if (members.size() < 2) return nullptr;
    std::vector<const std::string*> keys;
    keys.reserve(members.size());
    for (const auto& m : members) keys.push_back(&m.first);
    std::sort(keys.begin(), keys.end(), [](auto* a, auto* b) { return *a < *b; });
    const auto it =
        std::adjacent_find(keys.begin(), keys.end(), [](auto* a, auto* b) { return *a == *b; });
    return it == keys.end() ? nullptr : *it;
  }

  std::string_view text_;
  JsonLimits limits_;
  std::size_t pos_ = 0;
  JsonError error_;
};

}  // namespace

Result<Json, JsonError> parse_json(std::string_view text, JsonLimits limits) {
  return Parser(text, limits).run();
}

}  // namespace hoop::io
