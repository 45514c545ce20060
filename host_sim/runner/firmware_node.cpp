#include "host_sim/runner/firmware_node.hpp"

#include <stdexcept>

#include "firmware/adcs1/adcs1_app.hpp"
#include "firmware/adcs2/adcs2_app.hpp"
#include "host_sim/devices/sim_clock.hpp"

namespace adcs::sim {
namespace {

template <class App>
class Node final : public FirmwareNode {
 public:
  Node(const char* name, double power_mW) : name_(name), power_mW_(power_mW), app_(clock_) {
    if (!ok(app_.init())) throw std::runtime_error(std::string(name) + ": init failed");
  }
  const char* name() const override { return name_; }
  void poll_at(TimeUs t_us) override {
    clock_.set_time_us(t_us);
    app_.poll();
  }
  double board_power_mW() const override { return power_mW_; }
  std::uint32_t control_cycles() const override { return app_.counters().control_cycles; }

 private:
  const char* name_;
  double power_mW_;
  SimClock clock_;
  App app_;
};

}  // namespace

std::unique_ptr<FirmwareNode> make_firmware_node(const std::string& board, const Scenario& s) {
  if (board == "adcs1") return std::make_unique<Node<fw::Adcs1App>>("adcs1", s.adcs1_board_mW);
  if (board == "adcs2") return std::make_unique<Node<fw::Adcs2App>>("adcs2", s.adcs2_board_mW);
  throw std::invalid_argument("unknown board '" + board + "'");
}

}  // namespace adcs::sim
