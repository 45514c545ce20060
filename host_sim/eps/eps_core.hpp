// A small EPS for the simulation (issue F deliverable 7; seed 001 §3.6.1 OFF, Table H.1
// ADCS_ON / ADCS_OFF / ADCS_SET_DEFAULT): power switches for ADCS1 and ADCS2 and the default
// board, kept in the EPS's own EEPROM (parameter store, same three-copy records as the ADCS
// boards: ConfigParams::default_adcs). Telecommands on the dictionary port 10, authenticated
// like the ADCS boards' (modes/tc_auth.hpp; EPS_STATUS is open). At power-up the EPS switches
// the default board on ("Per default the EPS turns on the ADCS1 ... A settable variable in
// the EPS EEPROM determines if the EPS should start ADCS1 or ADCS2 per default").
// Host code (simulation of another subsystem); the switching itself is a PowerSwitch.
#pragma once
#include <cstdint>
#include <vector>

#include "can_protocol/dictionary/decoder.hpp"
#include "hal/nvm.hpp"
#include "modes/param_store.hpp"
#include "modes/tc_auth.hpp"

namespace adcs::sim {

/// Board power outputs (boards 1 = ADCS1, 2 = ADCS2).
class PowerSwitch {
 public:
  virtual ~PowerSwitch() = default;
  virtual void set(int board, bool on) = 0;
};

struct EpsCounters {
  std::uint32_t accepted = 0;
  std::uint32_t rejected = 0;
  std::uint32_t auth_refused = 0;
  std::uint16_t switch_events = 0;
};

class EpsCore {
 public:
  EpsCore(hal::Nvm& nvm, PowerSwitch& sw);
  /// Load the EEPROM and power the default board.
  Status init();
  /// Integration-time provisioning of the session key (as NodeCore::provision_key).
  Status provision_key(std::uint8_t key_id, const std::uint8_t* key);
  /// Port 10 request; reply = [cmd id][reason][detail][powered][default][...] or reason text.
  void command(const modes::TcFrame& f, std::vector<std::uint8_t>& reply);

  std::uint8_t powered() const { return powered_; }  //!< bit 0 ADCS1, bit 1 ADCS2
  std::uint8_t default_adcs() const { return default_; }
  const EpsCounters& counters() const { return n_; }

 private:
  void power(int board, bool on);
  Status set_default(std::uint8_t board);

  modes::ParamStore store_;
  modes::TcAuthenticator auth_;
  PowerSwitch& sw_;
  std::uint8_t powered_ = 0;
  std::uint8_t default_ = 1;
  EpsCounters n_{};
};

}  // namespace adcs::sim
