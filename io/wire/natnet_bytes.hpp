#pragma once
// Little-endian reading and writing for the NatNet codecs (internal to io/wire/natnet_*).
// The reader never reads past its span: every read checks the bytes left first and, when they
// are not there, records a NatnetError naming the field and its offset in the datagram. The
// writer counts what it would write past the end instead of writing it, so that an encoder
// can say how many bytes it needed.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>
#include <type_traits>

#include "io/wire/natnet_error.hpp"

namespace hoop::io::wire::natnet_detail {

template <class T>
concept Scalar = std::is_integral_v<T> || std::is_same_v<T, float> || std::is_same_v<T, double>;

template <class T>
using Bits = std::conditional_t<
    sizeof(T) == 1, std::uint8_t,
    std::conditional_t<sizeof(T) == 2, std::uint16_t,
                       std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;

class Reader {
 public:
  // `base`: the offset of bytes[0] in the datagram, so that errors name datagram offsets.
  Reader(std::span<const std::uint8_t> bytes, std::size_t base, const char* context)
      : bytes_(bytes), base_(base), context_(context) {}

  std::size_t offset() const { return base_ + pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  const NatnetError& error() const { return error_; }

  template <Scalar T>
  bool read(const char* field, T& out) {
    if (remaining() < sizeof(T)) return truncated(field, sizeof(T));
    Bits<T> bits = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      bits = static_cast<Bits<T>>(bits | (static_cast<Bits<T>>(bytes_[pos_ + i]) << (8 * i)));
    }
    out = std::bit_cast<T>(bits);
    pos_ += sizeof(T);
    return true;
  }

  bool skip(const char* field, std::size_t n) {
    if (remaining() < n) return truncated(field, n);
    pos_ += n;
    return true;
  }

  // An i32 count of items of at least `min_item_bytes` each: never negative, and the items
  // must fit in what is left (which bounds every loop over them by the datagram's size).
  bool count(const char* field, std::size_t min_item_bytes, std::int32_t& n) {
    const std::size_t at = offset();
    if (!read(field, n)) return false;
    if (n < 0) return fail(NatnetProblem::kNegative, field, at, n, 0, 0);
    if (static_cast<std::uint64_t>(n) * min_item_bytes > remaining()) {
      return fail(NatnetProblem::kCountPastEnd, field, at, n,
                  static_cast<std::int64_t>(min_item_bytes), remaining_signed());
    }
    return true;
  }

  // An i32 byte size of what follows (NatNet 4.1+): never negative, never past the end.
  bool size(const char* field, std::int32_t& n) {
    const std::size_t at = offset();
    if (!read(field, n)) return false;
    if (n < 0) return fail(NatnetProblem::kNegative, field, at, n, 0, 0);
    if (static_cast<std::size_t>(n) > remaining()) {
      return fail(NatnetProblem::kSizePastEnd, field, at, n, 0, remaining_signed());
    }
    return true;
  }

  // A NUL-terminated string of at most `max_length` bytes (the NUL not counted).
  bool string(const char* field, std::string_view& out, std::size_t max_length = 65535) {
    const auto* begin = bytes_.data() + pos_;
    const auto* nul = static_cast<const std::uint8_t*>(std::memchr(begin, 0, remaining()));
    if (nul == nullptr) {
      return fail(NatnetProblem::kUnterminated, field, offset(), 0, 0, remaining_signed());
    }
    const auto length = static_cast<std::size_t>(nul - begin);
    if (length > max_length) {
      return fail(NatnetProblem::kNameTooLong, field, offset(), static_cast<std::int64_t>(length),
                  static_cast<std::int64_t>(max_length), 0);
    }
    out = std::string_view(reinterpret_cast<const char*>(begin), length);
    pos_ += length + 1;
    return true;
  }

  // The next `n` bytes as a reader of their own (a sized section), and skips them here.
  Reader take(std::size_t n) {
    Reader sub(bytes_.subspan(pos_, n), offset(), context_);
    pos_ += n;
    return sub;
  }

  bool fail(NatnetProblem problem, const char* field, std::size_t at, std::int64_t value,
            std::int64_t needed, std::int64_t available) {
    error_ = NatnetError{context_, field, problem, at, value, needed, available};
    return false;
  }

  std::int64_t remaining_signed() const { return static_cast<std::int64_t>(remaining()); }

 private:
  bool truncated(const char* field, std::size_t n) {
    return fail(NatnetProblem::kTruncated, field, offset(), 0, static_cast<std::int64_t>(n),
                remaining_signed());
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t base_;
  std::size_t pos_ = 0;
  const char* context_;
  NatnetError error_;
};

class Writer {
 public:
  explicit Writer(std::span<std::uint8_t> out) : out_(out) {}

  std::size_t position() const { return pos_; }
  bool overflowed() const { return pos_ > out_.size(); }

  template <Scalar T>
  void put(T value) {
    const auto bits = std::bit_cast<Bits<T>>(value);
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      byte(static_cast<std::uint8_t>(bits >> (8 * i)));
    }
  }

  void zeros(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) byte(0);
  }

  void string(std::string_view s) {
    for (const char c : s) byte(static_cast<std::uint8_t>(c));
    byte(0);
  }

  // Overwrites an i32 written earlier (a section's byte size, once its content is known).
  void patch_i32(std::size_t at, std::int32_t value) {
    const auto bits = static_cast<std::uint32_t>(value);
    for (std::size_t i = 0; i < 4; ++i) {
      if (at + i < out_.size()) out_[at + i] = static_cast<std::uint8_t>(bits >> (8 * i));
    }
  }

 private:
  void byte(std::uint8_t b) {
    if (pos_ < out_.size()) out_[pos_] = b;
    ++pos_;
  }

  std::span<std::uint8_t> out_;
  std::size_t pos_ = 0;
};

}  // namespace hoop::io::wire::natnet_detail
