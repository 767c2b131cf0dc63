// CRTP over CAN framing: golden frames (bytes derived by hand from the layout documented in
// io/wire/crtp_can.hpp), the link ids, and reassembly under every loss pattern.

#include "io/wire/crtp_can.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace hoop::io::wire {
namespace {

using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::HasSubstr;

constexpr CanAddress kTo{0x100, false};

CrtpPacket make_packet(std::uint8_t header, std::vector<std::uint8_t> payload) {
  CrtpPacket p;
  p.header = header;
  p.size = static_cast<std::uint8_t>(payload.size());
  std::copy(payload.begin(), payload.end(), p.payload.begin());
  return p;
}

// Header 0x30 (port 3 ch 0, the legacy setpoint) with the 14 payload bytes 01..0E.
CrtpPacket setpoint_packet() {
  return make_packet(0x30, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14});
}

// Header 0x5D with the 30 payload bytes A0..BD.
CrtpPacket full_packet() {
  std::vector<std::uint8_t> payload;
  for (int i = 0; i < 30; ++i) payload.push_back(static_cast<std::uint8_t>(0xA0 + i));
  return make_packet(0x5D, payload);
}

std::vector<std::uint8_t> bytes_of(const CanFrameData& f) {
  return {f.data.begin(), f.data.begin() + f.len};
}

CanFrameData frame(CanAddress to, std::vector<std::uint8_t> bytes, bool fd = false) {
  CanFrameData f;
  f.id = to.id;
  f.extended = to.extended;
  f.fd = fd;
  f.len = static_cast<std::uint8_t>(bytes.size());
  std::copy(bytes.begin(), bytes.end(), f.data.begin());
  return f;
}

// Feeds frames; returns the packets delivered.
std::vector<CrtpPacket> feed_all(CrtpCanReassembler& r, const std::vector<CanFrameData>& frames) {
  std::vector<CrtpPacket> out;
  for (const auto& f : frames) {
    if (auto p = r.feed(f)) out.push_back(*p);
  }
  return out;
}

std::vector<CanFrameData> frames_of(const CrtpPacket& p, std::uint8_t sequence, bool fd = false,
                                    CanAddress to = kTo) {
  const CanFrameList list = encode_crtp_can(p, to, fd, sequence);
  return {list.view().begin(), list.view().end()};
}

// --- Link ids -----------------------------------------------------------------------------

TEST(CanLinkIds, VehicleAnswersOnIdPlusOneInTheSameFormat) {
  auto ids = can_link_ids(0x100);
  ASSERT_TRUE(ids.ok());
  EXPECT_EQ(ids->host_to_vehicle, (CanAddress{0x100, false}));
  EXPECT_EQ(ids->vehicle_to_host, (CanAddress{0x101, false}));
  ids = can_link_ids(0x7FE);
  ASSERT_TRUE(ids.ok());
  EXPECT_EQ(ids->vehicle_to_host, (CanAddress{0x7FF, false}));
  ids = can_link_ids(0x800);
  ASSERT_TRUE(ids.ok());
  EXPECT_EQ(ids->host_to_vehicle, (CanAddress{0x800, true}));
  EXPECT_EQ(ids->vehicle_to_host, (CanAddress{0x801, true}));
  ids = can_link_ids(0x1FFFFFFE);
  ASSERT_TRUE(ids.ok());
  EXPECT_EQ(ids->vehicle_to_host, (CanAddress{0x1FFFFFFF, true}));
}

TEST(CanLinkIds, RefusesIdsWhoseReplyIdDoesNotFit) {
  auto ids = can_link_ids(0x7FF);
  ASSERT_FALSE(ids.ok());
  EXPECT_THAT(ids.error().message, HasSubstr("0x800"));
  EXPECT_THAT(ids.error().message, HasSubstr("11 bits"));
  ids = can_link_ids(0x1FFFFFFF);
  ASSERT_FALSE(ids.ok());
  EXPECT_THAT(ids.error().message, HasSubstr("0x20000000"));
  ids = can_link_ids(0x20000000);
  ASSERT_FALSE(ids.ok());
  EXPECT_THAT(ids.error().message, HasSubstr("CAN id 0x20000000 does not fit 29 bits"));
}

