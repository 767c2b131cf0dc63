#pragma once
// The text of a command's answer (CommandAck::reason). Most reasons are static text, but some
// are made when the command is answered (the firmware check names the release found), and an
// answer crosses threads in a ring of plain words: so the answer carries its own copy, of
// fixed size, truncated past kMax characters. No allocation.

#include <algorithm>
#include <array>
#include <cstdint>
#include <ostream>
#include <string_view>

namespace hoop::daemon {

class AckReason {
 public:
  static constexpr std::size_t kMax = 127;

  AckReason() = default;
  AckReason(std::string_view text) { assign(text); }  // NOLINT: implicit, as the static texts
  AckReason(const char* text) : AckReason(std::string_view(text)) {}  // NOLINT

  void assign(std::string_view text) {
    size_ = static_cast<std::uint8_t>(std::min(text.size(), kMax));
    std::copy_n(text.begin(), size_, chars_.begin());
  }
  std::string_view view() const { return {chars_.data(), size_}; }
  operator std::string_view() const { return view(); }  // NOLINT
  bool empty() const { return size_ == 0; }

  friend bool operator==(const AckReason& a, std::string_view b) { return a.view() == b; }
  friend std::ostream& operator<<(std::ostream& os, const AckReason& r) { return os << r.view(); }

 private:
  std::array<char, kMax> chars_{};
  std::uint8_t size_ = 0;
};

}  // namespace hoop::daemon
