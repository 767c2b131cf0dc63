// hoopd/msg/State as the build writes it from the status description (io/status/state_idl.hpp):
// the text names every described field, in the description's order, with its type; the file
// idlc compiled is that text; and the C type idlc made from it has those fields.

#include "io/status/state_idl.hpp"

#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "io/dds/dds_msgs.hpp"

namespace hoop::status {
namespace {

// "        TYPE NAME;" lines of State_, in order.
std::vector<std::string> fields_of(const std::string& idl) {
  std::vector<std::string> out;
  std::istringstream in(idl);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.find("struct State_") != std::string::npos) inside = true;
    if (!inside || line.find("struct") != std::string::npos) continue;
    if (line.find("};") != std::string::npos) break;
    const auto semi = line.find(';');
    if (semi == std::string::npos || line.find("Header_") != std::string::npos) continue;
    const auto first = line.find_first_not_of(' ');
    out.push_back(line.substr(first, semi - first));
  }
  return out;
}

TEST(StateIdl, NamesEveryDescribedFieldInOrderWithItsType) {
  std::vector<std::string> expected;
  for (const Key& k : kDdsOnly)
    expected.push_back(std::string(k.dds_type) + " " + std::string(k.dds));
  for (const Key& k : kKeys) {
    if (!k.dds.empty()) expected.push_back(std::string(k.dds_type) + " " + std::string(k.dds));
  }
  ASSERT_EQ(expected.size(), 9u) << "the description's DDS fields";
  const std::string idl = state_idl();
  EXPECT_EQ(fields_of(idl), expected) << idl;
  // Units and meanings go along as comments: the age is in seconds here, ms in the JSON.
  EXPECT_NE(idl.find("double mocap_age;  // s: age of the quad's last believed pose"),
            std::string::npos)
      << idl;
  EXPECT_NE(idl.find("double battery_voltage;  // V: "), std::string::npos) << idl;
}

TEST(StateIdl, RefusesAFieldWithoutATypeOrNamedTwice) {
  const std::array untyped{Key{"x", "", "a flag", true, "x_flag"}};
  try {
    (void)state_idl(untyped, {});
    FAIL() << "a field without a type was written";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("x_flag of x has the type ''"), std::string::npos)
        << e.what();
  }
  const std::array twice{Key{"a", "", "one", true, "same", "boolean"},
                         Key{"b", "", "two", true, "same", "double"}};
  try {
    (void)state_idl(twice, {});
    FAIL() << "a field named twice was written";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("same is named twice"), std::string::npos) << e.what();
  }
  // Keys that feed no field are left out; the JSON-only keys are most of them.
  const std::array some{Key{"a", "", "one"}, Key{"b", "s", "two", true, "b_time", "double", "s"}};
  EXPECT_EQ(fields_of(state_idl({}, some)), std::vector<std::string>{"double b_time"});
}

// What idlc compiled is what the description writes, and the hand-written IDL no longer
// declares the State itself.
TEST(StateIdl, TheBuildCompiledTheDescribedState) {
  std::ifstream generated(HOOP_STATE_IDL);
  ASSERT_TRUE(generated) << HOOP_STATE_IDL;
  std::stringstream text;
  text << generated.rdbuf();
  EXPECT_EQ(text.str(), state_idl());

  std::ifstream own(std::string(HOOP_SOURCE_DIR) + "/io/dds/idl/hoopd_msgs.idl");
  ASSERT_TRUE(own);
  std::stringstream own_text;
  own_text << own.rdbuf();
  EXPECT_EQ(own_text.str().find("struct State_"), std::string::npos);

  using State = io::dds_msg::State;
  static_assert(std::is_same_v<decltype(State::daemon_time), double>);
  static_assert(std::is_same_v<decltype(State::armed), bool>);
  static_assert(std::is_same_v<decltype(State::state), char*>);
  static_assert(std::is_same_v<decltype(State::mocap_age), double>);
  static_assert(std::is_same_v<decltype(State::battery_voltage), double>);
  EXPECT_STREQ(io::dds_msg::kStateDesc.m_typename, "hoopd::msg::dds_::State_");
}

}  // namespace
}  // namespace hoop::status