// --- Golden frames ------------------------------------------------------------------------

TEST(CrtpCanGolden, SetpointInThreeClassicFrames) {
  // n = 1 + 14 = 15 = 0x0F; stream 0F 30 01 02 ... 0E (16 bytes), 7 per frame: 7 + 7 + 2.
  // Sequence 5: control 0x50 | index, and 0x08 on the last: 0x50, 0x51, 0x5A.
  const auto frames = frames_of(setpoint_packet(), 5);
  ASSERT_EQ(frames.size(), 3u);
  for (const auto& f : frames) {
    EXPECT_EQ(f.id, 0x100u);
    EXPECT_FALSE(f.extended);
    EXPECT_FALSE(f.fd);
  }
  EXPECT_THAT(bytes_of(frames[0]), ElementsAre(0x50, 0x0F, 0x30, 0x01, 0x02, 0x03, 0x04, 0x05));
  EXPECT_THAT(bytes_of(frames[1]), ElementsAre(0x51, 0x06, 0x07, 0x08, 0x09, 0x0A, 0x0B, 0x0C));
  EXPECT_THAT(bytes_of(frames[2]), ElementsAre(0x5A, 0x0D, 0x0E));
}

TEST(CrtpCanGolden, NullPacketInOneClassicFrame) {
  // Header FF alone: n = 1, stream 01 FF; sequence 0, index 0, last: control 0x08.
  const auto frames = frames_of(make_packet(0xFF, {}), 0);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_THAT(bytes_of(frames[0]), ElementsAre(0x08, 0x01, 0xFF));
}

TEST(CrtpCanGolden, OneFrameHoldsSixBytesOfPacketSevenTakeTwo) {
  // n = 6: stream 06 3C 01..05 is 7 bytes, one full frame (sequence 2: control 0x28).
  auto frames = frames_of(make_packet(0x3C, {1, 2, 3, 4, 5}), 2);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_THAT(bytes_of(frames[0]), ElementsAre(0x28, 0x06, 0x3C, 0x01, 0x02, 0x03, 0x04, 0x05));
  // n = 7: stream 07 3C 01..06 is 8 bytes: 7 + 1 (controls 0x20, 0x29).
  frames = frames_of(make_packet(0x3C, {1, 2, 3, 4, 5, 6}), 2);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_THAT(bytes_of(frames[0]), ElementsAre(0x20, 0x07, 0x3C, 0x01, 0x02, 0x03, 0x04, 0x05));
  EXPECT_THAT(bytes_of(frames[1]), ElementsAre(0x29, 0x06));
}

TEST(CrtpCanGolden, FullPacketInFiveClassicFramesOnAnExtendedId) {
  // n = 31 = 0x1F; stream 1F 5D A0..BD (32 bytes): 7 + 7 + 7 + 7 + 4. Sequence 15: F0..F3,
  // and F0 | 0x08 | 4 = FC on the last.
  const CanAddress to{0x12345678, true};
  const auto frames = frames_of(full_packet(), 15, false, to);
  ASSERT_EQ(frames.size(), 5u);
  for (const auto& f : frames) {
    EXPECT_EQ(f.id, 0x12345678u);
    EXPECT_TRUE(f.extended);
  }
  EXPECT_THAT(bytes_of(frames[0]), ElementsAre(0xF0, 0x1F, 0x5D, 0xA0, 0xA1, 0xA2, 0xA3, 0xA4));
  EXPECT_THAT(bytes_of(frames[1]), ElementsAre(0xF1, 0xA5, 0xA6, 0xA7, 0xA8, 0xA9, 0xAA, 0xAB));
  EXPECT_THAT(bytes_of(frames[2]), ElementsAre(0xF2, 0xAC, 0xAD, 0xAE, 0xAF, 0xB0, 0xB1, 0xB2));
  EXPECT_THAT(bytes_of(frames[3]), ElementsAre(0xF3, 0xB3, 0xB4, 0xB5, 0xB6, 0xB7, 0xB8, 0xB9));
  EXPECT_THAT(bytes_of(frames[4]), ElementsAre(0xFC, 0xBA, 0xBB, 0xBC, 0xBD));
}

