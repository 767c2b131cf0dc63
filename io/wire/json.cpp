// The Json value and its writer; the parser is in json_parser.cpp.

#include "io/wire/json.hpp"

#include <charconv>
#include <cmath>

#include "core/util/check.hpp"
#include "io/wire/utf8.hpp"

namespace hoop::io {

std::string JsonError::to_string() const {
  return "at byte " + std::to_string(offset) + ": " + message;
}

const char* to_string(Json::Type type) {
  switch (type) {
    case Json::Type::kNull:
      return "null";
    case Json::Type::kBool:
      return "bool";
    case Json::Type::kNumber:
      return "number";
    case Json::Type::kString:
      return "string";
    case Json::Type::kArray:
      return "array";
    case Json::Type::kObject:
      return "object";
  }
  return "?";
}

bool Json::as_bool() const {
  HOOP_CHECK(is_bool(), "the value is a " << to_string(type()));
  return std::get<bool>(value_);
}
double Json::as_number() const {
  HOOP_CHECK(is_number(), "the value is a " << to_string(type()));
  return std::get<double>(value_);
}
const std::string& Json::as_string() const {
  HOOP_CHECK(is_string(), "the value is a " << to_string(type()));
  return std::get<std::string>(value_);
}
const Json::Array& Json::as_array() const {
  HOOP_CHECK(is_array(), "the value is a " << to_string(type()));
  return std::get<Array>(value_);
}
const Json::Object& Json::as_object() const {
  HOOP_CHECK(is_object(), "the value is a " << to_string(type()));
  return std::get<Object>(value_);
}

const Json* Json::find(std::string_view key) const {
  if (!is_object()) return nullptr;
  for (const auto& [k, v] : std::get<Object>(value_)) {
    if (k == key) return &v;
  }
  return nullptr;
}

Json& Json::set(std::string key, Json value) {
  HOOP_CHECK(is_object(), "set(\"" << key << "\") on a " << to_string(type()));
  auto& members = std::get<Object>(value_);
  for (auto& [k, v] : members) {
    if (k == key) {
      v = std::move(value);
      return *this;
    }
  }
  members.emplace_back(std::move(key), std::move(value));
  return *this;
}

Json& Json::push(Json value) {
  HOOP_CHECK(is_array(), "push() on a " << to_string(type()));
  std::get<Array>(value_).push_back(std::move(value));
  return *this;
}

namespace {

void dump_number(double x, std::string& out) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  // Shortest round-trip form; -0 prints as "-0", which reads back as -0.
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, ec == std::errc{} ? end : buf);
}

void dump_string(std::string_view s, std::string& out) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += '"';
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {
      const std::size_t n = utf8_sequence_length(s.substr(i));
      if (n == 0) {
        out += "\xEF\xBF\xBD";  // U+FFFD for a byte that starts no valid sequence
        ++i;
      } else {
        out.append(s.substr(i, n));
        i += n;
      }
      continue;
    }
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          out += "\\u00";
          out += kHex[c >> 4];
          out += kHex[c & 0xf];
        } else {
          out += static_cast<char>(c);
        }
    }
    ++i;
  }
  out += '"';
}

}  // namespace

void Json::dump_to(std::string& out) const {
  switch (type()) {
    case Type::kNull:
      out += "null";
      return;
    case Type::kBool:
      out += std::get<bool>(value_) ? "true" : "false";
      return;
    case Type::kNumber:
      dump_number(std::get<double>(value_), out);
      return;
    case Type::kString:
      dump_string(std::get<std::string>(value_), out);
      return;
    case Type::kArray: {
      out += '[';
      bool first = true;
      for (const Json& v : std::get<Array>(value_)) {
        if (!first) out += ',';
        first = false;
        v.dump_to(out);
      }
      out += ']';
      return;
    }
    case Type::kObject: {
      out += '{';
      bool first = true;
      for (const auto& [k, v] : std::get<Object>(value_)) {
        if (!first) out += ',';
        first = false;
        dump_string(k, out);
        out += ':';
        v.dump_to(out);
      }
      out += '}';
      return;
    }
  }
}

std::string Json::dump() const {
  std::string out;
  dump_to(out);
  return out;
}

}  // namespace hoop::io
