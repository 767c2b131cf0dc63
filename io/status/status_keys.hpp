#pragma once
// The daemon's status, described once: every key of the control socket's `status`, `stats` and
// `trial` answers (docs/status.md), with its unit and meaning, and for the keys the DDS `State`
// message carries, that message's field, its IDL type and its unit there: the build writes
// hoopd/msg/State's IDL from this table (io/status/state_idl.hpp), so the message has exactly
// these fields, in this order (kDdsOnly's, then kKeys'). The writer (daemon/status_json.cpp)
// and hoopctl's reader (tools/hoopctl/render.cpp) name every key through status_key(), which
// does not compile for a key this table lacks; the tests hold the other directions: every key
// a status carries is here, every key here that is always present is in it, and the docs'
// table is this table (tests/daemon/status_keys_test.cpp). The DDS State sample takes each
// field's value from the answer's key named here (daemon/dds_telemetry.hpp state_sample).
//
// A path names a key from the answer's root: objects joined by '.', an array's elements by
// "[]" (tasks[].runs). A trial object is described under `last_trial`, where `status` has it;
// the `trial` answer is that object at its root.

#include <array>
#include <limits>
#include <string_view>

namespace hoop::status {

struct Key {
  std::string_view path;
  std::string_view unit;           // "" for a flag, a count, a name or an object
  std::string_view meaning;        // one line, for the docs
  bool always = true;              // present in every answer that has its parent
  std::string_view dds = {};       // the hoopd/msg/State field it feeds, if any
  std::string_view dds_type = {};  // that field's IDL type: boolean, double or string
  std::string_view dds_unit = {};  // and its unit there ("" as for `unit`)
};

// State fields the DDS message has and the JSON does not (the sample's own time and two flags
// the operator reads off `state`).
inline constexpr std::array kDdsOnly{
    Key{"(dds) daemon_time", "s", "daemon time of the sample", true, "daemon_time", "double", "s"},
    Key{"(dds) armed", "", "the state is not Disarmed", true, "armed", "boolean"},
    Key{"(dds) flying", "", "a state in which the vehicle may be in the air", true, "flying",
        "boolean"},
};

inline constexpr std::array kKeys{
    Key{"state", "", "the trial state: Disarmed, Armed, TakingOff, Hovering, ...", true, "state",
        "string"},
    Key{"uptime_s", "s", "since hoopd started"},
    Key{"config", "", "the config file it runs, or the built-in one"},
    Key{"realtime.fifo", "", "the real-time threads run SCHED_FIFO"},
    Key{"realtime.memory_locked", "", "mlockall succeeded"},
    Key{"realtime.warnings", "", "what real-time setup could not do, one line each"},
    Key{"quad.tracked", "", "the quad's last believed pose is younger than failsafes.mocap_stale",
        true, "mocap_fresh", "boolean"},
    Key{"quad.age_ms", "ms", "age of the quad's last believed pose (null before the first)", true,
        "mocap_age", "double", "s"},
    Key{"quad.position", "m", "the quad's last believed position [x, y, z]"},
    Key{"hoop.tracked", "", "the hoop's last believed pose is younger than failsafes.mocap_stale"},
    Key{"hoop.age_ms", "ms", "age of the hoop's last believed pose (null before the first)"},
    Key{"hoop.position", "m", "the hoop's last believed position [x, y, z]"},
    Key{"link.uri", "", "transports.link"},
    Key{"link.alive", "", "the vehicle answered within failsafes.link_loss", true, "link_alive",
        "boolean"},
    Key{"link.quality", "", "share of packets acknowledged, 0 to 1 (null: not measured)", true,
        "link_quality", "double"},
    Key{"link.sent", "", "setpoints sent"},
    Key{"link.lost", "", "setpoints the link knows were lost"},
    Key{"link.battery_v", "V", "the vehicle's battery as its link reported it (unknown until then)",
        true, "battery_voltage", "double", "V"},
    Key{"link.received", "", "packets received from the vehicle"},
    Key{"link.retries", "", "radio retransmissions"},
    Key{"link.up_per_s", "1/s", "packets up to the vehicle, per second"},
    Key{"link.down_per_s", "1/s", "packets down from the vehicle, per second"},
    Key{"link.rssi_dbm", "dBm", "the radio's signal strength (null: not measured)"},
    Key{"link.poses", "", "external poses streamed to the vehicle"},
    Key{"link.firmware.query", "",
        "the firmware version query: pending, answered, no answer, none"},
    Key{"link.firmware.version", "", "the version the vehicle gave"},
    Key{"link.firmware.power_path", "", "that release's power path (null: no release known)"},
    Key{"mocap.uri", "", "transports.mocap"},
    Key{"mocap.frames", "", "frames received"},
    Key{"mocap.dropped", "", "frames dropped by a full ring"},
    Key{"latency.frame_to_link_us.min", "µs", "mocap frame to setpoint handed to the link: least"},
    Key{"latency.frame_to_link_us.mean", "µs", "the same: mean"},
    Key{"latency.frame_to_link_us.p50", "µs", "the same: median"},
    Key{"latency.frame_to_link_us.p99", "µs", "the same: 99th percentile"},
    Key{"latency.frame_to_link_us.max", "µs", "the same: most"},
    Key{"latency.kill_to_stop_ms", "ms", "the last kill to the stop on the link (null: none yet)"},
    Key{"tasks", "", "the scheduler's tasks (also the `stats` answer's)"},
    Key{"tasks[].name", "", "control, planner, radio, world"},
    Key{"tasks[].period_ms", "ms", "the task's period"},
    Key{"tasks[].runs", "", "runs so far"},
    Key{"tasks[].overruns", "", "runs that ended past the next period's start"},
    Key{"tasks[].woken", "", "runs woken early by their wake word (a mocap frame, a setpoint)"},
    Key{"tasks[].exceptions", "", "exceptions that left the task's body (caught by the scheduler)"},
    Key{"tasks[].run_us.min", "µs", "a run's duration: least"},
    Key{"tasks[].run_us.mean", "µs", "the same: mean"},
    Key{"tasks[].run_us.p50", "µs", "the same: median"},
    Key{"tasks[].run_us.p99", "µs", "the same: 99th percentile"},
    Key{"tasks[].run_us.max", "µs", "the same: most"},
    Key{"tasks[].wake_us.min", "µs", "lateness of a run's start after its due time: least"},
    Key{"tasks[].wake_us.mean", "µs", "the same: mean"},
    Key{"tasks[].wake_us.p50", "µs", "the same: median"},
    Key{"tasks[].wake_us.p99", "µs", "the same: 99th percentile"},
    Key{"tasks[].wake_us.max", "µs", "the same: most"},
    Key{"tasks[].interval_ms.min", "ms", "time between run starts: least"},
    Key{"tasks[].interval_ms.mean", "ms", "the same: mean"},
    Key{"tasks[].interval_ms.p50", "ms", "the same: median"},
    Key{"tasks[].interval_ms.p99", "ms", "the same: 99th percentile"},
    Key{"tasks[].interval_ms.max", "ms", "the same: most"},
    Key{"replans", "", "solved replans of the trial under way or last flown"},
    Key{"faults", "", "faults raised this session"},
    Key{"last_trial", "", "the last trial (null before the first; the `trial` answer's root)"},
    Key{"last_trial.number", "", "trials flown this session"},
    Key{"last_trial.outcome", "", "clean, clipped_through, clipped_miss, miss, unscored, or dry"},
    Key{"last_trial.estimated_outcome", "", "unscored: the outcome estimated all the same", false},
    Key{"last_trial.hoop_age_s", "s", "unscored: the age of the hoop pose it was measured on",
        false},
    Key{"last_trial.error_cm", "cm", "distance from the hoop's centre where the quad crossed",
        false},
    Key{"last_trial.crossed", "", "the quad reached the hoop's plane", false},
    Key{"last_trial.contact", "", "the quad touched the hoop", false},
    Key{"last_trial.replans", "", "solved replans of that trial"},
    Key{"last_trial.at_s", "s", "daemon time the trial ended"},
    Key{"last_trial.passed", "", "dry run: the hoop was seen coming down through the passage",
        false},
    Key{"last_trial.passage_at_s", "s", "dry run: daemon time of that passage", false},
    Key{"last_trial.forecasts", "", "dry run: each replan's forecast of the passage", false},
    Key{"last_trial.forecasts[].replan", "", "the replan's number in the trial"},
    Key{"last_trial.forecasts[].before_passage_s", "s", "how long before the passage it was asked"},
    Key{"last_trial.forecasts[].time_error_ms", "ms", "its passage time, less the true one"},
    Key{"last_trial.forecasts[].position_error_cm", "cm", "its hoop centre off the true one"},
    Key{"last_trial.sim_truth", "", "sim://: the world's own score of the trial", false},
    Key{"last_trial.sim_truth.outcome", "", "the true outcome"},
    Key{"last_trial.sim_truth.error_cm", "cm", "the true crossing error"},
    Key{"last_trial.sim_truth.crossed", "", "the quad truly reached the hoop's plane"},
    Key{"last_trial.sim_truth.contact", "", "the quad truly touched the hoop"},
    Key{"last_trial.sim_truth.final", "", "the hoop has landed: the truth will not change"},
    Key{"log", "", "the flight log (with logging.directory set)", false},
    Key{"log.directory", "", "logging.directory"},
    Key{"log.file", "", "the current or last flight's file (\"\" before the first)"},
    Key{"log.files", "", "files written this session"},
    Key{"log.rows_written", "", "rows handed to the kernel whole"},
    Key{"log.rows_lost", "", "rows refused by the disk or dropped by a full ring"},
    Key{"log.write_errors", "", "refused writes"},
    Key{"log.trials_written", "", "trials appended to trials.jsonl"},
    Key{"log.last_error", "", "the last write error (\"\" when none)"},
};

// A key of the table, or an object or array on the way to one (link.firmware, tasks[]).
consteval bool described(std::string_view path) {
  for (const Key& k : kKeys) {
    if (k.path == path) return true;
    if (k.path.size() > path.size() && k.path.substr(0, path.size()) == path &&
        (k.path[path.size()] == '.' || k.path[path.size()] == '[')) {
      return true;
    }
  }
  return false;
}

// The member name of the described key at `path` (its last segment), for writing or reading
// it in its parent object. Does not compile for a path the table lacks.
consteval std::string_view status_key(std::string_view path) {
  if (!described(path)) throw "not a key of the status description (io/status/status_keys.hpp)";
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? path : path.substr(dot + 1);
}

// What a DDS field's value is in its own unit per unit of the answer's: 1 where the two
// units agree (or the field has none), 1e-3 from ms to s; NaN for a pair with no conversion
// here (tests/daemon/status_keys_test.cpp holds every described field to a finite one).
constexpr double dds_scale(const Key& k) {
  if (k.unit == k.dds_unit || k.dds_unit.empty()) return 1.0;
  if (k.unit == "ms" && k.dds_unit == "s") return 1e-3;
  return std::numeric_limits<double>::quiet_NaN();
}

// The described key at `path` itself, for another description of the same fact (a flight
// log column takes its unit and meaning from here). Does not compile for a path the table lacks.
consteval Key key(std::string_view path) {
  for (const Key& k : kKeys) {
    if (k.path == path) return k;
  }
  throw "not a key of the status description (io/status/status_keys.hpp)";
}

}  // namespace hoop::status
