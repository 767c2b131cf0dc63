#include "io/status/state_idl.hpp"

#include <set>
#include <stdexcept>

namespace hoop::status {

namespace {

void field(std::string& out, std::set<std::string_view>& names, const Key& k) {
  if (k.dds_type != "boolean" && k.dds_type != "double" && k.dds_type != "string") {
    throw std::logic_error("the DDS State field " + std::string(k.dds) + " of " +
                           std::string(k.path) + " has the type '" + std::string(k.dds_type) +
                           "'; expected boolean, double or string");
  }
  if (!names.insert(k.dds).second) {
    throw std::logic_error("the DDS State field " + std::string(k.dds) + " is named twice");
  }
  out += "        " + std::string(k.dds_type) + " " + std::string(k.dds) + ";  // ";
  if (!k.dds_unit.empty()) out += std::string(k.dds_unit) + ": ";
  out += std::string(k.meaning) + "\n";
}

}  // namespace

std::string state_idl() {
  return state_idl(kDdsOnly, kKeys);
}

std::string state_idl(std::span<const Key> first, std::span<const Key> then) {
  std::string out =
      "// hoopd/msg/State, written by the build from io/status/status_keys.hpp (the status\n"
      "// description): do not edit. Its topic and QoS are in io/dds/idl/hoopd_msgs.idl. A\n"
      "// double the status reports as null is NaN here.\n"
      "#ifndef HOOP_DDS_HOOPD_STATE_IDL\n"
      "#define HOOP_DDS_HOOPD_STATE_IDL\n"
      "\n"
      "#include \"std_msgs.idl\"\n"
      "\n"
      "module hoopd {\n"
      "  module msg {\n"
      "    module dds_ {\n"
      "      // The daemon at one instant: published when it changes and at a low rate.\n"
      "      @final\n"
      "      struct State_ {\n"
      "        std_msgs::msg::dds_::Header_ header;\n";
  std::set<std::string_view> names;
  for (const Key& k : first) field(out, names, k);
  for (const Key& k : then) {
    if (!k.dds.empty()) field(out, names, k);
  }
  out +=
      "      };\n"
      "    };\n"
      "  };\n"
      "};\n"
      "\n"
      "#endif\n";
  return out;
}

}  // namespace hoop::status
