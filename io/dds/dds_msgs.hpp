#pragma once
// The Cyclone DDS C API and the C types idlc generates from io/dds/idl/, for C++ files built
// with the project's warnings. The generated headers are C: their allocation macros use C
// casts, so they are included here, once, with those warnings off. Include this header, never
// the generated ones directly.

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#include <dds/dds.h>

#include "builtin_interfaces.h"
#include "geometry_msgs.h"
#include "hoopd_msgs.h"
#include "hoopd_state.h"
#include "motion_capture_tracking_interfaces.h"
#include "nav_msgs.h"
#include "std_msgs.h"
#pragma GCC diagnostic pop

namespace hoop::io::dds_msg {

// Short names for the generated types (C names are module path + type, '::' as '_').
using Time = builtin_interfaces_msg_dds__Time_;
using Header = std_msgs_msg_dds__Header_;
using Point = geometry_msgs_msg_dds__Point_;
using Quaternion = geometry_msgs_msg_dds__Quaternion_;
using Pose = geometry_msgs_msg_dds__Pose_;
using PoseStamped = geometry_msgs_msg_dds__PoseStamped_;
using Path = nav_msgs_msg_dds__Path_;
using NamedPose = motion_capture_tracking_interfaces_msg_dds__NamedPose_;
using NamedPoseArray = motion_capture_tracking_interfaces_msg_dds__NamedPoseArray_;
using State = hoopd_msg_dds__State_;
using TrialResult = hoopd_msg_dds__TrialResult_;

// The topic descriptors (what dds_create_topic needs); the DDS type names they carry are
// ROS 2's, e.g. "geometry_msgs::msg::dds_::PoseStamped_".
inline const dds_topic_descriptor_t& kPoseStampedDesc = geometry_msgs_msg_dds__PoseStamped__desc;
inline const dds_topic_descriptor_t& kPathDesc = nav_msgs_msg_dds__Path__desc;
inline const dds_topic_descriptor_t& kNamedPoseArrayDesc =
    motion_capture_tracking_interfaces_msg_dds__NamedPoseArray__desc;
inline const dds_topic_descriptor_t& kStateDesc = hoopd_msg_dds__State__desc;
inline const dds_topic_descriptor_t& kTrialResultDesc = hoopd_msg_dds__TrialResult__desc;

}  // namespace hoop::io::dds_msg
