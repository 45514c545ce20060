// Standard CSP service verbs: ping, ident, uptime/memfree/buf-free, ps, reboot.
#include <chrono>
#include <cstdio>
#include <cstring>

#include "can_protocol/services.hpp"
#include "ground/errors.hpp"
#include "ground/session.hpp"

namespace adcs::ground {
namespace {

std::string field(const std::uint8_t* p, std::size_t len) {
  std::size_t n = 0;
  while (n < len && p[n] != 0u) {
    ++n;
  }
  return std::string(reinterpret_cast<const char*>(p), n);
}

std::string hex32(std::uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08X", v);
  return b;
}

}  // namespace

int verb_ping(Session& s, const std::string& node, int size, int count) {
  const NodeRef n = s.node(node);
  if (size < 0 || size > static_cast<int>(csp::kMtu) || count < 1) {
    throw UsageError("ping: --size must be 0.." + std::to_string(csp::kMtu) + " and --count >= 1");
  }
  std::vector<std::uint8_t> req(static_cast<std::size_t>(size));
  for (std::size_t k = 0; k < req.size(); ++k) {
    req[k] = static_cast<std::uint8_t>(k * 7u + 1u);
  }
  nlohmann::json rtts = nlohmann::json::array();
  double sum = 0;
  std::string text;
  for (int i = 0; i < count; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const csp::Packet r = s.transact(n, csp::port::kPing, req);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (r.length != req.size() || (size > 0 && std::memcmp(r.data, req.data(), req.size()) != 0)) {
      throw CommError("protocol", "ping: the echo differs from the request");
    }
    rtts.push_back(ms);
    sum += ms;
    char b[160];
    std::snprintf(b, sizeof b, "%sreply from %s (address %u): %d bytes, rtt %.3f ms", i ? "\n" : "",
                  n.name.c_str(), n.address, size, ms);
    text += b;
  }
  nlohmann::json j{{"node", n.name}, {"address", n.address}, {"size", size},
                   {"rtt_ms", rtts[0].get<double>()}};
  if (count > 1) {
    j["rtts_ms"] = rtts;
    j["rtt_mean_ms"] = sum / count;
  }
  s.emit(j, text);
  return kExitOk;
}

int verb_ident(Session& s, const std::string& node) {
  const NodeRef n = s.node(node);
  const csp::Packet r = s.transact(n, csp::port::kCmp, {csp::kCmpRequest, csp::kCmpIdentExt});
  if (r.length != csp::kCmpIdentExtSize || r.data[0] != csp::kCmpReply || r.data[1] != csp::kCmpIdentExt) {
    throw CommError("protocol", "malformed CMP ident reply (" + std::to_string(r.length) + " bytes)");
  }
  const std::uint8_t* p = r.data + 2;
  const std::string host = field(p, csp::kHostnameLen);
  const std::string model = field(p += csp::kHostnameLen, csp::kModelLen);
  const std::string rev = field(p += csp::kModelLen, csp::kRevisionLen);
  const std::string date = field(p += csp::kRevisionLen, csp::kDateLen);
  const std::string time = field(p += csp::kDateLen, csp::kTimeLen);
  const std::uint32_t fw = dict::load_be(r.data + csp::kCmpIdentSize, 4);
  const std::uint32_t h = dict::load_be(r.data + csp::kCmpIdentSize + 4, 4);
  const bool match = h == dict::kDictionaryHash;
  if (!match) {
    std::fprintf(stderr, "adcs ground: warning: %s reports dictionary %s, this tool has %s\n",
                 n.name.c_str(), hex32(h).c_str(), hex32(dict::kDictionaryHash).c_str());
  }
  const std::string fws = std::to_string(fw >> 16) + "." + std::to_string((fw >> 8) & 0xFFu) + "." +
                          std::to_string(fw & 0xFFu);
  nlohmann::json j{{"node", n.name}, {"address", n.address}, {"hostname", host}, {"model", model},
                   {"revision", rev}, {"date", date}, {"time", time}, {"firmware_version", fws},
                   {"firmware_version_raw", fw}, {"dictionary_hash", hex32(h)},
                   {"tool_dictionary_hash", hex32(dict::kDictionaryHash)}, {"dictionary_match", match}};
  s.emit(j, host + " (" + model + ") firmware " + fws + " [" + rev + "] built " + date + " " + time +
                "\ndictionary " + hex32(h) + (match ? " (matches this tool)" : " (MISMATCH: tool has " + hex32(dict::kDictionaryHash) + ")"));
  return kExitOk;
}

int verb_u32_service(Session& s, const std::string& node, std::uint8_t port, const char* key) {
  const NodeRef n = s.node(node);
  const csp::Packet r = s.transact(n, port, {});
  if (r.length != 4u) {
    throw CommError("protocol", std::string(key) + ": reply of " + std::to_string(r.length) + " bytes, expected 4");
  }
  const std::uint32_t v = dict::load_be(r.data, 4);
  s.emit({{"node", n.name}, {key, v}}, n.name + " " + key + " " + std::to_string(v));
  return kExitOk;
}

int verb_ps(Session& s, const std::string& node) {
  const NodeRef n = s.node(node);
  const csp::Packet r = s.transact(n, csp::port::kPs, {csp::kPsRequestByte});
  const std::string text(reinterpret_cast<const char*>(r.data), r.length);
  s.emit({{"node", n.name}, {"ps", text}}, text);
  return kExitOk;
}

int verb_reboot(Session& s, const std::string& node, bool shutdown) {
  const NodeRef n = s.node(node);
  const std::uint32_t m = shutdown ? csp::kShutdownMagic : csp::kRebootMagic;
  const std::vector<std::uint8_t> req{static_cast<std::uint8_t>(m >> 24), static_cast<std::uint8_t>(m >> 16),
                                      static_cast<std::uint8_t>(m >> 8), static_cast<std::uint8_t>(m)};
  // The reboot service never replies: send and wait only briefly. The ADCS nodes need the
  // authentication trailer on this port (docs/MODES.md; libcsp's reboot service is open).
  bool got = false;
  (void)s.transact(n, csp::port::kReboot, req, Signing::Session, 0.05, &got);
  s.emit({{"node", n.name}, {"sent", shutdown ? "shutdown" : "reboot"}},
         std::string(shutdown ? "shutdown" : "reboot") + " sent to " + n.name + " (no reply expected)");
  return kExitOk;
}

}  // namespace adcs::ground
