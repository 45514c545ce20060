// What every verb of the ground tool shares: options, the lazily opened client, the
// transaction helper that turns a timeout into CommError, and output (text or JSON).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ground/client.hpp"
#include "ground/dict_lookup.hpp"

namespace adcs::ground {

struct Options {
  std::string bus = "udp:47000";
  int csp_version = 2;
  bool json = false;
  double timeout_s = 1.0;
  int own_address = -1;  //!< default: the dictionary's "ground" node
  std::string key_file;       //!< session key (docs/MODES.md); counter in key_file + ".seq"
  std::string root_key_file;  //!< root key, for REKEY only
};

/// How a request is authenticated (dictionary Auth of the command).
enum class Signing : std::uint8_t { None, Session, Root };

class Session {
 public:
  explicit Session(const Options& o) : opt(o) {}
  Client& client();
  NodeRef node(const std::string& text) const;
  /// Request/reply; throws CommError("timeout") naming the node and port. Signing: append the
  /// trailer with the session (--key) or root (--root-key) key and the next sequence number.
  csp::Packet transact(const NodeRef& n, std::uint8_t port, const std::vector<std::uint8_t>& req,
                       Signing sign = Signing::None, double timeout_s = -1.0, bool* got = nullptr);
  /// CMP ident (code 0x41): returns the node's dictionary hash; warns on stderr on mismatch.
  std::uint32_t check_dictionary(const NodeRef& n);
  /// Print a result: JSON object in --json mode, else the text.
  void emit(const nlohmann::json& j, const std::string& text) const;

  Options opt;
  /// Sequence number of the last signed request (0: none).
  std::uint64_t last_seq() const { return last_seq_; }

 private:
  Client::Signer signer(Signing sign);
  std::uint64_t last_seq_ = 0;
  std::unique_ptr<Client> client_;
  bool dict_checked_ = false;
};

// Verbs: each returns the exit status (0) or throws UsageError / CommError.
int verb_ping(Session& s, const std::string& node, int size, int count);
int verb_ident(Session& s, const std::string& node);
int verb_u32_service(Session& s, const std::string& node, std::uint8_t port, const char* key);
int verb_ps(Session& s, const std::string& node);
int verb_reboot(Session& s, const std::string& node, bool shutdown);
int verb_list(Session& s, const std::string& what);
int verb_send(Session& s, const std::string& node, const std::vector<std::string>& words);
int verb_get(Session& s, const std::string& node, const std::string& param);
int verb_set(Session& s, const std::string& node, const std::string& param, const std::string& value);
int verb_watch(Session& s, const std::string& node, double period_s, int count);
int verb_dump(Session& s, const std::string& node, const std::string& buffer, const std::string& out);
/// Ring log ("log") or SAMPLE capture ("sample") to out_dir/<node>_<source>.csv (+ .png).
int verb_log_dump(Session& s, const std::string& node, const std::string& source, const std::string& out_dir,
                  bool make_plot);
int verb_time_sync(Session& s, const std::string& node);
int verb_tle_upload(Session& s, const std::string& node, const std::string& file);
int verb_keygen(Session& s, const std::string& file, int id);
int verb_rekey(Session& s, const std::string& node, const std::string& new_key_file, std::uint64_t floor);

/// Send a telecommand already encoded; returns the reply fields (throws on NACK).
std::vector<dict::Value> run_command(Session& s, const NodeRef& n, const dict::CommandSpec& c,
                                     const std::vector<std::uint8_t>& req);

}  // namespace adcs::ground
