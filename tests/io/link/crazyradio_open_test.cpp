// Opening radio:// for real on this machine, which has no Crazyradio (and, in its container,
// no /dev/bus/usb): the error must say so. Never skipped: a machine with a dongle plugged in
// fails this test on purpose, so that it is noticed and the test is run by hand instead.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/link/crazyradio_pipe.hpp"
#include "io/link/libusb_device.hpp"

namespace hoop::io {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;

TEST(OpenRadioPipe, NoDongleHereSaysNoneIsPluggedIn) {
  uri::RadioEndpoint endpoint;  // radio://0/80/2M/E7E7E7E7E7
  const auto pipe = open_radio_pipe(endpoint);
  ASSERT_FALSE(pipe.ok());
  EXPECT_THAT(pipe.error().message, AnyOf(HasSubstr("no Crazyradio (USB 1915:7777) is plugged in"),
                                          HasSubstr("libusb could not start")));
}

TEST(OpenRadioPipe, AnyDongleIndexGetsTheSameAnswer) {
  const auto device = open_crazyradio(2);
  ASSERT_FALSE(device.ok());
  EXPECT_THAT(device.error().message,
              AnyOf(HasSubstr("no Crazyradio (USB 1915:7777) is plugged in"),
                    HasSubstr("libusb could not start")));
}

TEST(DongleChoice, MessagesCarryTheIndexAndTheCount) {
  EXPECT_EQ(dongle_choice_error(0, 0), "no Crazyradio (USB 1915:7777) is plugged in");
  EXPECT_EQ(dongle_choice_error(0, 1), "");
  EXPECT_EQ(dongle_choice_error(1, 2), "");
  EXPECT_EQ(dongle_choice_error(2, 1),
            "radio://2 asks for dongle 2, but 1 Crazyradio is plugged in (dongles count from 0)");
  EXPECT_EQ(dongle_choice_error(2, 2),
            "radio://2 asks for dongle 2, but 2 Crazyradios are plugged in (dongles count from 0)");
  EXPECT_THAT(dongle_choice_error(-1, 1), HasSubstr("dongle -1"));
}

}  // namespace
}  // namespace hoop::io