TEST(CrtpCanGolden, SetpointInOneFdFramePaddedTo20) {
  // Control 0x58 (sequence 5, last, index 0), then 0F 30 01..0E: 17 bytes; the next CAN FD
  // length is 20, so three 00 of padding.
  const auto frames = frames_of(setpoint_packet(), 5, true);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].fd);
  EXPECT_THAT(bytes_of(frames[0]),
              ElementsAre(0x58, 0x0F, 0x30, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09,
                          0x0A, 0x0B, 0x0C, 0x0D, 0x0E, 0x00, 0x00, 0x00));
}

TEST(CrtpCanGolden, FullPacketInOneFdFramePaddedTo48) {
  // Control 0x38 (sequence 3), 1F 5D A0..BD: 33 bytes, more than 32: a 48-byte frame.
  const auto frames = frames_of(full_packet(), 3, true, CanAddress{0x18DA00F1, true});
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].len, 48);
  EXPECT_TRUE(frames[0].extended);
  std::vector<std::uint8_t> expected{0x38, 0x1F, 0x5D};
  for (int i = 0; i < 30; ++i) expected.push_back(static_cast<std::uint8_t>(0xA0 + i));
  expected.resize(48, 0x00);
  EXPECT_THAT(bytes_of(frames[0]), ElementsAreArray(expected));
}

TEST(CrtpCanGolden, SmallFdFrameIsNotPadded) {
  // 08 01 FF: three bytes, a valid CAN FD length as it is.
  const auto frames = frames_of(make_packet(0xFF, {}), 0, true);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_THAT(bytes_of(frames[0]), ElementsAre(0x08, 0x01, 0xFF));
}

TEST(CrtpCanEncoder, CountsTheSequenceUpModulo16) {
  CrtpCanEncoder encoder(kTo, false, 14);
  EXPECT_EQ(encoder.encode(make_packet(0xFF, {})).frames[0].data[0], 0xE8);
  EXPECT_EQ(encoder.encode(make_packet(0xFF, {})).frames[0].data[0], 0xF8);
  EXPECT_EQ(encoder.encode(make_packet(0xFF, {})).frames[0].data[0], 0x08);
  EXPECT_EQ(encoder.next_sequence(), 1);
}

TEST(CrtpCanEncoder, RefusesAnOversizedPacket) {
  CrtpPacket p;
  p.size = 31;
  EXPECT_THROW(encode_crtp_can(p, kTo, false, 0), std::invalid_argument);
}

// --- Reassembly ---------------------------------------------------------------------------

TEST(CrtpCanReassembler, RoundTripsEverySizeInBothFramings) {
  for (const bool fd : {false, true}) {
    CrtpCanEncoder encoder(kTo, fd);
    CrtpCanReassembler r(kTo);
    for (std::uint8_t size = 0; size <= kCrtpMaxPayload; ++size) {
      std::vector<std::uint8_t> payload(size);
      for (std::uint8_t i = 0; i < size; ++i) payload[i] = static_cast<std::uint8_t>(size * 7 + i);
      const CrtpPacket p = make_packet(static_cast<std::uint8_t>(0x10 + size), payload);
      const CanFrameList list = encoder.encode(p);
      const auto got = feed_all(r, {list.view().begin(), list.view().end()});
      ASSERT_EQ(got.size(), 1u) << "size " << int{size} << " fd " << fd;
      EXPECT_EQ(got[0], p);
    }
    EXPECT_EQ(r.counters().packets, 31u);
    EXPECT_EQ(r.counters().dropped_packets, 0u);
    EXPECT_EQ(r.counters().stray_frames, 0u);
  }
}

