#pragma once
// The emulated Crazyflie's parameter table and its set-by-name service (port 2 channel 3), as
// param_logic.c in bitcraze/crazyflie-firmware answers it: ENOENT for an unknown group.name,
// EINVAL when the request's type byte is not the parameter's, EACCES for a read-only one.
// Fixed capacity: no allocation after construction.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "io/wire/crtp_codec.hpp"
#include "io/wire/crtp_param.hpp"

namespace hoop::io {

class EmulatedParams {
 public:
  static constexpr std::size_t kCapacity = 24;

  // The table a ground station of this project touches: stabilizer.estimator (u8),
  // stabilizer.controller (u8), locSrv.extPosStdDev and extQuatStdDev (float),
  // commander.enHighLevel (u8), kalman.resetEstimation (u8) and a read-only
  // firmware.revision0 (u32), with the firmware's defaults.
  EmulatedParams();

  // False when the table is full, the name exists, or group/name are empty or too long for a
  // set-by-name packet.
  bool add(std::string_view group, std::string_view name, wire::ParamType type, double value,
           bool read_only = false);
  std::optional<double> value(std::string_view group, std::string_view name) const;
  // How many times a set-by-name request changed `group.name` (0 when unknown).
  std::uint32_t set_count(std::string_view group, std::string_view name) const;

  // stabilizer.estimator as it stands (0 = the firmware's default choice, 1 complementary,
  // 2 Kalman: estimator.h): the ground station selects the Kalman filter at connect, and
  // the emulated firmware's estimator follows this value.
  int estimator() const;

  // The reply's errno for one request (and the new value when 0).
  std::uint8_t set_by_name(const wire::ParamSetByNameRequest& request);

 private:
  struct Entry {
    wire::CrtpText group;
    wire::CrtpText name;
    wire::ParamType type = wire::ParamType::kUint8;
    double value = 0;
    bool read_only = false;
    std::uint32_t sets = 0;
  };
  // The entry's index, or kCapacity when there is none.
  std::size_t index_of(std::string_view group, std::string_view name) const;

  std::array<Entry, kCapacity> entries_{};
  std::size_t count_ = 0;
};

}  // namespace hoop::io
