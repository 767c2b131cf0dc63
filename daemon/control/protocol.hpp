#pragma once
// The control socket's protocol, version 1: line-delimited JSON over a Unix stream socket
// (default /run/hoopd/control.sock), spoken by hoopctl and by anything that can write a line
// (`socat - UNIX-CONNECT:/run/hoopd/control.sock`).
//
// Each line is one JSON object in UTF-8, terminated by "\n" (a "\r" before it is ignored).
// A request is at most 1024 bytes before its newline; a reply at most 64 KiB (status replies
// carry per-task timing tables and outgrow 1024 bytes).
//
//   request   {"v":1,"id":7,"cmd":"arm"}
//     v     required, the protocol version; only 1 is spoken
//     id    optional non-negative integer below 2^53, echoed in the reply
//     cmd   status | arm | disarm | takeoff | trigger | land | kill | stats | trial
//     dry   optional boolean, with trigger only: a dry-run trial (the vehicle holds its hover
//           while the throw is tracked, predicted and replanned; each forecast is scored)
//     Other members are ignored, so that later versions may add optional ones.
//
//   reply     {"v":1,"id":7,"ok":true,"state":"Armed","message":"armed"}
//             {"v":1,"id":7,"ok":false,"error":"trigger is refused in TakingOff: it is ..."}
//     id       the request's id, or null when the request had none or could not be read
//     ok       whether the command was accepted
//     state    the trial state after the command (when the daemon says)
//     message  a short human answer (when accepted)
//     error    why not (always present when ok is false)
//     data     an object, for status, stats and trial
//
// Every request gets exactly one reply, in order. A line that is not a valid request
// (malformed JSON, too long, wrong version, unknown command) gets an error reply and the
// connection stays usable; an over-long line is discarded up to its newline. A command runs
// only once its newline has arrived: a client that dies mid-line runs nothing.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/util/result.hpp"
#include "io/wire/json.hpp"

namespace hoop::control_socket {

inline constexpr int kProtocolVersion = 1;
inline constexpr std::size_t kMaxRequestBytes = 1024;
inline constexpr std::size_t kMaxReplyBytes = 64 * 1024;
// Ids travel as JSON numbers (doubles); above this they would not come back intact.
inline constexpr std::uint64_t kMaxId = (std::uint64_t{1} << 53) - 1;

enum class Command { kStatus, kArm, kDisarm, kTakeoff, kTrigger, kLand, kKill, kStats, kTrial };
inline constexpr std::array kCommands{Command::kStatus,  Command::kArm,     Command::kDisarm,
                                      Command::kTakeoff, Command::kTrigger, Command::kLand,
                                      Command::kKill,    Command::kStats,   Command::kTrial};

std::string_view to_string(Command command);  // "status", "arm", ...
std::optional<Command> parse_command(std::string_view name);
std::string command_list();  // "status, arm, disarm, takeoff, trigger, land, kill, stats, trial"

struct Request {
  std::optional<std::uint64_t> id;
  Command command = Command::kStatus;
  bool dry = false;  // trigger only
};

// Why a line is not a request, and the request's id when it could still be read (so that the
// error reply goes to the right caller).
struct RequestError {
  std::optional<std::uint64_t> id;
  std::string message;
};

Result<Request, RequestError> parse_request(std::string_view line);
std::string encode_request(const Request& request);  // one line, without the "\n"

struct Reply {
  bool ok = false;
  std::string state, message, error;  // empty ones are left out of the line
  io::Json data;                      // null if none
};

// One line, without the "\n".
std::string encode_reply(const Reply& reply, std::optional<std::uint64_t> id);

// Helpers for the replies every server sends on its own.
Reply error_reply(std::string error);

struct ReceivedReply {
  std::optional<std::uint64_t> id;
  Reply reply;
};

// A reply line as the client reads it: strict about v, ok and the types of what is present.
Result<ReceivedReply, std::string> parse_reply(std::string_view line);

// The error of a reply to a peer the daemon does not let in starts with this; hoopctl turns it
// into its permission-denied exit status.
inline constexpr std::string_view kNotAuthorisedPrefix = "not authorised: ";

}  // namespace hoop::control_socket
