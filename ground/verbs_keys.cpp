// Key verbs: keygen (new key file), rekey (root-key authenticated REKEY telecommand).
// Procedure: docs/MODES.md "Key provisioning".
#include <cstdio>
#include <fstream>

#include "ground/errors.hpp"
#include "ground/key_file.hpp"
#include "ground/session.hpp"
#include "modes/tc_auth.hpp"
#include "modes/tc_dispatch.hpp"

namespace adcs::ground {
namespace {

/// Last accepted sequence number (low 32 bits) from the node's telemetry (read-only, open).
std::uint64_t node_auth_seq(Session& s, const NodeRef& n) {
  const csp::Packet r = s.transact(n, dict::kTelemetryPort, {dict::kTelemetryRequest});
  std::size_t off = 1;
  for (const dict::FieldSpec& f : dict::kTelemetry) {
    if (off + dict::wire_size(f.type) > r.length) {
      break;
    }
    if (f.id == dict::tlm::kAuthSeq) {
      return dict::load_be(r.data + off, 4);
    }
    off += dict::wire_size(f.type);
  }
  throw CommError("protocol", "telemetry without auth_seq");
}

}  // namespace

int verb_keygen(Session& s, const std::string& file, int id) {
  KeyFile k;
  k.id = static_cast<std::uint8_t>(id);
  std::ifstream rnd("/dev/urandom", std::ios::binary);
  rnd.read(reinterpret_cast<char*>(k.key.data()), static_cast<std::streamsize>(k.key.size()));
  if (!rnd) {
    throw UsageError("keygen: cannot read /dev/urandom");
  }
  try {
    write_key_file(file, k);
  } catch (const std::exception& e) {
    throw UsageError(std::string("keygen: ") + e.what());
  }
  s.emit({{"file", file}, {"key_id", id}}, "key " + std::to_string(id) + " written to " + file + " (mode 0600)");
  return kExitOk;
}

int verb_rekey(Session& s, const std::string& node, const std::string& new_key_file, std::uint64_t floor) {
  const NodeRef n = s.node(node);
  if (s.opt.root_key_file.empty()) {
    throw UsageError("rekey: give --root-key FILE (the key programmed into the boards' flash)");
  }
  KeyFile root, nk;
  try {
    root = read_key_file(s.opt.root_key_file);
    nk = read_key_file(new_key_file);
  } catch (const std::exception& e) {
    throw UsageError(std::string("rekey: ") + e.what());
  }
  if (nk.id == 0 || nk.id == modes::kRootKeyId) {
    throw UsageError("rekey: the new key id must be 1..254");
  }
  (void)s.check_dictionary(n);
  // One replay counter on the board for every key: start above what it has accepted.
  const std::uint64_t seq = next_sequence(s.opt.root_key_file, node_auth_seq(s, n) + 1);
  std::uint8_t wrapped[modes::kKeySize];
  modes::TcAuthenticator::wrap_key(root.key.data(), seq, nk.id, nk.key.data(), wrapped);
  std::vector<std::uint8_t> req{dict::cmd::kRekey, nk.id};
  for (int k = 7; k >= 0; --k) {
    req.push_back(static_cast<std::uint8_t>(floor >> (8 * k)));
  }
  req.insert(req.end(), wrapped, wrapped + modes::kKeySize);
  const Client::Signer sign = [&](std::uint16_t src, std::uint16_t dst, std::uint8_t sport, std::uint8_t dport,
                                  csp::Packet& p) {
    std::uint8_t hdr[modes::kAuthHeaderSize];
    modes::auth_header(src, dst, sport, hdr);
    modes::TcFrame f{hdr, sizeof hdr, dport, p.data, p.length};
    modes::TcAuthenticator::sign(root.key.data(), modes::kRootKeyId, seq, f, p.length, p.data + p.length);
    p.length = static_cast<std::uint16_t>(p.length + modes::kTrailerSize);
  };
  csp::Packet r;
  if (!s.client().transact(n.address, dict::kTelecommandPort, req.data(), req.size(), s.opt.timeout_s, r, sign)) {
    throw CommError("timeout", "rekey: no reply from " + n.name);
  }
  if (r.length < 3u || r.data[0] != dict::cmd::kRekey) {
    throw CommError("protocol", "rekey: malformed reply");
  }
  if (r.data[1] != 0u) {
    std::string why(reinterpret_cast<const char*>(r.data + 3), r.length - 3u);
    throw CommError("nack", "rekey: refused by the node: " +
                                std::string(dict::to_string(static_cast<dict::Reason>(r.data[1]))) + " (" + why + ")");
  }
  // The node's counter is now max(seq, floor): the new key's commands start above it.
  (void)next_sequence(new_key_file, (seq > floor ? seq : floor));
  s.emit({{"node", n.name}, {"key_id", nk.id}, {"seq", seq}, {"floor", floor}, {"result", "ok"}},
         n.name + " now uses key " + std::to_string(nk.id) + " (counter " + std::to_string(seq > floor ? seq : floor) + ")");
  return kExitOk;
}

}  // namespace adcs::ground
