// natnet:// source: set-up (sockets, bodies, the first requests), tear-down and statistics.

#include <algorithm>
#include <cctype>
#include <charconv>

#include "io/mocap/natnet_source.hpp"
#include "io/mocap/natnet_source_counters.hpp"
#include "io/wire/natnet_message.hpp"

namespace hoop::io {

namespace {

constexpr std::array<std::uint8_t, 4> kAppVersion = {0, 1, 0, 0};

bool is_streaming_id(const std::string& text) {
  return !text.empty() && text.size() <= 9 &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

NatnetSource::NatnetSource()
    : model_(std::make_unique<wire::NatnetModelDef>()), counters_(std::make_unique<Counters>()) {
  for (auto& p : pending_) p.buffer.resize(wire::kNatnetMaxDatagram + 1);
}

NatnetSource::~NatnetSource() {
  if (!multicast_ && has_server_ && command_.fd() >= 0) {
    const auto bye = wire::encode_request(wire::NatnetMessage::kDisconnect);
    natnet_net::send_datagram(command_.fd(), server_, bye);
  }
}

Result<std::unique_ptr<NatnetSource>> open_natnet_source(const uri::NatnetEndpoint& endpoint,
                                                         const NatnetBodies& bodies,
                                                         TimeBase time_base,
                                                         NatnetOptions options) {
  std::unique_ptr<NatnetSource> s(new NatnetSource());
  s->multicast_ = endpoint.multicast;
  s->y_up_ = endpoint.up == uri::UpAxis::kY;
  s->time_base_ = time_base;
  s->server_text_ =
      !endpoint.server.empty() ? endpoint.server : (endpoint.multicast ? "" : endpoint.host);
  const std::string* specs[2] = {&bodies.quad, &bodies.hoop};
  const char* labels[2] = {"quad", "hoop"};
  for (std::size_t i = 0; i < 2; ++i) {
    auto& t = s->targets_[i];
    t.label = labels[i];
    t.active = !specs[i]->empty();
    if (is_streaming_id(*specs[i])) {
      std::from_chars(specs[i]->data(), specs[i]->data() + specs[i]->size(), t.id);
    } else if (t.active) {
      t.name = *specs[i];
      if (s->server_text_.empty()) {
        return Error{"natnet: the " + t.label + " body '" + t.name +
                     "' is a name, which only Motive's MODELDEF maps to a streaming id, and no "
                     "server= is given to ask; give server=HOST or the body's numeric id"};
      }
    }
    t.shown_id.store(t.id, std::memory_order_relaxed);
  }

  if (!s->server_text_.empty()) {
    auto server = natnet_net::resolve_ipv4(s->server_text_, options.command_port);
    if (!server) return server.error();
    s->server_ = *server;
    s->has_server_ = true;
  }
  auto command = natnet_net::open_command_socket(endpoint.iface, options.receive_buffer_bytes);
  if (!command) return command.error();
  s->command_ = std::move(command).value();
  auto data = natnet_net::open_data_socket(endpoint.multicast, endpoint.host, endpoint.iface,
                                           endpoint.port, options.receive_buffer_bytes);
  if (!data) return data.error();
  s->data_ = std::move(data).value();

  s->options_ = std::move(options);
  s->start_ns_ = monotonic_ns();
  s->last_datagram_ns_ = s->start_ns_;
  s->model_wanted_ = s->has_server_;
  s->service_timers(s->start_ns_);  // CONNECT and REQUEST_MODELDEF now
  return s;
}

void NatnetSource::send(std::span<const std::uint8_t> bytes, std::atomic<std::uint64_t>& counter) {
  if (natnet_net::send_datagram(command_.fd(), server_, bytes)) bump(counter);
}

void NatnetSource::service_timers(std::int64_t now) {
  if (!has_server_) return;
  const auto retry = static_cast<std::int64_t>(options_.retry_interval_s * 1e9);
  const bool silent =
      now - last_datagram_ns_ > static_cast<std::int64_t>(options_.reconnect_after_s * 1e9);
  const bool need_connect =
      version_source_.load(std::memory_order_relaxed) != NatnetVersionSource::kServer || silent;
  if (need_connect && now >= next_connect_ns_) {
    send(wire::encode_connect("hoopd", kAppVersion), counters_->connects_sent);
    next_connect_ns_ = now + retry;
  }
  if (model_wanted_ && now >= next_model_request_ns_) {
    send(wire::encode_request(wire::NatnetMessage::kRequestModelDef),
         counters_->model_requests_sent);
    next_model_request_ns_ = now + retry;
  }
  if (!multicast_ && now >= next_keepalive_ns_) {
    if (next_keepalive_ns_ != 0) {  // not at start: CONNECT has just gone
      send(wire::encode_request(wire::NatnetMessage::kKeepAlive), counters_->keepalives_sent);
    }
    next_keepalive_ns_ = now + static_cast<std::int64_t>(options_.keepalive_interval_s * 1e9);
  }
  if (!server_info_warned_ &&
      version_source_.load(std::memory_order_relaxed) != NatnetVersionSource::kServer &&
      now - start_ns_ >= static_cast<std::int64_t>(options_.server_info_timeout_s * 1e9)) {
    server_info_warned_ = true;
    log(NatnetLogLevel::kWarning,
        "natnet: no SERVERINFO from " + natnet_net::to_string(server_) + " after CONNECT (is " +
            "Motive running with streaming on, and UDP port " +
            std::to_string(options_.command_port) + " reachable?); frames are decoded in the " +
            "layout they parse as (4.1+ or 3.0-4.0) until it answers, and rigid bodies named in " +
            "the config stay unmapped without its MODELDEF");
  }
}

std::int64_t NatnetSource::next_timer() const {
  if (!has_server_) return INT64_MAX;
  const bool answered =
      version_source_.load(std::memory_order_relaxed) == NatnetVersionSource::kServer;
  // CONNECT: on its retry while unanswered; else once the stream has been silent too long.
  const auto silence = static_cast<std::int64_t>(options_.reconnect_after_s * 1e9);
  std::int64_t next =
      answered ? std::max(next_connect_ns_, last_datagram_ns_ + silence + 1) : next_connect_ns_;
  if (model_wanted_) next = std::min(next, next_model_request_ns_);
  if (!multicast_) next = std::min(next, next_keepalive_ns_);
  if (!server_info_warned_ && !answered) {
    next =
        std::min(next, start_ns_ + static_cast<std::int64_t>(options_.server_info_timeout_s * 1e9));
  }
  return next;
}

MocapSourceStats NatnetSource::stats() const {
  return {counters_->frames.load(std::memory_order_relaxed),
          counters_->late.load(std::memory_order_relaxed)};
}

NatnetStats NatnetSource::natnet_stats() const {
  const auto& c = *counters_;
  const auto get = [](const std::atomic<std::uint64_t>& a) {
    return a.load(std::memory_order_relaxed);
  };
  NatnetStats s;
  s.datagrams = get(c.datagrams);
  s.bytes = get(c.bytes);
  s.frames = get(c.frames);
  s.late = get(c.late);
  s.malformed = get(c.malformed);
  s.other_messages = get(c.other_messages);
  s.server_infos = get(c.server_infos);
  s.model_defs = get(c.model_defs);
  s.connects_sent = get(c.connects_sent);
  s.keepalives_sent = get(c.keepalives_sent);
  s.model_requests_sent = get(c.model_requests_sent);
  s.body_overflows = get(c.body_overflows);
  NatnetBodyStats* out[2] = {&s.quad, &s.hoop};
  for (std::size_t i = 0; i < 2; ++i) {
    out[i]->id = targets_[i].shown_id.load(std::memory_order_relaxed);
    out[i]->missing = get(targets_[i].missing);
    out[i]->untracked = get(targets_[i].untracked);
  }
  s.last_frame_number = c.last_frame_number.load(std::memory_order_relaxed);
  s.last_receive_ns = c.last_receive_ns.load(std::memory_order_relaxed);
  s.last_latency_s = c.last_latency_s.load(std::memory_order_relaxed);
  const auto v = shown_version_.load(std::memory_order_relaxed);
  s.version = {static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v & 0xFF)};
  s.version_source = version_source_.load(std::memory_order_relaxed);
  return s;
}

void NatnetSource::log(NatnetLogLevel level, const std::string& line) const {
  if (options_.log) options_.log(level, line);
}

}  // namespace hoop::io
