// Scenario [[commands]] (docs/SCENARIOS.md "Commands"): telecommands applied by the runner at
// t_s through the entry points the telecommand dispatcher uses on a board — mode requests via
// ModeCore::request() (Table H.1 checks apply: a rejected request is recorded, not forced),
// point_ref via ModeCore::apply_config() (persisted config unchanged, takes effect at once).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/stamped.hpp"
#include "host_sim/runner/firmware_node.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace adcs::sim {

class CommandSchedule {
 public:
  explicit CommandSchedule(std::vector<Command> commands) : cmds_(std::move(commands)) {}
  /// Applies the commands due at or before t_us (each once; a rejected one again every 10 s
  /// until its retry_until_s).
  void apply(TimeUs t_us, std::vector<std::unique_ptr<FirmwareNode>>& nodes);
  /// summary "commands": [[t_s, board, name, args/value, result], ...]
  nlohmann::ordered_json results() const { return log_; }

 private:
  std::vector<Command> cmds_;
  nlohmann::ordered_json log_ = nlohmann::ordered_json::array();
};

}  // namespace adcs::sim
