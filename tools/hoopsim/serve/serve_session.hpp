#pragma once
// One `hoopsim serve` run's world and vehicle, ticked by the real-time loop (serve.cpp): the
// simulated world (core/sim/sim_world.hpp) with the packet-level Crazyflie
// (io/emulation/crazyflie_emulator.hpp) as its firmware on the CRTP UDP port, and its mocap
// frames out as NatNet. Each 1 ms tick at world time t:
//   1. every waiting CRTP datagram crosses the world's radio: setpoints and poses may be lost
//      (the scenario's radio.loss_probability; the radio's retries carry the rest), and all
//      arrive after the trial's radio latency;
//   2. the packets that have arrived go through the emulator, which drives the world's own
//      vehicle firmware (one commander, one estimator: core/firmware); its replies go back to
//      the peer; a set of hoopsim.throw to 1 is a throw trigger;
//   3. due log data goes out (the battery voltage is the world's, sagging under load);
//   4. NatNet requests are answered; the world steps; every frame that has arrived by t goes
//      out as a FRAMEOFDATA (and, with --dds-poses, as a NamedPoseArray: dds_pose_publisher.hpp);
//      a due throw is released;
//   5. once the thrown hoop has landed, the world's score is the result; with a truth log,
//      the vehicle's true state is recorded (truth_log.hpp).
// Events are reported through `log`, one line each.

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <deque>
#include "core/sim/scenario.hpp"
#include "core/sim/sim_world.hpp"
#include "io/emulation/crazyflie_emulator.hpp"
#include "io/link/udp_pipe.hpp"

#include "tools/hoopsim/serve/dds_pose_publisher.hpp"
#include "tools/hoopsim/serve/natnet_frames.hpp"
#include "tools/hoopsim/serve/natnet_server.hpp"
#include "tools/hoopsim/serve/throw_control.hpp"
#include "tools/hoopsim/serve/truth_log.hpp"

namespace hoop::tools {

// The u8 vehicle param a client sets to 1 to have the hoop thrown.
inline constexpr const char* kThrowParamGroup = "hoopsim";
inline constexpr const char* kThrowParamName = "throw";

struct ServeWorldSettings {
  // The config's nominal vehicle (vehicle.*; the rotors through config::rotor_params): unset
  // until serve fills them, and the world's plant refuses them so.
  model::QuadParams vehicle;
  sim::RotorParams rotors;
  // sim.seed and sim.throw_delay, or the command line's: serve fills them (a seed has no unset
  // value; the delay is NaN until then, and the thrower refuses it so).
  std::uint64_t seed = 0;
  double throw_delay_s = NAN;
  double throw_after_s = -1.0;  // < 0: no timer
  std::int64_t epoch_ns = 0;    // CLOCK_MONOTONIC of world time 0 (the NatNet stamps)
  ServedBodies bodies;          // the config's (natnet_frames.hpp)
};

class ServeSession {
 public:
  using Log = std::function<void(const std::string&)>;

  // The scenario, the servers, the log, the DDS publisher (none: frames on NatNet only) and
  // the truth log (none: not written) must outlive the session.
  ServeSession(const sim::Scenario& scenario, const ServeWorldSettings& settings,
               NatnetServer& natnet, io::UdpCrtpServer& crtp, Log log,
               DdsPosePublisher* dds_poses = nullptr, TruthLog* truth = nullptr);

  void tick(double t);
  // SIGUSR1 arrived: a throw trigger at t.
  void signal_throw(double t);

  // World time of the result line, once the thrown hoop has landed.
  std::optional<double> result_time() const { return result_t_; }
  const io::CrazyflieEmulator& emulator() const { return emulator_; }

 private:
  void drain_crtp(double t);
  void deliver_crtp(double t);
  void trigger(ThrowTrigger trigger, double t);
  void send_frame(const flight::MocapFrame& frame);
  void report_result(double t);

  ServeWorldSettings settings_;
  NatnetServer& natnet_;
  io::UdpCrtpServer& crtp_;
  Log log_;
  DdsPosePublisher* dds_poses_;
  TruthLog* truth_;
  sim::SimWorld world_;
  io::CrazyflieEmulator emulator_;
  io::CrazyflieEmulator::Replies replies_;
  struct InFlight {
    double at;
    io::wire::CrtpPacket packet;
  };
  std::deque<InFlight> uplink_;  // crossing the world's radio
  ThrowControl throws_;
  std::uint32_t throw_sets_ = 0;
  bool had_peer_ = false;
  bool announced_hover_ = false;
  std::int32_t frame_number_ = 0;
  std::array<io::wire::NatnetRigidBody, 2> frame_bodies_{};
  std::vector<std::uint8_t> datagram_;
  std::optional<double> result_t_;
};

}  // namespace hoop::tools
