// The CAN pipe over a socketpair(AF_UNIX, SOCK_SEQPACKET) that carries struct can_frame and
// struct canfd_frame datagrams as a CAN_RAW socket does; the test plays the vehicle on the
// other end with the codec (its own encoder and reassembler, and its own conversion to the
// kernel's structs). And open_can_pipe on this machine's kernel.

#include "io/link/can_pipe.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

namespace hoop::io {
namespace {

using ::testing::HasSubstr;
using wire::CanAddress;
using wire::CanFrameData;

wire::CrtpPacket make_packet(std::uint8_t header, std::uint8_t size) {
  wire::CrtpPacket p;
  p.header = header;
  p.size = size;
  for (std::uint8_t i = 0; i < size; ++i) p.payload[i] = static_cast<std::uint8_t>(0x60 + i);
  return p;
}

// The vehicle: the other end of the socketpair, speaking the framing with ids swapped.
class Vehicle {
 public:
  Vehicle(int fd, std::uint32_t id, bool extended, bool fd_frames)
      : fd_(fd),
        encoder_(CanAddress{id + 1, extended}, fd_frames),
        reassembler_(CanAddress{id, extended}) {
    ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
  }
  ~Vehicle() { close(); }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

  void write_datagram(const void* bytes, std::size_t size) {
    ASSERT_EQ(::send(fd_, bytes, size, 0), static_cast<ssize_t>(size));
  }
  // As the kernel lays the frame out (linux/can.h), independently of the pipe's conversion.
  void write_frame(const CanFrameData& f) {
    const canid_t id = f.extended ? f.id | CAN_EFF_FLAG : f.id;
    if (f.fd) {
      canfd_frame k{};
      k.can_id = id;
      k.len = f.len;
      std::memcpy(k.data, f.data.data(), f.len);
      write_datagram(&k, sizeof k);
    } else {
      can_frame k{};
      k.can_id = id;
      k.len = f.len;
      std::memcpy(k.data, f.data.data(), f.len);
      write_datagram(&k, sizeof k);
    }
  }
  std::vector<CanFrameData> frames_of(const wire::CrtpPacket& p) {
    const wire::CanFrameList list = encoder_.encode(p);
    return {list.view().begin(), list.view().end()};
  }
  void send(const wire::CrtpPacket& p) {
    for (const auto& f : frames_of(p)) write_frame(f);
  }

  // Every datagram waiting, raw.
  std::vector<std::vector<std::uint8_t>> read_datagrams() {
    std::vector<std::vector<std::uint8_t>> out;
    std::uint8_t buffer[128];
    ssize_t n;
    while ((n = ::recv(fd_, buffer, sizeof buffer, 0)) >= 0) out.emplace_back(buffer, buffer + n);
    return out;
  }
  // Every packet in the waiting datagrams.
  std::vector<wire::CrtpPacket> read_packets() {
    std::vector<wire::CrtpPacket> out;
    for (const auto& d : read_datagrams()) {
      CanFrameData f;
      canid_t id = 0;
      if (d.size() == sizeof(canfd_frame)) {
        canfd_frame k;
        std::memcpy(&k, d.data(), sizeof k);
        id = k.can_id;
        f.fd = true;
        f.len = k.len;
        std::memcpy(f.data.data(), k.data, k.len);
      } else {
        EXPECT_EQ(d.size(), sizeof(can_frame));
        can_frame k;
        std::memcpy(&k, d.data(), sizeof k);
        id = k.can_id;
        f.len = k.len;
        std::memcpy(f.data.data(), k.data, k.len);
      }
      f.extended = (id & CAN_EFF_FLAG) != 0;
      f.id = id & CAN_EFF_MASK;
      if (auto p = reassembler_.feed(f)) out.push_back(*p);
    }
    return out;
  }
  const wire::CrtpCanCounters& counters() const { return reassembler_.counters(); }

