// Log verbs: dump NODE [log|sample] --out DIR downloads the node's ring log in external flash
// or its SAMPLE capture (host_sim/node/log_wire.hpp) into DIR/<node>_<source>.csv and plots it
// with scripts/plot_dump.py (Debian's /usr/bin/python3 + matplotlib; skipped if missing).
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "ground/errors.hpp"
#include "ground/session.hpp"
#include "host_sim/node/log_wire.hpp"

#ifndef ADCS_PLOT_SCRIPT
#define ADCS_PLOT_SCRIPT "scripts/plot_dump.py"
#endif

namespace adcs::ground {
namespace {

std::string mode_name(std::uint8_t m) {
  return m < dict::kNumStates ? dict::kStateNames[m] : "?";
}

std::string csv_row(std::uint32_t seq, const node::LogFields& f) {
  char b[200];
  std::snprintf(b, sizeof b, "%u,%u.%03u,%u,%u,%s,%.3f,%d,%d,%u,%u,%u\n", seq, f.uptime_ms / 1000u,
                f.uptime_ms % 1000u, f.unix_s, f.mode, mode_name(f.mode).c_str(), f.omega_mdps / 1000.0,
                f.rate_valid ? 1 : 0, f.time_valid ? 1 : 0, f.control_cycles, f.commands_accepted, f.boot_count);
  return b;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) {
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return q + "'";
}

// Plot through Debian's python; returns the PNG path or "" with the reason in note.
std::string plot(const std::string& csv, const std::string& png, std::string& note) {
  if (::access("/usr/bin/python3", X_OK) != 0) {
    note = "plot skipped: /usr/bin/python3 not found";
    return "";
  }
  const std::string cmd = "/usr/bin/python3 " + quoted(ADCS_PLOT_SCRIPT) + " " + quoted(csv) + " " + quoted(png) + " >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) == 0) {
    return png;
  }
  note = rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) == 3 ? "plot skipped: python3-matplotlib not installed"
                                                             : "plot failed: " + cmd;
  return "";
}

}  // namespace

const char* kLogCsvHeader =
    "seq,uptime_s,unix_s,mode,mode_name,omega_dps,rate_valid,time_valid,control_cycles,commands_accepted,boot_count\n";

int verb_log_dump(Session& s, const std::string& node, const std::string& source, const std::string& out_dir,
                  bool make_plot) {
  const NodeRef n = s.node(node);
  const std::uint8_t src = source == "sample" ? node::kDumpSample : node::kDumpLog;
  (void)s.check_dictionary(n);
  std::ostringstream csv;
  csv << kLogCsvHeader;
  std::uint32_t cursor = 0, span = 0;
  std::size_t rows = 0;
  for (std::size_t guard = 0; guard < 100000; ++guard) {
    const csp::Packet r = s.transact(n, dict::kDumpPort, {src, static_cast<std::uint8_t>(cursor >> 24),
                                     static_cast<std::uint8_t>(cursor >> 16), static_cast<std::uint8_t>(cursor >> 8),
                                     static_cast<std::uint8_t>(cursor)});
    if (r.length < node::kLogReplyHeader || r.data[0] != src) {
      throw CommError("protocol", "dump " + source + ": malformed reply");
    }
    if (r.data[1] != 0u) {
      throw CommError("nack", "dump " + source + ": refused by the node: " + dict::to_string(static_cast<dict::Reason>(r.data[1])));
    }
    const std::uint32_t next = node::get_be(r.data + 2, 4);
    span = node::get_be(r.data + 6, 4);
    const std::size_t k = r.data[10];
    if (r.length != node::kLogReplyHeader + k * node::kLogWireRecord || next < cursor) {
      throw CommError("protocol", "dump " + source + ": reply length/cursor inconsistent");
    }
    for (std::size_t i = 0; i < k; ++i) {
      const std::uint8_t* rec = r.data + node::kLogReplyHeader + i * node::kLogWireRecord;
      csv << csv_row(node::get_be(rec, 4), node::decode_log(rec + 4));
    }
    rows += k;
    if (next >= span || next == cursor) {
      break;
    }
    cursor = next;
  }
  if (out_dir.empty() || out_dir == "-") {
    if (s.opt.json) {
      s.emit({{"node", n.name}, {"source", source}, {"rows", rows}, {"span_slots", span}, {"csv", csv.str()}}, "");
    } else {
      std::cout << csv.str();
    }
    return kExitOk;
  }
  ::mkdir(out_dir.c_str(), 0755);
  const std::string base = out_dir + "/" + n.name + "_" + source;
  std::ofstream f(base + ".csv");
  f << csv.str();
  f.close();
  if (!f) {
    throw UsageError("dump: cannot write " + base + ".csv");
  }
  std::string note;
  const std::string png = make_plot && rows > 0 ? plot(base + ".csv", base + ".png", note) : "";
  nlohmann::json j{{"node", n.name}, {"source", source}, {"rows", rows}, {"span_slots", span}, {"csv", base + ".csv"}};
  j["plot"] = png.empty() ? nlohmann::json(nullptr) : nlohmann::json(png);
  std::string text = std::to_string(rows) + " " + source + " records from " + n.name + " written to " + base + ".csv";
  if (!png.empty()) {
    text += ", plot " + png;
  } else if (!note.empty()) {
    j["plot_note"] = note;
    text += " (" + note + ")";
  }
  s.emit(j, text);
  return kExitOk;
}

}  // namespace adcs::ground
