// MODELDEF: hand-written descriptions of 3.0, 4.0, 4.1 and 4.2 decoded, malformed ones
// refused with the field and offset, encode -> decode round trips.

#include "io/wire/natnet_modeldef.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "tests/counting_allocator.hpp"
#include "tests/io/wire/natnet_golden_modeldefs.hpp"

namespace hoop::io::wire {
namespace {

using Bytes = std::vector<std::uint8_t>;

template <std::size_t N>
Bytes bytes_of(const std::uint8_t (&golden)[N]) {
  return Bytes(golden, golden + N);
}

void put_i32(Bytes& b, std::size_t at, std::int32_t v) {
  for (std::size_t i = 0; i < 4; ++i) {
    b[at + i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(v) >> (8 * i));
  }
}

class NatnetModelDefTest : public ::testing::Test {
 protected:
  std::string error_of(const Bytes& b, NatnetVersion v) {
    const auto status = decode_modeldef(b, v, *model);
    return status ? std::string("(decoded)") : status.error().to_string();
  }
  std::unique_ptr<NatnetModelDef> model = std::make_unique<NatnetModelDef>();
};

TEST_F(NatnetModelDefTest, Decodes30ParsingEveryDescriptionToItsEnd) {
  const auto status = decode_modeldef(bytes_of(golden::kModelDef30), {3, 0}, *model);
  ASSERT_TRUE(status) << status.error().to_string();
  EXPECT_EQ(model->description_count, 4);
  ASSERT_EQ(model->bodies().size(), 1u);  // the skeleton's bone is not a streamed body
  const auto& b = model->bodies()[0];
  EXPECT_EQ(b.name.view(), "cf1");
  EXPECT_EQ(b.id, 1);
  EXPECT_EQ(b.parent_id, -1);
  EXPECT_EQ(b.marker_count, 1);
  EXPECT_EQ(b.rotation_offset, NatnetQuat{});
  ASSERT_NE(model->find("cf1"), nullptr);
  EXPECT_EQ(model->find("cf1")->id, 1);
  EXPECT_EQ(model->find("cf"), nullptr);
}

TEST_F(NatnetModelDefTest, Decodes40WithMarkerNames) {
  const auto status = decode_modeldef(bytes_of(golden::kModelDef40), {4, 0}, *model);
  ASSERT_TRUE(status) << status.error().to_string();
  ASSERT_EQ(model->bodies().size(), 1u);
  EXPECT_EQ(model->bodies()[0].name.view(), "cf1");
  EXPECT_EQ(model->bodies()[0].marker_count, 1);
  // Read as 3.0, the marker name would be taken for the next description's type.
  EXPECT_FALSE(decode_modeldef(bytes_of(golden::kModelDef40), {3, 0}, *model));
}

TEST_F(NatnetModelDefTest, Decodes41SkippingDescriptionsByTheirSizes) {
  const auto status = decode_modeldef(bytes_of(golden::kModelDef41), {4, 1}, *model);
  ASSERT_TRUE(status) << status.error().to_string();
  EXPECT_EQ(model->description_count, 4);
  ASSERT_EQ(model->bodies().size(), 1u);
  EXPECT_EQ(model->bodies()[0].name.view(), "hoop");
  EXPECT_EQ(model->bodies()[0].id, 2);
  EXPECT_EQ(model->bodies()[0].offset, (NatnetVec3{0.5f, 0.0f, 0.0f}));
}

TEST_F(NatnetModelDefTest, Decodes42WithTheRotationOffset) {
  const auto status = decode_modeldef(bytes_of(golden::kModelDef42), {4, 2}, *model);
  ASSERT_TRUE(status) << status.error().to_string();
  ASSERT_EQ(model->bodies().size(), 1u);
  EXPECT_EQ(model->bodies()[0].rotation_offset, (NatnetQuat{0.5f, 0.5f, 0.5f, 0.5f}));
  EXPECT_EQ(model->bodies()[0].marker_count, 1);
  // Without the rotation offset (4.1), the description is 16 bytes shorter than its size.
  EXPECT_EQ(error_of(bytes_of(golden::kModelDef42), {4, 1}),
            "NatNet MODELDEF: rigid body marker count 1056964608 at byte 40 runs past the end "
            "(at least 17968398336 bytes, 34 left)");
}

TEST_F(NatnetModelDefTest, RefusesARigidBodyDescriptionShorterThanItsSize) {
  auto b = bytes_of(golden::kModelDef41);
  put_i32(b, 33, 30);  // its content is 29 bytes
  EXPECT_EQ(error_of(b, {4, 1}),
            "NatNet MODELDEF: rigid body description size 30 at byte 33 disagrees with its "
            "content (29 bytes)");
}

TEST_F(NatnetModelDefTest, RefusesBadCountsSizesAndTypes) {
  auto b = bytes_of(golden::kModelDef30);
  put_i32(b, 4, -1);
  EXPECT_EQ(error_of(b, {3, 0}), "NatNet MODELDEF: description count -1 at byte 4");
  b = bytes_of(golden::kModelDef30);
  put_i32(b, 114, 9);  // the camera becomes type 9, which 3.0 cannot skip
  EXPECT_EQ(error_of(b, {3, 0}),
            "NatNet MODELDEF: description type 9 at byte 114 is not a known description type "
            "(0..6), and before NatNet 4.1 there is no size to skip it by");
  b = bytes_of(golden::kModelDef41);
  put_i32(b, 97, 4);  // type 9's size runs one byte past the payload
  EXPECT_EQ(error_of(b, {4, 1}),
            "NatNet MODELDEF: description size 4 at byte 97 runs past the end (3 bytes left)");
}

TEST_F(NatnetModelDefTest, RefusesANameLongerThan255Bytes) {
  const std::string name(300, 'n');
  Bytes b = {NN_U16(5), NN_U16(0), NN_U32(1), NN_U32(1)};
  for (const char c : name) b.push_back(static_cast<std::uint8_t>(c));
  b.resize(b.size() + 1 + 24, 0);  // NUL; id, parent, offset, no markers
  b[2] = NN_B(b.size() - 4, 0);
  b[3] = NN_B(b.size() - 4, 1);
  EXPECT_EQ(error_of(b, {3, 0}),
            "NatNet MODELDEF: rigid body name at byte 12 is 300 bytes long (at most 255)");
}

TEST_F(NatnetModelDefTest, EveryTruncationOfEveryGoldenModelDefIsRefused) {
  const std::pair<Bytes, NatnetVersion> cases[] = {
      {bytes_of(golden::kModelDef30), {3, 0}},
      {bytes_of(golden::kModelDef40), {4, 0}},
      {bytes_of(golden::kModelDef41), {4, 1}},
      {bytes_of(golden::kModelDef42), {4, 2}},
  };
  for (const auto& [full, version] : cases) {
    for (std::size_t n = 4; n < full.size(); ++n) {
      Bytes cut(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n));
      cut[2] = NN_B(n - 4, 0);
      cut[3] = NN_B(n - 4, 1);
      EXPECT_FALSE(decode_modeldef(cut, version, *model)) << "payload of " << n - 4 << " bytes";
    }
  }
}

TEST_F(NatnetModelDefTest, DecodingAllocatesNothing) {
  const Bytes b30 = bytes_of(golden::kModelDef30);
  const Bytes b42 = bytes_of(golden::kModelDef42);
  const hoop::testing::AllocationCounter allocations;
  EXPECT_TRUE(decode_modeldef(b30, {3, 0}, *model));
  EXPECT_TRUE(decode_modeldef(b42, {4, 2}, *model));
  EXPECT_FALSE(decode_modeldef(b42, {4, 1}, *model));
  EXPECT_EQ(allocations.count(), 0u);
}

TEST_F(NatnetModelDefTest, RoundTripsRigidBodiesInEveryVersion) {
  std::vector<NatnetRigidBodyDescription> bodies(3);
  const std::string names[3] = {"cf1", "hoop", std::string(255, 'x')};
  for (std::size_t i = 0; i < 3; ++i) {
    bodies[i].name.assign(names[i]);
    bodies[i].id = static_cast<std::int32_t>(10 + i);
    bodies[i].offset = {0.1f * static_cast<float>(i), 0.0f, 1.0f};
    bodies[i].rotation_offset = {0.0f, 0.0f, 0.6f, 0.8f};
  }
  for (const NatnetVersion v :
       {NatnetVersion{3, 0}, NatnetVersion{4, 0}, NatnetVersion{4, 1}, NatnetVersion{4, 2}}) {
    Bytes out(4096);
    const auto n = encode_modeldef(bodies, v, out);
    ASSERT_TRUE(n) << n.error().message;
    out.resize(*n);
    const auto status = decode_modeldef(out, v, *model);
    ASSERT_TRUE(status) << status.error().to_string();
    ASSERT_EQ(model->bodies().size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(model->bodies()[i].name.view(), bodies[i].name.view());
      EXPECT_EQ(model->bodies()[i].id, bodies[i].id);
      EXPECT_EQ(model->bodies()[i].offset, bodies[i].offset);
      EXPECT_EQ(model->bodies()[i].rotation_offset,
                v.at_least(4, 2) ? bodies[i].rotation_offset : NatnetQuat{});
    }
  }
}

TEST_F(NatnetModelDefTest, KeepsTheFirst128RigidBodies) {
  std::vector<NatnetRigidBodyDescription> bodies(130);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    bodies[i].name.assign("b" + std::to_string(i));
    bodies[i].id = static_cast<std::int32_t>(i);
  }
  Bytes out(16384);
  const auto n = encode_modeldef(bodies, {4, 1}, out);
  ASSERT_TRUE(n);
  out.resize(*n);
  ASSERT_TRUE(decode_modeldef(out, {4, 1}, *model));
  EXPECT_EQ(model->bodies().size(), kNatnetMaxRigidBodyDescriptions);
  EXPECT_EQ(model->rigid_bodies_dropped, 2);
  EXPECT_EQ(model->description_count, 130);
}

}  // namespace
}  // namespace hoop::io::wire
