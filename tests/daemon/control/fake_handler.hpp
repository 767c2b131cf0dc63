#pragma once
// A scripted CommandHandler, shared by the server tests and the fake daemon that the hoopctl
// command-line tests talk to: arm is accepted, trigger refused (as in TakingOff), status and
// stats carry data, land throws. It records what it was asked, under a lock, because the
// server calls it on its own thread.

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "daemon/control/control_server.hpp"

namespace hoop::control_socket::testing {

inline io::Json example_task() {
  const auto stats = [](double min, double mean, double p50, double p99, double max) {
    return io::Json{{"min", min}, {"mean", mean}, {"p50", p50}, {"p99", p99}, {"max", max}};
  };
  return io::Json{{"name", "control"},
                  {"period_ms", 10},
                  {"runs", 1234},
                  {"overruns", 0},
                  {"run_us", stats(1, 2, 2, 5, 9)},
                  {"wake_us", stats(1, 2, 2, 5, 9)},
                  {"interval_ms", stats(9.9, 10, 10, 10.1, 10.3)}};
}

class FakeHandler : public CommandHandler {
 public:
  // Bytes of padding in every stats reply, to make replies big enough to fill buffers.
  explicit FakeHandler(std::size_t stats_padding = 0) : stats_padding_(stats_padding) {}

  Reply handle(const Request& request, const PeerCredentials& peer) override {
    const Command command = request.command;
    {
      std::lock_guard lock(mutex_);
      calls_.push_back(command);
      peers_.push_back(peer);
    }
    Reply reply;
    reply.ok = true;
    reply.state = "Hovering";
    switch (command) {
      case Command::kArm:
        reply.state = "Armed";
        reply.message = "armed";
        break;
      case Command::kTrigger:
        reply.ok = false;
        reply.state = "TakingOff";
        reply.error = "trigger is refused in TakingOff: it is accepted only in Hovering";
        break;
      case Command::kLand:
        throw std::runtime_error("the landing planner fell over");
      case Command::kStatus: {
        const io::Json quad{
            {"tracked", true}, {"age_ms", 3.1}, {"position", io::Json::array({0.5, -1, 1.25})}};
        reply.data = io::Json{{"state", "Hovering"},
                              {"uptime_s", 12.3},
                              {"quad", quad},
                              {"tasks", io::Json::array({example_task()})},
                              {"last_trial", nullptr}};
        break;
      }
      case Command::kStats: {
        io::Json data{{"tasks", io::Json::array({example_task()})}};
        if (stats_padding_ > 0) data["padding"] = std::string(stats_padding_, 'p');
        reply.data = std::move(data);
        break;
      }
      case Command::kKill:
        reply.state = "Emergency";
        reply.message = "motors stopped";
        break;
      default:
        reply.message = std::string(to_string(command)) + " done";
        break;
    }
    return reply;
  }

  std::vector<Command> calls() const {
    std::lock_guard lock(mutex_);
    return calls_;
  }
  std::vector<PeerCredentials> peers() const {
    std::lock_guard lock(mutex_);
    return peers_;
  }

 private:
  std::size_t stats_padding_;
  mutable std::mutex mutex_;
  std::vector<Command> calls_;
  std::vector<PeerCredentials> peers_;
};

}  // namespace hoop::control_socket::testing
