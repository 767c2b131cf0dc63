// Safelink between the pipe and the fake Crazyflie, whose side is written after the nRF
// firmware (crazyflie2-nrf-firmware src/esb.c), not after the pipe: the handshake, the toggle
// bits on the wire, no duplicate up and no loss down when acks are lost, the fallback for
// firmware without safelink, and the downlink packets the toggle bit drops.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/io/link/crazyradio_rig.hpp"

namespace hoop::io::testing {
namespace {

using ::testing::ElementsAre;

std::size_t deliveries_of(const FakeCrazyradio& radio, std::uint8_t first_byte) {
  return static_cast<std::size_t>(std::count_if(
      radio.delivered().begin(), radio.delivered().end(), [&](const wire::CrtpPacket& p) {
        return (p.header & 0xF3) == 0x20 && p.size > 0 && p.payload[0] == first_byte;
      }));
}

TEST(CrazyradioSafelink, HandshakeIsFF0501EchoedThenToggleBits) {
  auto rig = open_rig();  // safelink on by default
  ASSERT_TRUE(rig.pipe);
  EXPECT_EQ(rig.pipe->stats().safelink, SafelinkState::kOn);
  EXPECT_TRUE(rig.radio->crazyflie_safelink());
  ASSERT_EQ(rig.radio->out_transfers().size(), 1u);
  EXPECT_EQ(rig.radio->out_transfers()[0], (Bytes{0xFF, 0x05, 0x01}));

  // Four acked packets on port 2: the up bit (bit 3) starts at 0 and flips on every ack; the
  // down bit (bit 2) flips on every downlink packet accepted, here the empty acks.
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(rig.pipe->send(make_packet(0x20, {0})).acked);
  std::vector<std::uint8_t> bits;
  for (std::size_t i = 1; i < rig.radio->out_transfers().size(); ++i) {
    bits.push_back(rig.radio->out_transfers()[i][0] & 0x0C);
  }
  EXPECT_THAT(bits, ElementsAre(0x00, 0x0C, 0x00, 0x0C));
  EXPECT_EQ(rig.radio->delivered().size(), 4u);
}

TEST(CrazyradioSafelink, ResendAfterLostAckKeepsItsBitAndIsDroppedAsDuplicate) {
  auto rig = open_rig();
  ASSERT_TRUE(rig.pipe);
  rig.radio->push_loss({0, kEveryAttempt});  // the Crazyflie gets it four times, we no ack
  const PipeSend r = rig.pipe->send(make_packet(0x20, {7}));
  EXPECT_TRUE(r.acked);  // the resend
  const auto& outs = rig.radio->out_transfers();
  ASSERT_EQ(outs.size(), 3u);                   // request, packet, resend
  EXPECT_EQ(outs[1][0], outs[2][0]);            // same toggle bits
  EXPECT_EQ(deliveries_of(*rig.radio, 7), 1u);  // 4 radio attempts + 1 resend, 1 delivered
  // The next packet is a new one and is delivered.
  EXPECT_TRUE(rig.pipe->send(make_packet(0x20, {8})).acked);
  EXPECT_EQ(deliveries_of(*rig.radio, 8), 1u);
}

TEST(CrazyradioSafelink, DownlinkPacketIsNotLostWhenItsAckIsLost) {
  FakeCrazyflie cf;
  cf.stm32_paced = false;
  auto rig = open_rig({}, 0x0053, cf, answer_plus_one());
  ASSERT_TRUE(rig.pipe);
  ASSERT_FALSE(rig.pipe->send(make_packet(0x20, {10})).reply);  // answer 11 now queued
  rig.radio->push_loss({0, kEveryAttempt});  // the ack carrying 11 is lost, four times
  const PipeSend r = rig.pipe->send(make_packet(0xFF, {}));
  ASSERT_TRUE(r.acked);
  ASSERT_TRUE(r.reply);  // the Crazyflie resent it in the resend's ack
  EXPECT_EQ(*r.reply, make_packet(0x00, {11}));
  // And only once.
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(rig.pipe->send(make_packet(0xFF, {})).reply);
  EXPECT_EQ(rig.pipe->stats().packets_down, 1u);
}

TEST(CrazyradioSafelink, WithoutSafelinkThatDownlinkPacketIsLost) {
  FakeCrazyflie cf;
  cf.stm32_paced = false;
  CrazyradioSettings s;
  s.safelink = false;
  auto rig = open_rig(s, 0x0053, cf, answer_plus_one());
  ASSERT_TRUE(rig.pipe);
  rig.pipe->send(make_packet(0x20, {10}));
  rig.radio->push_loss({0, kEveryAttempt});
  EXPECT_FALSE(rig.pipe->send(make_packet(0xFF, {})).reply);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(rig.pipe->send(make_packet(0xFF, {})).reply);
  EXPECT_EQ(rig.pipe->stats().packets_down, 0u);
}

TEST(CrazyradioSafelink, DownlinkWithTheOtherDownBitIsDropped) {
  auto rig = open_rig();
  ASSERT_TRUE(rig.pipe);
  // After the handshake the pipe expects down bit 0. 0x01 = acked; 0x04 = port 0 ch 0 with
  // the down bit set, i.e. a packet the host already took: dropped, and counted.
  rig.radio->inject_reply({0x01, 0x04, 'x'});
  const PipeSend stale = rig.pipe->send(make_packet(0xFF, {}));
  EXPECT_TRUE(stale.acked);
  EXPECT_FALSE(stale.reply);
  EXPECT_EQ(rig.pipe->stats().down_duplicates, 1u);
  // The expectation did not move: a packet with down bit 0 is taken (then 1 is expected).
  rig.radio->inject_reply({0x01, 0x00, 'y'});
  const PipeSend fresh = rig.pipe->send(make_packet(0xFF, {}));
  ASSERT_TRUE(fresh.reply);
  EXPECT_EQ(*fresh.reply, make_packet(0x00, {'y'}));
  rig.radio->inject_reply({0x01, 0x00, 'z'});
  EXPECT_FALSE(rig.pipe->send(make_packet(0xFF, {})).reply);
  EXPECT_EQ(rig.pipe->stats().down_duplicates, 2u);
}

TEST(CrazyradioSafelink, FirmwareWithoutSafelinkFallsBackAfterTenTries) {
  FakeCrazyflie cf;
  cf.knows_safelink = false;
  auto rig = open_rig({}, 0x0053, cf);
  ASSERT_TRUE(rig.pipe);
  EXPECT_EQ(rig.pipe->stats().safelink, SafelinkState::kNoEcho);
  EXPECT_EQ(rig.radio->out_transfers().size(), 10u);
  // Plain packets from then on: link bits 11.
  ASSERT_TRUE(rig.pipe->send(make_packet(0x20, {1})).acked);
  EXPECT_EQ(rig.radio->out_transfers().back()[0], 0x2C);
}

TEST(CrazyradioSafelink, LostEchoIsRetriedAndTheFirmwareQuirkIsSurvived) {
  // The echo's ack lost on the first attempt: the dongle retransmits the request, and the
  // Crazyflie, having just sent its echo, answers that one with its empty ack instead
  // (esb.c). The pipe's next request gets the echo.
  auto fake = std::make_unique<FakeCrazyradio>();
  FakeCrazyradio* radio = fake.get();
  fake->push_loss({0, 1});
  auto pipe = CrazyradioPipe::open(std::move(fake), {});
  ASSERT_TRUE(pipe.ok());
  EXPECT_EQ(pipe.value()->stats().safelink, SafelinkState::kOn);
  EXPECT_EQ(radio->out_transfers().size(), 2u);
  EXPECT_TRUE(pipe.value()->send(make_packet(0x20, {3})).acked);
  EXPECT_EQ(deliveries_of(*radio, 3), 1u);
}

TEST(CrazyradioSafelink, CrazyflieOffAtOpenIsNegotiatedOnFirstContact) {
  auto fake = std::make_unique<FakeCrazyradio>();
  FakeCrazyradio* radio = fake.get();
  fake->set_loss({kEveryAttempt, 0});  // nobody there
  auto opened = CrazyradioPipe::open(std::move(fake), {});
  ASSERT_TRUE(opened.ok());
  CrazyradioPipe& pipe = *opened.value();
  EXPECT_EQ(pipe.stats().safelink, SafelinkState::kNotAnswered);
  EXPECT_FALSE(radio->crazyflie_safelink());

  radio->set_loss({});  // the Crazyflie is switched on
  const PipeSend r = pipe.send(make_packet(0x20, {5}));
  EXPECT_TRUE(r.acked);
  EXPECT_EQ(pipe.stats().safelink, SafelinkState::kOn);
  EXPECT_TRUE(radio->crazyflie_safelink());
  EXPECT_EQ(radio->out_transfers().back(), (Bytes{0xFF, 0x05, 0x01}));
  // And the toggles work from there: a lost ack does not duplicate.
  radio->push_loss({0, kEveryAttempt});
  EXPECT_TRUE(pipe.send(make_packet(0x20, {6})).acked);
  EXPECT_EQ(deliveries_of(*radio, 6), 1u);
}

TEST(CrazyradioSafelink, RebootedCrazyflieIsRenegotiatedByEnableSafelink) {
  auto rig = open_rig({}, 0x0053, {}, answer_plus_one());
  ASSERT_TRUE(rig.pipe);
  rig.pipe->send(make_packet(0x20, {1}));
  rig.radio->reboot_crazyflie();
  // Rebooted, the Crazyflie sends its answers with down bit 0 and its empty acks with an
  // alternating one: the pipe, still toggling, drops what does not fit.
  for (std::uint8_t i = 10; i < 16; ++i) rig.pipe->send(make_packet(0x20, {i}));
  EXPECT_GT(rig.pipe->stats().down_duplicates, 0u);
  EXPECT_EQ(rig.pipe->enable_safelink(), SafelinkState::kOn);
  EXPECT_TRUE(rig.radio->crazyflie_safelink());
  rig.radio->push_loss({0, kEveryAttempt});
  EXPECT_TRUE(rig.pipe->send(make_packet(0x20, {2})).acked);
  EXPECT_EQ(deliveries_of(*rig.radio, 2), 1u);
}

TEST(CrazyradioSafelink, DownlinkDuringNegotiationComesOutOfReceive) {
  // An old Crazyflie answers the requests with what it has queued: console text here. The
  // STM32 hands it to the radio on the first request, so it rides the second one's ack.
  FakeCrazyflie cf;
  cf.knows_safelink = false;
  auto fake = std::make_unique<FakeCrazyradio>(0x0053, cf);
  fake->queue_downlink(make_packet(0x00, {'h', 'i'}));
  auto pipe = CrazyradioPipe::open(std::move(fake), {});
  ASSERT_TRUE(pipe.ok());
  EXPECT_EQ(pipe.value()->stats().safelink, SafelinkState::kNoEcho);
  const auto text = pipe.value()->receive();
  ASSERT_TRUE(text);
  EXPECT_EQ(*text, make_packet(0x00, {'h', 'i'}));
  EXPECT_FALSE(pipe.value()->receive());
}

}  // namespace
}  // namespace hoop::io::testing
