#include "daemon/control/socket_file.hpp"

#include <fcntl.h>
#include <grp.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <vector>

namespace hoop::control_socket {

namespace {

std::string reason() {
  return std::strerror(errno);
}

void say(const Logger& log, LogLevel level, const std::string& text) {
  if (log) log(level, text);
}

// getgrnam_r / getgrgid_r with a buffer that grows until the entry fits.
template <class Lookup>
std::optional<group> lookup_group(std::vector<char>& buffer, Lookup&& lookup) {
  while (true) {
    group entry{};
    group* found = nullptr;
    const int err = lookup(&entry, buffer.data(), buffer.size(), &found);
    if (err == ERANGE && buffer.size() < (1u << 20)) {
      buffer.resize(buffer.size() * 2);
      continue;
    }
    if (err != 0 || found == nullptr) return std::nullopt;
    return entry;
  }
}

sockaddr_un address_of(const std::string& path) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  return address;
}

// Whether a daemon answers on the socket file at `path`: true, false (stale), or an error.
Result<bool> someone_listening(const std::string& path) {
  const int probe = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (probe < 0) return Error{"cannot create a socket: " + reason()};
  const sockaddr_un address = address_of(path);
  const int rc = ::connect(probe, reinterpret_cast<const sockaddr*>(&address), sizeof address);
  const int err = errno;
  ::close(probe);
  if (rc == 0) return true;
  // EAGAIN: its backlog is full, so it is very much there.
  if (err == EAGAIN) return true;
  if (err == ECONNREFUSED) return false;
  return Error{"cannot check whether a daemon listens on " + path + ": " + std::strerror(err)};
}

Result<bool> prepare_directory(const std::filesystem::path& dir, const SocketGroup& group,
                               const Logger& log) {
  if (dir.empty()) return true;
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) return Error{dir.string() + " is not a directory; use --socket PATH"};
    return true;
  }
  if (errno != ENOENT)
    return Error{"cannot reach " + dir.string() + ": " + reason() + "; use --socket PATH"};
  if (::mkdir(dir.c_str(), 0770) != 0 && errno != EEXIST) {
    return Error{"cannot create " + dir.string() + ": " + reason() + "; use --socket PATH"};
  }
  // mkdir's mode passed through the umask; the group needs its bits whatever the umask is.
  if (::chmod(dir.c_str(), 0770) != 0) {
    return Error{"cannot set the mode of " + dir.string() + ": " + reason()};
  }
  if (group.exists && ::chown(dir.c_str(), static_cast<uid_t>(-1), group.gid) != 0) {
    say(log, LogLevel::kWarning,
        "cannot give " + dir.string() + " to group " + group.name + ": " + reason());
  }
  say(log, LogLevel::kInfo, "created " + dir.string() + " (mode 0770, group " + group.name + ")");
  return true;
}

}  // namespace

SocketGroup resolve_group(const std::string& name, const Logger& log) {
  std::vector<char> buffer(1024);
  if (!name.empty()) {
    const auto found = lookup_group(buffer, [&](group* g, char* b, std::size_t n, group** out) {
      return getgrnam_r(name.c_str(), g, b, n, out);
    });
    if (found) return SocketGroup{found->gr_gid, found->gr_name, true};
  }
  const gid_t own = ::getegid();
  const auto primary = lookup_group(buffer, [&](group* g, char* b, std::size_t n, group** out) {
    return getgrgid_r(own, g, b, n, out);
  });
  SocketGroup fallback{own, primary ? std::string(primary->gr_name) : std::to_string(own), false};
  if (!name.empty()) {
    say(log, LogLevel::kWarning,
        "group '" + name + "' does not exist; the control socket is for group " + fallback.name +
            " (gid " + std::to_string(own) + ") instead (sudo groupadd --system " + name + ")");
  }
  return fallback;
}

Result<ListeningSocket> listen_on(const std::string& path, const SocketGroup& group, int backlog,
                                  const Logger& log) {
  if (path.empty()) return Error{"the control socket path is empty"};
  if (path.size() >= sizeof(sockaddr_un::sun_path)) {
    return Error{"socket path " + path + " is " + std::to_string(path.size()) +
                 " bytes long; a Unix socket path must be shorter than " +
                 std::to_string(sizeof(sockaddr_un::sun_path)) + "; use --socket PATH"};
  }
  const auto dir = prepare_directory(std::filesystem::path(path).parent_path(), group, log);
  if (!dir) return dir.error();

  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (!S_ISSOCK(st.st_mode)) {
      return Error{path + " exists and is not a socket; remove it or use --socket PATH"};
    }
    const auto listening = someone_listening(path);
    if (!listening) return listening.error();
    if (*listening) {
      return Error{"another hoopd is already listening on " + path +
                   "; stop it first or use --socket PATH"};
    }
    if (::unlink(path.c_str()) != 0 && errno != ENOENT) {
      return Error{"cannot remove the stale socket " + path + ": " + reason()};
    }
    say(log, LogLevel::kInfo, "removed the stale socket " + path + " (no daemon answered on it)");
  } else if (errno != ENOENT) {
    return Error{"cannot reach " + path + ": " + reason() + "; use --socket PATH"};
  }

  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) return Error{"cannot create a socket: " + reason()};
  const auto fail = [&](std::string what, bool bound) -> Error {
    const std::string why = reason();
    ::close(fd);
    if (bound) ::unlink(path.c_str());
    return Error{what + ": " + why};
  };
  const sockaddr_un address = address_of(path);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    Error e = fail("cannot bind " + path, false);
    e.message += "; use --socket PATH";
    return e;
  }
  // Between bind and chmod the file has the umask's mode; the 0770 directory covers the gap.
  if (::chmod(path.c_str(), 0660) != 0) return fail("cannot set the mode of " + path, true);
  if (::chown(path.c_str(), static_cast<uid_t>(-1), group.gid) != 0) {
    say(log, LogLevel::kWarning,
        "cannot give " + path + " to group " + group.name + ": " + reason() +
            "; only this daemon's user and root can connect");
  }
  if (::listen(fd, backlog) != 0) return fail("cannot listen on " + path, true);
  if (::stat(path.c_str(), &st) != 0) return fail("cannot stat " + path, true);
  return ListeningSocket{fd, st.st_dev, st.st_ino};
}

void remove_socket_file(const std::string& path, const ListeningSocket& socket) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && st.st_dev == socket.device && st.st_ino == socket.inode) {
    ::unlink(path.c_str());
  }
}

}  // namespace hoop::control_socket
