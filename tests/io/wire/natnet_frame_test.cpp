// FRAMEOFDATA: hand-written datagrams of 3.0, 4.0, 4.1 and 4.2 decoded field by field,
// malformed ones refused with the field and offset, encode -> decode round trips, and the
// Y-up to Z-up conversion.

#include "io/wire/natnet_frame.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <vector>

#include "io/wire/natnet_axes.hpp"
#include "tests/counting_allocator.hpp"
#include "tests/io/wire/natnet_golden_frames.hpp"

namespace hoop::io::wire {
namespace {

using Bytes = std::vector<std::uint8_t>;

template <std::size_t N>
Bytes bytes_of(const std::uint8_t (&golden)[N]) {
  return Bytes(golden, golden + N);
}

void put_i32(Bytes& b, std::size_t at, std::int32_t v) {
  for (int i = 0; i < 4; ++i)
    b[at + i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(v) >> (8 * i));
}

void set_payload_size(Bytes& b, std::size_t n) {
  b[2] = static_cast<std::uint8_t>(n & 0xFF);
  b[3] = static_cast<std::uint8_t>(n >> 8);
}

std::string error_of(const Bytes& b, NatnetVersion v) {
  NatnetFrame f;
  const auto status = decode_frame(b, v, f);
  return status ? std::string("(decoded)") : status.error().to_string();
}

void expect_two_bodies(const NatnetFrame& f) {
  ASSERT_EQ(f.rigid_body_count, 2);
  ASSERT_EQ(f.bodies().size(), 2u);
  const auto& a = f.bodies()[0];
  EXPECT_EQ(a.id, 1);
  EXPECT_EQ(a.position, (NatnetVec3{1.0f, 2.0f, 3.0f}));
  EXPECT_EQ(a.orientation, (NatnetQuat{0.0f, 0.0f, 0.0f, 1.0f}));
  EXPECT_EQ(a.mean_error, 0.0625f);
  EXPECT_TRUE(a.tracking_valid());
  const auto& b = f.bodies()[1];
  EXPECT_EQ(b.id, 7);
  EXPECT_EQ(b.position, (NatnetVec3{-1.0f, 0.5f, 0.25f}));
  EXPECT_EQ(b.orientation, (NatnetQuat{0.5f, 0.5f, 0.5f, 0.5f}));
  EXPECT_FALSE(b.tracking_valid());
}

TEST(NatnetFrame, Decodes30WithEverySectionParsedToItsEnd) {
  NatnetFrame f;
  const auto status = decode_frame(bytes_of(golden::kFrame30), {3, 0}, f);
  ASSERT_TRUE(status) << status.error().to_string();
  EXPECT_EQ(f.frame_number, 42);
  expect_two_bodies(f);
  EXPECT_EQ(f.labeled_marker_count, 2);
  EXPECT_EQ(f.timecode, 0x01020304u);
  EXPECT_EQ(f.timecode_subframe, 5u);
  EXPECT_EQ(f.timestamp, 12.5);
  EXPECT_EQ(f.camera_mid_exposure, 1000u);
  EXPECT_EQ(f.camera_data_received, 1500u);
  EXPECT_EQ(f.transmit, 3000u);
  EXPECT_EQ(f.precision_seconds, 0u);
  EXPECT_TRUE(f.model_list_changed());
  EXPECT_FALSE(f.recording());
  EXPECT_EQ(f.trailing_bytes, 0u);
}

TEST(NatnetFrame, Decodes31And40LikeTheir30Layout) {
  NatnetFrame f;
  ASSERT_TRUE(decode_frame(bytes_of(golden::kFrame30), {3, 1}, f));
  EXPECT_EQ(f.frame_number, 42);
  const auto status = decode_frame(bytes_of(golden::kFrame40), {4, 0}, f);
  ASSERT_TRUE(status) << status.error().to_string();
  EXPECT_EQ(f.frame_number, 43);
  ASSERT_EQ(f.bodies().size(), 1u);
  EXPECT_EQ(f.bodies()[0].id, 3);
  EXPECT_EQ(f.bodies()[0].position, (NatnetVec3{0.5f, 1.0f, 2.0f}));
  EXPECT_EQ(f.labeled_marker_count, 1);
  EXPECT_EQ(f.camera_mid_exposure, 2000u);
  EXPECT_EQ(f.transmit, 4000u);
  EXPECT_EQ(f.params, 0);
}

TEST(NatnetFrame, Decodes41SkippingSectionsByTheirSizes) {
  NatnetFrame f;
  const auto status = decode_frame(bytes_of(golden::kFrame41), {4, 1}, f);
  ASSERT_TRUE(status) << status.error().to_string();
  EXPECT_EQ(f.frame_number, 42);
  expect_two_bodies(f);
  EXPECT_EQ(f.labeled_marker_count, 2);
  EXPECT_EQ(f.timestamp, 12.5);
  EXPECT_EQ(f.transmit, 3000u);
  EXPECT_EQ(f.precision_seconds, 1700000000u);
  EXPECT_EQ(f.precision_fraction, 0x80000000u);
  EXPECT_TRUE(f.recording());
  EXPECT_TRUE(f.model_list_changed());
  EXPECT_EQ(f.trailing_bytes, 0u);
}

TEST(NatnetFrame, Decodes42LikeIts41Layout) {
  NatnetFrame f;
  const auto status = decode_frame(bytes_of(golden::kFrame42), {4, 2}, f);
  ASSERT_TRUE(status) << status.error().to_string();
  EXPECT_EQ(f.frame_number, 44);
  ASSERT_EQ(f.bodies().size(), 1u);
  EXPECT_EQ(f.bodies()[0].id, 5);
  EXPECT_EQ(f.bodies()[0].position, (NatnetVec3{3.0f, 2.0f, 1.0f}));
  EXPECT_EQ(f.precision_seconds, 1700000000u);
  // Versions after 4.2 are read as 4.2.
  ASSERT_TRUE(decode_frame(bytes_of(golden::kFrame42), {4, 3}, f));
  EXPECT_EQ(f.frame_number, 44);
}

TEST(NatnetFrame, TheTwoLayoutsDoNotDecodeAsEachOther) {
  NatnetFrame f;
  EXPECT_FALSE(decode_frame(bytes_of(golden::kFrame41), {4, 0}, f));
  EXPECT_FALSE(decode_frame(bytes_of(golden::kFrame30), {4, 1}, f));
}

TEST(NatnetFrame, RefusesANegativeRigidBodyCount) {
  auto b = bytes_of(golden::kFrame41);
  put_i32(b, 55, -3);
  EXPECT_EQ(error_of(b, {4, 1}), "NatNet frame: rigid body count -3 at byte 55");
}

TEST(NatnetFrame, RefusesACountThatRunsPastTheEnd) {
  auto b = bytes_of(golden::kFrame30);
  put_i32(b, 47, 1000);
  EXPECT_EQ(error_of(b, {3, 0}),
            "NatNet frame: rigid body count 1000 at byte 47 runs past the end (at least 38000 "
            "bytes, 276 left)");
}

TEST(NatnetFrame, RefusesASectionSizeThatDisagreesWithItsCount) {
  auto b = bytes_of(golden::kFrame41);
  put_i32(b, 59, 80);
  EXPECT_EQ(error_of(b, {4, 1}),
            "NatNet frame: rigid body section size 80 at byte 59 disagrees with its content (76 "
            "bytes)");
  b = bytes_of(golden::kFrame41);
  put_i32(b, 281, 40);  // labeled markers: 2 x 26 = 52
  EXPECT_EQ(error_of(b, {4, 1}),
            "NatNet frame: labeled marker section size 40 at byte 281 disagrees with its "
            "content (52 bytes)");
}

TEST(NatnetFrame, RefusesASkippedSectionSizePastTheEnd) {
  auto b = bytes_of(golden::kFrame41);
  put_i32(b, 143, 5000);  // skeleton section size
  EXPECT_EQ(error_of(b, {4, 1}),
            "NatNet frame: skeleton section size 5000 at byte 143 runs past the end (300 bytes "
            "left)");
  put_i32(b, 143, -1);
  EXPECT_EQ(error_of(b, {4, 1}), "NatNet frame: skeleton section size -1 at byte 143");
}

TEST(NatnetFrame, RefusesNDataBytesPastTheDatagram) {
  auto b = bytes_of(golden::kFrame41);
  b.resize(300);
  EXPECT_EQ(error_of(b, {4, 1}),
            "NatNet header: n_data_bytes 443 at byte 2 runs past the end (296 bytes left)");
  EXPECT_EQ(error_of(Bytes{7, 0, 0}, {4, 1}),
            "NatNet header: n_data_bytes at byte 2 needs 2 bytes, 1 left");
}

TEST(NatnetFrame, RefusesATruncatedSuffix) {
  auto b = bytes_of(golden::kFrame30);
  set_payload_size(b, 321);  // the end-of-data tag loses 2 of its 4 bytes
  EXPECT_EQ(error_of(b, {3, 0}), "NatNet frame: end of data at byte 323 needs 4 bytes, 2 left");
}

TEST(NatnetFrame, RefusesAnUnterminatedMarkerSetName) {
  const Bytes b = {NN_U16(7), NN_U16(14), NN_U32(1), NN_U32(1), 'a', 'b', 'c', 'd', 'e', 'f'};
  EXPECT_EQ(error_of(b, {3, 0}),
            "NatNet frame: marker set name at byte 12 has no terminating NUL (6 bytes left)");
}

TEST(NatnetFrame, RefusesOtherMessagesAndOldVersions) {
  auto b = bytes_of(golden::kFrame30);
  b[0] = 5;
  EXPECT_EQ(error_of(b, {3, 0}), "NatNet frame: message id 5 at byte 0, expected 7");
  EXPECT_EQ(error_of(bytes_of(golden::kFrame30), {2, 9}),
            "NatNet frame: version 2.9 is not supported (3.0 and later are)");
}

TEST(NatnetFrame, EveryTruncationOfEveryGoldenFrameIsRefused) {
  const std::pair<Bytes, NatnetVersion> cases[] = {
      {bytes_of(golden::kFrame30), {3, 0}},
      {bytes_of(golden::kFrame40), {4, 0}},
      {bytes_of(golden::kFrame41), {4, 1}},
      {bytes_of(golden::kFrame42), {4, 2}},
  };
  for (const auto& [full, version] : cases) {
    for (std::size_t n = 4; n < full.size(); ++n) {
      Bytes cut(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n));
      set_payload_size(cut, n - 4);
      NatnetFrame f;
      EXPECT_FALSE(decode_frame(cut, version, f)) << "payload of " << n - 4 << " bytes";
    }
  }
}

TEST(NatnetFrame, KeepsTheFirst64BodiesOfALargerFrame) {
  std::vector<NatnetRigidBody> bodies(70);
  for (std::size_t i = 0; i < bodies.size(); ++i) bodies[i].id = static_cast<std::int32_t>(i);
  NatnetFrameContent content;
  content.rigid_bodies = bodies;
  Bytes out(8192);
  const auto n = encode_frame(content, {4, 1}, out);
  ASSERT_TRUE(n) << n.error().message;
  out.resize(*n);
  NatnetFrame f;
  ASSERT_TRUE(decode_frame(out, {4, 1}, f));
  EXPECT_EQ(f.rigid_body_count, 70);
  EXPECT_TRUE(f.bodies_overflowed());
  ASSERT_EQ(f.bodies().size(), kNatnetMaxRigidBodies);
  EXPECT_EQ(f.bodies().back().id, 63);
}

TEST(NatnetFrame, EncodesThe40And42GoldenFramesByteForByte) {
  const NatnetRigidBody body40{3, {0.5f, 1.0f, 2.0f}, {0, 0, 0, 1}, 0.0625f, 1};
  const NatnetLabeledMarker marker40{9, {1.0f, 2.0f, 3.0f}, 0.25f, 0, 0.0f};
  NatnetFrameContent c;
  c.frame_number = 43;
  c.rigid_bodies = {&body40, 1};
  c.labeled_markers = {&marker40, 1};
  c.timestamp = 12.5;
  c.camera_mid_exposure = 2000;
  c.camera_data_received = 2500;
  c.transmit = 4000;
  Bytes out(1024);
  auto n = encode_frame(c, {4, 0}, out);
  ASSERT_TRUE(n);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(*n)),
            bytes_of(golden::kFrame40));

  const NatnetRigidBody body42{5, {3.0f, 2.0f, 1.0f}, {0.5f, 0.5f, 0.5f, 0.5f}, 0.0f, 1};
  c.frame_number = 44;
  c.rigid_bodies = {&body42, 1};
  c.labeled_markers = {};
  c.precision_seconds = 1700000000;
  n = encode_frame(c, {4, 2}, out);
  ASSERT_TRUE(n);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(*n)),
            bytes_of(golden::kFrame42));
}