 private:
  int fd_;
  wire::CrtpCanEncoder encoder_;
  wire::CrtpCanReassembler reassembler_;
};

struct Link {
  std::unique_ptr<CanPipe> pipe;
  std::unique_ptr<Vehicle> vehicle;
};

Link make_link(std::uint32_t id, bool fd) {
  int fds[2];
  EXPECT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, fds), 0);
  Link link;
  link.pipe = std::make_unique<CanPipe>(fds[0], CanPipeOptions{id, fd});
  link.vehicle = std::make_unique<Vehicle>(fds[1], id, id > 0x7FF, fd);
  return link;
}

TEST(CanPipe, SendsClassicFramesAsTheKernelLaysThemOut) {
  Link link = make_link(0x100, false);
  EXPECT_FALSE(link.pipe->acknowledges());
  const PipeSend sent = link.pipe->send(make_packet(0x30, 14));
  EXPECT_TRUE(sent.sent);
  EXPECT_TRUE(sent.error.empty());
  const auto datagrams = link.vehicle->read_datagrams();
  ASSERT_EQ(datagrams.size(), 3u);
  // struct can_frame: can_id 0x100 little-endian, len, 3 bytes of padding, data[8]. Frame 0:
  // control 0x00 (sequence 0, index 0), n = 0x0F, header 0x30, payload 60..64.
  EXPECT_EQ(datagrams[0], (std::vector<std::uint8_t>{0x00, 0x01, 0x00, 0x00, 8, 0, 0, 0, 0x00, 0x0F,
                                                     0x30, 0x60, 0x61, 0x62, 0x63, 0x64}));
  // The last: control 0x0A (last, index 2), payload bytes 6C 6D; len 3, the rest zero.
  EXPECT_EQ(datagrams[2], (std::vector<std::uint8_t>{0x00, 0x01, 0x00, 0x00, 3, 0, 0, 0, 0x0A, 0x6C,
                                                     0x6D, 0, 0, 0, 0, 0}));
  EXPECT_EQ(link.pipe->stats().frames_out, 3u);
  EXPECT_EQ(link.pipe->stats().packets_out, 1u);
}

TEST(CanPipe, SendsOneFdFramePerPacketOnAnExtendedId) {
  Link link = make_link(0x18DA00F1, true);
  ASSERT_TRUE(link.pipe->send(make_packet(0x5D, 30)).sent);
  const auto datagrams = link.vehicle->read_datagrams();
  ASSERT_EQ(datagrams.size(), 1u);
  ASSERT_EQ(datagrams[0].size(), 72u);
  // can_id 0x18DA00F1 | CAN_EFF_FLAG = 0x98DA00F1 little-endian; len 48 (33 bytes padded); flags
  // CANFD_BRS | CANFD_FDF = 0x05; data: control 0x08, n 0x1F, header 0x5D, payload 60..7D.
  EXPECT_EQ(std::vector<std::uint8_t>(datagrams[0].begin(), datagrams[0].begin() + 11),
            (std::vector<std::uint8_t>{0xF1, 0x00, 0xDA, 0x98, 48, 0x05, 0, 0, 0x08, 0x1F, 0x5D}));
  EXPECT_EQ(datagrams[0][8 + 32], 0x7D);
  EXPECT_EQ(datagrams[0][8 + 33], 0x00);
}

TEST(CanPipe, CarriesPacketsBothWaysInBothFramings) {
  for (const bool fd : {false, true}) {
    for (const std::uint32_t id : {0x100u, 0x7FEu, 0x800u, 0x1FFFFFFEu}) {
      SCOPED_TRACE(testing::Message() << "fd " << fd << " id 0x" << std::hex << id);
      Link link = make_link(id, fd);
      std::vector<wire::CrtpPacket> sent;
      for (std::uint8_t size = 0; size <= 30; size += 6) {
        sent.push_back(make_packet(static_cast<std::uint8_t>(0x30 + size), size));
        ASSERT_TRUE(link.pipe->send(sent.back()).sent);
      }
      EXPECT_EQ(link.vehicle->read_packets(), sent);
      for (const auto& p : sent) link.vehicle->send(p);
      std::vector<wire::CrtpPacket> got;
      while (auto p = link.pipe->receive()) got.push_back(*p);
      EXPECT_EQ(got, sent);
      EXPECT_EQ(link.pipe->stats().reassembly.packets, sent.size());
      EXPECT_EQ(link.pipe->stats().reassembly.stray_frames, 0u);
    }
  }
}

