#pragma once
// The control socket's file: its directory, its group, and its life on the filesystem. Kept
// apart from the server loop because every step here is about sharing a path with other
// processes (an old daemon's leftover, a daemon still running, the operators' group).

#include <sys/types.h>

#include <string>

#include "core/util/result.hpp"
#include "daemon/control/log.hpp"

namespace hoop::control_socket {

struct SocketGroup {
  gid_t gid = 0;
  std::string name;     // as the user database spells it, or the gid's digits
  bool exists = false;  // false: the group asked for is missing and this is our primary group
};

// The group `name`, or (with one warning) the process's own primary group when there is none.
SocketGroup resolve_group(const std::string& name, const Logger& log);

struct ListeningSocket {
  int fd = -1;  // non-blocking, close-on-exec, listening
  dev_t device = 0;
  ino_t inode = 0;  // of the socket file, so that we only ever unlink our own
};

// Creates the directory when missing (0770, given to the group), refuses when another daemon
// answers on `path`, removes a stale socket file, binds, and sets the file to 0660 and the
// group. Errors name the path and the system's reason.
Result<ListeningSocket> listen_on(const std::string& path, const SocketGroup& group, int backlog,
                                  const Logger& log);

// Unlinks `path` if it is still the socket `socket` bound (a successor may have replaced it).
void remove_socket_file(const std::string& path, const ListeningSocket& socket);

}  // namespace hoop::control_socket
