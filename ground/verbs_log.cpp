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

// One CSV row per sample of a record (host_sim/node/log_wire.hpp): the counts are the
// sample's own, the other columns the block's latest values.
std::string csv_rows(std::uint32_t seq, const node::LogBlock& b) {
  std::string out;
  for (std::size_t k = 0; k < b.n; ++k) {
    const std::uint32_t t_ms = b.uptime_ms + static_cast<std::uint32_t>(k) * b.period_ms;
    char m[2][40];
    for (std::size_t u = 0; u < 2u; ++u) {
      const std::int16_t* c = b.mag_counts[k][u];
      const bool ok = c[0] != node::kMagInvalid;
      std::snprintf(m[u], sizeof m[u], "%d,%d,%d,%d", ok ? 1 : 0, ok ? c[0] : 0, ok ? c[1] : 0, ok ? c[2] : 0);
    }
    char r[400];
    std::snprintf(r, sizeof r,
                  "%u,%zu,%u.%03u,%u,%u,%s,%u,%d,%d,%d,%s,%s,%.5f,%.5f,%.5f,%.5f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f\n", seq, k,
                  t_ms / 1000u, t_ms % 1000u, b.unix_s, b.mode, mode_name(b.mode).c_str(), b.faults, b.rate_valid ? 1 : 0,
                  b.time_valid ? 1 : 0, b.est_valid ? 1 : 0, m[0], m[1], b.q_BN_q15[0] / 32767.0, b.q_BN_q15[1] / 32767.0,
                  b.q_BN_q15[2] / 32767.0, b.q_BN_q15[3] / 32767.0, b.omega_BN_B_mdps[0] / 1000.0,
                  b.omega_BN_B_mdps[1] / 1000.0, b.omega_BN_B_mdps[2] / 1000.0, b.dipole_e4Am2[0] * 1e-4,
                  b.dipole_e4Am2[1] * 1e-4, b.dipole_e4Am2[2] * 1e-4);
    out += r;
  }
  return out;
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
    "seq,sample,uptime_s,unix_s,mode,mode_name,faults,rate_valid,time_valid,est_valid,"
    "mag0_valid,mag0_x,mag0_y,mag0_z,mag1_valid,mag1_x,mag1_y,mag1_z,q_w,q_x,q_y,q_z,"
    "omega_x_dps,omega_y_dps,omega_z_dps,dipole_x_Am2,dipole_y_Am2,dipole_z_Am2\n";

int verb_log_dump(Session& s, const std::string& node, const std::string& source, const std::string& out_dir,
                  bool make_plot) {
  const NodeRef n = s.node(node);
  const std::uint8_t src = source == "sample" ? node::kDumpSample : node::kDumpLog;
  (void)s.check_dictionary(n);
  std::ostringstream csv;
  csv << kLogCsvHeader;
  std::uint32_t cursor = 0, span = 0;
  std::size_t rows = 0, records = 0;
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
      const node::LogBlock b = node::decode_block(rec + 4);
      csv << csv_rows(node::get_be(rec, 4), b);
      rows += b.n;
    }
    records += k;
    if (next >= span || next == cursor) {
      break;
    }
    cursor = next;
  }
  if (out_dir.empty() || out_dir == "-") {
    if (s.opt.json) {
      s.emit({{"node", n.name}, {"source", source}, {"rows", rows}, {"records", records}, {"span_slots", span}, {"csv", csv.str()}}, "");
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
  nlohmann::json j{{"node", n.name}, {"source", source}, {"rows", rows}, {"records", records}, {"span_slots", span}, {"csv", base + ".csv"}};
  j["plot"] = png.empty() ? nlohmann::json(nullptr) : nlohmann::json(png);
  std::string text = std::to_string(rows) + " samples in " + std::to_string(records) + " " + source + " records from " + n.name + " written to " + base + ".csv";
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
