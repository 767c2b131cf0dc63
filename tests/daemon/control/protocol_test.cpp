#include "daemon/control/protocol.hpp"

#include <gtest/gtest.h>

#include <random>

namespace hoop::control_socket {
namespace {

RequestError request_error(std::string_view line) {
  auto r = parse_request(line);
  EXPECT_FALSE(r.ok()) << line;
  return r.ok() ? RequestError{} : r.error();
}

TEST(Protocol, EveryCommandRoundTrips) {
  for (const Command c : kCommands) {
    EXPECT_EQ(parse_command(to_string(c)), c);
    for (const auto id : {std::optional<std::uint64_t>{}, std::optional<std::uint64_t>{7}}) {
      const auto parsed = parse_request(encode_request({id, c}));
      ASSERT_TRUE(parsed.ok()) << encode_request({id, c});
      EXPECT_EQ(parsed->command, c);
      EXPECT_EQ(parsed->id, id);
    }
  }
  EXPECT_EQ(parse_command("fly"), std::nullopt);
  EXPECT_EQ(parse_command("ARM"), std::nullopt);
  EXPECT_EQ(encode_request({7, Command::kArm}), R"({"v":1,"id":7,"cmd":"arm"})");
  EXPECT_EQ(encode_request({std::nullopt, Command::kStatus}), R"({"v":1,"cmd":"status"})");
  EXPECT_EQ(command_list(), "status, arm, disarm, takeoff, trigger, land, kill, stats, trial");
}

TEST(Protocol, AcceptsWhitespaceMemberOrderAndUnknownMembers) {
  const auto r = parse_request(" {\"cmd\" : \"kill\", \"future\": [1], \"v\":1.0, \"id\":0}\r");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->command, Command::kKill);
  EXPECT_EQ(r->id, 0u);
  EXPECT_EQ(parse_request(R"({"v":1,"id":null,"cmd":"arm"})")->id, std::nullopt);
  EXPECT_EQ(parse_request(R"({"v":1,"id":9007199254740991,"cmd":"arm"})")->id, kMaxId);
}

TEST(Protocol, ATriggerMayBeADryRun) {
  const auto dry = parse_request(R"({"v":1,"cmd":"trigger","dry":true})");
  ASSERT_TRUE(dry.ok()) << dry.error().message;
  EXPECT_TRUE(dry->dry);
  EXPECT_FALSE(parse_request(R"({"v":1,"cmd":"trigger","dry":false})")->dry);
  EXPECT_FALSE(parse_request(R"({"v":1,"cmd":"trigger"})")->dry);
  EXPECT_EQ(parse_request(R"({"v":1,"id":2,"cmd":"arm","dry":true})").error().message,
            "\"dry\" goes with trigger only, not arm");
  EXPECT_EQ(parse_request(R"({"v":1,"cmd":"trigger","dry":"yes"})").error().message,
            "\"dry\" must be true or false, found \"yes\"");
  EXPECT_EQ(encode_request({3, Command::kTrigger, true}),
            R"({"v":1,"id":3,"cmd":"trigger","dry":true})");
  EXPECT_EQ(parse_request(encode_request({3, Command::kTrigger, true}))->dry, true);
}

TEST(Protocol, EveryRequestErrorSaysWhat) {
  struct Case {
    const char* line;
    std::optional<std::uint64_t> id;
    const char* message;
  };
  const std::string commands = "commands: " + command_list();
  const Case cases[] = {
      {"{\"v\":1,", std::nullopt,
       "malformed JSON at byte 7: syntax error while parsing object key - unexpected end of "
       "input; expected string literal"},
      {"arm", std::nullopt,
       "malformed JSON at byte 0: syntax error while parsing value - invalid literal"},
      {"", std::nullopt,
       "malformed JSON at byte 0: syntax error while parsing value - unexpected "
       "end of input; expected '[', '{', or a literal"},
      {"[1]", std::nullopt,
       "a request must be a JSON object like {\"v\":1,\"cmd\":\"status\"}, found an array"},
      {R"({"v":1,"id":-1,"cmd":"arm"})", std::nullopt,
       "\"id\" must be a non-negative integer below 2^53, found -1"},
      {R"({"v":1,"id":1.5,"cmd":"arm"})", std::nullopt,
       "\"id\" must be a non-negative integer below 2^53, found 1.5"},
      {R"({"v":1,"id":"7","cmd":"arm"})", std::nullopt,
       "\"id\" must be a non-negative integer below 2^53, found \"7\""},
      {R"({"v":1,"id":9007199254740994,"cmd":"arm"})", std::nullopt,
       "\"id\" must be a non-negative integer below 2^53, found 9007199254740994"},
      // Issue 13: 2^53 + 1 reads as 2^53 in a double and came back altered; now refused.
      {R"({"v":1,"id":9007199254740993,"cmd":"arm"})", std::nullopt,
       "\"id\" must be a non-negative integer below 2^53, found 9007199254740993"},
      // Issue 13: an unknown command's name forged log lines; it is escaped.
      {"{\"v\":1,\"id\":6,\"cmd\":\"x\\nstate Hovering\\u0000\"}", 6,
       "unknown command 'x\\nstate Hovering\\x00'; commands: status, arm, disarm, takeoff, "
       "trigger, land, kill, stats, trial"},
      {R"({"id":3,"cmd":"arm"})", 3, "missing \"v\": this daemon speaks protocol version 1"},
      {R"({"v":2,"id":7,"cmd":"arm"})", 7, "unsupported protocol version 2; this daemon speaks 1"},
      {R"({"v":"1","cmd":"arm"})", std::nullopt,
       "unsupported protocol version \"1\"; this daemon speaks 1"},
      {R"({"v":1,"id":4})", 4,
       "missing \"cmd\"; commands: status, arm, disarm, takeoff, "
       "trigger, land, kill, stats, trial"},
      {R"({"v":1,"cmd":7})", std::nullopt,
       "\"cmd\" must be a string, found 7; commands: status, arm, disarm, takeoff, trigger, "
       "land, kill, stats, trial"},
      {R"({"v":1,"id":5,"cmd":"fly"})", 5,
       "unknown command 'fly'; commands: status, arm, disarm, takeoff, trigger, land, kill, "
       "stats, trial"},
  };
  for (const auto& c : cases) {
    const RequestError e = request_error(c.line);
    EXPECT_EQ(e.message, c.message) << c.line;
    EXPECT_EQ(e.id, c.id) << c.line;
  }
}

TEST(Protocol, HostileValuesAreShortenedInMessages) {
  const std::string name(500, 'x');
  const RequestError e = request_error(R"({"v":1,"cmd":")" + name + "\"}");
  EXPECT_EQ(e.message,
            "unknown command '" + std::string(37, 'x') + "...'; commands: " + command_list());
  const RequestError v = request_error(R"({"v":")" + name + R"(","cmd":"arm"})");
  EXPECT_LT(v.message.size(), 120u);
}

