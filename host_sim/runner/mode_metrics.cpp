#include "host_sim/runner/mode_metrics.hpp"

#include <algorithm>
#include <limits>

namespace adcs::sim {

nlohmann::ordered_json timeline_json(const std::vector<ModeTransition>& tl) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const ModeTransition& m : tl) a.push_back({m.t_s, m.mode, m.cause});
  return a;
}

double first_detumble_s(const std::vector<ModeTransition>& tl) {
  for (const ModeTransition& m : tl) {
    if (m.mode == "detumble") return m.t_s;
  }
  return -1.0;
}

double worst_resume_s(const std::vector<ModeTransition>& tl) {
  double worst = -1.0;
  bool started = false;
  for (std::size_t i = 0; i < tl.size(); ++i) {
    if (tl[i].mode == "detumble") started = true;
    if (!started || tl[i].mode != "off" || i + 1 >= tl.size()) continue;
    const double t_on = tl[i + 1].t_s;  // the boot entry (OFF -> DIAGNOSTICS) at power-on
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t k = i + 1; k < tl.size() && tl[k].mode != "off"; ++k) {
      if (tl[k].mode == "detumble") {
        dt = tl[k].t_s - t_on;
        break;
      }
    }
    worst = std::max(worst, dt);
  }
  return worst;
}

void ModeMetrics::update(const std::vector<std::unique_ptr<FirmwareNode>>& nodes) {
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    for (std::size_t b = a + 1; b < nodes.size(); ++b) {
      const drivers::ActuationWindow wa = nodes[a]->window();
      const drivers::ActuationWindow wb = nodes[b]->window();
      if (!wa.valid || !wb.valid || wa.enable_mask == 0 || wb.enable_mask == 0) continue;
      if (wa.t_on_us < wb.t_off_us && wb.t_on_us < wa.t_off_us) ++double_driven_;
    }
  }
}

void ModeMetrics::write_board(nlohmann::ordered_json& fw, const FirmwareNode& n) {
  fw["mode_timeline"] = timeline_json(n.transitions());
  fw["resets"] = n.resets();
  fw["watchdog_resets"] = n.watchdog_resets();
  fw["faults_detected"] = n.faults_detected();
  nlohmann::ordered_json f = nlohmann::ordered_json::array();
  for (const FdiRecord& r : n.fdi_events()) {
    f.push_back({r.t_s, static_cast<int>(r.event.kind), r.event.unit, r.event.detail});
  }
  fw["fdi_events"] = f;  // [t_s, kind (modes::FdiEventKind), unit/driver, detail]
  if (const fw::ModeCore* c = n.mode_core()) {
    fw["boot_count"] = c->persist().boot_count;
    fw["last_reset_cause"] = c->persist().last_reset_cause;
    const fw::DiagReport& d = c->diag_report();  // the last DIAGNOSTICS result table (telemetry diag_*)
    fw["diagnostics"] = {{"t_s", d.t_s},           {"result", d.result},   {"mag", d.mag},
                         {"coil_pass", d.coil_pass}, {"coil_fail", d.coil_fail}, {"gyro", d.gyro},
                         {"sun", d.sun},           {"gyro_faults", c->supervisor().gyro_failed()}};
  }
}

void ModeMetrics::write(nlohmann::ordered_json& j, const std::vector<std::unique_ptr<FirmwareNode>>& nodes) const {
  using J = nlohmann::ordered_json;
  if (nodes.empty()) {
    j["mode_timeline"] = J::array();
    j["time_to_detumble_start_s"] = nullptr;
    j["detumble_resume_max_s"] = nullptr;
  } else {
    const auto& tl = nodes.front()->transitions();
    j["mode_timeline"] = timeline_json(tl);
    const double t = first_detumble_s(tl);
    j["time_to_detumble_start_s"] = t >= 0.0 ? J(t) : J(nullptr);
    const double r = worst_resume_s(tl);
    j["detumble_resume_max_s"] = r == std::numeric_limits<double>::infinity() ? J("never") : r >= 0.0 ? J(r) : J(nullptr);
  }
  std::uint64_t faults = 0, resets = 0;
  for (const auto& n : nodes) {
    faults += n->faults_detected();
    resets += n->resets();
  }
  j["faults_detected"] = faults;
  j["resets"] = resets;
  j["coils_double_driven_periods"] = double_driven_;
}

}  // namespace adcs::sim
