#pragma once
// natnet:// mocap: OptiTrack Motive's NatNet stream as MocapFrames (docs/protocols/natnet.md).
//
// Multicast: the data socket is bound to the group's port (SO_REUSEADDR) and joins the group
// on `iface`; commands go from an ephemeral socket to the server's command port 1510.
// Unicast: CONNECT from the command socket, KEEPALIVE every keepalive_interval_s; frames may
// arrive on either socket. Both: CONNECT asks for SERVERINFO (the bitstream version, the
// clock of the frame stamps) and REQUEST_MODELDEF for the rigid-body names, again whenever a
// frame says the model list changed. Each is re-sent every retry_interval_s until answered.
//
// Version: SERVERINFO's. Until one arrives, a frame is decoded in whichever of the two frame
// layouts (4.1+ with section sizes, or 3.0-4.0) it parses as exactly, and a MODELDEF in the
// first of 4.2, 4.1, 4.0, 3.0 that parses; after server_info_timeout_s without SERVERINFO a
// warning says so. Bodies named in the config stay invalid until a MODELDEF names them;
// bodies given as numeric streaming ids need none.
//
// receive() reads every datagram of both sockets in arrival order (kernel stamps; never
// skipping to the newest) and returns one MocapFrame per FRAMEOFDATA: capture_time is the
// arrival in daemon seconds less Motive's own latency (transmit - camera mid-exposure, in
// ticks of high_res_clock_frequency, when known and under 1 s); a body is valid when it is in
// the frame, tracked, and finite; up=y converts Motive's Y-up to Z-up (natnet_axes.hpp).
// Decoding does not allocate; only set-up, and the log lines of rare events, do.

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <netinet/in.h>

#include "core/flight/mocap_frame.hpp"
#include "core/uri/endpoint.hpp"
#include "core/util/result.hpp"
#include "io/mocap/arrival_monitor.hpp"
#include "io/mocap/natnet_socket.hpp"
#include "io/mocap_source.hpp"
#include "io/monotonic_clock.hpp"
#include "io/wire/natnet_frame.hpp"
#include "io/wire/natnet_modeldef.hpp"

namespace hoop::io {

// transports.quad_body / hoop_body: a Motive rigid-body name, or a numeric streaming id
// ("3"); empty: no such body (never valid).
struct NatnetBodies {
  std::string quad;
  std::string hoop;
};

enum class NatnetLogLevel { kInfo, kWarning };

struct NatnetOptions {
  std::uint16_t command_port = 1510;   // the server's
  double keepalive_interval_s = 2.0;   // unicast
  double retry_interval_s = 1.0;       // CONNECT, REQUEST_MODELDEF until answered
  double server_info_timeout_s = 1.0;  // then the warning that there is no SERVERINFO
  double reconnect_after_s = 3.0;      // silence after which CONNECT is sent again
  int receive_buffer_bytes = 4 << 20;
  // Called on the receiving thread for rare events (version learned, model mapped, body not
  // in the model, malformed datagrams: the 1st, 2nd, 4th, 8th, ...). May be empty.
  std::function<void(NatnetLogLevel, std::string_view)> log;
};

struct NatnetBodyStats {
  std::int32_t id = -1;         // streaming id; -1 while a name is not in the MODELDEF
  std::uint64_t missing = 0;    // frames without it (or before its name was mapped)
  std::uint64_t untracked = 0;  // frames with it not tracked (or not finite)
};

enum class NatnetVersionSource : std::uint8_t { kNone, kInferred, kServer };

struct NatnetStats {
  std::uint64_t datagrams = 0;
  std::uint64_t bytes = 0;
  std::uint64_t frames = 0;     // returned by receive()
  std::uint64_t late = 0;       // frame number not above the previous frame's
  std::uint64_t malformed = 0;  // refused by a decoder, and skipped
  std::uint64_t other_messages = 0;
  std::uint64_t server_infos = 0;
  std::uint64_t model_defs = 0;
  std::uint64_t connects_sent = 0;
  std::uint64_t keepalives_sent = 0;
  std::uint64_t model_requests_sent = 0;
  std::uint64_t body_overflows = 0;  // frames with more rigid bodies than are kept
  NatnetBodyStats quad;
  NatnetBodyStats hoop;
  std::int32_t last_frame_number = 0;
  std::int64_t last_receive_ns = 0;  // CLOCK_MONOTONIC arrival of the last frame
  double last_latency_s = 0.0;       // Motive's latency in the last frame (0 if unknown)
  wire::NatnetVersion version;
  NatnetVersionSource version_source = NatnetVersionSource::kNone;
};

class NatnetSource final : public MocapSource {
 public:
  ~NatnetSource() override;  // DISCONNECT, when unicast
  NatnetSource(const NatnetSource&) = delete;
  NatnetSource& operator=(const NatnetSource&) = delete;

