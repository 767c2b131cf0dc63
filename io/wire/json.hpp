#pragma once
// JSON for the control socket, the daemon's status and trial records, and hoopsim's reports:
// nlohmann-json's value, with the strict reading the control socket needs in front of it.
//
// `Json` is nlohmann::ordered_json, so that members keep their insertion order and what the
// daemon builds is what the operator reads. Text from another process goes through
// parse_json(), never through Json::parse(): nlohmann-json keeps the last of two equal keys
// (two "cmd" members would make a request mean two things), skips a byte-order mark, accepts
// numbers that overflow to infinity, and bounds neither depth nor size. Text goes out through
// dump_json(), never through Json::dump(): the latter throws on invalid UTF-8 in a string, and a
// string may hold a client's bytes.

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/util/result.hpp"

namespace hoop::io {

using Json = nlohmann::ordered_json;

struct JsonLimits {
  int max_depth = 16;                   // nesting of arrays and objects
  std::size_t max_bytes = 1024 * 1024;  // the whole text
};

struct JsonError {
  std::string message;            // what went wrong, e.g. "duplicate key 'cmd' in an object"
  std::size_t offset = 0;         // byte offset into the text where it went wrong
  std::string to_string() const;  // "at byte 12: duplicate key 'cmd' in an object"
};

// One JSON text, surrounded by optional whitespace and nothing else, within `limits`, with no
// duplicate key in any object, valid UTF-8 in every string, finite numbers and no byte-order
// mark.
Result<Json, JsonError> parse_json(std::string_view text, JsonLimits limits = {});

// Compact text with no whitespace. NaN and infinities print as null (JSON has no spelling for
// them); invalid UTF-8 in strings prints as U+FFFD, so the output is always valid JSON.
std::string dump_json(const Json& value);

// `text` with every byte that is not well-formed UTF-8 replaced by U+FFFD, by the same rule
// as dump_json: for text that goes where only UTF-8 may (a figure's title, cairo).
std::string valid_utf8(std::string_view text);

// Text from another process as a log line may carry it: printable ASCII as it is, anything
// else escaped (\n, \xHH), so that it cannot forge log lines; cut to `max` characters.
std::string printable(std::string_view text, std::size_t max = 40);

// The member named `key`, or nullptr when `value` is not an object or has no such member.
const Json* find_member(const Json& value, std::string_view key);

}  // namespace hoop::io
