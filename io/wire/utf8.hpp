#pragma once
// UTF-8 validation and encoding, shared by the JSON parser (which rejects invalid text) and the
// writer (which must never emit it).

#include <cstddef>
#include <string>
#include <string_view>

namespace hoop::io {

// The length (1 to 4) of the well-formed UTF-8 sequence that starts `s`, or 0 when `s` is empty
// or starts with an ill-formed one: a stray continuation byte, a truncated sequence, an overlong
// form, a UTF-16 surrogate (U+D800 to U+DFFF) or a code point above U+10FFFF.
std::size_t utf8_sequence_length(std::string_view s);

// Appends the UTF-8 form of `code_point`, which must be a Unicode scalar value.
void append_utf8(std::string& out, char32_t code_point);

}  // namespace hoop::io
