#include "host_sim/node/app_node.hpp"

namespace adcs::node {

AppNode::AppNode(hal::CanController& can, fw::ModeCore& core, const NodeConfig& cfg, const csp::IdentInfo& ident,
                 fw::OrbitInputs* orbit)
    : target_(core), node_(can, target_, cfg, ident) {
  target_.set_orbit_inputs(orbit);
}

AppNode::~AppNode() = default;

Status AppNode::init() { return node_.init(); }

Status AppNode::provision_key(std::uint8_t key_id, const std::uint8_t* key) { return node_.provision_key(key_id, key); }

Status AppNode::attach_log(hal::ExternalFlash& flash, const modes::RingLogConfig& cfg, std::uint32_t period_ms) {
  return node_.attach_log(flash, cfg, period_ms);
}

void AppNode::set_app_counters(const fw::AppCounters* app) { node_.set_app_counters(app); }

void AppNode::step(std::uint64_t now_us, const modes::RateInput& rate, const LogInputs& in) {
  target_.set_rate(rate);
  node_.set_log_inputs(in);
  node_.step(now_us);
}

const NodeCore& AppNode::node() const { return node_; }

}  // namespace adcs::node
