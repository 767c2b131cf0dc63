#pragma once
// A small JSON value, parser and writer for the control socket (no JSON library is allowed in
// the tree). Parsing is a pure function over bytes with explicit limits, so it can be fuzzed
// and fed hostile input: a request line comes from any process that can reach the socket.
//
// Numbers are doubles (integers are exact up to 2^53). Object members keep their insertion
// order, so what the daemon builds is what the operator reads; duplicate keys are rejected by
// the parser because two "cmd" members would make a request mean two things.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/util/result.hpp"

namespace hoop::io {

struct JsonLimits {
  int max_depth = 16;                   // nesting of arrays and objects; bounds the recursion
  std::size_t max_bytes = 1024 * 1024;  // the whole text
};

struct JsonError {
  std::string message;            // what went wrong, e.g. "expected ':' after an object key"
  std::size_t offset = 0;         // byte offset into the text where it went wrong
  std::string to_string() const;  // "at byte 12: expected ':' after an object key"
};

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  using Array = std::vector<Json>;
  using Member = std::pair<std::string, Json>;
  using Object = std::vector<Member>;

  Json() = default;            // null
  Json(std::nullptr_t) {}      // NOLINT: implicit, so that builders read like JSON.
  Json(bool b) : value_(b) {}  // NOLINT
  template <class T>
  requires(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) Json(T number)
      : value_(static_cast<double>(number)) {}          // NOLINT
  Json(std::string s) : value_(std::move(s)) {}         // NOLINT
  Json(std::string_view s) : value_(std::string(s)) {}  // NOLINT
  Json(const char* s) : value_(std::string(s)) {}       // NOLINT
  Json(const void*) = delete;               // any other pointer would silently become a bool
  Json(Array a) : value_(std::move(a)) {}   // NOLINT
  Json(Object o) : value_(std::move(o)) {}  // NOLINT

  static Json array() { return Json(Array{}); }
  static Json object() { return Json(Object{}); }

  Type type() const { return static_cast<Type>(value_.index()); }
  bool is_null() const { return type() == Type::kNull; }
  bool is_bool() const { return type() == Type::kBool; }
  bool is_number() const { return type() == Type::kNumber; }
  bool is_string() const { return type() == Type::kString; }
  bool is_array() const { return type() == Type::kArray; }
  bool is_object() const { return type() == Type::kObject; }

  // Reading the wrong type is a programming error (HOOP_CHECK): test with is_*() first.
  bool as_bool() const;
  double as_number() const;
  const std::string& as_string() const;
  const Array& as_array() const;
  const Object& as_object() const;

  // The member named `key`, or nullptr when this is not an object or has no such member.
  const Json* find(std::string_view key) const;

  // Builders. set() replaces an existing member in place (keeping its position) or appends.
  Json& set(std::string key, Json value);
  Json& push(Json value);

  // Compact text with no whitespace. Numbers print in the shortest form that reads back to the
  // same double; NaN and infinities print as null (JSON has no spelling for them); invalid
  // UTF-8 in strings prints as U+FFFD, so the output is always valid JSON.
  std::string dump() const;
  void dump_to(std::string& out) const;

  friend bool operator==(const Json&, const Json&) = default;

 private:
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> value_;
};

const char* to_string(Json::Type type);  // "null", "bool", "number", ...

// One JSON text, surrounded by optional whitespace and nothing else.
Result<Json, JsonError> parse_json(std::string_view text, JsonLimits limits = {});

}  // namespace hoop::io
