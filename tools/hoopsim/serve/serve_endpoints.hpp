#pragma once
// Where `hoopsim serve` listens: --natnet ADDR:PORT (Motive's command port, where clients send
// CONNECT and REQUEST_MODELDEF) and --crtp udp://HOST:PORT (the simulated Crazyflie). Pure
// parsing, with errors that quote what was given.
//
// NatNet as natnet:// clients (io/mocap/natnet_source.hpp) expect it:
//   unicast ADDR (e.g. 127.0.0.1): the command socket is bound to ADDR:PORT, and frames go to
//     each client that sent CONNECT, at the address and port CONNECT came from (the client's
//     command socket). The daemon's URI is natnet://ADDR (commands go to ADDR:1510).
//   multicast ADDR (224.0.0.0/4, e.g. 239.255.42.99): the command socket is bound to any
//     address at PORT, and frames go to the group at the data port PORT + 1 only. The
//     daemon's URI is natnet://ADDR:PORT+1?server=HOST.

#include <netinet/in.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "core/uri/endpoint.hpp"
#include "core/util/result.hpp"

namespace hoop::tools {

struct NatnetListen {
  std::string address;     // as given (dotted IPv4)
  in_addr ip{};            // the same, parsed
  std::uint16_t port = 0;  // command port; 0 = ephemeral (tests)
  bool multicast = false;
  // Where frames go when multicast: PORT + 1 (Motive's 1510/1511 pair).
  std::uint16_t data_port() const { return static_cast<std::uint16_t>(port + 1); }
  std::string text() const { return address + ":" + std::to_string(port); }
};

// "ADDR:PORT": a dotted IPv4 address and a port 0..65534 (the data port is PORT + 1).
Result<NatnetListen> parse_natnet_listen(std::string_view text);

// "udp://HOST:PORT" as the daemon's transports.link would name it.
Result<uri::UdpEndpoint> parse_crtp_listen(std::string_view text);

}  // namespace hoop::tools
