#include "host_sim/runner/command_schedule.hpp"

#include <cmath>

#include "modes/mode_types.hpp"

namespace adcs::sim {
namespace {

modes::Mode mode_of(const std::string& s) {
  if (s == "pointing") return modes::Mode::Pointing;
  if (s == "detumble") return modes::Mode::Detumble;
  if (s == "standby") return modes::Mode::Standby;
  return modes::Mode::Idle;  // the scenario reader accepts only these four names
}

std::string apply_one(const Command& c, TimeUs t_us, fw::ModeCore& core) {
  if (c.name == "mode") {
    const modes::CommandResult r = core.request(t_us, mode_of(c.args));
    return r.accepted ? "accepted" : std::string("rejected: ") + modes::to_string(r.reason);
  }
  modes::ConfigParams p = core.config();
  p.point_ref = static_cast<std::uint8_t>(std::lround(c.value));
  return ok(core.apply_config(p)) ? "accepted" : "rejected: invalid config";
}

}  // namespace

void CommandSchedule::apply(TimeUs t_us, std::vector<std::unique_ptr<FirmwareNode>>& nodes) {
  constexpr double kRetry_s = 10.0;  // the ground re-sends a rejected command (retry_until_s)
  for (Command& c : cmds_) {
    if (c.t_s < 0.0 || static_cast<TimeUs>(std::llround(c.t_s * 1e6)) > t_us) continue;
    bool accepted = true;
    for (auto& n : nodes) {
      if (!c.board.empty() && c.board != n->name()) continue;
      fw::ModeCore* core = n->mode_core();
      const std::string res = core != nullptr ? apply_one(c, t_us, *core) : "rejected: unpowered";
      accepted = accepted && res == "accepted";
      log_.push_back({static_cast<double>(t_us) * 1e-6, n->name(), c.name, c.name == "mode" ? nlohmann::ordered_json(c.args) : nlohmann::ordered_json(c.value), res});
    }
    c.t_s = (!accepted && c.t_s + kRetry_s <= c.retry_until_s) ? c.t_s + kRetry_s : -1.0;  // -1: done
  }
}

}  // namespace adcs::sim
