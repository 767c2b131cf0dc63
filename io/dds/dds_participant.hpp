#pragma once
// Ownership of Cyclone DDS entities (C API handles) and the domain participant they hang off.
// Deleting a participant deletes everything created under it, so the participant outlives the
// readers, writers and topics made from it (declare it first among a class's members).
// This header keeps the C API out of its includers: handles are plain int32 here.

#include <cstdint>
#include <string_view>
#include <utility>

#include "core/util/result.hpp"

namespace hoop::io {

// dds_entity_t (checked against Cyclone's in the .cpp). Valid handles are > 0; a negative
// value is a dds_return_t error code.
using DdsHandle = std::int32_t;

// One owned entity, deleted with dds_delete when this goes. Move-only.
class DdsEntity {
 public:
  DdsEntity() = default;
  explicit DdsEntity(DdsHandle handle) : handle_(handle) {}
  ~DdsEntity() { reset(); }
  DdsEntity(DdsEntity&& other) noexcept : handle_(other.release()) {}
  DdsEntity& operator=(DdsEntity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = other.release();
    }
    return *this;
  }
  DdsEntity(const DdsEntity&) = delete;
  DdsEntity& operator=(const DdsEntity&) = delete;

  DdsHandle get() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }
  DdsHandle release() {
    const DdsHandle h = handle_;
    handle_ = 0;
    return h;
  }
  void reset();

 private:
  DdsHandle handle_ = 0;
};

// "dds_create_topic 'rt/poses': Bad Parameter": what failed, and dds_strretcode's text.
Error dds_error(std::string_view what, std::int32_t return_code);

// The lowest and highest DDS domain ids (the RTPS port mapping's range, as ROS 2 documents).
inline constexpr int kMinDdsDomain = 0;
inline constexpr int kMaxDdsDomain = 232;

class DdsParticipant {
 public:
  // A participant on `domain` (0..232), configured as CYCLONEDDS_URI says (or Cyclone's
  // defaults: multicast discovery on the default interface).
  static Result<DdsParticipant> create(int domain);

  DdsHandle handle() const { return entity_.get(); }
  int domain() const { return domain_; }

 private:
  DdsParticipant(DdsEntity entity, int domain) : entity_(std::move(entity)), domain_(domain) {}
  DdsEntity entity_;
  int domain_ = 0;
};

}  // namespace hoop::io
