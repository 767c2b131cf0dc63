// Formats a NatnetError for a log line; the only place the NatNet codecs allocate.

#include "io/wire/natnet_error.hpp"

#include <sstream>

namespace hoop::io::wire {

std::string NatnetError::to_string() const {
  std::ostringstream out;
  out << context << ": " << field;
  switch (problem) {
    case NatnetProblem::kTruncated:
      out << " at byte " << offset << " needs " << needed << " bytes, " << available << " left";
      break;
    case NatnetProblem::kNegative:
      out << " " << value << " at byte " << offset;
      break;
    case NatnetProblem::kCountPastEnd:
      out << " " << value << " at byte " << offset << " runs past the end (at least "
          << value * needed << " bytes, " << available << " left)";
      break;
    case NatnetProblem::kSizePastEnd:
      out << " " << value << " at byte " << offset << " runs past the end (" << available
          << " bytes left)";
      break;
    case NatnetProblem::kSizeMismatch:
      out << " " << value << " at byte " << offset << " disagrees with its content (" << needed
          << " bytes)";
      break;
    case NatnetProblem::kUnterminated:
      out << " at byte " << offset << " has no terminating NUL (" << available << " bytes left)";
      break;
    case NatnetProblem::kNameTooLong:
      out << " at byte " << offset << " is " << value << " bytes long (at most " << needed << ")";
      break;
    case NatnetProblem::kWrongMessage:
      out << " " << value << " at byte " << offset << ", expected " << needed;
      break;
    case NatnetProblem::kUnknownType:
      out << " " << value << " at byte " << offset
          << " is not a known description type (0..6), and before NatNet 4.1 there is no size"
             " to skip it by";
      break;
    case NatnetProblem::kUnsupportedVersion:
      out << " " << value << "." << needed << " is not supported (3.0 and later are)";
      break;
  }
  return out.str();
}

}  // namespace hoop::io::wire
