#pragma once
// CRTP over CAN on Linux SocketCAN: can://IFNAME?id=ID&fd=0|1. The framing (ids ID and ID+1,
// segments, sequence numbers) is io/wire/crtp_can.hpp; this pipe moves its frames through a
// CAN_RAW socket as struct can_frame (16 bytes) or struct canfd_frame (72 bytes) datagrams.
//
// The pipe itself works over any fd that carries those datagrams, so that it can be tested
// where the kernel has no AF_CAN (a socketpair(AF_UNIX, SOCK_SEQPACKET) with the vehicle played
// on the other end); open() makes the real socket: bound to IFNAME, CAN FD enabled when fd=1,
// and a kernel receive filter that passes only the vehicle's id.
//
// No acknowledgements (acknowledges() is false). send() writes a packet's frames without
// blocking; if the socket fills part-way, the packet counts as not sent and the vehicle's
// reassembler drops its head when the next packet starts. receive() reads the frames waiting
// (at most 64 per call) through the reassembler and returns as soon as one completes a packet.

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "core/uri/endpoint.hpp"
#include "core/util/result.hpp"
#include "io/link/packet_pipe.hpp"
#include "io/wire/crtp_can.hpp"

namespace hoop::io {

struct CanPipeOptions {
  std::uint32_t id = 0;  // base id: host->vehicle on id, vehicle->host on id+1
  bool fd = false;       // send CAN FD frames, and take 72-byte datagrams
};

struct CanPipeStats {
  std::uint64_t packets_out = 0;  // every frame of the packet handed to the socket
  std::uint64_t frames_out = 0;
  std::uint64_t send_full = 0;       // packets not (wholly) sent: the socket was full
  std::uint64_t frames_in = 0;       // datagrams read that were CAN frames
  std::uint64_t malformed = 0;       // datagrams of another size, or a length beyond the frame's
  std::uint64_t not_data = 0;        // remote (RTR) and error frames: skipped
  wire::CrtpCanCounters reassembly;  // packets in, dropped packets, stray and foreign frames
};

class CanPipe final : public PacketPipe {
 public:
  // The SocketCAN socket on endpoint.ifname; errors name the interface and what is missing.
  static Result<std::unique_ptr<CanPipe>> open(const uri::CanEndpoint& endpoint);
  // Over `fd`, which the pipe owns (and makes non-blocking). options.id must be a valid link
  // id (wire::can_link_ids), a precondition.
  CanPipe(int fd, const CanPipeOptions& options);
  ~CanPipe() override;
  CanPipe(const CanPipe&) = delete;
  CanPipe& operator=(const CanPipe&) = delete;

  bool acknowledges() const override { return false; }
  PipeSend send(const wire::CrtpPacket& packet) override;
  std::optional<wire::CrtpPacket> receive() override;

  CanPipeStats stats() const;

 private:
  CanPipe(int fd, const CanPipeOptions& options, const wire::CanLinkIds& ids);

  int fd_;
  bool fd_frames_;
  wire::CrtpCanEncoder encoder_;
  wire::CrtpCanReassembler reassembler_;
  CanPipeStats stats_;
  std::string_view failure_;  // set once the socket failed for good
};

// open_link's entry point: CanPipe::open as a PacketPipe.
Result<std::unique_ptr<PacketPipe>> open_can_pipe(const uri::CanEndpoint& endpoint);

}  // namespace hoop::io
