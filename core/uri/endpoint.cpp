#include "core/uri/endpoint.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <map>
#include <optional>
#include <vector>

namespace hoop::uri {

namespace {

// scheme://body?key=value&key=value
struct Parts {
  std::string scheme;
  std::string body;
  std::map<std::string, std::string> query;
};

Error fail(std::string_view text, const std::string& what) {
  return Error{what + " in '" + std::string(text) + "'"};
}

Result<Parts> split(std::string_view text) {
  const auto sep = text.find("://");
  if (sep == std::string_view::npos || sep == 0) {
    return fail(text, "expected SCHEME://..., found no scheme");
  }
  Parts parts;
  parts.scheme = std::string(text.substr(0, sep));
  std::string_view rest = text.substr(sep + 3);
  const auto q = rest.find('?');
  parts.body = std::string(rest.substr(0, q));
  if (q != std::string_view::npos) {
    std::string_view query = rest.substr(q + 1);
    while (!query.empty()) {
      const auto amp = query.find('&');
      const std::string_view item = query.substr(0, amp);
      const auto eq = item.find('=');
      if (eq == std::string_view::npos || eq == 0) {
        return fail(text, "expected key=value in the query, found '" + std::string(item) + "'");
      }
      const std::string key(item.substr(0, eq));
      if (!parts.query.emplace(key, std::string(item.substr(eq + 1))).second) {
        return fail(text, "query key '" + key + "' given twice");
      }
      if (amp == std::string_view::npos) break;
      query = query.substr(amp + 1);
    }
  }
  return parts;
}

std::optional<Error> only_keys(std::string_view text, const Parts& parts,
                               std::initializer_list<std::string_view> allowed) {
  for (const auto& [key, value] : parts.query) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      return fail(text, "unknown query key '" + key + "' for " + parts.scheme + "://" +
                            (list.empty() ? " (it takes none)" : " (known: " + list + ")"));
    }
  }
  return std::nullopt;
}

std::optional<long long> to_integer(std::string_view s, int base = 10) {
  if (base == 16 && s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) s.remove_prefix(2);
  long long value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value, base);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

bool is_hostname(std::string_view s) {
  if (s.empty() || s.size() > 253) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '_';
  });
}

std::optional<std::array<int, 4>> to_ipv4(std::string_view s) {
  std::array<int, 4> octets{};
  for (int i = 0; i < 4; ++i) {
    const auto dot = s.find('.');
    if ((i < 3) == (dot == std::string_view::npos)) return std::nullopt;
    const auto value = to_integer(s.substr(0, dot));
    if (!value || *value < 0 || *value > 255) return std::nullopt;
    octets[i] = static_cast<int>(*value);
    if (i < 3) s = s.substr(dot + 1);
  }
  return octets;
}

// HOST:PORT with the port optional (then default_port, or an error when it is 0).
Result<std::pair<std::string, std::uint16_t>> host_port(std::string_view text,
                                                        std::string_view body,
                                                        std::uint16_t default_port) {
  const auto colon = body.rfind(':');
  std::string_view host = body.substr(0, colon);
  std::uint16_t port = default_port;
  if (colon != std::string_view::npos) {
    const auto value = to_integer(body.substr(colon + 1));
    if (!value || *value < 1 || *value > 65535) {
      return fail(text,
                  "expected a port 1..65535, found '" + std::string(body.substr(colon + 1)) + "'");
    }
    port = static_cast<std::uint16_t>(*value);
  } else if (default_port == 0) {
    return fail(text, "expected HOST:PORT, found no port");
  }
  if (!is_hostname(host)) {
    return fail(text, "expected a host name or IPv4 address, found '" + std::string(host) + "'");
  }
  return std::pair{std::string(host), port};
}