TEST(Protocol, EncodesRepliesAsDocumented) {
  Reply armed;
  armed.ok = true;
  armed.state = "Armed";
  armed.message = "armed";
  EXPECT_EQ(encode_reply(armed, 7),
            R"({"v":1,"id":7,"ok":true,"state":"Armed","message":"armed"})");
  const Reply refused =
      error_reply("trigger is refused in TakingOff: it is accepted only in Hovering");
  EXPECT_EQ(encode_reply(refused, 7),
            R"({"v":1,"id":7,"ok":false,"error":"trigger is refused in TakingOff: it is )"
            R"(accepted only in Hovering"})");
  EXPECT_EQ(encode_reply(error_reply(""), std::nullopt),
            R"({"v":1,"id":null,"ok":false,"error":"refused"})");
  Reply status;
  status.ok = true;
  status.state = "Hovering";
  status.data = io::Json::object();
  status.data["uptime_s"] = 12.5;
  EXPECT_EQ(encode_reply(status, std::nullopt),
            R"({"v":1,"id":null,"ok":true,"state":"Hovering","data":{"uptime_s":12.5}})");
}

TEST(Protocol, RepliesRoundTrip) {
  Reply reply;
  reply.ok = true;
  reply.state = "Hovering";
  reply.message = "line\nbreak \"quoted\"";
  reply.data = io::Json::object();
  reply.data["tasks"] = io::Json::array();
  for (const auto id : {std::optional<std::uint64_t>{}, std::optional<std::uint64_t>{42}}) {
    const std::string line = encode_reply(reply, id);
    EXPECT_EQ(line.find('\n'), std::string::npos);
    const auto back = parse_reply(line);
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(back->id, id);
    EXPECT_TRUE(back->reply.ok);
    EXPECT_EQ(back->reply.state, reply.state);
    EXPECT_EQ(back->reply.message, reply.message);
    EXPECT_EQ(back->reply.data, reply.data);
  }
  const auto refused = parse_reply(encode_reply(error_reply("no"), 3));
  ASSERT_TRUE(refused.ok());
  EXPECT_FALSE(refused->reply.ok);
  EXPECT_EQ(refused->reply.error, "no");
  EXPECT_TRUE(refused->reply.data.is_null());
}

TEST(Protocol, RejectsMalformedReplies) {
  const std::pair<const char*, const char*> cases[] = {
      {"{",
       "malformed reply: at byte 1: syntax error while parsing object key - "
       "unexpected end of input; expected string literal"},
      {"[]", "malformed reply: not a JSON object"},
      {R"({"ok":true})", "unsupported protocol version (none) in the reply; this hoopctl speaks 1"},
      {R"({"v":2,"ok":true})",
       "unsupported protocol version 2 in the reply; this hoopctl speaks 1"},
      {R"({"v":1,"id":-3,"ok":true})", "malformed reply: bad \"id\" -3"},
      {R"({"v":1,"ok":"yes"})", "malformed reply: \"ok\" must be true or false"},
      {R"({"v":1,"ok":true,"state":3})", "malformed reply: \"state\" must be a string"},
      {R"({"v":1,"ok":false})", "malformed reply: a refusal without an \"error\""},
      {R"({"v":1,"ok":true,"data":[1]})", "malformed reply: \"data\" must be an object"},
  };
  for (const auto& [line, message] : cases) {
    const auto r = parse_reply(line);
    ASSERT_FALSE(r.ok()) << line;
    EXPECT_EQ(r.error(), message) << line;
  }
}

TEST(Protocol, MangledRequestsNeverThrow) {
  const std::string seed = R"({"v":1,"id":12,"cmd":"trigger"})";
  std::mt19937 rng(5);
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string line = seed;
    for (int k = 0, edits = 1 + static_cast<int>(rng() % 3); k < edits; ++k) {
      line[rng() % line.size()] = static_cast<char>(rng() % 256);
    }
    const auto r = parse_request(line);
    if (r.ok()) {
      ++accepted;
      EXPECT_EQ(parse_request(encode_request(*r))->command, r->command);
    } else {
      EXPECT_FALSE(r.error().message.empty());
      EXPECT_TRUE(parse_reply(encode_reply(error_reply(r.error().message), r.error().id)).ok());
    }
  }
  EXPECT_GT(accepted, 0);
}

}  // namespace
}  // namespace hoop::control_socket
