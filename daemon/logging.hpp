#pragma once
// hoopd's log: spdlog to stderr. Under systemd (JOURNAL_STREAM set) each line starts with the
// syslog priority in angle brackets ("<4>" for a warning), which journald reads as the
// line's level; elsewhere a timestamp and the level name.

#include "config/schema.hpp"

namespace hoop::daemon {

void set_up_logging(config::LogLevel level);

}  // namespace hoop::daemon
