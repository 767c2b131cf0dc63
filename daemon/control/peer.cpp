#include "daemon/control/peer.hpp"

#include <grp.h>
#include <pwd.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>

#include "daemon/control/protocol.hpp"

namespace hoop::control_socket {

namespace {

// getpwuid_r with a buffer that grows until the entry fits; nullopt when there is no entry.
std::optional<std::string> login_name(uid_t uid) {
  std::vector<char> buffer(1024);
  while (true) {
    passwd entry{};
    passwd* found = nullptr;
    const int err = getpwuid_r(uid, &entry, buffer.data(), buffer.size(), &found);
    if (err == ERANGE && buffer.size() < (1u << 20)) {
      buffer.resize(buffer.size() * 2);
      continue;
    }
    if (err != 0 || found == nullptr) return std::nullopt;
    return std::string(entry.pw_name);
  }
}

}  // namespace

Result<PeerCredentials> peer_credentials(int fd) {
  ucred cred{};
  socklen_t size = sizeof cred;
  if (getsockopt(fd, SOL_SOCKET, SO_PEERCRED, &cred, &size) != 0) {
    return Error{std::string("SO_PEERCRED: ") + std::strerror(errno)};
  }
  return PeerCredentials{cred.pid, cred.uid, cred.gid};
}

std::vector<gid_t> system_groups(uid_t uid, gid_t primary_gid) {
  const auto name = login_name(uid);
  if (!name) return {};
  std::vector<gid_t> groups(32);
  while (true) {
    int count = static_cast<int>(groups.size());
    if (getgrouplist(name->c_str(), primary_gid, groups.data(), &count) >= 0) {
      groups.resize(static_cast<std::size_t>(count));
      return groups;
    }
    // Too small: count now holds the size needed (glibc); grow at least twofold regardless.
    if (groups.size() >= 65536) return groups;
    groups.resize(std::max(static_cast<std::size_t>(count), groups.size() * 2));
  }
}

bool authorised(const PeerCredentials& peer, const AccessPolicy& policy) {
  if (peer.uid == 0 || peer.uid == policy.daemon_uid) return true;
  if (peer.gid == policy.group_gid) return true;
  if (!policy.groups) return false;
  const auto groups = policy.groups(peer.uid, peer.gid);
  return std::find(groups.begin(), groups.end(), policy.group_gid) != groups.end();
}

std::string refusal_message(const PeerCredentials& peer, const AccessPolicy& policy,
                            const std::string& user) {
  // usermod takes a numeric gid too, so the advice holds for a group without a name.
  const std::string group =
      policy.group_name.empty() ? std::to_string(policy.group_gid) : policy.group_name;
  return std::string(kNotAuthorisedPrefix) + "uid " + std::to_string(peer.uid) +
         " is not in group " + group + " (sudo usermod -aG " + group + " " +
         (user.empty() ? std::string("USER") : user) + ")";
}

std::string user_name(uid_t uid) {
  return login_name(uid).value_or("");
}

}  // namespace hoop::control_socket
