#pragma once
// The emulated Crazyflie's log subsystem (port 5) as log.c in bitcraze/crazyflie-firmware runs
// it: a TOC of a handful of variables (pm.vbat is not id 0, so a client has to walk it), up
// to 16 blocks of at most 26 value bytes, started with a period (0 = send once) by the
// original start command (10 ms units) or, on releases from 2024.10, the v2 one (ms; older
// releases answer it ENOEXEC), and data packets [block][u24 ms][values]. Fixed capacity: no
// allocation after construction.

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "io/wire/crtp_log.hpp"

namespace hoop::io {

// The emulated TOC, in id order.
enum class EmulatedLogVar : std::uint16_t {
  kRoll = 0,            // stabilizer.roll (float, deg): the setpoint in effect
  kPitch = 1,           // stabilizer.pitch (float, deg)
  kYaw = 2,             // stabilizer.yaw (float, deg): 0
  kThrust = 3,          // stabilizer.thrust (float): the thrust in effect
  kPmState = 4,         // pm.state (int8): 0 = on battery
  kVbat = 5,            // pm.vbat (float, V)
  kSupervisorInfo = 6,  // supervisor.info (uint16): the supervisor's bitfield
  kLocX = 7,            // locSrv.x (float, m): the last external position or pose
  kLocY = 8,            // locSrv.y
  kLocZ = 9,            // locSrv.z
};
inline constexpr std::size_t kEmulatedLogVarCount = 10;

struct EmulatedLogEntry {
  std::string_view group;
  std::string_view name;
  wire::LogType type;
};
std::span<const EmulatedLogEntry> emulated_log_toc();

class EmulatedLog {
 public:
  static constexpr std::size_t kMaxBlocks = 16;  // LOG_MAX_BLOCKS
  static constexpr std::size_t kMaxOps = 128;    // LOG_MAX_OPS, over all blocks

  // `start_v2`: the firmware knows the v2 start command (firmware::has_log_start_v2).
  explicit EmulatedLog(bool start_v2 = true) : start_v2_(start_v2) {}

  // Channel 0 (TOC) and channel 1 (control) requests; the reply, when there is one, goes to
  // `reply` and the function returns true.
  bool handle_toc(const wire::LogTocRequest& request, wire::CrtpPacket& reply) const;
  bool handle_control(const wire::LogControlRequest& request, double t, wire::CrtpPacket& reply);

  // The data packet of one block due at `t`, if any, starting the search at block `from`;
  // `values` holds every TOC variable's current value by id. Returns the index after the
  // block that produced `out` (pass it as `from` again), or kMaxBlocks when none is due.
  std::size_t next_due(double t, std::size_t from,
                       const std::array<double, kEmulatedLogVarCount>& values,
                       std::uint32_t timestamp_ms, wire::CrtpPacket& out);

  std::size_t blocks_in_use() const;
  std::size_t blocks_started() const;

 private:
  struct Block {
    bool used = false;
    std::uint8_t id = 0;
    std::array<wire::LogVariable, wire::kLogMaxValueBytes> vars{};
    std::uint8_t var_count = 0;
    std::size_t bytes = 0;
    bool started = false;
    bool once = false;  // started with period 0: one packet, then stopped
    double period_s = 0;
    double due = 0;
  };
  Block* find(std::uint8_t id);
  std::uint8_t append(Block& block, const wire::LogControlRequest& request);
  std::size_t ops_in_use() const;

  bool start_v2_;
  std::array<Block, kMaxBlocks> blocks_{};
};

}  // namespace hoop::io
