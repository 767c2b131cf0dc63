#pragma once
// Transport endpoints as typed values, parsed from the URIs operators write in the config
// (cflib's conventions for links, so URIs users already type keep working). The config layer
// validates with these parsers; the io layer opens transports from the same typed values.
//
//   mocap:  sim://
//           natnet://GROUP:PORT?server=HOST&iface=ADDR&up=z|y   (multicast: GROUP is 224/4)
//           natnet://SERVER[:PORT]?iface=ADDR&up=z|y             (unicast: CONNECT + KEEPALIVE)
//           (either with cmd=PORT: the server's command port, when it is not Motive's 1510)
//           dds://TOPIC?domain=N&type=named_pose_array|pose_stamped
//   link:   sim://
//           radio://DONGLE/CHANNEL/RATE[/ADDRESS]   e.g. radio://0/80/2M/E7E7E7E7E7
//           udp://HOST:PORT
//           can://IFNAME?id=ID&fd=0|1

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "core/util/result.hpp"

namespace hoop::uri {

struct SimEndpoint {
  bool operator==(const SimEndpoint&) const = default;
};

enum class UpAxis { kZ, kY };

struct NatnetEndpoint {
  std::string host;           // multicast group, or the server itself when unicast
  std::uint16_t port = 1511;  // data port
  bool multicast = true;
  std::string server;                 // where commands go; defaults to host when unicast
  std::uint16_t command_port = 1510;  // the server's (Motive's) command port
  std::string iface;                  // local interface address; empty: any
  UpAxis up = UpAxis::kZ;
  bool operator==(const NatnetEndpoint&) const = default;
};

enum class DdsPoseType { kNamedPoseArray, kPoseStamped };

struct DdsEndpoint {
  std::string topic;  // DDS topic name, e.g. rt/poses
  int domain = 0;
  DdsPoseType type = DdsPoseType::kNamedPoseArray;
  bool operator==(const DdsEndpoint&) const = default;
};

enum class RadioRate { k250K, k1M, k2M };

struct RadioEndpoint {
  int dongle = 0;
  int channel = 80;
  RadioRate rate = RadioRate::k2M;
  std::uint64_t address = 0xE7E7E7E7E7;  // 40 bits
  bool operator==(const RadioEndpoint&) const = default;
};

struct UdpEndpoint {
  std::string host;
  std::uint16_t port = 0;
  bool operator==(const UdpEndpoint&) const = default;
};

struct CanEndpoint {
  std::string ifname;
  std::uint32_t id = 0;  // 11-bit if ≤ 0x7FF, else 29-bit extended
  bool fd = false;
  bool operator==(const CanEndpoint&) const = default;
};

using MocapEndpoint = std::variant<SimEndpoint, NatnetEndpoint, DdsEndpoint>;
using LinkEndpoint = std::variant<SimEndpoint, RadioEndpoint, UdpEndpoint, CanEndpoint>;

// Errors say what was expected and what was found, e.g.
// "radio channel must be 0..125, found 200 in 'radio://0/200/2M'".
Result<MocapEndpoint> parse_mocap_uri(std::string_view text);
Result<LinkEndpoint> parse_link_uri(std::string_view text);

// The scheme's name ("sim", "natnet", ...), for summaries.
std::string_view scheme_name(const MocapEndpoint& endpoint);
std::string_view scheme_name(const LinkEndpoint& endpoint);

}  // namespace hoop::uri
