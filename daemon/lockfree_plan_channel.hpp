#pragma once
// The plan channel of the real-time daemon: the control and planner threads meet in two
// triple buffers (daemon/rt/triple_buffer.hpp). A request is published by the control thread
// and taken once by the planner; the answer, outcome and whole plan, is copied by the planner
// into a preallocated slot and published by index swap, then flown by the control thread.
// Neither side waits for the other and nothing allocates after construction.

#include "daemon/flight_tasks.hpp"
#include "daemon/rt/triple_buffer.hpp"

namespace hoop::daemon {

class LockFreePlanChannel final : public PlanChannel {
 public:
  explicit LockFreePlanChannel(int knots) : answers_(Answer{{}, slq::Plan(knots)}) {}

  void post_request(const flight::PlanRequest& request) override {
    requests_.write_slot() = request;
    requests_.publish();
  }
  bool take_answer(double, flight::PlanOutcome& outcome, const slq::Plan*& plan) override {
    if (!answers_.update()) return false;
    outcome = answers_.read().outcome;
    plan = &answers_.read().plan;
    return true;
  }
  std::optional<flight::PlanRequest> take_request() override {
    if (!requests_.update()) return std::nullopt;
    return requests_.read();
  }
  void post_answer(const flight::PlanOutcome& outcome, const slq::Plan& plan, double) override {
    Answer& slot = answers_.write_slot();
    slot.outcome = outcome;
    slot.plan = plan;  // same knot count: copies into the slot's storage
    answers_.publish();
  }

 private:
  struct Answer {
    flight::PlanOutcome outcome;
    slq::Plan plan;
  };
  rt::TripleBuffer<flight::PlanRequest> requests_;
  rt::TripleBuffer<Answer> answers_;
};

}  // namespace hoop::daemon
