// The radio thread's per-packet path, CrazyradioPipe::send() with safelink, makes no heap
// allocation (packet_pipe.hpp). The device here answers from fixed buffers (the fake dongle
// allocates, being test code); tests/counting_allocator.cpp, linked into this executable,
// counts every operator new.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "io/link/crazyradio_pipe.hpp"
#include "tests/counting_allocator.hpp"

namespace hoop::io {
namespace {

// Echoes the safelink request; otherwise acks with, in turn, a log packet and an empty ack
// with RSSI, each carrying the down bit the host just sent (the one it expects).
class ScriptedDongle final : public UsbDevice {
 public:
  UsbResult control_out(std::uint8_t, std::uint16_t, std::uint16_t,
                        std::span<const std::uint8_t>) override {
    return std::size_t{0};
  }
  UsbResult bulk_out(std::uint8_t, std::span<const std::uint8_t> bytes,
                     std::chrono::milliseconds) override {
    const bool request = bytes.size() == 3 && bytes[0] == 0xFF && bytes[1] == 0x05;
    const auto down = static_cast<std::uint8_t>(bytes[0] & 0x04);
    if (request) {
      reply_ = {0x01, 0xFF, 0x05, 0x01};
      size_ = 4;
    } else if (++count_ % 2 == 0) {
      reply_ = {0x11, static_cast<std::uint8_t>(0x52 | down), 0x07, 0x00, 0x01, 0x02};
      size_ = 6;
    } else {
      reply_ = {0x01, static_cast<std::uint8_t>(0xF3 | down), 0x01, 0x30};
      size_ = 4;
    }
    return bytes.size();
  }
  UsbResult bulk_in(std::uint8_t, std::span<std::uint8_t> buffer,
                    std::chrono::milliseconds) override {
    std::copy_n(reply_.begin(), size_, buffer.begin());
    return size_;
  }
  std::uint16_t bcd_device() const override { return 0x0053; }

 private:
  std::array<std::uint8_t, 8> reply_{};
  std::size_t size_ = 0;
  int count_ = 0;
};

TEST(CrazyradioAllocation, SendMakesNoHeapAllocation) {
  auto opened = CrazyradioPipe::open(std::make_unique<ScriptedDongle>(), {});
  ASSERT_TRUE(opened.ok());
  CrazyradioPipe& pipe = *opened.value();
  ASSERT_EQ(pipe.stats().safelink, SafelinkState::kOn);

  wire::CrtpPacket setpoint;
  setpoint.header = 0x30;
  setpoint.size = 14;
  int acked = 0;
  int replies = 0;
  const hoop::testing::AllocationCounter counter;
  for (int i = 0; i < 1000; ++i) {
    const PipeSend r = pipe.send(setpoint);
    acked += r.acked ? 1 : 0;
    replies += r.reply ? 1 : 0;
    (void)pipe.receive();
  }
  const std::size_t allocations = counter.count();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(acked, 1000);
  EXPECT_EQ(replies, 500);  // every other ack a log packet, taken by its down bit
  EXPECT_EQ(pipe.stats().rssi_dbm, -48);
}

}  // namespace
}  // namespace hoop::io