Result<MocapEndpoint> parse_natnet(std::string_view text, const Parts& parts) {
  if (auto e = only_keys(text, parts, {"server", "cmd", "iface", "up"})) return *e;
  auto hp = host_port(text, parts.body, 1511);
  if (!hp) return hp.error();
  NatnetEndpoint n;
  n.host = hp->first;
  n.port = hp->second;
  const auto ip = to_ipv4(n.host);
  n.multicast = ip && (*ip)[0] >= 224 && (*ip)[0] <= 239;
  if (auto it = parts.query.find("server"); it != parts.query.end()) {
    if (!is_hostname(it->second)) {
      return fail(text, "expected server=HOST, found '" + it->second + "'");
    }
    n.server = it->second;
  } else if (n.multicast) {
    return fail(text, "multicast natnet:// needs server=HOST (Motive's address, for commands)");
  } else {
    n.server = n.host;
  }
  if (auto it = parts.query.find("cmd"); it != parts.query.end()) {
    const auto value = to_integer(it->second);
    if (!value || *value < 1 || *value > 65535) {
      return fail(text, "expected cmd=PORT 1..65535, found '" + it->second + "'");
    }
    n.command_port = static_cast<std::uint16_t>(*value);
  }
  if (auto it = parts.query.find("iface"); it != parts.query.end()) {
    if (!to_ipv4(it->second)) {
      return fail(text, "expected iface=IPv4 address, found '" + it->second + "'");
    }
    n.iface = it->second;
  }
  if (auto it = parts.query.find("up"); it != parts.query.end()) {
    if (it->second == "z") {
      n.up = UpAxis::kZ;
    } else if (it->second == "y") {
      n.up = UpAxis::kY;
    } else {
      return fail(text, "expected up=z or up=y, found '" + it->second + "'");
    }
  }
  return MocapEndpoint{n};
}

Result<MocapEndpoint> parse_dds(std::string_view text, const Parts& parts) {
  if (auto e = only_keys(text, parts, {"domain", "type"})) return *e;
  DdsEndpoint d;
  d.topic = parts.body;
  if (d.topic.empty() || d.topic.front() == '/' || d.topic.back() == '/') {
    return fail(text, "expected a DDS topic such as rt/poses, found '" + d.topic + "'");
  }
  if (auto it = parts.query.find("domain"); it != parts.query.end()) {
    const auto value = to_integer(it->second);
    if (!value || *value < 0 || *value > 232) {
      return fail(text, "expected domain=0..232, found '" + it->second + "'");
    }
    d.domain = static_cast<int>(*value);
  }
  if (auto it = parts.query.find("type"); it != parts.query.end()) {
    if (it->second == "named_pose_array") {
      d.type = DdsPoseType::kNamedPoseArray;
    } else if (it->second == "pose_stamped") {
      d.type = DdsPoseType::kPoseStamped;
    } else {
      return fail(
          text, "expected type=named_pose_array or type=pose_stamped, found '" + it->second + "'");
    }
  }
  return MocapEndpoint{d};
}

std::vector<std::string_view> split_path(std::string_view body) {
  std::vector<std::string_view> out;
  while (true) {
    const auto slash = body.find('/');
    out.push_back(body.substr(0, slash));
    if (slash == std::string_view::npos) break;
    body = body.substr(slash + 1);
  }
  return out;
}

Result<LinkEndpoint> parse_radio(std::string_view text, const Parts& parts) {
  if (auto e = only_keys(text, parts, {})) return *e;
  const auto fields = split_path(parts.body);
  if (fields.size() < 3 || fields.size() > 4) {
    return fail(text, "expected radio://DONGLE/CHANNEL/RATE[/ADDRESS]");
  }
  RadioEndpoint r;
  const auto dongle = to_integer(fields[0]);
  if (!dongle || *dongle < 0 || *dongle > 15) {
    return fail(text, "expected a dongle index 0..15, found '" + std::string(fields[0]) + "'");
  }
  r.dongle = static_cast<int>(*dongle);
  const auto channel = to_integer(fields[1]);
  if (!channel || *channel < 0 || *channel > 125) {
    return fail(text, "expected a radio channel 0..125, found '" + std::string(fields[1]) + "'");
  }
  r.channel = static_cast<int>(*channel);
  if (fields[2] == "250K") {
    r.rate = RadioRate::k250K;
  } else if (fields[2] == "1M") {
    r.rate = RadioRate::k1M;
  } else if (fields[2] == "2M") {
    r.rate = RadioRate::k2M;
  } else {
    return fail(text,
                "expected a data rate 250K, 1M or 2M, found '" + std::string(fields[2]) + "'");
  }
  if (fields.size() == 4) {
    const auto address = fields[3].size() == 10 ? to_integer(fields[3], 16) : std::nullopt;
    if (!address) {
      return fail(text, "expected a 10-hex-digit address such as E7E7E7E7E7, found '" +
                            std::string(fields[3]) + "'");
    }
    r.address = static_cast<std::uint64_t>(*address);
  }
  return LinkEndpoint{r};
}

