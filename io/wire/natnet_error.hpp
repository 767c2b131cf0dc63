#pragma once
// Why a NatNet datagram was refused: which field, at which byte offset of the datagram, with
// which value. Plain data (static strings and integers), so that the decoders on the ingest
// thread can report an error without allocating; to_string() formats it for a log line, e.g.
// "NatNet frame: rigid body count -3 at byte 12".

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>

#include "core/util/result.hpp"

namespace hoop::io::wire {

enum class NatnetProblem : std::uint8_t {
  kTruncated,           // the field needs `needed` bytes, `available` are left
  kNegative,            // a count or size below zero
  kCountPastEnd,        // `value` items of at least `needed` bytes each cannot fit `available`
  kSizePastEnd,         // a byte size `value` larger than the `available` bytes left
  kSizeMismatch,        // a byte size `value` that disagrees with its content (`needed` bytes)
  kUnterminated,        // a string with no NUL in the `available` bytes left
  kNameTooLong,         // a name of `value` bytes (at most `needed`)
  kWrongMessage,        // message id `value` where `needed` was expected
  kUnknownType,         // a description type `value` that this version cannot skip
  kUnsupportedVersion,  // NatNet `value`.`needed`; 3.0 and later are decoded
};

struct NatnetError {
  const char* context = "NatNet";  // "NatNet frame", "NatNet MODELDEF", ...
  const char* field = "";          // "rigid body count"
  NatnetProblem problem = NatnetProblem::kTruncated;
  std::size_t offset = 0;  // byte offset of the field from the start of the datagram
  std::int64_t value = 0;
  std::int64_t needed = 0;
  std::int64_t available = 0;

  std::string to_string() const;
};

// What the decoders that fill a caller's object return: nothing, or why not.
using NatnetStatus = Result<std::monostate, NatnetError>;

}  // namespace hoop::io::wire
