#pragma once
// A CrazyradioPipe opened over a FakeCrazyradio, keeping a pointer to the fake (which the pipe
// owns) so that tests can steer the radio and look at what went over USB.

#include <gtest/gtest.h>

#include <memory>

#include "io/link/crazyradio_pipe.hpp"
#include "tests/io/link/fake_crazyradio.hpp"

namespace hoop::io::testing {

struct CrazyradioRig {
  FakeCrazyradio* radio = nullptr;
  std::unique_ptr<CrazyradioPipe> pipe;
};

inline CrazyradioRig open_rig(const CrazyradioSettings& settings = {}, std::uint16_t bcd = 0x0053,
                              FakeCrazyflie crazyflie = {}, Responder responder = {}) {
  auto fake = std::make_unique<FakeCrazyradio>(bcd, crazyflie);
  fake->set_responder(std::move(responder));
  CrazyradioRig rig;
  rig.radio = fake.get();
  auto pipe = CrazyradioPipe::open(std::move(fake), settings);
  EXPECT_TRUE(pipe.ok()) << (pipe.ok() ? "" : pipe.error().message);
  if (pipe.ok()) rig.pipe = std::move(pipe).value();
  return rig;
}

// A responder that answers every non-null packet with port 0 (console) carrying the packet's
// first payload byte + 1, so a test can tell which packet an answer is for.
inline Responder answer_plus_one() {
  return [](const wire::CrtpPacket& p) -> std::optional<wire::CrtpPacket> {
    if ((p.header & 0xF3) == 0xF3 || p.size == 0) return std::nullopt;
    return make_packet(0x00, {static_cast<std::uint8_t>(p.payload[0] + 1)});
  };
}

}  // namespace hoop::io::testing
