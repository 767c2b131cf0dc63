#include "daemon/virtual_scheduler.hpp"

#include <cmath>

#include "core/util/check.hpp"

namespace hoop::daemon {

void VirtualScheduler::add(Task& task) {
  const double p = task.period();
  HOOP_CHECK(std::isfinite(p) && p > 0.0, "task " << task.name() << " has period " << p);
  entries_.push_back({&task, 0});
}

void VirtualScheduler::run_due(double now) {
  // A tolerance well under any period: k·period computed in floating point lands a hair
  // past the grid point it means.
  constexpr double kSlack = 1e-12;
  for (Entry& e : entries_) {
    const double period = e.task->period();
    if (static_cast<double>(e.next) * period > now + kSlack) continue;
    e.task->run(now);
    const long after = e.next;
    while (static_cast<double>(e.next) * period <= now + kSlack) ++e.next;
    skipped_ += e.next - after - 1;
  }
}

}  // namespace hoop::daemon
