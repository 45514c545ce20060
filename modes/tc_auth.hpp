// Telecommand authentication: HMAC-SHA-256 truncated to 16 bytes (RFC 2104; truncation as RFC
// 4231 §4.6 / NIST SP 800-107 allow, 128 bits) over a label, key id, a 64-bit sequence number,
// the CSP header, the destination port and the command body. Replay protection across resets:
// the last accepted sequence number lives in the parameter store (security record, never
// defaulted) and is written BEFORE a command is reported Accepted. Window rule: accepted iff
// last < seq <= last + window. No key provisioned, or security records lost -> every command
// given to verify() is refused; the node calls verify() for every mutating command.
//
// Trailer appended to the CSP payload (25 bytes):
//   [0] key id  [1..8] sequence number, big endian  [9..24] tag
// Tag = HMAC-SHA-256(K, "ATC1" | key id | seq(8, BE) | header_len(1) | header | port(1) |
//                       body_len(2, BE) | body)[0..15]
// Re-keying (docs/MODES.md): a command authenticated like any other but with the ROOT key
// (key id 0xFF; K_root lives in write-protected flash, provisioned before launch, never in the
// EEPROM or telemetry). Body (41 bytes): next key id (1..254) | seq floor (8, BE) |
//   wrapped key (32) = next key XOR HMAC-SHA-256(K_root, "AKW1" | seq(8, BE) | next key id).
// It stores the next key and sets the replay counter to max(seq, floor); it also recovers from
// "security lost".
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/core/status.hpp"
#include "modes/adcs_params.hpp"
#include "modes/param_store.hpp"
#include "modes/sha256.hpp"

namespace adcs::modes {

inline constexpr std::size_t kTagSize = 16;
inline constexpr std::size_t kTrailerSize = 1 + 8 + kTagSize;
inline constexpr std::uint8_t kRootKeyId = 0xFF;
inline constexpr std::size_t kRekeyBodySize = 1 + 8 + kKeySize;

enum class AuthResult : std::uint8_t {
  Accepted,
  NoKey,          //!< no session key provisioned
  SecurityLost,   //!< key or replay counter beyond repair: re-key needed
  TooShort,       //!< no room for the trailer
  WrongKeyId,
  BadTag,
  Replay,         //!< seq <= last accepted
  OutsideWindow,  //!< seq > last + window
  PersistFailed,  //!< the counter could not be stored: refused
  BadRekey,       //!< malformed re-key body / no root key
};
constexpr const char* to_string(AuthResult r) {
  switch (r) {
    case AuthResult::Accepted: return "accepted";
    case AuthResult::NoKey: return "no key";
    case AuthResult::SecurityLost: return "security lost";
    case AuthResult::TooShort: return "too short";
    case AuthResult::WrongKeyId: return "wrong key id";
    case AuthResult::BadTag: return "bad tag";
    case AuthResult::Replay: return "replay";
    case AuthResult::OutsideWindow: return "outside window";
    case AuthResult::PersistFailed: return "persist failed";
    case AuthResult::BadRekey: return "bad re-key";
  }
  return "?";
}

/// An incoming telecommand: the serialised CSP header, the port and the payload with trailer.
struct TcFrame {
  const std::uint8_t* header = nullptr;
  std::size_t header_len = 0;  //!< [byte] <= 255
  std::uint8_t port = 0;
  const std::uint8_t* payload = nullptr;
  std::size_t payload_len = 0;  //!< [byte] body + kTrailerSize
};

struct AuthConfig {
  std::uint64_t window = 1ULL << 20;  //!< largest accepted jump of the sequence number
};

class TcAuthenticator {
 public:
  /// root_key: kKeySize bytes from the provisioning area (all zero = no root key).
  TcAuthenticator(ParamStore& store, const std::uint8_t* root_key, AuthConfig cfg = {});

  /// Read the key and the replay counter from the store (call after store.init()).
  void load();

  /// Session-key command. On Accepted the counter is already persisted; body_len is the
  /// command body length (payload without trailer).
  AuthResult verify(const TcFrame& f, std::size_t& body_len);
  /// Root-key re-key command (body layout above). The tag covers the whole body; the re-key
  /// fields start at body_offset (1 when the body starts with a dictionary command id).
  AuthResult rekey(const TcFrame& f, std::size_t body_offset = 0);

  bool has_key() const { return key_set_; }
  std::uint8_t key_id() const { return key_id_; }
  std::uint64_t last_seq() const { return last_seq_; }
  std::uint32_t rejected() const { return rejected_; }

  // Ground side (host tools and tests): trailer for a body, and the key wrap.
  static void sign(const std::uint8_t* key, std::uint8_t key_id, std::uint64_t seq, const TcFrame& f,
                   std::size_t body_len, std::uint8_t trailer[kTrailerSize]);
  static void wrap_key(const std::uint8_t* root_key, std::uint64_t seq, std::uint8_t new_key_id,
                       const std::uint8_t* new_key, std::uint8_t wrapped[kKeySize]);

 private:
  AuthResult check(HmacSha256& mac, std::uint8_t want_id, const TcFrame& f, std::size_t& body_len,
                   std::uint64_t& seq) const;
  AuthResult refuse(AuthResult r) {
    ++rejected_;
    return r;
  }
  [[nodiscard]] Status persist_seq(std::uint64_t seq);

  ParamStore& store_;
  AuthConfig cfg_;
  HmacSha256 session_;
  HmacSha256 root_;
  bool root_set_ = false;
  bool key_set_ = false;
  std::uint8_t key_id_ = 0;
  std::uint64_t last_seq_ = 0;
  std::uint32_t rejected_ = 0;
};

}  // namespace adcs::modes