TEST(NatnetFrame, RoundTripsEveryVersion) {
  const NatnetRigidBody bodies[2] = {
      {11, {0.1f, -0.2f, 1.3f}, {0.1f, 0.2f, 0.3f, 0.927f}, 1e-4f, 1},
      {12, {-2.0f, 0.0f, 0.5f}, {0, 0, 0, 1}, 0.0f, 0}};
  const NatnetLabeledMarker markers[3] = {};
  NatnetFrameContent c;
  c.frame_number = 1234;
  c.rigid_bodies = bodies;
  c.labeled_markers = markers;
  c.timestamp = 99.25;
  c.camera_mid_exposure = 10;
  c.camera_data_received = 20;
  c.transmit = 30;
  c.precision_seconds = 7;
  c.precision_fraction = 8;
  c.params = 1;
  for (const NatnetVersion v : {NatnetVersion{3, 0}, NatnetVersion{3, 1}, NatnetVersion{4, 0},
                                NatnetVersion{4, 1}, NatnetVersion{4, 2}}) {
    Bytes out(2048);
    const auto n = encode_frame(c, v, out);
    ASSERT_TRUE(n) << n.error().message;
    out.resize(*n);
    NatnetFrame f;
    const auto status = decode_frame(out, v, f);
    ASSERT_TRUE(status) << status.error().to_string();
    EXPECT_EQ(f.frame_number, 1234);
    ASSERT_EQ(f.bodies().size(), 2u);
    EXPECT_EQ(f.bodies()[0], bodies[0]);
    EXPECT_EQ(f.bodies()[1], bodies[1]);
    EXPECT_EQ(f.labeled_marker_count, 3);
    EXPECT_EQ(f.timestamp, 99.25);
    EXPECT_EQ(f.transmit, 30u);
    EXPECT_EQ(f.precision_seconds, v.has_sizes() ? 7u : 0u);
    EXPECT_TRUE(f.recording());
  }
}

