#include "host_sim/runner/bus_node.hpp"

#include <poll.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "can_protocol/dictionary/dictionary_gen.hpp"

#ifndef ADCS_FW_VERSION_STR
#define ADCS_FW_VERSION_STR "0.0.0"
#define ADCS_FW_VERSION_NUM 0
#endif

namespace adcs::sim {
namespace {

constexpr double kMdegPerRad = 180000.0 / M_PI;

std::int16_t sat16(double v) {
  return static_cast<std::int16_t>(std::lround(std::clamp(v, -32767.0, 32767.0)));
}

}  // namespace

BusNodeConfig bus_node_config(const std::string& board, int address, csp::Version v) {
  const dict::NodeSpec* spec = nullptr;
  for (const dict::NodeSpec& n : dict::kNodes)
    if (board == n.name && n.mask != 0U) spec = &n;
  if (spec == nullptr) throw std::invalid_argument("board '" + board + "' is not in the dictionary");
  BusNodeConfig c;
  c.node.version = v;
  c.node.address = static_cast<std::uint16_t>(address >= 0 ? address : spec->address);
  c.node.board = spec->mask == dict::node::kAdcs1Mask ? modes::Board::Adcs1 : modes::Board::Adcs2;
  c.node.task_names = "main loop: csp poll, control 10 Hz, slow 1 Hz";
  c.ident.hostname = spec->name;
  c.ident.model = "adcs host node";
  c.ident.revision = ADCS_FW_VERSION_STR;
  c.ident.date = __DATE__;
  c.ident.time = __TIME__;
  c.ident.firmware_version = ADCS_FW_VERSION_NUM;
  c.ident.dictionary_hash = dict::kDictionaryHash;
  return c;
}

BusNode::BusNode(FirmwareNode& fw, hal::CanController& can, const BusNodeConfig& cfg)
    : fw_(fw), can_(can), cfg_(cfg) {
  cfg_.node.root_key = cfg_.keys.has_root ? cfg_.keys.root.data() : nullptr;
}

void BusNode::rebuild(TimeUs /*t_us*/) {
  node_.reset();
  boots_seen_ = fw_.boots();
  fw::ModeCore* core = fw_.mode_core();
  if (core == nullptr) return;
  node_.emplace(can_, *core, cfg_.node, cfg_.ident, fw_.orbit_inputs());  // ADCS2's application, ADCS1: none
  status_ = node_->init() == Status::InvalidArgument ? Status::InvalidArgument : Status::Ok;
  if (ok(status_) && cfg_.keys.session_id != 0U) status_ = node_->provision_key(cfg_.keys.session_id, cfg_.keys.session.data());
  node_->set_app_counters(fw_.app_counters());
  if (ok(status_) && cfg_.ring_log) {
    // One-orbit ring log (H.2.4: ADCS1 ≈1.3 MB at 10 Hz, ADCS2 ≈1 MB at 1 Hz) in the board's flash.
    const bool adcs1 = cfg_.node.board == modes::Board::Adcs1;
    hal::ExternalFlash& flash = fw_.board().flash();
    const modes::RingLogConfig lc{0, modes::log_sectors_for(adcs1 ? 1300000U : 1000000U, flash.sector_size())};
    status_ = node_->attach_log(flash, lc, adcs1 ? 100U : 1000U);
  }
}

node::LogInputs BusNode::log_inputs() {
  node::LogInputs in;
  for (int u = 0; u < 2; ++u) {
    const drivers::MagCounts c = fw_.mag_counts(u);
    in.mag_valid[u] = c.valid;
    for (int k = 0; k < 3; ++k) in.mag_counts[u][k] = sat16(c.b_B[k]);
  }
  const fw::DetumbleTelemetry& tm = fw_.telemetry();
  for (int k = 0; k < 3; ++k) in.dipole_e4Am2[k] = sat16(tm.m_B_uAm2[k] * 1e-2);
  if (const fw::ModeCore* mc = fw_.mode_core()) in.faults = mc->supervisor().faults();
  if (const fw::EstimationTask* e = fw_.estimation()) {
    const auto& o = e->output();
    in.est_valid = o.valid;
    const math::Quatf& q = o.value.q_BN;
    const float qs[4] = {q.w, q.x, q.y, q.z};
    for (int k = 0; k < 4; ++k) in.q_BN_q15[k] = sat16(qs[k] * 32767.0);
    for (int k = 0; k < 3; ++k) in.omega_BN_B_mdps[k] = sat16(o.value.omega_BN_B[k] * kMdegPerRad);
    const float* r = e->telemetry().residual;
    in.residual_mag_mrad = sat16(std::sqrt(r[3] * r[3] + r[4] * r[4] + r[5] * r[5]) * 1000.0);
  }
  return in;
}

node::Request BusNode::step(TimeUs t_us) {
  if (fw_.boots() != boots_seen_ || (fw_.mode_core() == nullptr) != !node_) rebuild(t_us);
  if (!node_) return node::Request::None;
  node_->step(static_cast<std::uint64_t>(t_us), fw_.rate(), log_inputs());
  return node_->node().pending_request();
}

SimBus::SimBus(const std::string& spec, std::vector<std::unique_ptr<FirmwareNode>>& nodes, const Scenario& /*sc*/,
               const BusKeys& keys)
    : nodes_(nodes), spec_(spec) {
  for (auto& n : nodes_) {
    std::string err;
    auto be = hal::open_can_backend(spec, err);
    if (!be) throw std::runtime_error("cannot open bus '" + spec + "': " + err);
    BusNodeConfig cfg = bus_node_config(n->name(), -1, csp::Version::V2);
    cfg.keys = keys;
    bus_nodes_.push_back(std::make_unique<BusNode>(*n, *be, cfg));
    backends_.push_back(std::move(be));
  }
}

void SimBus::step(TimeUs t_us) {
  for (std::size_t i = 0; i < bus_nodes_.size(); ++i) {
    const node::Request r = bus_nodes_[i]->step(t_us);
    if (r != node::Request::None) nodes_[i]->reset(t_us, modes::ResetCause::Software);
    if (!ok(bus_nodes_[i]->status())) {
      throw std::runtime_error(std::string(bus_nodes_[i]->name()) + ": CSP node set-up failed (" +
                               to_string(bus_nodes_[i]->status()) + ")");
    }
  }
}

void SimBus::serve_until(std::chrono::steady_clock::time_point until, TimeUs t_us) {
  std::vector<pollfd> fds;
  for (const auto& b : backends_) fds.push_back({b->fd(), POLLIN, 0});
  for (;;) {  // bounded by the wall-clock deadline
    const auto left = until - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) return;
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(left).count();
    (void)::poll(fds.data(), fds.size(), static_cast<int>(std::min<long long>(5, std::max<long long>(ms, 0))));
    step(t_us);
  }
}

std::string SimBus::describe() const {
  std::string s;
  for (const auto& b : bus_nodes_) {
    if (!s.empty()) s += ",";
    s += std::string(b->name()) + "@" + std::to_string(b->address());
  }
  return s + " on " + (backends_.empty() ? spec_ : backends_.front()->describe());
}

}  // namespace adcs::sim
