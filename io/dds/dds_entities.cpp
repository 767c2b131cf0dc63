// Topics, readers, writers and QoS profiles over the Cyclone C API.

#include "io/dds/dds_entities.hpp"

namespace hoop::io {

DdsQos sensor_qos(std::int32_t depth, std::optional<std::int64_t> deadline_ns) {
  DdsQos qos(dds_create_qos());
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, depth);
  if (deadline_ns) dds_qset_deadline(qos.get(), *deadline_ns);
  return qos;
}

DdsQos reliable_qos(std::int32_t depth, Durability durability) {
  DdsQos qos(dds_create_qos());
  // A writer blocks at most this long when a reader's resource limits are full; with
  // keep-last history that never happens, but the bound keeps a stuck reader from stalling
  // the telemetry thread.
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, depth);
  if (durability == Durability::kTransientLocal) {
    dds_qset_durability(qos.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
    // What a Cyclone writer keeps for late joiners is the durability-service history (default
    // keep-last 1), not the history above; make them agree, as rmw_cyclonedds does.
    dds_qset_durability_service(qos.get(), 0, DDS_HISTORY_KEEP_LAST, depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_durability(qos.get(), DDS_DURABILITY_VOLATILE);
  }
  return qos;
}

Result<DdsEntity> create_topic(const DdsParticipant& participant,
                               const dds_topic_descriptor_t& type, const std::string& name) {
  const dds_entity_t topic =
      dds_create_topic(participant.handle(), &type, name.c_str(), nullptr, nullptr);
  if (topic < 0) {
    return dds_error("dds_create_topic '" + name + "' of type " + type.m_typename, topic);
  }
  return DdsEntity(topic);
}

Result<DdsEntity> create_reader(const DdsParticipant& participant, const DdsEntity& topic,
                                const dds_qos_t& qos, const std::string& name_for_errors) {
  const dds_entity_t reader = dds_create_reader(participant.handle(), topic.get(), &qos, nullptr);
  if (reader < 0) return dds_error("dds_create_reader on '" + name_for_errors + "'", reader);
  return DdsEntity(reader);
}

Result<DdsEntity> create_writer(const DdsParticipant& participant, const DdsEntity& topic,
                                const dds_qos_t& qos, const std::string& name_for_errors) {
  const dds_entity_t writer = dds_create_writer(participant.handle(), topic.get(), &qos, nullptr);
  if (writer < 0) return dds_error("dds_create_writer on '" + name_for_errors + "'", writer);
  return DdsEntity(writer);
}

bool counted_write(const DdsEntity& writer, const void* sample, DdsWriteStats& stats) {
  const dds_return_t rc = dds_write(writer.get(), sample);
  if (rc < 0) {
    ++stats.failed;
    stats.last_error = rc;
    return false;
  }
  ++stats.written;
  return true;
}

}  // namespace hoop::io
