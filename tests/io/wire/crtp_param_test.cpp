// Param set-by-name codecs against bytes derived by hand from crtp_parameters.md (port 2, misc
// channel 3) and param_logic.c's reply.

#include "io/wire/crtp_param.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/io/wire/crtp_test_util.hpp"

namespace hoop::io::wire {
namespace {

using testing::Bytes;
using testing::packet_of;
using testing::wire_bytes;

Bytes encoded(std::string_view group, std::string_view name, ParamType type, double value) {
  auto p = encode_param_set_by_name(group, name, type, value);
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().message);
  return p.ok() ? wire_bytes(*p) : Bytes{};
}

TEST(CrtpParam, SetByNameU8GoldenBytes) {
  // Header: port 2 << 4 | 0x0C | channel 3 = 0x2F. [0x00 set by name]["stabilizer\0"]
  // ["estimator\0"][type 0x08 = u8][value 2]: 1 + 11 + 10 + 1 + 1 = 24 bytes.
  EXPECT_EQ(encoded("stabilizer", "estimator", ParamType::kUint8, 2),
            (Bytes{0x2F, 0x00, 's', 't', 'a', 'b', 'i', 'l', 'i', 'z',  'e',  'r', 0x00,
                   'e',  's',  't', 'i', 'm', 'a', 't', 'o', 'r', 0x00, 0x08, 0x02}));
}

TEST(CrtpParam, SetByNameFloatGoldenBytes) {
  // 0.01f = 0x3C23D70A -> 0A D7 23 3C; type 0x06 = float. 1 + 7 + 13 + 1 + 4 = 26 bytes.
  EXPECT_EQ(encoded("locSrv", "extPosStdDev", ParamType::kFloat, 0.01),
            (Bytes{0x2F, 0x00, 'l', 'o', 'c', 'S', 'r', 'v',  0x00, 'e',  'x',  't',  'P', 'o',
                   's',  'S',  't', 'd', 'D', 'e', 'v', 0x00, 0x06, 0x0A, 0xD7, 0x23, 0x3C}));
}

TEST(CrtpParam, IntegerTypesAreLittleEndianTwosComplement) {
  // i16 -2 = 0xFFFE -> FE FF; u16 1000 = 0x03E8 -> E8 03; i32 -1 -> FF FF FF FF.
  EXPECT_EQ(encoded("g", "n", ParamType::kInt16, -2),
            (Bytes{0x2F, 0x00, 'g', 0x00, 'n', 0x00, 0x01, 0xFE, 0xFF}));
  EXPECT_EQ(encoded("g", "n", ParamType::kUint16, 1000),
            (Bytes{0x2F, 0x00, 'g', 0x00, 'n', 0x00, 0x09, 0xE8, 0x03}));
  EXPECT_EQ(encoded("g", "n", ParamType::kInt32, -1),
            (Bytes{0x2F, 0x00, 'g', 0x00, 'n', 0x00, 0x02, 0xFF, 0xFF, 0xFF, 0xFF}));
  EXPECT_EQ(encoded("g", "n", ParamType::kInt8, -128),
            (Bytes{0x2F, 0x00, 'g', 0x00, 'n', 0x00, 0x00, 0x80}));
}

TEST(CrtpParam, InvalidInputsAreRefusedWithTheOffendingValue) {
  // 15 + 15 characters: 1 + 16 + 16 + 1 + 1 = 35 bytes > 30.
  auto too_long =
      encode_param_set_by_name("abcdefghijklmno", "abcdefghijklmno", ParamType::kUint8, 1);
  ASSERT_FALSE(too_long.ok());
  EXPECT_NE(too_long.error().message.find("35 bytes"), std::string::npos)
      << too_long.error().message;
  // Exactly 30 fits: 1 + (13 + 1) + (12 + 1) + 1 type + 1 value = 30 with a u8; one more
  // character does not.
  EXPECT_TRUE(encode_param_set_by_name("abcdefghijklm", "abcdefghijkl", ParamType::kUint8, 1).ok());
  EXPECT_FALSE(
      encode_param_set_by_name("abcdefghijklm", "abcdefghijklm", ParamType::kUint8, 1).ok());
  auto range = encode_param_set_by_name("g", "n", ParamType::kUint8, 256);
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.error().message.find("256"), std::string::npos);
  EXPECT_FALSE(encode_param_set_by_name("g", "n", ParamType::kUint8, -1).ok());
  EXPECT_FALSE(encode_param_set_by_name("g", "n", ParamType::kUint8, 1.5).ok());
  EXPECT_FALSE(encode_param_set_by_name("g", "n", ParamType::kFloat, NAN).ok());
  EXPECT_FALSE(encode_param_set_by_name("g", "n", ParamType::kFloat, 1e40).ok());
  EXPECT_FALSE(encode_param_set_by_name("", "n", ParamType::kUint8, 1).ok());
  EXPECT_FALSE(encode_param_set_by_name("g.h", "n", ParamType::kUint8, 1).ok());
}

