#include "daemon/control/protocol.hpp"

#include <cmath>

namespace hoop::control_socket {

namespace {

constexpr std::array<std::string_view, kCommands.size()> kNames{
    "status", "arm", "disarm", "takeoff", "trigger", "land", "kill", "stats", "trial"};

// A value as it appears in a message: its JSON text, cut short so that a hostile line cannot
// make the reply (or the log) long.
std::string quote_value(const io::Json& value) {
  std::string text = io::dump_json(value);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

// "an array", "a number", "null": the type as a message names it.
std::string with_article(const io::Json& value) {
  if (value.is_null()) return "null";
  if (value.is_array()) return "an array";
  if (value.is_object()) return "an object";
  if (value.is_boolean()) return "a bool";
  return std::string("a ") + value.type_name();
}

// An integer in [0, 2^53 - 1]: every such integer survives a trip through a double, so a
// client that keeps its numbers as doubles gets its id back intact.
std::optional<std::uint64_t> as_id(const io::Json& value) {
  if (!value.is_number()) return std::nullopt;
  const auto x = value.get<double>();
  if (!(x >= 0) || x > static_cast<double>(kMaxId) || std::floor(x) != x) return std::nullopt;
  return static_cast<std::uint64_t>(x);
}

}  // namespace

std::string_view to_string(Command command) {
  return kNames[static_cast<std::size_t>(command)];
}

std::optional<Command> parse_command(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return kCommands[i];
  }
  return std::nullopt;
}

std::string command_list() {
  std::string list;
  for (const auto name : kNames) {
    if (!list.empty()) list += ", ";
    list += name;
  }
  return list;
}

Result<Request, RequestError> parse_request(std::string_view line) {
  const auto json = io::parse_json(line);
  if (!json) {
    return RequestError{std::nullopt, "malformed JSON " + json.error().to_string()};
  }
  if (!json->is_object()) {
    return RequestError{std::nullopt, std::string("a request must be a JSON object like "
                                                  "{\"v\":1,\"cmd\":\"status\"}, found ") +
                                          with_article(*json)};
  }
  Request request;
  if (const io::Json* id = io::find_member(*json, "id"); id && !id->is_null()) {
    request.id = as_id(*id);
    if (!request.id) {
      return RequestError{std::nullopt, "\"id\" must be a non-negative integer below 2^53, found " +
                                            quote_value(*id)};
    }
  }
  const io::Json* v = io::find_member(*json, "v");
  if (!v) {
    return RequestError{request.id, "missing \"v\": this daemon speaks protocol version " +
                                        std::to_string(kProtocolVersion)};
  }
  if (!v->is_number() || v->get<double>() != kProtocolVersion) {
    return RequestError{request.id, "unsupported protocol version " + quote_value(*v) +
                                        "; this daemon speaks " + std::to_string(kProtocolVersion)};
  }
  const io::Json* cmd = io::find_member(*json, "cmd");
  if (!cmd) return RequestError{request.id, "missing \"cmd\"; commands: " + command_list()};
  if (!cmd->is_string()) {
    return RequestError{request.id, "\"cmd\" must be a string, found " + quote_value(*cmd) +
                                        "; commands: " + command_list()};
  }
  const auto command = parse_command(cmd->get_ref<const std::string&>());
  if (!command) {
    return RequestError{request.id, "unknown command '" +
                                        io::printable(cmd->get_ref<const std::string&>()) +
                                        "'; commands: " + command_list()};
  }
  request.command = *command;
  if (const io::Json* dry = io::find_member(*json, "dry"); dry && !dry->is_null()) {
    if (!dry->is_boolean()) {
      return RequestError{request.id, "\"dry\" must be true or false, found " + quote_value(*dry)};
    }
    if (dry->get<bool>() && request.command != Command::kTrigger) {
      return RequestError{request.id, "\"dry\" goes with trigger only, not " +
                                          std::string(to_string(request.command))};
    }
    request.dry = dry->get<bool>();
  }
  return request;
}

std::string encode_request(const Request& request) {
  io::Json line = io::Json::object();
  line["v"] = kProtocolVersion;
  if (request.id) line["id"] = *request.id;
  line["cmd"] = to_string(request.command);
  if (request.dry) line["dry"] = true;
  return io::dump_json(line);
}

std::string encode_reply(const Reply& reply, std::optional<std::uint64_t> id) {
  io::Json line = io::Json::object();
  line["v"] = kProtocolVersion;
  line["id"] = id ? io::Json(*id) : io::Json();
  line["ok"] = reply.ok;
  if (!reply.state.empty()) line["state"] = reply.state;
  if (!reply.message.empty()) line["message"] = reply.message;
  // A refusal always says why, even when the handler forgot to.
  if (!reply.ok || !reply.error.empty()) {
    line["error"] = reply.error.empty() ? std::string("refused") : reply.error;
  }
  if (!reply.data.is_null()) line["data"] = reply.data;
  return io::dump_json(line);
}

Reply error_reply(std::string error) {
  Reply reply;
  reply.ok = false;
  reply.error = std::move(error);
  return reply;
}

Result<ReceivedReply, std::string> parse_reply(std::string_view line) {
  auto json = io::parse_json(line, {.max_depth = 16, .max_bytes = kMaxReplyBytes});
  if (!json) return "malformed reply: " + json.error().to_string();
  if (!json->is_object()) return std::string("malformed reply: not a JSON object");
  const io::Json* v = io::find_member(*json, "v");
  if (!v || !v->is_number() || v->get<double>() != kProtocolVersion) {
    return "unsupported protocol version " + (v ? quote_value(*v) : std::string("(none)")) +
           " in the reply; this hoopctl speaks " + std::to_string(kProtocolVersion);
  }
  ReceivedReply received;
  if (const io::Json* id = io::find_member(*json, "id"); id && !id->is_null()) {
    received.id = as_id(*id);
    if (!received.id) return "malformed reply: bad \"id\" " + quote_value(*id);
  }
  const io::Json* ok = io::find_member(*json, "ok");
  if (!ok || !ok->is_boolean()) return std::string("malformed reply: \"ok\" must be true or false");
  Reply& reply = received.reply;
  reply.ok = ok->get<bool>();
  for (auto [key, field] : {std::pair{"state", &reply.state}, std::pair{"message", &reply.message},
                            std::pair{"error", &reply.error}}) {
    const io::Json* value = io::find_member(*json, key);
    if (!value) continue;
    if (!value->is_string())
      return std::string("malformed reply: \"") + key + "\" must be a string";
    *field = value->get_ref<const std::string&>();
  }
  if (!reply.ok && !io::find_member(*json, "error")) {
    return std::string("malformed reply: a refusal without an \"error\"");
  }
  if (const io::Json* data = io::find_member(*json, "data"); data && !data->is_null()) {
    if (!data->is_object()) return std::string("malformed reply: \"data\" must be an object");
    reply.data = *data;
  }
  return received;
}

}  // namespace hoop::control_socket
