#pragma once
// Topics, readers and writers over the C API with errors as Result, and the QoS profiles hoopd
// uses (io/dds/README.md says which topic gets which):
//   sensor:   best-effort, keep-last N, optionally an offered/requested deadline
//   reliable: reliable, keep-last N, volatile or transient-local
// For hoop_dds's own files and its tests; includes the C API (io/dds/dds_msgs.hpp).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/util/result.hpp"
#include "io/dds/dds_msgs.hpp"
#include "io/dds/dds_participant.hpp"

namespace hoop::io {

struct DdsQosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using DdsQos = std::unique_ptr<dds_qos_t, DdsQosDeleter>;

enum class Durability { kVolatile, kTransientLocal };

// Best-effort, keep-last `depth`; with a deadline (ns) when given. A writer offers it (it
// promises a sample at least that often); a reader requests it, and matches only writers that
// offer the same or shorter.
DdsQos sensor_qos(std::int32_t depth, std::optional<std::int64_t> deadline_ns = std::nullopt);
// Reliable, keep-last `depth`. Transient-local: the writer keeps its last `depth` samples for
// readers that join later (and that ask for transient-local themselves).
DdsQos reliable_qos(std::int32_t depth, Durability durability = Durability::kVolatile);

Result<DdsEntity> create_topic(const DdsParticipant& participant,
                               const dds_topic_descriptor_t& type, const std::string& name);
Result<DdsEntity> create_reader(const DdsParticipant& participant, const DdsEntity& topic,
                                const dds_qos_t& qos, const std::string& name_for_errors);
Result<DdsEntity> create_writer(const DdsParticipant& participant, const DdsEntity& topic,
                                const dds_qos_t& qos, const std::string& name_for_errors);

// What a publisher's writes came to.
struct DdsWriteStats {
  std::uint64_t written = 0;
  std::uint64_t failed = 0;     // dds_write errors
  std::int32_t last_error = 0;  // dds_return_t of the last one
};
// dds_write, counted in `stats`; false when it failed.
bool counted_write(const DdsEntity& writer, const void* sample, DdsWriteStats& stats);

}  // namespace hoop::io
