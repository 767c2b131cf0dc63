# hoop_dds: Cyclone DDS (C API) for ROS 2-compatible mocap in and telemetry out.
