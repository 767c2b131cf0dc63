#pragma once
// Splits a byte stream into bounded lines. A line that outgrows the bound is reported once, at
// the moment it does (so its sender hears at once), and then skipped up to its newline: memory
// per client stays bounded however long a line is, and the stream resynchronises on the next
// line.

#include <cstddef>
#include <string>
#include <string_view>

namespace hoop::control_socket {

class LineFramer {
 public:
  explicit LineFramer(std::size_t max_line) : max_line_(max_line) {}

  // Calls on_line(std::string_view) for every complete line (without its "\n" and a "\r"
  // before it) and on_overlong() once for every line longer than max_line bytes. Either may
  // return false to stop there. Returns how many bytes were taken: all of them, or up to the
  // end of what the stopping callback was called for; the caller keeps the rest for later.
  template <class OnLine, class OnOverlong>
  std::size_t feed(std::string_view bytes, OnLine&& on_line, OnOverlong&& on_overlong) {
    const std::size_t size = bytes.size();
    const auto taken = [&] { return size - bytes.size(); };
    while (!bytes.empty()) {
      const std::size_t newline = bytes.find('\n');
      const std::size_t through = newline == std::string_view::npos ? bytes.size() : newline + 1;
      const std::string_view chunk = bytes.substr(0, newline);
      bool go_on = true;
      if (discarding_) {
        discarding_ = newline == std::string_view::npos;
      } else if (pending_.size() + chunk.size() > max_line_) {
        pending_.clear();
        discarding_ = newline == std::string_view::npos;
        go_on = on_overlong();
      } else if (newline == std::string_view::npos) {
        pending_.append(chunk);
      } else {
        std::string_view line = chunk;
        if (!pending_.empty()) {
          pending_.append(chunk);
          line = pending_;
        }
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        go_on = on_line(line);
        pending_.clear();
      }
      bytes.remove_prefix(through);
      if (!go_on) break;
    }
    return taken();
  }

  // True when part of a line has arrived without its newline.
  bool mid_line() const { return !pending_.empty() || discarding_; }

 private:
  std::size_t max_line_;
  std::string pending_;
  bool discarding_ = false;
};

}  // namespace hoop::control_socket
