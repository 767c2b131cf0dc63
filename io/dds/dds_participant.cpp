// Entity ownership and the participant: the only place that deletes Cyclone entities.

#include "io/dds/dds_participant.hpp"

#include <string>
#include <type_traits>

#include "io/dds/dds_msgs.hpp"

namespace hoop::io {

static_assert(std::is_same_v<DdsHandle, dds_entity_t>, "DdsHandle must be Cyclone's dds_entity_t");
static_assert(std::is_same_v<std::int32_t, dds_return_t>, "dds_return_t must be int32");

void DdsEntity::reset() {
  // Deleting a child of an already deleted participant fails harmlessly (already deleted).
  if (handle_ > 0) dds_delete(handle_);
  handle_ = 0;
}

Error dds_error(std::string_view what, std::int32_t return_code) {
  return Error{std::string(what) + ": " + dds_strretcode(return_code)};
}

Result<DdsParticipant> DdsParticipant::create(int domain) {
  if (domain < kMinDdsDomain || domain > kMaxDdsDomain) {
    return Error{"DDS domain must be " + std::to_string(kMinDdsDomain) + ".." +
                 std::to_string(kMaxDdsDomain) + ", found " + std::to_string(domain)};
  }
  const dds_entity_t handle =
      dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  if (handle < 0) {
    return dds_error(
        "dds_create_participant on domain " + std::to_string(domain) + " (check CYCLONEDDS_URI)",
        handle);
  }
  return DdsParticipant(DdsEntity(handle), domain);
}

}  // namespace hoop::io