TEST(CrtpParam, SetReplyCarriesTheErrno) {
  // The firmware's header 0x23 (port 2 channel 3, link bits 0); the type byte's place holds
  // the errno: 0 = set, 2 = ENOENT.
  auto ok = decode_param_set_reply(packet_of({0x23, 0x00, 'p', 'm', 0x00, 'v', 0x00, 0x00}));
  ASSERT_TRUE(ok.ok()) << describe(ok.error());
  EXPECT_EQ(ok->group.view(), "pm");
  EXPECT_EQ(ok->name.view(), "v");
  EXPECT_EQ(ok->error, crtp_errno::kOk);
  auto missing = decode_param_set_reply(packet_of({0x23, 0x00, 'a', 0x00, 'b', 0x00, 0x02}));
  ASSERT_TRUE(missing.ok());
  EXPECT_EQ(missing->error, crtp_errno::kNoEntry);
  auto reply = encode_param_set_reply("a", "b", crtp_errno::kNoEntry);
  ASSERT_TRUE(reply.ok());
  EXPECT_EQ(wire_bytes(*reply), (Bytes{0x23, 0x00, 'a', 0x00, 'b', 0x00, 0x02}));
}

TEST(CrtpParam, MalformedRepliesAreRefused) {
  EXPECT_FALSE(decode_param_set_reply(packet_of({0x23, 0x00, 'a', 0x00, 'b', 0x00})).ok());
  EXPECT_FALSE(decode_param_set_reply(packet_of({0x23, 0x00, 'a', 0x00, 'b'})).ok());
  EXPECT_FALSE(decode_param_set_reply(packet_of({0x23, 0x00, 'a'})).ok());
  EXPECT_FALSE(decode_param_set_reply(packet_of({0x23, 0x01, 'a', 0x00, 'b', 0x00, 0})).ok());
  EXPECT_FALSE(decode_param_set_reply(packet_of({0x23})).ok());
}

TEST(CrtpParam, ValueUpdatedNotice) {
  // [0x01][id 0x0102 LE][value]: the firmware changed a parameter itself.
  auto u = decode_param_value_updated(packet_of({0x23, 0x01, 0x02, 0x01, 0x07}));
  ASSERT_TRUE(u.ok());
  EXPECT_EQ(u->id, 0x0102);
  EXPECT_EQ(Bytes(u->value.view().begin(), u->value.view().end()), Bytes{0x07});
  EXPECT_FALSE(decode_param_value_updated(packet_of({0x23, 0x01, 0x02})).ok());
}

TEST(CrtpParam, RequestDecodesForTheCrazyfliesSide) {
  auto p = encode_param_set_by_name("locSrv", "extPosStdDev", ParamType::kFloat, 0.25);
  ASSERT_TRUE(p.ok());
  auto req = decode_param_set_by_name(*p);
  ASSERT_TRUE(req.ok()) << describe(req.error());
  EXPECT_EQ(req->group, "locSrv");
  EXPECT_EQ(req->name, "extPosStdDev");
  EXPECT_EQ(req->type, 0x06);
  EXPECT_EQ(decode_param_value(ParamType::kFloat, req->value), 0.25);
  EXPECT_FALSE(decode_param_set_by_name(packet_of({0x2F, 0x00, 'a', 0x00, 'b'})).ok());
  EXPECT_FALSE(decode_param_set_by_name(packet_of({0x2F, 0x00, 'a', 0x00, 'b', 0x00})).ok());
}

TEST(CrtpParam, ValuesRoundTripThroughEveryType) {
  std::array<std::uint8_t, 8> buf{};
  for (auto [type, value] :
       std::initializer_list<std::pair<ParamType, double>>{{ParamType::kInt8, -5},
                                                           {ParamType::kInt16, -300},
                                                           {ParamType::kInt32, -70000},
                                                           {ParamType::kInt64, -5e12},
                                                           {ParamType::kUint8, 200},
                                                           {ParamType::kUint16, 60000},
                                                           {ParamType::kUint32, 4e9},
                                                           {ParamType::kFloat, 0.5}}) {
    auto n = encode_param_value(type, value, buf);
    ASSERT_TRUE(n.ok()) << param_type_name(type);
    EXPECT_EQ(*n, param_type_size(type));
    EXPECT_EQ(decode_param_value(type, std::span<const std::uint8_t>(buf.data(), *n)), value)
        << param_type_name(type);
  }
  EXPECT_EQ(decode_param_value(ParamType::kUint32, std::span<const std::uint8_t>(buf.data(), 3)),
            std::nullopt);
  EXPECT_EQ(param_type_from_byte(0x04), std::nullopt);
  EXPECT_EQ(param_type_from_byte(0x0A), ParamType::kUint32);
}

}  // namespace
}  // namespace hoop::io::wire
