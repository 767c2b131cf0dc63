#pragma once
// Who is on the other end of a control connection, and whether they may command the vehicle.
//
// The socket file's mode (0660, group hoop) is the first gate; this is the second, checked on
// every connection from the kernel's own record of the peer (SO_PEERCRED), so that a socket
// left too open by accident (a chmod, a bind mount) still commands nothing for strangers.
// Allowed: root, the daemon's own user, and members of the socket's group (primary or
// supplementary, as the user database says).

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

#include "core/util/result.hpp"

namespace hoop::control_socket {

struct PeerCredentials {
  pid_t pid = 0;
  uid_t uid = 0;
  gid_t gid = 0;
};

// The kernel's credentials of the process that connected `fd` (a connected Unix socket).
Result<PeerCredentials> peer_credentials(int fd);

// The groups a user belongs to, given the user's uid and primary gid. Injectable so that the
// decision below is testable; system_groups() is the real one.
using GroupLookup = std::function<std::vector<gid_t>(uid_t uid, gid_t primary_gid)>;

// The user database's view (getpwuid_r + getgrouplist); empty when the uid has no entry.
// May consult NSS (LDAP, sssd), so it is called once per connection, not per command.
std::vector<gid_t> system_groups(uid_t uid, gid_t primary_gid);

struct AccessPolicy {
  uid_t daemon_uid = 0;
  gid_t group_gid = 0;
  std::string group_name;  // for the refusal message
  GroupLookup groups;      // empty: only root, the daemon's uid and the primary gid count
};

bool authorised(const PeerCredentials& peer, const AccessPolicy& policy);

// "not authorised: uid 1000 is not in group hoop (sudo usermod -aG hoop alice)"; `user_name`
// is the peer's login name, or empty when it has none (then "USER").
std::string refusal_message(const PeerCredentials& peer, const AccessPolicy& policy,
                            const std::string& user_name);

// The login name of `uid`, or empty when the user database has none.
std::string user_name(uid_t uid);

}  // namespace hoop::control_socket
