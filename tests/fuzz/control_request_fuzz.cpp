// libFuzzer target for the control protocol, the one input that comes from other processes:
// the bytes, cut into the pieces a socket could deliver (the first byte says where), go
// through the server's LineFramer at the server's bound (kMaxRequestBytes), and every line is
// read as a request by parse_request (the daemon's side) and as a reply by parse_reply
// (hoopctl's side). Invariants, each a finding when broken:
//   - a line the framer hands over is within the bound and holds no newline;
//   - a request that parses encodes to a line that parses to the same request;
//   - a refused request or reply says why;
//   - every line the protocol writes (the request's encoding, the error reply to a refused
//     request, a parsed reply encoded again) is one valid JSON text (so valid UTF-8) without
//     a newline.
// Hand-written because no Debian package fuzzes our protocol; libFuzzer drives it.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "daemon/control/line_framer.hpp"
#include "daemon/control/protocol.hpp"
#include "io/wire/json.hpp"

namespace {

namespace socket = hoop::control_socket;

void check(bool ok) {
  if (!ok) std::abort();
}

void check_written(std::string_view line) {
  check(line.find('\n') == std::string_view::npos);
  // nlohmann-json's own reader refuses invalid UTF-8 in strings; outside them JSON is ASCII.
  check(!hoop::io::Json::parse(line, nullptr, /*allow_exceptions=*/false).is_discarded());
}

bool on_line(std::string_view line) {
  check(line.size() <= socket::kMaxRequestBytes);
  check(line.find('\n') == std::string_view::npos);
  const auto request = socket::parse_request(line);
  if (request) {
    const std::string again = socket::encode_request(*request);
    check_written(again);
    const auto reread = socket::parse_request(again);
    check(static_cast<bool>(reread));
    check(reread->id == request->id && reread->command == request->command &&
          reread->dry == request->dry);
  } else {
    check(!request.error().message.empty());
    check_written(
        socket::encode_reply(socket::error_reply(request.error().message), request.error().id));
  }
  const auto reply = socket::parse_reply(line);
  if (reply) {
    check_written(socket::encode_reply(reply->reply, reply->id));
  } else {
    check(!reply.error().empty());
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte: the size of the pieces the rest arrives in (1 to 256 bytes).
  const std::size_t piece = static_cast<std::size_t>(data[0]) + 1;
  std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  socket::LineFramer framer(socket::kMaxRequestBytes);
  while (!bytes.empty()) {
    const std::string_view chunk = bytes.substr(0, piece);
    const std::size_t taken = framer.feed(chunk, on_line, [] { return true; });
    check(taken == chunk.size());
    bytes.remove_prefix(chunk.size());
  }
  return 0;
}