TEST(CrtpCanReassembler, TakesTheHandDerivedFrames) {
  // The golden setpoint frames, typed in, not encoded.
  CrtpCanReassembler r(kTo);
  const auto got = feed_all(r, {frame(kTo, {0x50, 0x0F, 0x30, 0x01, 0x02, 0x03, 0x04, 0x05}),
                                frame(kTo, {0x51, 0x06, 0x07, 0x08, 0x09, 0x0A, 0x0B, 0x0C}),
                                frame(kTo, {0x5A, 0x0D, 0x0E})});
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], setpoint_packet());
  // An FD frame with padding beyond what the CAN FD lengths need is still one packet.
  const auto fd = feed_all(r, {frame(kTo, {0x68, 0x01, 0xFF, 0x00, 0x00, 0x00}, true)});
  ASSERT_EQ(fd.size(), 1u);
  EXPECT_EQ(fd[0], make_packet(0xFF, {}));
}

TEST(CrtpCanReassembler, LostFirstFrameLeavesItsTailStray) {
  CrtpCanReassembler r(kTo);
  auto a = frames_of(setpoint_packet(), 1);
  const auto b = frames_of(full_packet(), 2);
  a.erase(a.begin());
  a.insert(a.end(), b.begin(), b.end());
  const auto got = feed_all(r, a);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], full_packet());
  EXPECT_EQ(r.counters().dropped_packets, 0u);  // it never began
  EXPECT_EQ(r.counters().stray_frames, 2u);
}

TEST(CrtpCanReassembler, LostMiddleFrameDropsThePacket) {
  CrtpCanReassembler r(kTo);
  auto a = frames_of(full_packet(), 1);
  a.erase(a.begin() + 2);
  const auto b = frames_of(setpoint_packet(), 2);
  a.insert(a.end(), b.begin(), b.end());
  const auto got = feed_all(r, a);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], setpoint_packet());
  EXPECT_EQ(r.counters().dropped_packets, 1u);
  EXPECT_EQ(r.counters().stray_frames, 2u);  // frames 3 and 4 of the first packet
}

TEST(CrtpCanReassembler, LostLastFrameDropsThePacketWhenTheNextStarts) {
  CrtpCanReassembler r(kTo);
  auto a = frames_of(full_packet(), 1);
  a.pop_back();
  const auto b = frames_of(setpoint_packet(), 2);
  a.insert(a.end(), b.begin(), b.end());
  const auto got = feed_all(r, a);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], setpoint_packet());
  EXPECT_EQ(r.counters().dropped_packets, 1u);
  EXPECT_EQ(r.counters().stray_frames, 0u);
}

TEST(CrtpCanReassembler, DuplicatedFramesDropThePacket) {
  const auto a = frames_of(setpoint_packet(), 4);
  {  // 0 1 1 2
    CrtpCanReassembler r(kTo);
    EXPECT_TRUE(feed_all(r, {a[0], a[1], a[1], a[2]}).empty());
    EXPECT_EQ(r.counters().dropped_packets, 1u);
    EXPECT_EQ(r.counters().stray_frames, 2u);
  }
  {  // 0 0 1 2: a repeated start is refused, and what follows it is orphaned
    CrtpCanReassembler r(kTo);
    EXPECT_TRUE(feed_all(r, {a[0], a[0], a[1], a[2]}).empty());
    EXPECT_EQ(r.counters().dropped_packets, 1u);
    EXPECT_EQ(r.counters().stray_frames, 3u);
  }
  {  // 0 1 2 2: the packet is out before the duplicate arrives
    CrtpCanReassembler r(kTo);
    EXPECT_EQ(feed_all(r, {a[0], a[1], a[2], a[2]}).size(), 1u);
    EXPECT_EQ(r.counters().stray_frames, 1u);
  }
}

TEST(CrtpCanReassembler, DuplicatedSingleFramePacketIsDeliveredOnce) {
  for (const bool fd : {false, true}) {
    CrtpCanReassembler r(kTo);
    const auto a = frames_of(make_packet(0xFF, {}), 9, fd);
    const auto b = frames_of(make_packet(0xFF, {}), 10, fd);
    EXPECT_EQ(feed_all(r, {a[0], a[0], b[0]}).size(), 2u);
    EXPECT_EQ(r.counters().stray_frames, 1u);
  }
}

