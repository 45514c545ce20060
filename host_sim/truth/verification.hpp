// Self-checks of the truth model that are too long for a unit test under the sanitisers;
// `./adcs verify` calls them in a release build. The unit tests run the same functions over
// shorter spans.
#pragma once
#include "common/math/types.hpp"
#include "host_sim/truth/rigid_body.hpp"

namespace adcs::sim {

struct TorqueFreeResult {
  double max_momentum_error = 0.0;  //!< [-] max over the run of |H_N(t) − H_N(0)| / |H_N(0)|
  double max_energy_error = 0.0;    //!< [-] max over the run of |E(t) − E(0)| / E(0)
  long steps = 0;                   //!< outer steps taken
  long substeps = 0;                //!< RKMK4 sub-steps taken
};

/// Propagates torque-free motion from identity attitude and omega0_B for duration [s] in
/// outer steps of dt [s] and reports the conservation errors of momentum (N) and energy.
TorqueFreeResult run_torque_free(const math::Mat3d& J_B, const math::Vec3d& omega0_B, double duration,
                                 double dt = 0.1, const IntegratorSettings& settings = IntegratorSettings{});

/// The validation cases of docs/TRUTH_MODEL.md with AAUSAT3 inertia: 10 deg/s for 10 orbits
/// (58 400 s, limit 1e-6) and 720 deg/s for one day (86 400 s, limit 1e-4), rate along the
/// body direction (1, −2, 3)/√14.
TorqueFreeResult verify_torque_free_10dps_10_orbits();
TorqueFreeResult verify_torque_free_720dps_1_day();

}  // namespace adcs::sim
