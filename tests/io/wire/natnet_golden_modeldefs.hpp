#pragma once
// MODELDEF datagrams written out by hand (layout in io/wire/natnet_modeldef.hpp, from the
// SDK's PacketClient.cpp and NatNetClient.py), one field per line; the float patterns are
// those of natnet_golden_frames.hpp.

#include <cstdint>

#include "tests/io/wire/natnet_golden_frames.hpp"

namespace hoop::io::wire::golden {

// NatNet 3.0: a marker set, a rigid body with one marker (position and label, no name), a
// skeleton with one bone, a camera. Payload 146 = 4 + 17 + 48 + 41 + 36.
inline constexpr std::uint8_t kModelDef30[] = {
    NN_U16(5),
    NN_U16(146),  // MODELDEF, 146 bytes
    NN_U32(4),    // byte 4: 4 descriptions
    NN_U32(0),    // byte 8: marker set
    'm',
    's',
    0,          // name "ms"
    NN_U32(2),  // 2 markers
    'm',
    '1',
    0,
    'm',
    '2',
    0,          // their names
    NN_U32(1),  // byte 25: rigid body
    'c',
    'f',
    '1',
    0,                    // byte 29: name "cf1"
    NN_U32(1),            // id 1
    NN_U32(0xFFFFFFFFu),  // parent -1
    NN_F0,
    NN_F0,
    NN_F0,      // offset
    NN_U32(1),  // 1 marker
    NN_FH,
    NN_F0,
    NN_F0,      // its position (0.5, 0, 0)
    NN_U32(7),  // its active label
    NN_U32(2),  // byte 73: skeleton
    's',
    'k',
    0,          // name "sk"
    NN_U32(4),  // id 4
    NN_U32(1),  // 1 bone:
    'b',
    0,          //   name "b"
    NN_U32(5),  //   id 5
    NN_U32(4),  //   parent 4
    NN_F0,
    NN_F0,
    NN_F0,      //   offset
    NN_U32(0),  //   no markers
    NN_U32(5),  // byte 114: camera
    'c',
    'a',
    'm',
    0,  // name "cam"
    NN_F1,
    NN_F2,
    NN_F3,  // position
    NN_F0,
    NN_F0,
    NN_F0,
    NN_F1,  // orientation
};
static_assert(sizeof kModelDef30 == 4 + 146);

// NatNet 4.0: rigid-body markers gain names; a device. Payload 85 = 4 + 51 + 30.
inline constexpr std::uint8_t kModelDef40[] = {
    NN_U16(5),
    NN_U16(85),  // MODELDEF, 85 bytes
    NN_U32(2),   // 2 descriptions
    NN_U32(1),   // byte 8: rigid body
    'c',
    'f',
    '1',
    0,                    // name "cf1"
    NN_U32(1),            // id 1
    NN_U32(0xFFFFFFFFu),  // parent -1
    NN_F0,
    NN_F0,
    NN_F0,      // offset
    NN_U32(1),  // 1 marker
    NN_FH,
    NN_F0,
    NN_F0,      // position
    NN_U32(7),  // active label
    'm',
    'k',
    0,          // marker name "mk"
    NN_U32(4),  // byte 59: device
    NN_U32(1),  // id 1
    'd',
    'e',
    'v',
    0,  // name "dev"
    's',
    'n',
    0,          // serial "sn"
    NN_U32(0),  // device type
    NN_U32(0),  // channel data type
    NN_U32(1),  // 1 channel
    'c',
    'h',
    0,  // "ch"
};
static_assert(sizeof kModelDef40 == 4 + 85);

// NatNet 4.1: each description with its byte size; an asset, and a type this decoder does
// not know (9), skipped by its size. Payload 100 = 4 + 21 + 37 + 27 + 11.
inline constexpr std::uint8_t kModelDef41[] = {
    NN_U16(5),
    NN_U16(100),  // MODELDEF, 100 bytes
    NN_U32(4),    // 4 descriptions
    NN_U32(0),
    NN_U32(13),  // byte 8: marker set, 13 bytes
    'm',
    's',
    0,
    NN_U32(2),
    'm',
    '1',
    0,
    'm',
    '2',
    0,
    NN_U32(1),
    NN_U32(29),  // byte 29: rigid body, 29 bytes (size at byte 33)
    'h',
    'o',
    'o',
    'p',
    0,                    // name "hoop"
    NN_U32(2),            // id 2
    NN_U32(0xFFFFFFFFu),  // parent -1
    NN_FH,
    NN_F0,
    NN_F0,      // offset (0.5, 0, 0)
    NN_U32(0),  // no markers
    NN_U32(6),
    NN_U32(19),  // byte 66: asset, 19 bytes
    'a',
    's',
    0,          // name "as"
    NN_U32(0),  // asset type
    NN_U32(3),  // id 3
    NN_U32(0),  // no rigid bodies
    NN_U32(0),  // no markers
    NN_U32(9),
    NN_U32(3),  // byte 93: type 9, 3 bytes
    1,
    2,
    3,
};
static_assert(sizeof kModelDef41 == 4 + 100);

// NatNet 4.2: the rigid body's rotation offset follows its position offset.
// Payload 74 = 4 + 70.
inline constexpr std::uint8_t kModelDef42[] = {
    NN_U16(5),
    NN_U16(74),  // MODELDEF, 74 bytes
    NN_U32(1),   // 1 description
    NN_U32(1),
    NN_U32(62),  // rigid body, 62 bytes
    'c',
    'f',
    '1',
    0,                    // name "cf1"
    NN_U32(1),            // id 1
    NN_U32(0xFFFFFFFFu),  // parent -1
    NN_F0,
    NN_F0,
    NN_F0,  // offset
    NN_FH,
    NN_FH,
    NN_FH,
    NN_FH,      // rotation offset (0.5, 0.5, 0.5, 0.5)
    NN_U32(1),  // 1 marker
    NN_FH,
    NN_F0,
    NN_F0,      // position
    NN_U32(3),  // active label
    'm',
    0,  // name "m"
};
static_assert(sizeof kModelDef42 == 4 + 74);

}  // namespace hoop::io::wire::golden
