// What the telecommand dispatcher (modes/tc_dispatch.hpp) acts on in a bare CSP node: the
// parameter store records (Table H.2 config, TEST sequence), the on-board UTC, the last TLE
// (strictly parsed by estimation/sgp4), SAMPLE requests for NodeCore, test_gain in RAM.
// Flight code. Host code must not touch it directly (polymorphic, compiled without RTTI).
#pragma once
#include <cstdint>

#include "host_sim/node/node_state.hpp"
#include "modes/param_store.hpp"
#include "modes/tc_dispatch.hpp"

namespace adcs::node {

class NodeTarget final : public modes::TcTarget {
 public:
  NodeTarget(modes::ParamStore& store, NodeState& st) : store_(store), st_(st) {}
  /// Read the config and TEST sequence records (after store.init()).
  void load();

  const modes::ConfigParams& config() const override { return cfg_; }
  Status write_config(const modes::ConfigParams& c) override;
  const modes::TestSequence& test_sequence() const override { return seq_; }
  Status write_test_sequence(const modes::TestSequence& s) override;
  void driver_override(std::uint8_t driver, bool enabled) override;
  void start_sample(std::uint16_t duration_s) override;
  std::uint64_t time_sync(std::uint64_t unix_ms) override;
  modes::TleUpload upload_tle(const std::uint8_t* lines) override;
  modes::RateInput rate() const override { return rate_; }
  bool extra_param(std::uint8_t id, dict::Value& v) const override;
  Status set_extra_param(std::uint8_t id, const dict::Value& v) override;

  void set_now(std::uint64_t now_us) { now_us_ = now_us; }
  void set_rate(const modes::RateInput& w) { rate_ = w; }
  void set_firmware_version(std::uint32_t v) { firmware_version_ = v; }

 private:
  modes::ParamStore& store_;
  NodeState& st_;
  modes::ConfigParams cfg_{};
  modes::TestSequence seq_{};
  modes::RateInput rate_{};
  std::uint64_t now_us_ = 0;
  std::uint32_t firmware_version_ = 0;
};

}  // namespace adcs::node
