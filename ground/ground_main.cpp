// adcs_ground (./adcs ground): telecommands and telemetry over CAN, driven by the dictionary.
//   adcs_ground [--bus BUS] [--csp-version 1|2] [--json] [--timeout S] VERB NODE [ARGS...]
// Exit status: 0 ok; 1 communication failure (bus cannot be opened, timeout, NACK or a
// malformed reply); 2 usage error (unknown verb/node/command/parameter, bad or out-of-range
// argument: checked against the dictionary before anything is sent). With --json, errors
// are also printed on stdout as {"error": "...", "kind": "usage|timeout|nack|bus|protocol"}.
#include <iostream>

#include <CLI/CLI.hpp>

#include "can_protocol/csp_types.hpp"
#include "ground/errors.hpp"
#include "ground/mag_calibration.hpp"
#include "ground/session.hpp"

using namespace adcs::ground;

namespace {

int fail(const Options& o, const std::string& kind, const std::string& msg, int rc) {
  std::cerr << "adcs ground: error: " << msg << std::endl;
  if (o.json) {
    std::cout << nlohmann::json{{"error", msg}, {"kind", kind}, {"exit", rc}}.dump() << std::endl;
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"adcs ground: ADCS ground tool (CSP over CAN, dictionary-driven).\n"
               "NODE is a dictionary name (adcs1, adcs2) or a CSP address.\n"
               "Exit status: 0 ok, 1 timeout/NACK/bus failure, 2 usage error."};
  app.require_subcommand(1);
  app.fallthrough();  // global options may also follow the verb
  app.add_option("--bus", o.bus, "CAN backend: udp:PORT (loopback bus) or socketcan:IFACE")->capture_default_str();
  app.add_option("--csp-version", o.csp_version, "CSP wire version")->check(CLI::IsMember({1, 2}))->capture_default_str();
  app.add_flag("--json", o.json, "machine-readable output (one JSON object per result)");
  app.add_option("--timeout", o.timeout_s, "reply timeout [s]")->check(CLI::Range(0.001, 600.0))->capture_default_str();
  app.add_option("--address", o.own_address, "own CSP address (default: the dictionary's ground node)")->check(CLI::Range(0, 31));
  app.add_option("--key", o.key_file, "session key file: signs every mutating request (counter in FILE.seq)");
  app.add_option("--root-key", o.root_key_file, "root key file (rekey only)");

  std::string node, a1, a2;
  std::vector<std::string> words;
  int size = 8, count = 1;
  double period = 1.0;
  bool shutdown = false;
  std::function<int(Session&)> action;
  auto nodeopt = [&](CLI::App* c) { c->add_option("NODE", node, "adcs1, adcs2 or a CSP address")->required(); };

  auto* ping = app.add_subcommand("ping", "CSP ping (port 1): round-trip time");
  nodeopt(ping);
  ping->add_option("--size", size, "payload bytes")->capture_default_str();
  ping->add_option("--count", count, "pings to send")->capture_default_str();
  ping->callback([&] { action = [&](Session& s) { return verb_ping(s, node, size, count); }; });
  auto* ident = app.add_subcommand("ident", "CMP ident: firmware version, build, dictionary hash");
  nodeopt(ident);
  ident->callback([&] { action = [&](Session& s) { return verb_ident(s, node); }; });
  auto* uptime = app.add_subcommand("uptime", "uptime service (port 6) [s]");
  nodeopt(uptime);
  uptime->callback([&] { action = [&](Session& s) { return verb_u32_service(s, node, adcs::csp::port::kUptime, "uptime_s"); }; });
  auto* memfree = app.add_subcommand("memfree", "memfree service (port 3) [bytes]");
  nodeopt(memfree);
  memfree->callback([&] { action = [&](Session& s) { return verb_u32_service(s, node, adcs::csp::port::kMemfree, "memfree_bytes"); }; });
  auto* buffree = app.add_subcommand("buf-free", "buf_free service (port 5)");
  nodeopt(buffree);
  buffree->callback([&] { action = [&](Session& s) { return verb_u32_service(s, node, adcs::csp::port::kBufFree, "buffers_free"); }; });
  auto* ps = app.add_subcommand("ps", "ps service (port 2): task list");
  nodeopt(ps);
  ps->callback([&] { action = [&](Session& s) { return verb_ps(s, node); }; });
  auto* reboot = app.add_subcommand("reboot", "reboot service (port 4) with the reboot (or shutdown) magic");
  nodeopt(reboot);
  reboot->add_flag("--shutdown", shutdown, "send the shutdown magic instead");
  reboot->callback([&] { action = [&](Session& s) { return verb_reboot(s, node, shutdown); }; });
  auto* list = app.add_subcommand("list", "print the dictionary: commands, params, telemetry, buffers (no bus needed)");
  list->add_option("WHAT", a1, "commands|params|telemetry|buffers|all");
  list->callback([&] { action = [&](Session& s) { return verb_list(s, a1); }; });
  auto* send = app.add_subcommand("send", "send a telecommand: send NODE COMMAND [ARGS...] ('list commands' for help)");
  nodeopt(send);
  send->add_option("COMMAND", words, "command name and its arguments")->required();
  send->callback([&] { action = [&](Session& s) { return verb_send(s, node, words); }; });
  auto* get = app.add_subcommand("get", "read a parameter: get NODE PARAM");
  nodeopt(get);
  get->add_option("PARAM", a1)->required();
  get->callback([&] { action = [&](Session& s) { return verb_get(s, node, a1); }; });
  auto* set = app.add_subcommand("set", "write a parameter: set NODE PARAM VALUE");
  nodeopt(set);
  set->add_option("PARAM", a1)->required();
  set->add_option("VALUE", a2)->required();
  set->callback([&] { action = [&](Session& s) { return verb_set(s, node, a1, a2); }; });
  auto* watch = app.add_subcommand("watch", "live telemetry, refreshed in place (--json: one line per sample)");
  nodeopt(watch);
  watch->add_option("--period", period, "seconds between samples")->check(CLI::Range(0.05, 3600.0))->capture_default_str();
  watch->add_option("--count", count, "samples (0: until Ctrl-C)");
  watch->callback([&] { action = [&](Session& s) { return verb_watch(s, node, period, count); }; });
  auto* dump = app.add_subcommand("dump", "download the ring log (default), the SAMPLE capture or a dictionary "
                                           "buffer: dump NODE [log|sample|BUFFER] [-o DIR|FILE] [--no-plot]");
  nodeopt(dump);
  a1 = "log";
  bool no_plot = false;
  dump->add_option("SOURCE", a1, "log (ring log in flash), sample (SAMPLE capture) or a dictionary buffer name")
      ->capture_default_str();
  dump->add_option("-o,--out", a2, "log/sample: directory for NODE_SOURCE.csv/.png; buffer: CSV file (default: stdout)");
  dump->add_flag("--no-plot", no_plot, "log/sample: CSV only");
  dump->callback([&] {
    action = [&](Session& s) {
      return a1 == "log" || a1 == "sample" ? verb_log_dump(s, node, a1, a2, !no_plot) : verb_dump(s, node, a1, a2);
    };
  });
  auto* sample = app.add_subcommand("sample", "download the SAMPLE capture (start it with 'send NODE SAMPLE SECONDS'): "
                                              "sample NODE [-o DIR] [--no-plot]");
  nodeopt(sample);
  sample->add_option("-o,--out", a2, "directory for NODE_sample.csv/.png (default: CSV to stdout)");
  sample->add_flag("--no-plot", no_plot, "CSV only");
  sample->callback([&] { action = [&](Session& s) { return verb_log_dump(s, node, "sample", a2, !no_plot); }; });
  auto* ts = app.add_subcommand("time-sync", "set the node's UTC from this machine's clock (TIME_SYNC)");
  nodeopt(ts);
  ts->callback([&] { action = [&](Session& s) { return verb_time_sync(s, node); }; });
  auto* tle = app.add_subcommand("tle-upload", "upload a TLE file (lines '1 ...' and '2 ...', 69 chars each)");
  nodeopt(tle);
  tle->add_option("FILE", a2)->required();
  tle->callback([&] { action = [&](Session& s) { return verb_tle_upload(s, node, a2); }; });

  auto* keygen = app.add_subcommand("keygen", "write a new random key file: keygen FILE [--id N] (no bus)");
  keygen->add_option("FILE", a2)->required();
  int key_id = 1;
  keygen->add_option("--id", key_id, "key id (1..254; 255 = root key)")->check(CLI::Range(1, 255))->capture_default_str();
  keygen->callback([&] { action = [&](Session& s) { return verb_keygen(s, a2, key_id); }; });
  auto* rekey = app.add_subcommand("rekey", "install a new session key (REKEY, signed with --root-key): rekey NODE NEW_KEY_FILE");
  nodeopt(rekey);
  rekey->add_option("NEW_KEY_FILE", a2)->required();
  std::uint64_t floor = 0;
  rekey->add_option("--floor", floor, "replay-counter floor (above any sequence number used before)")->capture_default_str();
  rekey->callback([&] { action = [&](Session& s) { return verb_rekey(s, node, a2, floor); }; });

  auto* calmag = app.add_subcommand("calibrate-mag", "magnetometer hard/soft iron from a dump CSV: calibrate-mag FILE "
                                                     "[--raw PREFIX] [--ref PREFIX] [--field F] (no bus)");
  calmag->add_option("FILE", a2)->required();
  std::string cal_raw, cal_ref;
  double cal_field = 0.0;
  calmag->add_option("--raw", cal_raw, "raw columns <PREFIX>_x/_y/_z (default: mag_raw*, mag*count*, mag*, fw_b_B)");
  calmag->add_option("--ref", cal_ref, "reference field columns (default: b_B if present)");
  calmag->add_option("--field", cal_field, "constant field magnitude in the raw unit when there is no reference column");
  calmag->callback([&] { action = [&](Session& s) { return verb_calibrate_mag(s, a2, cal_raw, cal_ref, cal_field); }; });

  // `count` defaults: ping 1; watch 0 (forever) unless given.
  watch->preparse_callback([&](std::size_t) { count = 0; });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitUsage;
  }
  Session s(o);
  try {
    return action(s);
  } catch (const UsageError& e) {
    return fail(o, "usage", e.what(), kExitUsage);
  } catch (const CommError& e) {
    return fail(o, e.kind, e.what(), kExitComm);
  }
}