TEST(NatnetFrame, EncodeSaysWhenTheBufferIsTooSmall) {
  NatnetFrameContent c;
  Bytes out(10);
  const auto n = encode_frame(c, {4, 1}, out);
  ASSERT_FALSE(n);
  EXPECT_EQ(n.error().message, "NatNet frame: needs 126 bytes, the buffer has 10");
}

TEST(NatnetFrame, DecodingAllocatesNothingEvenWhenItRefuses) {
  const Bytes frames[] = {bytes_of(golden::kFrame30), bytes_of(golden::kFrame41)};
  auto bad = bytes_of(golden::kFrame41);
  put_i32(bad, 55, -3);
  NatnetFrame f;
  const hoop::testing::AllocationCounter allocations;
  EXPECT_TRUE(decode_frame(frames[0], {3, 0}, f));
  EXPECT_TRUE(decode_frame(frames[1], {4, 1}, f));
  EXPECT_FALSE(decode_frame(bad, {4, 1}, f));
  EXPECT_FALSE(decode_frame(frames[0], {4, 1}, f));
  EXPECT_EQ(allocations.count(), 0u);
}

TEST(NatnetAxes, YUpToZUpIsTheRotationAboutXThatTakesUpToUp) {
  const auto pose = y_up_to_z_up({1.0f, 2.0f, 3.0f}, {0.0f, 0.0f, 0.0f, 1.0f});
  EXPECT_EQ(pose.position, (NatnetVec3{1.0f, -3.0f, 2.0f}));  // Motive's up (y) is z
  // A yaw about Motive's up axis is a yaw about z.
  const float s = std::sqrt(0.5f);
  const auto yaw = y_up_to_z_up({}, {0.0f, s, 0.0f, s});
  EXPECT_EQ(yaw.orientation, (NatnetQuat{0.0f, 0.0f, s, s}));
  // In general, rotating then converting equals converting then rotating.
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized();
  const Eigen::Vector3d v(0.4, -1.1, 2.5);
  const auto qz = y_up_to_z_up({}, {static_cast<float>(q.x()), static_cast<float>(q.y()),
                                    static_cast<float>(q.z()), static_cast<float>(q.w())});
  const Eigen::Quaterniond qz_e(qz.orientation.w, qz.orientation.x, qz.orientation.y,
                                qz.orientation.z);
  const auto c = [](const Eigen::Vector3d& p) { return Eigen::Vector3d(p.x(), -p.z(), p.y()); };
  EXPECT_TRUE((qz_e * c(v)).isApprox(c(q * v), 1e-6));
}

}  // namespace
}  // namespace hoop::io::wire
