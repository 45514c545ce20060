#include "ground/session.hpp"

#include <cstdio>
#include <iostream>

#include "can_protocol/services.hpp"
#include "ground/errors.hpp"
#include "ground/key_file.hpp"
#include "modes/tc_auth.hpp"
#include "modes/tc_dispatch.hpp"

namespace adcs::ground {

Client& Session::client() {
  if (!client_) {
    std::uint16_t own = static_cast<std::uint16_t>(opt.own_address);
    if (opt.own_address < 0) {
      own = dict::node::kGroundAddress;
    }
    client_ = std::make_unique<Client>(opt.bus, opt.csp_version == 1 ? csp::Version::V1 : csp::Version::V2, own);
  }
  return *client_;
}

NodeRef Session::node(const std::string& text) const {
  return resolve_node(text, csp::max_address(opt.csp_version == 1 ? csp::Version::V1 : csp::Version::V2) - 1u);
}

Client::Signer Session::signer(Signing sign) {
  if (sign == Signing::None) {
    return nullptr;
  }
  const std::string& file = sign == Signing::Root ? opt.root_key_file : opt.key_file;
  if (file.empty()) {
    if (sign == Signing::Root) {
      throw UsageError("REKEY is authenticated with the root key: give --root-key FILE");
    }
    std::fprintf(stderr, "adcs ground: warning: mutating request sent without --key: the ADCS nodes refuse it\n");
    return nullptr;
  }
  KeyFile k;
  try {
    k = read_key_file(file);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  const std::uint8_t id = sign == Signing::Root ? modes::kRootKeyId : k.id;
  const std::uint64_t seq = next_sequence(file);
  last_seq_ = seq;
  return [k, id, seq](std::uint16_t src, std::uint16_t dst, std::uint8_t sport, std::uint8_t dport, csp::Packet& p) {
    std::uint8_t hdr[modes::kAuthHeaderSize];
    modes::auth_header(src, dst, sport, hdr);
    modes::TcFrame f;
    f.header = hdr;
    f.header_len = sizeof hdr;
    f.port = dport;
    f.payload = p.data;
    f.payload_len = p.length;
    modes::TcAuthenticator::sign(k.key.data(), id, seq, f, p.length, p.data + p.length);
    p.length = static_cast<std::uint16_t>(p.length + modes::kTrailerSize);
  };
}

csp::Packet Session::transact(const NodeRef& n, std::uint8_t port, const std::vector<std::uint8_t>& req,
                              Signing sign, double timeout_s, bool* got) {
  csp::Packet reply;
  const bool ok = client().transact(n.address, port, req.data(), req.size(), timeout_s > 0 ? timeout_s : opt.timeout_s,
                                    reply, signer(sign));
  if (got != nullptr) {
    *got = ok;
    return reply;
  }
  if (!ok) {
    char b[200];
    std::snprintf(b, sizeof b, "timeout: no reply from %s (address %u, port %u) within %.3g s on %s (CSP v%d)",
                  n.name.c_str(), n.address, port, opt.timeout_s, opt.bus.c_str(), opt.csp_version);
    throw CommError("timeout", b);
  }
  return reply;
}

std::uint32_t Session::check_dictionary(const NodeRef& n) {
  const csp::Packet r = transact(n, csp::port::kCmp, {csp::kCmpRequest, csp::kCmpIdentExt});
  if (r.length != csp::kCmpIdentExtSize || r.data[0] != csp::kCmpReply || r.data[1] != csp::kCmpIdentExt) {
    throw CommError("protocol", "malformed CMP ident reply (" + std::to_string(r.length) + " bytes)");
  }
  const std::uint32_t h = dict::load_be(r.data + csp::kCmpIdentSize + 4, 4);
  if (h != dict::kDictionaryHash && !dict_checked_) {
    std::fprintf(stderr,
                 "adcs ground: warning: %s reports dictionary 0x%08X, this tool has 0x%08X: "
                 "commands and telemetry may be decoded wrongly\n",
                 n.name.c_str(), h, dict::kDictionaryHash);
  }
  dict_checked_ = true;
  return h;
}

void Session::emit(const nlohmann::json& j, const std::string& text) const {
  if (opt.json) {
    std::cout << j.dump() << std::endl;
  } else {
    std::cout << text << std::endl;
  }
}

}  // namespace adcs::ground
