#pragma once
// hoopd/msg/State's IDL, written from the status description (io/status/status_keys.hpp): the
// build runs io/status/generate_state_idl.cpp, which writes this text to hoopd_state.idl for
// idlc (io/dds/CMakeLists.txt), so the DDS message and the control socket's status cannot
// drift apart. Hand-written text generation: no package turns a C++ table into IDL.

#include <span>
#include <string>

#include "io/status/status_keys.hpp"

namespace hoop::status {

// The whole IDL file: header guard, the std_msgs include, and hoopd::msg::dds_::State_ with a
// std_msgs Header and then each described DDS field, kDdsOnly's first and then kKeys', each
// with its unit and meaning as a comment. Throws std::logic_error for a described field whose
// type is not boolean, double or string, or a field named twice.
std::string state_idl();
// The same from any two tables: `first`'s fields, then those of `then`'s keys that name one.
std::string state_idl(std::span<const Key> first, std::span<const Key> then);

}  // namespace hoop::status
