// Dictionary verbs: list, send (telecommands), get/set (parameters).
#include <cstdio>
#include <sstream>

#include "ground/dictionary_text_gen.hpp"
#include "ground/errors.hpp"
#include "ground/session.hpp"

namespace adcs::ground {
namespace {

std::string nack_text(const std::string& what, dict::Reason r, std::uint8_t arg, const dict::CommandSpec* c,
                      bool remote, const std::string& node_text = "") {
  std::string t = what + (remote ? ": refused by the node: " : ": invalid: ") + dict::to_string(r);
  if (!node_text.empty()) {
    return t + " (" + node_text + ")";  // the node's reason names the state or the range
  }
  if (c != nullptr && (r == dict::Reason::OutOfRange || r == dict::Reason::BadFormat) && arg < c->n_args) {
    const dict::ArgSpec& a = dict::kArgs[c->first_arg + arg];
    t += std::string(" (argument '") + a.name + "', allowed " + range_text(a.range, a.unit) + ")";
  }
  return t;
}

std::string reply_text(const csp::Packet& r, std::size_t from) {
  std::string t;
  for (std::size_t k = from; k < r.length; ++k) {
    const char ch = static_cast<char>(r.data[k]);
    t += (ch >= 0x20 && ch < 0x7F) ? ch : '?';
  }
  return t;
}

Signing signing_of(const dict::CommandSpec& c) {
  return c.auth == dict::Auth::Open ? Signing::None : c.auth == dict::Auth::Root ? Signing::Root : Signing::Session;
}

void check_node_accepts(const NodeRef& n, std::uint8_t nodes, const std::string& what) {
  if (n.mask != dict::kAnyNode && (nodes & n.mask) == 0u) {
    throw UsageError(what + " is not accepted by " + n.name + " (dictionary)");
  }
}

}  // namespace

int verb_list(Session& s, const std::string& what) {
  nlohmann::json j = nlohmann::json::object();
  std::ostringstream t;
  const bool all = what.empty() || what == "all";
  if (!all && what != "commands" && what != "params" && what != "telemetry" && what != "buffers") {
    throw UsageError("list: expected commands, params, telemetry, buffers or all");
  }
  t << "dictionary 0x" << std::hex << dict::kDictionaryHash << std::dec << "\n";
  if (all || what == "commands") {
    t << "commands (send NODE COMMAND ARGS...):\n";
    for (const dict::CommandSpec& c : dict::kCommands) {
      t << "  " << command_usage(c) << "\n";
      nlohmann::json args = nlohmann::json::array();
      for (std::size_t a = 0; a < c.n_args; ++a) {
        const dict::ArgSpec& as = dict::kArgs[c.first_arg + a];
        args.push_back({{"name", as.name}, {"type", dict::to_string(as.range.type)}, {"range", range_text(as.range, as.unit)}});
      }
      j["commands"].push_back({{"name", c.name}, {"id", c.id}, {"args", args},
                               {"help", text::kCommandHelp[&c - dict::kCommands]}});
    }
  }
  if (all || what == "params") {
    t << "parameters (get/set NODE PARAM [VALUE]):\n";
    for (std::size_t k = 0; k < dict::count_of(dict::kParams); ++k) {
      const dict::ParamSpec& p = dict::kParams[k];
      t << "  " << p.name << " (id " << int(p.id) << ", " << dict::to_string(p.range.type) << " "
        << range_text(p.range, p.unit) << ", " << (p.writable ? "rw" : "ro") << "): " << text::kParamHelp[k] << "\n";
      j["params"].push_back({{"name", p.name}, {"id", p.id}, {"type", dict::to_string(p.range.type)},
                             {"range", range_text(p.range, p.unit)}, {"writable", p.writable}});
    }
  }
  if (all || what == "telemetry") {
    t << "telemetry (watch NODE):\n";
    for (std::size_t k = 0; k < dict::count_of(dict::kTelemetry); ++k) {
      const dict::FieldSpec& f = dict::kTelemetry[k];
      t << "  " << f.name << " (" << dict::to_string(f.type) << ", " << f.unit << "): " << text::kTelemetryHelp[k] << "\n";
      j["telemetry"].push_back({{"name", f.name}, {"id", f.id}, {"type", dict::to_string(f.type)}, {"unit", f.unit}});
    }
  }
  if (all || what == "buffers") {
    t << "buffers (dump NODE BUFFER):\n";
    for (std::size_t k = 0; k < dict::count_of(dict::kBuffers); ++k) {
      const dict::BufferSpec& b = dict::kBuffers[k];
      t << "  " << b.name << " (id " << int(b.id) << ", " << b.rows << " rows): " << text::kBufferHelp[k] << "\n";
      j["buffers"].push_back({{"name", b.name}, {"id", b.id}, {"rows", b.rows}});
    }
  }
  j["dictionary_hash"] = dict::kDictionaryHash;
  std::string out = t.str();
  out.pop_back();
  s.emit(j, out);
  return kExitOk;
}

std::vector<dict::Value> run_command(Session& s, const NodeRef& n, const dict::CommandSpec& c,
                                     const std::vector<std::uint8_t>& req) {
  // Same decoder as the node: a type/range error never goes on the bus.
  dict::DecodedCommand d;
  const dict::Verdict v = dict::decode_command(req.data(), req.size(), n.mask, dict::kAnyState, d);
  if (v.reason != dict::Reason::Ok) {
    throw UsageError(nack_text(c.name, v.reason, v.arg, &c, false));
  }
  (void)s.check_dictionary(n);
  const csp::Packet r = s.transact(n, dict::kTelecommandPort, req, signing_of(c));
  if (r.length < 3u || r.data[0] != c.id) {
    throw CommError("protocol", std::string(c.name) + ": malformed reply (" + std::to_string(r.length) + " bytes)");
  }
  const auto reason = static_cast<dict::Reason>(r.data[1]);
  if (reason != dict::Reason::Ok) {
    throw CommError("nack", nack_text(c.name, reason, r.data[2], &c, true, reply_text(r, 3)));
  }
  std::vector<dict::Value> out;
  std::size_t off = 3;
  for (std::size_t k = 0; k < c.n_reply; ++k) {
    const dict::FieldSpec& f = dict::kReplyFields[c.first_reply + k];
    if (off + dict::wire_size(f.type) > r.length) {
      throw CommError("protocol", std::string(c.name) + ": reply too short");
    }
    out.push_back(dict::load_value(f.type, r.data + off));
    off += dict::wire_size(f.type);
  }
  return out;
}

int verb_send(Session& s, const std::string& node, const std::vector<std::string>& words) {
  const NodeRef n = s.node(node);
  if (words.empty()) {
    throw UsageError("send: missing COMMAND (run 'list commands')");
  }
  const dict::CommandSpec& c = find_command(words[0]);
  check_node_accepts(n, c.nodes, c.name);
  if (words.size() - 1u != c.n_args) {
    throw UsageError(std::string(c.name) + " takes " + std::to_string(c.n_args) + " argument(s), got " +
                     std::to_string(words.size() - 1u) + "\n  usage: " + command_usage(c));
  }
  std::vector<std::uint8_t> req{c.id};
  nlohmann::json args = nlohmann::json::object();
  for (std::size_t a = 0; a < c.n_args; ++a) {
    const dict::ArgSpec& as = dict::kArgs[c.first_arg + a];
    const dict::Value v = parse_value(words[a + 1], as.range, std::string(c.name) + ": argument '" + as.name + "'", as.unit);
    std::uint8_t buf[2 * dict::kTleLineLen];  // the largest wire value (a TLE)
    const std::size_t k = dict::store_value(as.range.type, v, buf);
    req.insert(req.end(), buf, buf + k);
    args[as.name] = value_number(as.range.type, v);
  }
  const std::vector<dict::Value> rep = run_command(s, n, c, req);
  nlohmann::json reply = nlohmann::json::object();
  std::string text = std::string(c.name) + " accepted by " + n.name;
  for (std::size_t k = 0; k < rep.size(); ++k) {
    const dict::FieldSpec& f = dict::kReplyFields[c.first_reply + k];
    reply[f.name] = value_number(f.type, rep[k]);
    text += std::string("\n  ") + f.name + " = " + value_text(f.type, rep[k]);
  }
  s.emit({{"node", n.name}, {"command", c.name}, {"args", args}, {"result", "ok"}, {"reply", reply}}, text);
  return kExitOk;
}

namespace {

int param_op(Session& s, const NodeRef& n, std::size_t idx, const std::vector<std::uint8_t>& req, const char* verb) {
  const dict::ParamSpec& p = dict::kParams[idx];
  (void)s.check_dictionary(n);
  const csp::Packet r = s.transact(n, dict::kParameterPort, req,
                                   req[0] == dict::kParamSet ? Signing::Session : Signing::None);
  if (r.length < 3u || r.data[0] != req[0] || r.data[1] != p.id) {
    throw CommError("protocol", std::string(verb) + " " + p.name + ": malformed reply");
  }
  const auto reason = static_cast<dict::Reason>(r.data[2]);
  if (reason != dict::Reason::Ok) {
    std::string t = std::string(verb) + " " + p.name + ": refused by the node: " + dict::to_string(reason);
    const std::string why = reply_text(r, 3);
    if (!why.empty()) {
      t += " (" + why + ")";
    } else if (reason == dict::Reason::OutOfRange) {
      t += " (allowed " + range_text(p.range, p.unit) + ")";
    }
    throw CommError("nack", t);
  }
  if (r.length != 3u + dict::wire_size(p.range.type)) {
    throw CommError("protocol", std::string(verb) + " " + p.name + ": reply length " + std::to_string(r.length));
  }
  const dict::Value v = dict::load_value(p.range.type, r.data + 3);
  s.emit({{"node", n.name}, {"param", p.name}, {"value", value_number(p.range.type, v)}, {"unit", p.unit}},
         std::string(p.name) + " = " + value_text(p.range.type, v) + (std::string(p.unit) != "-" ? std::string(" ") + p.unit : ""));
  return kExitOk;
}

}  // namespace

int verb_get(Session& s, const std::string& node, const std::string& param) {
  const NodeRef n = s.node(node);
  const std::size_t idx = find_param(param);
  check_node_accepts(n, dict::kParams[idx].nodes, dict::kParams[idx].name);
  return param_op(s, n, idx, {dict::kParamGet, dict::kParams[idx].id}, "get");
}

int verb_set(Session& s, const std::string& node, const std::string& param, const std::string& value) {
  const NodeRef n = s.node(node);
  const std::size_t idx = find_param(param);
  const dict::ParamSpec& p = dict::kParams[idx];
  check_node_accepts(n, p.nodes, p.name);
  if (!p.writable) {
    throw UsageError(std::string("set ") + p.name + ": parameter is read-only");
  }
  const dict::Value v = parse_value(value, p.range, std::string("set ") + p.name, p.unit);
  std::vector<std::uint8_t> req{dict::kParamSet, p.id};
  std::uint8_t buf[2 * dict::kTleLineLen];  // the largest wire value (a TLE)
  const std::size_t k = dict::store_value(p.range.type, v, buf);
  req.insert(req.end(), buf, buf + k);
  return param_op(s, n, idx, req, "set");
}

}  // namespace adcs::ground
