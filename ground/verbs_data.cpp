// Data verbs: watch (live telemetry), dump (buffer to CSV), time-sync, tle-upload.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "ground/errors.hpp"
#include "ground/session.hpp"

namespace adcs::ground {
namespace {

volatile std::sig_atomic_t g_watch_stop = 0;
void on_sigint(int /*sig*/) { g_watch_stop = 1; }

/// "not run", "ok" or the failed gyro checks, e.g. "x stuck, y noise" (telemetry diag_gyro).
std::string diag_gyro_text(std::uint32_t b) {
  if ((b & 0x8000U) == 0) return "not run";
  static const char* const kCheck[] = {"unreadable", "offset", "noise", "stuck"};
  std::string t;
  for (int c = 0; c < 4; ++c) {
    for (int a = 0; a < 3; ++a) {
      if (((b >> (3 * c + a)) & 1U) == 0) continue;
      t += (t.empty() ? "" : ", ") + std::string(1, static_cast<char>('x' + a)) + " " + kCheck[c];
    }
  }
  return t.empty() ? "ok" : t;
}

nlohmann::json decode_telemetry(const csp::Packet& r, std::string& text) {
  nlohmann::json j = nlohmann::json::object();
  std::size_t off = 1;
  for (const dict::FieldSpec& f : dict::kTelemetry) {
    if (off + dict::wire_size(f.type) > r.length) {
      throw CommError("protocol", "telemetry frame too short (" + std::to_string(r.length) + " bytes)");
    }
    const dict::Value v = dict::load_value(f.type, r.data + off);
    off += dict::wire_size(f.type);
    j[f.name] = value_number(f.type, v);
    char line[128];
    std::string val = value_text(f.type, v);
    if (std::string(f.name) == "state" && v.i >= 0 && static_cast<std::size_t>(v.i) < dict::kNumStates) {
      val += std::string(" (") + dict::kStateNames[v.i] + ")";
      j["state_name"] = dict::kStateNames[v.i];
    }
    // DIAGNOSTICS result table (docs/MODES.md): masks in hex, the verdict and the failed checks by name.
    if (std::string(f.unit) == "bitmask") {
      char hex[24];
      std::snprintf(hex, sizeof hex, "0x%llX", static_cast<unsigned long long>(v.i));
      val = hex;
    }
    if (std::string(f.name) == "diag_result" && v.i >= 0 && v.i <= 3) {
      static const char* const kVerdict[] = {"none", "pass", "recovered", "no working set"};
      val += std::string(" (") + kVerdict[v.i] + ")";
      j["diag_result_name"] = kVerdict[v.i];
    }
    if (std::string(f.name) == "diag_gyro") {
      const std::string failed = diag_gyro_text(static_cast<std::uint32_t>(v.i));
      val += " (" + failed + ")";
      j["diag_gyro_text"] = failed;
    }
    std::snprintf(line, sizeof line, "  %-20s %16s %s\n", f.name, val.c_str(),
                  std::string(f.unit) == "-" ? "" : f.unit);
    text += line;
  }
  return j;
}

}  // namespace

int verb_watch(Session& s, const std::string& node, double period_s, int count) {
  const NodeRef n = s.node(node);
  (void)s.check_dictionary(n);
  std::signal(SIGINT, on_sigint);
  for (int i = 0; (count <= 0 || i < count) && g_watch_stop == 0; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const csp::Packet r = s.transact(n, dict::kTelemetryPort, {dict::kTelemetryRequest});
    if (r.length < 1u || r.data[0] != dict::kTelemetryRequest) {
      throw CommError("protocol", "malformed telemetry reply");
    }
    std::string text;
    nlohmann::json j = decode_telemetry(r, text);
    j["node"] = n.name;
    j["sample"] = i;
    if (s.opt.json) {
      std::cout << j.dump() << std::endl;
    } else {
      // Refresh in place: cursor home + clear screen (ANSI), then the table.
      std::cout << "\033[H\033[J" << n.name << " telemetry (sample " << i << ", every " << period_s
                << " s, Ctrl-C to stop)\n" << text << std::flush;
    }
    if (count <= 0 || i + 1 < count) {
      std::this_thread::sleep_until(t0 + std::chrono::duration<double>(period_s));
    }
  }
  return kExitOk;
}

int verb_dump(Session& s, const std::string& node, const std::string& buffer, const std::string& out) {
  const NodeRef n = s.node(node);
  const dict::BufferSpec& b = find_buffer(buffer);
  (void)s.check_dictionary(n);
  std::ostringstream csv;
  for (std::size_t c = 0; c < b.n_cols; ++c) {
    csv << (c ? "," : "") << dict::kTelemetry[dict::kBufferColumns[b.first_col + c]].name;
  }
  csv << "\n";
  std::size_t row = 0, total = 0;
  for (std::size_t guard = 0; guard < 1000; ++guard) {
    const csp::Packet r = s.transact(n, dict::kDumpPort, {b.id, static_cast<std::uint8_t>(row >> 8), static_cast<std::uint8_t>(row)});
    if (r.length < 2u || r.data[0] != b.id) {
      throw CommError("protocol", "dump: malformed reply");
    }
    if (r.data[1] != 0u) {
      throw CommError("nack", std::string("dump: refused by the node: ") + dict::to_string(static_cast<dict::Reason>(r.data[1])));
    }
    if (r.length < 7u) {
      throw CommError("protocol", "dump: reply too short");
    }
    total = dict::load_be(r.data + 4, 2);
    const std::size_t k = r.data[6];
    std::size_t off = 7;
    for (std::size_t i = 0; i < k; ++i) {
      for (std::size_t c = 0; c < b.n_cols; ++c) {
        const dict::FieldSpec& f = dict::kTelemetry[dict::kBufferColumns[b.first_col + c]];
        if (off + dict::wire_size(f.type) > r.length) {
          throw CommError("protocol", "dump: row data too short");
        }
        csv << (c ? "," : "") << value_text(f.type, dict::load_value(f.type, r.data + off));
        off += dict::wire_size(f.type);
      }
      csv << "\n";
    }
    row += k;
    if (k == 0 || row >= total) {
      break;
    }
  }
  if (out.empty() || out == "-") {
    if (s.opt.json) {
      s.emit({{"node", n.name}, {"buffer", b.name}, {"rows", row}, {"csv", csv.str()}}, "");
    } else {
      std::cout << csv.str();
    }
  } else {
    std::ofstream f(out);
    f << csv.str();
    if (!f) {
      throw UsageError("dump: cannot write " + out);
    }
    s.emit({{"node", n.name}, {"buffer", b.name}, {"rows", row}, {"file", out}},
           std::to_string(row) + " rows of " + b.name + " from " + n.name + " written to " + out);
  }
  return kExitOk;
}

int verb_time_sync(Session& s, const std::string& node) {
  const NodeRef n = s.node(node);
  const dict::CommandSpec& c = find_command("TIME_SYNC");
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const long long ms = std::chrono::duration_cast<std::chrono::milliseconds>(now).count();
  const auto unix_s = static_cast<std::uint32_t>(ms / 1000);
  const auto msr = static_cast<std::uint16_t>(ms % 1000);
  std::vector<std::uint8_t> req{c.id, static_cast<std::uint8_t>(unix_s >> 24), static_cast<std::uint8_t>(unix_s >> 16),
                                static_cast<std::uint8_t>(unix_s >> 8), static_cast<std::uint8_t>(unix_s),
                                static_cast<std::uint8_t>(msr >> 8), static_cast<std::uint8_t>(msr)};
  const std::vector<dict::Value> rep = run_command(s, n, c, req);
  const long long prev_ms = rep.size() == 2 ? rep[0].i * 1000 + rep[1].i : 0;
  nlohmann::json j{{"node", n.name}, {"unix_s", unix_s}, {"ms", msr}, {"node_had_time", prev_ms != 0}};
  std::string text = n.name + " clock set to " + std::to_string(unix_s) + "." + std::to_string(1000 + msr).substr(1) + " s UTC";
  if (prev_ms != 0) {
    j["previous_offset_ms"] = prev_ms - ms;  // node minus ground at the request (one-way delay included)
    text += "; it was off by " + std::to_string(prev_ms - ms) + " ms";
  } else {
    text += "; it had no time before";
  }
  s.emit(j, text);
  return kExitOk;
}

int verb_tle_upload(Session& s, const std::string& node, const std::string& file) {
  const NodeRef n = s.node(node);
  const dict::CommandSpec& c = find_command("TLE_UPLOAD");
  std::ifstream in(file);
  if (!in) {
    throw UsageError("tle-upload: cannot read " + file);
  }
  std::string line, l1, l2;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) {
      line.pop_back();
    }
    if (line.rfind("1 ", 0) == 0 && l1.empty()) {
      l1 = line;
    } else if (line.rfind("2 ", 0) == 0 && !l1.empty() && l2.empty()) {
      l2 = line;
    }
  }
  if (l1.size() != dict::kTleLineLen || l2.size() != dict::kTleLineLen) {
    throw UsageError("tle-upload: " + file + " needs a line '1 ...' and a line '2 ...' of 69 characters each");
  }
  std::vector<std::uint8_t> req{c.id};
  req.insert(req.end(), l1.begin(), l1.end());
  req.insert(req.end(), l2.begin(), l2.end());
  const std::vector<dict::Value> rep = run_command(s, n, c, req);
  const long long year = rep.size() > 0 ? rep[0].i : 0;
  const long long day = rep.size() > 1 ? rep[1].i : 0;
  char b[160];
  std::snprintf(b, sizeof b, "TLE accepted by %s: epoch year %02lld day %lld.%03lld", n.name.c_str(), year,
                day / 1000, day % 1000);
  s.emit({{"node", n.name}, {"result", "ok"}, {"epoch_year", year}, {"epoch_day", static_cast<double>(day) / 1000.0}}, b);
  return kExitOk;
}

}  // namespace adcs::ground
