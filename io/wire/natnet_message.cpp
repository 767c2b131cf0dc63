// NatNet header, SERVERINFO and the client's requests.

#include "io/wire/natnet_message.hpp"

#include <algorithm>

#include "io/wire/natnet_bytes.hpp"

namespace hoop::io::wire {

using natnet_detail::Reader;
using natnet_detail::Writer;

void NatnetName::assign(std::string_view text) {
  length = static_cast<std::uint8_t>(std::min(text.size(), kNatnetMaxNameLength));
  std::copy_n(text.data(), length, chars.data());
  chars[length] = '\0';
}

Result<NatnetHeader, NatnetError> decode_header(std::span<const std::uint8_t> datagram) {
  Reader r(datagram, 0, "NatNet header");
  NatnetHeader h;
  if (!r.read("message id", h.message_id)) return r.error();
  if (!r.read("n_data_bytes", h.payload_bytes)) return r.error();
  if (h.payload_bytes > r.remaining()) {
    r.fail(NatnetProblem::kSizePastEnd, "n_data_bytes", 2, h.payload_bytes, 0,
           r.remaining_signed());
    return r.error();
  }
  return h;
}

Result<NatnetServerInfo, NatnetError> decode_server_info(std::span<const std::uint8_t> datagram) {
  auto header = decode_header(datagram);
  if (!header) return header.error();
  Reader r(datagram.subspan(kNatnetHeaderBytes, header->payload_bytes), kNatnetHeaderBytes,
           "NatNet SERVERINFO");
  if (header->message_id != static_cast<std::uint16_t>(NatnetMessage::kServerInfo)) {
    r.fail(NatnetProblem::kWrongMessage, "message id", 0, header->message_id,
           static_cast<std::int64_t>(NatnetMessage::kServerInfo), 0);
    return r.error();
  }
  NatnetServerInfo info;
  // The name field is 256 bytes whatever the name's length; the name must end inside it.
  if (r.remaining() < 256) {
    r.skip("app name", 256);
    return r.error();
  }
  Reader name_field = r.take(256);
  std::string_view name;
  if (!name_field.string("app name", name)) return name_field.error();
  info.app_name.assign(name);
  for (auto& b : info.app_version) {
    if (!r.read("app version", b)) return r.error();
  }
  for (auto& b : info.natnet_version) {
    if (!r.read("natnet version", b)) return r.error();
  }
  if (r.remaining() == 0) return info;  // a NatNet 2.x server stops here
  std::uint8_t multicast = 0;
  if (!r.read("high_res_clock_frequency", info.high_res_clock_frequency) ||
      !r.read("data port", info.data_port) || !r.read("is_multicast", multicast)) {
    return r.error();
  }
  for (auto& b : info.multicast_group) {
    if (!r.read("multicast group", b)) return r.error();
  }
  info.multicast = multicast != 0;
  info.has_connection_info = true;
  return info;
}

namespace {

void put_header(Writer& w, NatnetMessage message, std::size_t payload) {
  w.put(static_cast<std::uint16_t>(message));
  w.put(static_cast<std::uint16_t>(payload));
}

void put_name_field(Writer& w, std::string_view name) {
  const std::size_t n = std::min(name.size(), kNatnetMaxNameLength);
  w.string(name.substr(0, n));
  w.zeros(256 - n - 1);
}

}  // namespace

std::array<std::uint8_t, kNatnetHeaderBytes + kNatnetServerInfoPayload> encode_server_info(
    const NatnetServerInfo& info) {
  std::array<std::uint8_t, kNatnetHeaderBytes + kNatnetServerInfoPayload> out{};
  Writer w(out);
  put_header(w, NatnetMessage::kServerInfo, kNatnetServerInfoPayload);
  put_name_field(w, info.app_name.view());
  for (const auto b : info.app_version) w.put(b);
  for (const auto b : info.natnet_version) w.put(b);
  w.put(info.high_res_clock_frequency);
  w.put(info.data_port);
  w.put(static_cast<std::uint8_t>(info.multicast ? 1 : 0));
  for (const auto b : info.multicast_group) w.put(b);
  return out;
}

std::array<std::uint8_t, kNatnetHeaderBytes + kNatnetConnectPayload> encode_connect(
    std::string_view app_name, std::array<std::uint8_t, 4> app_version) {
  std::array<std::uint8_t, kNatnetHeaderBytes + kNatnetConnectPayload> out{};
  Writer w(out);
  put_header(w, NatnetMessage::kConnect, kNatnetConnectPayload);
  put_name_field(w, app_name);
  for (const auto b : app_version) w.put(b);
  w.zeros(4);              // the client's NatNet library version: none, it depacketizes itself
  w.put(std::uint8_t{0});  // subscribed_data_only: every body
  w.zeros(4);              // bitstream version: the server's own
  w.put(std::uint8_t{0});  // the SDK's clients end the payload with a NUL
  return out;
}

std::array<std::uint8_t, kNatnetHeaderBytes> encode_request(NatnetMessage message) {
  std::array<std::uint8_t, kNatnetHeaderBytes> out{};
  Writer w(out);
  put_header(w, message, 0);
  return out;
}

}  // namespace hoop::io::wire
