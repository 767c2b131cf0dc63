#pragma once
// What hoopctl prints for a reply: pure functions from the reply's JSON to text, so that they
// are tested without a daemon. Every key is optional: a daemon older or newer than this
// hoopctl, or one that has not measured something yet, still gets a readable screen.

#include <string>

#include "daemon/control/protocol.hpp"
#include "io/wire/json.hpp"

namespace hoop::hoopctl {

// The one-screen status view from a status reply's data.
std::string render_status(const io::Json& data);

// The per-task timing table (a stats reply's data["tasks"], or status's).
std::string render_tasks(const io::Json& tasks);

// One line about a trial (a trial reply's data, or status's "last_trial"); null: none yet.
std::string render_trial(const io::Json& trial);

// The human answer to an accepted reply: the view for status, stats and trial, the daemon's
// message (or the state) for the others. Ends with a newline.
std::string render_answer(control_socket::Command command, const control_socket::Reply& reply);

// Short numbers for a terminal: "1234", "10.3", "0.125", "-" for a missing value.
std::string format_number(const io::Json* value);

}  // namespace hoop::hoopctl