TEST(CanPipe, IgnoresFramesOfOtherIds) {
  Link link = make_link(0x100, false);
  const auto mine = link.vehicle->frames_of(make_packet(0x30, 14));
  wire::CrtpCanEncoder other(CanAddress{0x200, false}, false);
  wire::CrtpCanEncoder echo(CanAddress{0x100, false}, false);  // the host's own id
  const wire::CanFrameList noise = other.encode(make_packet(0x30, 14));
  const wire::CanFrameList own = echo.encode(make_packet(0xFF, 0));
  link.vehicle->write_frame(mine[0]);
  link.vehicle->write_frame(noise.frames[0]);
  link.vehicle->write_frame(mine[1]);
  link.vehicle->write_frame(own.frames[0]);
  link.vehicle->write_frame(noise.frames[1]);
  link.vehicle->write_frame(mine[2]);
  EXPECT_EQ(link.pipe->receive(), make_packet(0x30, 14));
  EXPECT_FALSE(link.pipe->receive().has_value());
  EXPECT_EQ(link.pipe->stats().reassembly.foreign_frames, 3u);
  EXPECT_EQ(link.pipe->stats().frames_in, 6u);
}

TEST(CanPipe, ALostFrameDropsExactlyOnePacket) {
  for (const bool fd : {false, true}) {
    Link link = make_link(0x321, fd);
    for (int i = 0; i < 5; ++i) {
      const auto frames = link.vehicle->frames_of(make_packet(static_cast<std::uint8_t>(i), 20));
      for (std::size_t k = 0; k < frames.size(); ++k) {
        if (i == 2 && k == 0) continue;  // lost on the bus
        link.vehicle->write_frame(frames[k]);
      }
    }
    std::vector<std::uint8_t> headers;
    while (auto p = link.pipe->receive()) headers.push_back(p->header);
    EXPECT_EQ(headers, (std::vector<std::uint8_t>{0, 1, 3, 4})) << "fd " << fd;
  }
  // Classic, a middle frame lost: the packet was begun, so it counts as dropped.
  Link link = make_link(0x321, false);
  for (int i = 0; i < 3; ++i) {
    const auto frames = link.vehicle->frames_of(make_packet(static_cast<std::uint8_t>(i), 20));
    for (std::size_t k = 0; k < frames.size(); ++k) {
      if (!(i == 1 && k == 1)) link.vehicle->write_frame(frames[k]);
    }
  }
  EXPECT_EQ(link.pipe->receive()->header, 0);
  EXPECT_EQ(link.pipe->receive()->header, 2);
  EXPECT_FALSE(link.pipe->receive().has_value());
  EXPECT_EQ(link.pipe->stats().reassembly.dropped_packets, 1u);
}

TEST(CanPipe, CountsDatagramsThatAreNoFrame) {
  Link link = make_link(0x100, false);
  const std::uint8_t ten[10] = {};
  link.vehicle->write_datagram(ten, sizeof ten);
  canfd_frame fd_frame{};  // 72 bytes: not taken without fd=1
  fd_frame.can_id = 0x101;
  fd_frame.len = 3;
  link.vehicle->write_datagram(&fd_frame, sizeof fd_frame);
  can_frame too_long{};
  too_long.can_id = 0x101;
  too_long.len = 9;
  link.vehicle->write_datagram(&too_long, sizeof too_long);
  can_frame remote{};
  remote.can_id = 0x101 | CAN_RTR_FLAG;
  link.vehicle->write_datagram(&remote, sizeof remote);
  link.vehicle->send(make_packet(0x30, 3));
  EXPECT_EQ(link.pipe->receive(), make_packet(0x30, 3));
  EXPECT_EQ(link.pipe->stats().malformed, 3u);
  EXPECT_EQ(link.pipe->stats().not_data, 1u);
}

