// hoopsim serve's NatNet content (natnet_frames.hpp).

#include "tools/hoopsim/serve/natnet_frames.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <charconv>

namespace hoop::tools {

namespace {

// Motive's mean marker residual for a well-tracked body is a fraction of a millimetre.
constexpr float kMeanError = 0.0002f;

// A numeric spec is a streaming id (io/mocap/natnet_source.hpp reads it so).
bool streaming_id(const std::string& spec, std::int32_t& id) {
  if (spec.empty() || spec.size() > 9) return false;
  if (!std::all_of(spec.begin(), spec.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return false;
  }
  std::from_chars(spec.data(), spec.data() + spec.size(), id);
  return true;
}

io::wire::NatnetRigidBody body(std::int32_t id, const flight::BodyPose& pose) {
  io::wire::NatnetRigidBody b;
  b.id = id;
  b.position = {static_cast<float>(pose.position.x()), static_cast<float>(pose.position.y()),
                static_cast<float>(pose.position.z())};
  b.orientation = {static_cast<float>(pose.attitude.x()), static_cast<float>(pose.attitude.y()),
                   static_cast<float>(pose.attitude.z()), static_cast<float>(pose.attitude.w())};
  b.mean_error = pose.valid ? kMeanError : 0.0f;
  b.params = pose.valid ? 0x01 : 0x00;
  return b;
}

std::uint64_t ticks(std::int64_t ns) {
  return ns > 0 ? static_cast<std::uint64_t>(ns) : 0;
}

}  // namespace

Result<ServedBodies> served_bodies(const std::string& quad_spec, const std::string& hoop_spec) {
  if (quad_spec.empty() || hoop_spec.empty()) {
    return Error{
        "transports.quad_body and hoop_body must both name a body for hoopsim serve "
        "(found '" +
        quad_spec + "' and '" + hoop_spec + "')"};
  }
  ServedBodies s;
  s.quad_name = quad_spec;
  s.hoop_name = hoop_spec;
  const bool quad_numeric = streaming_id(quad_spec, s.quad_id);
  const bool hoop_numeric = streaming_id(hoop_spec, s.hoop_id);
  if (quad_numeric) s.quad_name = "quad";
  if (hoop_numeric) s.hoop_name = "hoop";
  // A named body gives way to a numbered one that took its default id.
  if (s.quad_id == s.hoop_id && !hoop_numeric) s.hoop_id = s.quad_id + 1;
  if (s.quad_id == s.hoop_id && !quad_numeric) s.quad_id = s.hoop_id + 1;
  if (s.quad_id == s.hoop_id) {
    return Error{"transports.quad_body '" + quad_spec + "' and hoop_body '" + hoop_spec +
                 "' would both stream as id " + std::to_string(s.quad_id)};
  }
  if (s.quad_name == s.hoop_name) {
    return Error{"transports.quad_body and hoop_body are both '" + s.quad_name + "'"};
  }
  return s;
}

io::wire::NatnetFrameContent frame_content(const flight::MocapFrame& frame,
                                           const ServedBodies& served, const FrameStamps& stamps,
                                           std::array<io::wire::NatnetRigidBody, 2>& bodies) {
  bodies[0] = body(served.quad_id, frame.quad);
  bodies[1] = body(served.hoop_id, frame.hoop);
  io::wire::NatnetFrameContent c;
  c.frame_number = stamps.frame_number;
  c.rigid_bodies = bodies;
  c.timestamp = stamps.timestamp_s;
  c.camera_mid_exposure = ticks(stamps.capture_ns);
  c.camera_data_received = ticks(stamps.transmit_ns);
  c.transmit = ticks(stamps.transmit_ns);
  return c;
}

std::vector<io::wire::NatnetRigidBodyDescription> model_descriptions(const ServedBodies& served) {
  std::vector<io::wire::NatnetRigidBodyDescription> out(2);
  out[0].name.assign(served.quad_name);
  out[0].id = served.quad_id;
  out[1].name.assign(served.hoop_name);
  out[1].id = served.hoop_id;
  return out;
}

io::wire::NatnetServerInfo server_info(const NatnetListen& listen) {
  io::wire::NatnetServerInfo info;
  info.app_name.assign("hoopsim");
  info.app_version = {1, 0, 0, 0};
  info.natnet_version = {kServeNatnetVersion.major, kServeNatnetVersion.minor, 0, 0};
  info.has_connection_info = true;
  info.high_res_clock_frequency = kServeClockHz;
  info.data_port = listen.data_port();
  info.multicast = listen.multicast;
  if (listen.multicast) {
    const std::uint32_t group = ntohl(listen.ip.s_addr);
    info.multicast_group = {
        static_cast<std::uint8_t>(group >> 24), static_cast<std::uint8_t>(group >> 16),
        static_cast<std::uint8_t>(group >> 8), static_cast<std::uint8_t>(group)};
  }
  return info;
}

}  // namespace hoop::tools
