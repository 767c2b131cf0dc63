// The emulated Crazyflie's parameters (io/emulation/emulated_params.hpp).

#include "io/emulation/emulated_params.hpp"

namespace hoop::io {

using wire::ParamType;

EmulatedParams::EmulatedParams() {
  // Defaults as the firmware declares them (estimator.c, controller.c, crtp_localization_
  // service.c, crtp_commander_high_level.c, kalman_supervisor, version.c).
  add("stabilizer", "estimator", ParamType::kUint8, 0);
  add("stabilizer", "controller", ParamType::kUint8, 0);
  add("locSrv", "extPosStdDev", ParamType::kFloat, 0.01);
  add("locSrv", "extQuatStdDev", ParamType::kFloat, 4.5e-3);
  add("commander", "enHighLevel", ParamType::kUint8, 1);
  add("kalman", "resetEstimation", ParamType::kUint8, 0);
  add("firmware", "revision0", ParamType::kUint32, 0x1D2C3B4A, /*read_only=*/true);
}

bool EmulatedParams::add(std::string_view group, std::string_view name, ParamType type,
                         double value, bool read_only) {
  if (count_ == kCapacity || index_of(group, name) != kCapacity) return false;
  // Whatever a set-by-name request could name: the packet must hold it.
  if (!wire::encode_param_set_by_name(group, name, type, value).ok()) return false;
  Entry& e = entries_[count_++];
  e.group = wire::CrtpText::from(group);
  e.name = wire::CrtpText::from(name);
  e.type = type;
  e.value = value;
  e.read_only = read_only;
  return true;
}

std::size_t EmulatedParams::index_of(std::string_view group, std::string_view name) const {
  for (std::size_t i = 0; i < count_; ++i) {
    if (entries_[i].group.view() == group && entries_[i].name.view() == name) return i;
  }
  return kCapacity;
}

std::optional<double> EmulatedParams::value(std::string_view group, std::string_view name) const {
  const std::size_t i = index_of(group, name);
  if (i == kCapacity) return std::nullopt;
  return entries_[i].value;
}

std::uint32_t EmulatedParams::set_count(std::string_view group, std::string_view name) const {
  const std::size_t i = index_of(group, name);
  return i == kCapacity ? 0 : entries_[i].sets;
}

int EmulatedParams::estimator() const {
  return static_cast<int>(value("stabilizer", "estimator").value_or(0));
}

std::uint8_t EmulatedParams::set_by_name(const wire::ParamSetByNameRequest& request) {
  const std::size_t i = index_of(request.group, request.name);
  if (i == kCapacity) return wire::crtp_errno::kNoEntry;
  Entry* e = &entries_[i];
  if (request.type != static_cast<std::uint8_t>(e->type)) return wire::crtp_errno::kInvalid;
  if (e->read_only) return wire::crtp_errno::kAccess;
  // The firmware copies the value's bytes without a length check; a short one is refused here.
  const auto v = wire::decode_param_value(e->type, request.value);
  if (!v) return wire::crtp_errno::kInvalid;
  e->value = *v;
  ++e->sets;
  return wire::crtp_errno::kOk;
}

}  // namespace hoop::io