  std::optional<flight::MocapFrame> receive(double timeout_s) override;
  MocapSourceStats stats() const override;
  // Any thread may read these (relaxed atomics).
  NatnetStats natnet_stats() const;

  std::uint16_t command_port() const { return command_.local_port(); }
  std::uint16_t data_port() const { return data_.local_port(); }

 private:
  struct Target {
    std::string label;  // "quad", "hoop"
    std::string name;   // empty: by id (or no body)
    bool active = false;
    std::int32_t id = -1;
    std::atomic<std::int32_t> shown_id{-1};
    std::atomic<std::uint64_t> missing{0};
    std::atomic<std::uint64_t> untracked{0};
  };
  struct Pending {
    std::vector<std::uint8_t> buffer;
    std::size_t size = 0;
    std::int64_t receive_ns = 0;
    bool full = false;
  };
  struct Counters;

  NatnetSource();
  friend Result<std::unique_ptr<NatnetSource>> open_natnet_source(const uri::NatnetEndpoint&,
                                                                  const NatnetBodies&, TimeBase,
                                                                  NatnetOptions);

  void service_timers(std::int64_t now);
  std::int64_t next_timer() const;
  void send(std::span<const std::uint8_t> bytes, std::atomic<std::uint64_t>& counter);
  std::optional<flight::MocapFrame> handle(const Pending& p);
  std::optional<flight::MocapFrame> on_frame(std::span<const std::uint8_t> bytes, std::int64_t at);
  bool decode(std::span<const std::uint8_t> bytes);
  void on_server_info(std::span<const std::uint8_t> bytes);
  void on_model_def(std::span<const std::uint8_t> bytes);
  void map_names();
  flight::BodyPose pose(Target& target) const;
  double latency_s() const;
  void malformed(const wire::NatnetError& error);
  void log(NatnetLogLevel level, const std::string& line) const;

  natnet_net::UdpSocket command_;
  natnet_net::UdpSocket data_;
  sockaddr_in server_{};
  bool has_server_ = false;
  bool multicast_ = true;
  bool y_up_ = false;
  std::string server_text_;
  TimeBase time_base_;
  NatnetOptions options_;
  std::array<Pending, 2> pending_;  // [0] command socket, [1] data socket
  std::unique_ptr<wire::NatnetModelDef> model_;
  wire::NatnetFrame frame_;
  ArrivalMonitor arrivals_;
  wire::NatnetVersion version_;
  std::atomic<NatnetVersionSource> version_source_{NatnetVersionSource::kNone};
  std::atomic<std::uint16_t> shown_version_{0};
  std::uint64_t clock_frequency_ = 0;
  std::array<Target, 2> targets_;  // quad, hoop
  std::int64_t start_ns_ = 0;
  std::int64_t last_datagram_ns_ = 0;
  std::int64_t next_connect_ns_ = 0;
  std::int64_t next_model_request_ns_ = 0;
  std::int64_t next_keepalive_ns_ = 0;
  bool model_wanted_ = true;
  bool model_changed_before_ = false;
  bool server_info_warned_ = false;
  bool have_last_frame_ = false;
  std::int32_t last_frame_number_ = 0;
  std::unique_ptr<Counters> counters_;
};

// Opens the sockets and sends CONNECT and REQUEST_MODELDEF; errors name what failed (an
// iface that is not this machine's, a data port held without SO_REUSEADDR, a refused group
// join, with the errno text, a body named with no server to ask for names).
Result<std::unique_ptr<NatnetSource>> open_natnet_source(const uri::NatnetEndpoint& endpoint,
                                                         const NatnetBodies& bodies,
                                                         TimeBase time_base,
                                                         NatnetOptions options = {});

}  // namespace hoop::io