TEST(CrtpCanReassembler, ReorderedFramesDropThePacket) {
  CrtpCanReassembler r(kTo);
  const auto a = frames_of(setpoint_packet(), 4);
  EXPECT_TRUE(feed_all(r, {a[0], a[2], a[1]}).empty());
  EXPECT_EQ(r.counters().dropped_packets, 1u);
  EXPECT_EQ(r.counters().stray_frames, 2u);
}

TEST(CrtpCanReassembler, ChangedSequenceMidPacketDropsIt) {
  CrtpCanReassembler r(kTo);
  const auto a = frames_of(full_packet(), 4);
  const auto b = frames_of(full_packet(), 5);
  // a0 a1, then b's third frame (index 2 but sequence 5): neither packet can be whole.
  EXPECT_TRUE(feed_all(r, {a[0], a[1], b[2], b[3], b[4]}).empty());
  EXPECT_EQ(r.counters().dropped_packets, 1u);
  EXPECT_EQ(r.counters().stray_frames, 3u);
}

TEST(CrtpCanReassembler, TruncatedOrOverlongSegmentsDropThePacket) {
  const auto a = frames_of(setpoint_packet(), 6);
  auto short_middle = a[1];
  short_middle.len = 7;
  auto short_last = a[2];
  short_last.len = 2;
  auto long_last = a[2];
  long_last.len = 4;
  for (const auto& bad : {short_middle, short_last, long_last}) {
    CrtpCanReassembler r(kTo);
    const bool middle = bad.data[0] == a[1].data[0];
    EXPECT_TRUE(
        feed_all(r, middle ? std::vector{a[0], bad, a[2]} : std::vector{a[0], a[1], bad}).empty());
    EXPECT_EQ(r.counters().dropped_packets, 1u);
  }
  CrtpCanReassembler r(kTo);
  auto short_first = a[0];
  short_first.len = 5;
  EXPECT_TRUE(feed_all(r, {short_first, a[1], a[2]}).empty());
  EXPECT_EQ(r.counters().dropped_packets, 0u);
  EXPECT_EQ(r.counters().stray_frames, 3u);
}

TEST(CrtpCanReassembler, WrongTotalOrLastFlagDropsThePacket) {
  CrtpCanReassembler r(kTo);
  // n = 0 and n = 32 are no packet.
  EXPECT_FALSE(r.feed(frame(kTo, {0x08, 0x00})));
  EXPECT_FALSE(r.feed(frame(kTo, {0x18, 0x20, 0xFF}, true)));
  EXPECT_EQ(r.counters().stray_frames, 2u);
  // n = 15 begun, then its second frame flagged last (7 bytes would still be missing).
  EXPECT_FALSE(r.feed(frame(kTo, {0x20, 0x0F, 0x30, 0x01, 0x02, 0x03, 0x04, 0x05})));
  EXPECT_FALSE(r.feed(frame(kTo, {0x29, 0x06, 0x07, 0x08, 0x09, 0x0A, 0x0B, 0x0C})));
  EXPECT_EQ(r.counters().dropped_packets, 1u);
  // n = 8 begun (7 + 2 bytes), then its last frame without the last flag.
  EXPECT_FALSE(r.feed(frame(kTo, {0x30, 0x08, 0x30, 0x01, 0x02, 0x03, 0x04, 0x05})));
  EXPECT_FALSE(r.feed(frame(kTo, {0x31, 0x06, 0x07})));
  EXPECT_EQ(r.counters().dropped_packets, 2u);
  // A single classic frame claiming more than it holds, and a first frame flagged last.
  EXPECT_FALSE(r.feed(frame(kTo, {0x48, 0x05, 0x30, 0x01})));
  EXPECT_FALSE(r.feed(frame(kTo, {0x58, 0x0F, 0x30, 0x01, 0x02, 0x03, 0x04, 0x05})));
  EXPECT_EQ(r.counters().packets, 0u);
  EXPECT_EQ(r.counters().stray_frames, 6u);
}

