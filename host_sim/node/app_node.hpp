// A board application's CSP node as one object: fw::AppTcTarget over the application's
// ModeCore + NodeCore (node_core.hpp). Flight code, every member out of line: host code
// (compiled with RTTI and UBSan's vptr checks) holds it without touching the polymorphic
// target compiled without RTTI (see can_interface.hpp PacketSink).
//   AppNode n(can, app.modes(), cfg, ident, orbit);  n.init();  every pass: n.step(t, rate, log);
#pragma once
#include <cstdint>

#include "firmware/common/app_tc_target.hpp"
#include "host_sim/node/node_core.hpp"

namespace adcs::node {

class AppNode {
 public:
  /// orbit: where an uploaded TLE / TIME_SYNC go (ADCS2's estimation), nullptr: nowhere.
  AppNode(hal::CanController& can, fw::ModeCore& core, const NodeConfig& cfg, const csp::IdentInfo& ident,
          fw::OrbitInputs* orbit);
  // Out of line on purpose: host code must not inline the polymorphic target's destruction.
  ~AppNode();  // NOLINT(performance-trivially-destructible)
  AppNode(const AppNode&) = delete;
  AppNode& operator=(const AppNode&) = delete;

  [[nodiscard]] Status init();
  [[nodiscard]] Status provision_key(std::uint8_t key_id, const std::uint8_t* key);
  [[nodiscard]] Status attach_log(hal::ExternalFlash& flash, const modes::RingLogConfig& cfg, std::uint32_t period_ms);
  void set_app_counters(const fw::AppCounters* app);
  /// One pass at board time now_us with the application's |ω| and log inputs.
  void step(std::uint64_t now_us, const modes::RateInput& rate, const LogInputs& in);
  const NodeCore& node() const;

 private:
  fw::AppTcTarget target_;
  NodeCore node_;
};

}  // namespace adcs::node
