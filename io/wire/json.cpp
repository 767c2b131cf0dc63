// The strict front end over nlohmann-json (see json.hpp for why it is needed). The text is read
// twice: once by a SAX handler that enforces the limits and the rules nlohmann-json does not,
// with a byte offset for each refusal, and once by nlohmann-json's own builder, which then
// cannot fail. A request is at most 1 KB and a reply 64 KB, so the second pass costs little
// and no internal (detail) builder class of the library is needed.

#include "io/wire/json.hpp"

#include <cstdint>
#include <iterator>
#include <unordered_set>
#include <vector>

namespace hoop::io {

namespace {

// A byte iterator that remembers how far the lexer has read, so that a refusal raised from a
// SAX event (which carries no position) can still say where it is.
class TrackedIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackedIterator(const char* at, const char** furthest) : at_(at), furthest_(furthest) {}
  reference operator*() const {
    if (at_ + 1 > *furthest_) *furthest_ = at_ + 1;
    return *at_;
  }
  TrackedIterator& operator++() {
    ++at_;
    return *this;
  }
  TrackedIterator operator++(int) {
    TrackedIterator before = *this;
    ++at_;
    return before;
  }
  bool operator==(const TrackedIterator& other) const { return at_ == other.at_; }

 private:
  const char* at_;
  const char** furthest_;
};

bool number_byte(char c) {
  return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-';
}

class StrictReader final : public nlohmann::json_sax<Json> {
 public:
  static constexpr int kNumberOverflow = 406;  // nlohmann-json's out_of_range.406

  StrictReader(std::string_view text, JsonLimits limits)
      : text_(text), limits_(limits), furthest_(text.data()) {}

  const char** furthest() { return &furthest_; }
  const std::optional<JsonError>& error() const { return error_; }

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }  // JSON text has no binary values
  bool start_object(std::size_t) override {
    if (!enter()) return false;
    keys_.emplace_back();
    return true;
  }
  bool key(string_t& key) override {
    if (keys_.back().insert(key).second) return true;
    return refuse("duplicate key '" + printable(key) + "' in an object", key_start());
  }
  bool end_object() override {
    keys_.pop_back();
    --depth_;
    return true;
  }
  bool start_array(std::size_t) override { return enter(); }
  bool end_array() override {
    --depth_;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    // A number that overflows a double: the library would make it infinity, which JSON cannot
    // write back.
    if (e.id == kNumberOverflow) return refuse("number out of range", number_start());
    // The library counts the bytes it has read, the offending one included.
    return refuse(library_message(e.what()), position > 0 ? position - 1 : 0);
  }

 private:
  bool enter() {
    if (++depth_ <= limits_.max_depth) return true;
    return refuse("nesting deeper than " + std::to_string(limits_.max_depth) + " levels",
                  read() - 1);
  }
  bool refuse(std::string message, std::size_t offset) {
    error_ = JsonError{std::move(message), std::min(offset, text_.size())};
    return false;
  }
  std::size_t read() const { return static_cast<std::size_t>(furthest_ - text_.data()); }
  // The key's opening quote: the last quote before its closing one that no backslash escapes.
  std::size_t key_start() const {
    std::size_t at = read() - 1;
    while (at > 0) {
      --at;
      if (text_[at] != '"') continue;
      std::size_t slashes = 0;
      while (slashes < at && text_[at - 1 - slashes] == '\\') ++slashes;
      if (slashes % 2 == 0) return at;
    }
    return 0;
  }
  // The number's first byte: the lexer has read one byte past it.
  std::size_t number_start() const {
    std::size_t at = read();
    if (at > 0 && !number_byte(text_[at - 1])) --at;
    while (at > 0 && number_byte(text_[at - 1])) --at;
    return at;
  }
  // "[json.exception.parse_error.101] parse error at line 1, column 4: syntax error ..." without
  // its prefix: the offset says where, and the id means nothing to an operator.
  static std::string library_message(std::string_view what) {
    if (const auto id = what.find("] "); what.starts_with("[json.exception.") && id != what.npos) {
      what.remove_prefix(id + 2);
    }
    if (what.starts_with("parse error")) {
      if (const auto colon = what.find(": "); colon != std::string_view::npos) {
        what.remove_prefix(colon + 2);
      }
    }
    // "...; last read: '<the token so far>'; expected ..." would carry up to a request's worth
    // of the client's bytes into the log: the offset says where instead.
    std::string message(what);
    if (const auto read = message.find("; last read: '"); read != std::string::npos) {
      const auto expected = message.rfind("'; expected ");
      message = message.substr(0, read) + (expected != std::string::npos && expected > read
                                               ? message.substr(expected + 1)
                                               : std::string());
    }
    return printable(message, 200);
  }

  std::string_view text_;
  JsonLimits limits_;
  const char* furthest_;
  int depth_ = 0;
  std::vector<std::unordered_set<std::string>> keys_;
  std::optional<JsonError> error_;
};

}  // namespace

std::string JsonError::to_string() const {
  return "at byte " + std::to_string(offset) + ": " + message;
}

Result<Json, JsonError> parse_json(std::string_view text, JsonLimits limits) {
  if (text.size() > limits.max_bytes) {
    return JsonError{"text of " + std::to_string(text.size()) + " bytes exceeds the limit of " +
                         std::to_string(limits.max_bytes),
                     limits.max_bytes};
  }
  if (text.starts_with("\xEF\xBB\xBF")) {
    return JsonError{"a byte-order mark before the JSON value", 0};
  }
  StrictReader reader(text, limits);
  const TrackedIterator first(text.data(), reader.furthest());
  const TrackedIterator last(text.data() + text.size(), reader.furthest());
  if (!Json::sax_parse(first, last, &reader)) {
    if (reader.error()) return *reader.error();
    return JsonError{"unreadable JSON", 0};
  }
  Json value = Json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) return JsonError{"unreadable JSON", 0};
  return value;
}

std::string dump_json(const Json& value) {
  return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string valid_utf8(std::string_view text) {
  // dump_json writes valid UTF-8 (U+FFFD for what is not); reading its text back cannot fail.
  return Json::parse(dump_json(std::string(text))).get<std::string>();
}

std::string printable(std::string_view s, std::size_t max) {
  const bool cut = s.size() > max;
  std::string out;
  for (const char c : s.substr(0, cut ? max - std::min<std::size_t>(max, 3) : max)) {
    const auto b = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\\') {
      out += "\\\\";
    } else if (b < 0x20 || b >= 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[b >> 4];
      out += kHex[b & 0xf];
    } else {
      out += c;
    }
  }
  if (cut) out += "...";
  return out;
}

const Json* find_member(const Json& value, std::string_view key) {
  if (!value.is_object()) return nullptr;
  const auto it = value.find(key);
  return it == value.end() ? nullptr : &*it;
}

}  // namespace hoop::io
