// Parsing hoopsim serve's --natnet and --crtp (serve_endpoints.hpp).

#include "tools/hoopsim/serve/serve_endpoints.hpp"

#include <arpa/inet.h>

#include <charconv>
#include <variant>

namespace hoop::tools {

Result<NatnetListen> parse_natnet_listen(std::string_view text) {
  const std::string quoted = "--natnet '" + std::string(text) + "'";
  const auto colon = text.rfind(':');
  if (colon == std::string_view::npos) {
    return Error{quoted + ": expected ADDR:PORT (e.g. 127.0.0.1:1510), found no port"};
  }
  NatnetListen out;
  out.address = std::string(text.substr(0, colon));
  if (::inet_pton(AF_INET, out.address.c_str(), &out.ip) != 1) {
    return Error{quoted + ": expected a dotted IPv4 address, found '" + out.address + "'"};
  }
  const std::string_view port = text.substr(colon + 1);
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc{} || end != port.data() + port.size() || value > 65534) {
    return Error{quoted + ": expected a port 0..65534 (the data port is PORT + 1), found '" +
                 std::string(port) + "'"};
  }
  out.port = static_cast<std::uint16_t>(value);
  const std::uint32_t first = ntohl(out.ip.s_addr) >> 24;
  out.multicast = first >= 224 && first <= 239;
  return out;
}

Result<uri::UdpEndpoint> parse_crtp_listen(std::string_view text) {
  auto parsed = uri::parse_link_uri(text);
  if (!parsed) return Error{"--crtp: " + parsed.error().message};
  if (const auto* udp = std::get_if<uri::UdpEndpoint>(&*parsed)) return *udp;
  return Error{"--crtp '" + std::string(text) +
               "': expected udp://HOST:PORT (the simulated Crazyflie speaks CRTP over UDP)"};
}

}  // namespace hoop::tools