TEST(CanPipe, AFullSocketIsNotSentAndTheNextPacketGoesThrough) {
  Link link = make_link(0x100, false);
  int sent = 0;
  PipeSend result;
  for (int i = 0; i < 100000; ++i) {
    result = link.pipe->send(make_packet(0x30, 30));
    if (!result.sent) break;
    ++sent;
  }
  ASSERT_FALSE(result.sent);
  EXPECT_TRUE(result.error.empty()) << result.error;
  EXPECT_GT(sent, 0);
  EXPECT_EQ(link.pipe->stats().send_full, 1u);
  // The vehicle drains the queue; the partial packet at its end is dropped, the next is whole.
  EXPECT_EQ(link.vehicle->read_packets().size(), static_cast<std::size_t>(sent));
  ASSERT_TRUE(link.pipe->send(make_packet(0x31, 2)).sent);
  const auto after = link.vehicle->read_packets();
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0], make_packet(0x31, 2));
}

TEST(CanPipe, APeerThatClosedFailsThePipe) {
  Link link = make_link(0x100, false);
  link.vehicle->close();
  EXPECT_FALSE(link.pipe->receive().has_value());
  EXPECT_EQ(link.pipe->stats().malformed, 0u);  // the hang-up is no empty datagram
  const PipeSend result = link.pipe->send(make_packet(0x30, 1));
  EXPECT_FALSE(result.sent);
  EXPECT_EQ(result.error, "CAN socket's peer closed it");
  EXPECT_FALSE(link.pipe->send(make_packet(0x30, 1)).error.empty());  // and keeps failing
}

TEST(CanPipe, RefusesAnIdWithoutRoomForTheReplyId) {
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, fds), 0);
  EXPECT_THROW(CanPipe(fds[0], CanPipeOptions{0x7FF, false}), std::invalid_argument);
  ::close(fds[0]);
  ::close(fds[1]);
  auto pipe = open_can_pipe(uri::CanEndpoint{"can0", 0x7FF, false});
  ASSERT_FALSE(pipe.ok());
  EXPECT_THAT(pipe.error().message, HasSubstr("can://can0: CAN id 0x7FF"));
}

TEST(OpenCanPipe, SaysWhatThisKernelLacks) {
  const int probe = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  const int probe_errno = errno;
  if (probe >= 0) ::close(probe);
  if (probe < 0 && probe_errno == EAFNOSUPPORT) {
    auto pipe = open_can_pipe(uri::CanEndpoint{"can0", 0x100, false});
    ASSERT_FALSE(pipe.ok());
    EXPECT_EQ(pipe.error().message,
              "can://can0: this kernel has no SocketCAN (socket(PF_CAN) failed: Address family "
              "not supported by protocol); it needs CONFIG_CAN and CONFIG_CAN_RAW (modprobe "
              "can_raw)");
  } else if (probe >= 0) {
    auto pipe = open_can_pipe(uri::CanEndpoint{"hoopnocan9", 0x100, true});
    ASSERT_FALSE(pipe.ok());
    EXPECT_THAT(pipe.error().message,
                HasSubstr("can://hoopnocan9: no network interface named 'hoopnocan9'"));
  } else {
    // CAN without CAN_RAW: the message says so.
    auto pipe = open_can_pipe(uri::CanEndpoint{"can0", 0x100, false});
    ASSERT_FALSE(pipe.ok());
    EXPECT_THAT(pipe.error().message, HasSubstr("CONFIG_CAN_RAW"));
  }
}

}  // namespace
}  // namespace hoop::io