TEST(CrtpCanReassembler, FramesTooShortOrTooLongAreStray) {
  CrtpCanReassembler r(kTo);
  EXPECT_FALSE(r.feed(frame(kTo, {})));
  EXPECT_FALSE(r.feed(frame(kTo, {0x08})));
  auto overlong = frame(kTo, {0x08, 0x01, 0xFF});
  overlong.len = 9;  // a classic frame holds 8
  EXPECT_FALSE(r.feed(overlong));
  auto overlong_fd = frame(kTo, {0x08, 0x01, 0xFF}, true);
  overlong_fd.len = 65;
  EXPECT_FALSE(r.feed(overlong_fd));
  EXPECT_EQ(r.counters().stray_frames, 4u);
}

TEST(CrtpCanReassembler, FdFramesMustHoldAWholePacket) {
  CrtpCanReassembler r(kTo);
  EXPECT_FALSE(r.feed(frame(kTo, {0x09, 0x01, 0xFF}, true)));        // index 1
  EXPECT_FALSE(r.feed(frame(kTo, {0x10, 0x01, 0xFF}, true)));        // not last
  EXPECT_FALSE(r.feed(frame(kTo, {0x28, 0x03, 0x30, 0x01}, true)));  // n = 3, 2 bytes
  EXPECT_EQ(r.counters().stray_frames, 3u);
  EXPECT_EQ(r.counters().packets, 0u);
}

TEST(CrtpCanReassembler, IgnoresOtherIdsAndFormatsBetweenSegments) {
  CrtpCanReassembler r(kTo);
  const auto a = frames_of(setpoint_packet(), 7);
  const auto other = frames_of(setpoint_packet(), 8, false, CanAddress{0x101, false});
  const auto same_number_extended = frames_of(setpoint_packet(), 8, false, CanAddress{0x100, true});
  const auto got = feed_all(r, {a[0], other[0], a[1], same_number_extended[0], other[1], a[2]});
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], setpoint_packet());
  EXPECT_EQ(r.counters().foreign_frames, 3u);
  EXPECT_EQ(r.counters().stray_frames, 0u);
}

TEST(CrtpCanReassembler, MixedFramingsAndTheSequenceWrap) {
  CrtpCanReassembler r(kTo);
  std::uint64_t delivered = 0;
  for (int i = 0; i < 40; ++i) {
    const bool fd = i % 3 == 0;
    const auto got = feed_all(r, frames_of(full_packet(), static_cast<std::uint8_t>(i % 16), fd));
    delivered += got.size();
  }
  EXPECT_EQ(delivered, 40u);
  EXPECT_EQ(r.counters().packets, 40u);
}

TEST(CrtpCanReassembler, RepeatedSequenceIsRefusedUntilReset) {
  // The documented price of refusing duplicates: a start under the sequence number just used.
  CrtpCanReassembler r(kTo);
  EXPECT_EQ(feed_all(r, frames_of(setpoint_packet(), 3)).size(), 1u);
  EXPECT_TRUE(feed_all(r, frames_of(setpoint_packet(), 3)).empty());
  r.reset();
  EXPECT_EQ(feed_all(r, frames_of(setpoint_packet(), 3)).size(), 1u);
}

TEST(CrtpCanReassembler, OneLostFrameInAStreamDropsExactlyOnePacket) {
  CrtpCanEncoder encoder(kTo, false);
  CrtpCanReassembler r(kTo);
  int delivered = 0;
  int frame_number = 0;
  for (int i = 0; i < 20; ++i) {
    const CanFrameList list = encoder.encode(full_packet());
    for (const CanFrameData& f : list.view()) {
      if (frame_number++ == 37) continue;  // the lost one (packet 7, its third frame)
      if (r.feed(f)) ++delivered;
    }
  }
  EXPECT_EQ(delivered, 19);
  EXPECT_EQ(r.counters().dropped_packets, 1u);
}

}  // namespace
}  // namespace hoop::io::wire