Result<LinkEndpoint> parse_udp(std::string_view text, const Parts& parts) {
  if (auto e = only_keys(text, parts, {})) return *e;
  auto hp = host_port(text, parts.body, 0);
  if (!hp) return hp.error();
  return LinkEndpoint{UdpEndpoint{hp->first, hp->second}};
}

Result<LinkEndpoint> parse_can(std::string_view text, const Parts& parts) {
  if (auto e = only_keys(text, parts, {"id", "fd"})) return *e;
  CanEndpoint c;
  c.ifname = parts.body;
  // IFNAMSIZ is 16 including the terminating NUL.
  if (c.ifname.empty() || c.ifname.size() > 15 || c.ifname.find('/') != std::string::npos) {
    return fail(text, "expected an interface name of 1..15 characters, found '" + c.ifname + "'");
  }
  const auto id_it = parts.query.find("id");
  if (id_it == parts.query.end()) return fail(text, "can:// needs id=CAN_ID (e.g. id=0x100)");
  const auto id = to_integer(id_it->second, 16);
  if (!id || *id < 0 || *id > 0x1FFFFFFF) {
    return fail(text, "expected id=0x0..0x1FFFFFFF, found '" + id_it->second + "'");
  }
  c.id = static_cast<std::uint32_t>(*id);
  if (auto it = parts.query.find("fd"); it != parts.query.end()) {
    if (it->second != "0" && it->second != "1") {
      return fail(text, "expected fd=0 or fd=1, found '" + it->second + "'");
    }
    c.fd = it->second == "1";
  }
  return LinkEndpoint{c};
}

template <class Endpoint>
Result<Endpoint> parse_sim(std::string_view text, const Parts& parts) {
  if (!parts.body.empty() || !parts.query.empty()) {
    return fail(text, "sim:// takes no host, path or query");
  }
  return Endpoint{SimEndpoint{}};
}

}  // namespace

Result<MocapEndpoint> parse_mocap_uri(std::string_view text) {
  auto parts = split(text);
  if (!parts) return parts.error();
  if (parts->scheme == "sim") return parse_sim<MocapEndpoint>(text, *parts);
  if (parts->scheme == "natnet") return parse_natnet(text, *parts);
  if (parts->scheme == "dds") return parse_dds(text, *parts);
  return fail(text, "expected a mocap URI scheme sim://, natnet:// or dds://, found '" +
                        parts->scheme + "://'");
}

Result<LinkEndpoint> parse_link_uri(std::string_view text) {
  auto parts = split(text);
  if (!parts) return parts.error();
  if (parts->scheme == "sim") return parse_sim<LinkEndpoint>(text, *parts);
  if (parts->scheme == "radio") return parse_radio(text, *parts);
  if (parts->scheme == "udp") return parse_udp(text, *parts);
  if (parts->scheme == "can") return parse_can(text, *parts);
  return fail(text, "expected a link URI scheme sim://, radio://, udp:// or can://, found '" +
                        parts->scheme + "://'");
}

std::string_view scheme_name(const MocapEndpoint& endpoint) {
  static constexpr std::string_view kNames[] = {"sim", "natnet", "dds"};
  return kNames[endpoint.index()];
}

std::string_view scheme_name(const LinkEndpoint& endpoint) {
  static constexpr std::string_view kNames[] = {"sim", "radio", "udp", "can"};
  return kNames[endpoint.index()];
}

}  // namespace hoop::uri
