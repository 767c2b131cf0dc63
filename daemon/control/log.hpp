#pragma once
// The control server's log: a callback rather than spdlog, so that the server is testable on
// its own and the daemon decides where lines go.

#include <functional>
#include <string_view>

namespace hoop::control_socket {

enum class LogLevel { kDebug, kInfo, kWarning, kError };

using Logger = std::function<void(LogLevel, std::string_view)>;

}  // namespace hoop::control_socket
