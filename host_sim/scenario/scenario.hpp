// A simulation scenario: everything a run needs, read from a TOML file (docs/SCENARIOS.md
// documents every key). load_scenario() applies --set overrides and, for a Monte Carlo run,
// the dispersions; every unknown key is an error naming file, line and key.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/math/quaternion.hpp"
#include "common/math/types.hpp"
#include "host_sim/env/environment_model.hpp"
#include "host_sim/truth/rigid_body.hpp"
#include "host_sim/truth/spacecraft_config.hpp"

namespace adcs::sim {

/// Sensor error parameters (consumed by the device models; recorded in the summary).
struct SensorErrors {
  math::Vec3d mag_bias_nT = math::Vec3d::Zero();  //!< [nT] magnetometer bias, sensor axes
  double mag_noise_deg = 3.0;                     //!< [deg] angular noise 1σ (seed 001 §4.6.1)
  double mag_noise_nT = 0.0;                      //!< [nT] per-axis 1σ; > 0 replaces the angular noise
  math::Vec3d mag_misalignment_deg = math::Vec3d::Zero();  //!< [deg] mounting rotation (rot. vector)
  math::Vec3d gyro_bias_deg_s = math::Vec3d::Zero();       //!< [deg/s]
  double gyro_noise_deg_s = 0.2;                           //!< [deg/s] 1σ (seed 001 §4.6.3)
};

struct ActuatorErrors {
  double coil_temp_C = 30.0;                      //!< [°C] coil temperature (resistance)
  math::Vec3d dipole_scale = math::Vec3d::Ones(); //!< [-] per-axis dipole scale factor
  bool axis_lost[3] = {false, false, false};      //!< every coil of the axis open (seed Table 7.2)
};

/// Which B-dot configuration the boards run (control/bdot BdotConfig presets).
enum class BdotPreset { kDesigned, kSeed };

/// Detumble scoring (summary metrics detumble_time_s, energy_to_detumble_mWh, ...).
struct DetumbleScoring {
  double threshold_deg_s = 0.3;  //!< [deg/s] every body axis below (seed 001 Table 7.1)
  double hold_orbits = 1.0;      //!< [orbits] must stay below at least this long
};

/// Placeholder fault entry ([[faults]] in the scenario): recorded, not yet injected.
struct Fault {
  double t_s = 0.0;     //!< [s] injection time
  std::string kind;     //!< e.g. "coil_open", "sensor_stuck"
  std::string target;   //!< e.g. "coil.x.air_a"
  double value = 0.0;
};

/// One [[commands]] entry: a telecommand the runner applies to the board(s) at t_s through
/// the same ModeCore entry points the telecommand dispatcher uses (docs/SCENARIOS.md):
///   name "mode"       args = "pointing" | "detumble" | "standby" | "idle"  (ModeCore::request)
///   name "point_ref"  value = 1..7 (ADCS2_POINT_REF, ModeCore::apply_config)
struct Command {
  double t_s = 0.0;     //!< [s] board time of the command
  std::string name;
  std::string args;
  double value = 0.0;
  std::string board;    //!< "adcs1" | "adcs2" | "" (every board)
  double retry_until_s = 0.0;  //!< [s] a rejected command is re-sent every 10 s until then
};

/// One [[dispersions]] entry.
struct Dispersion {
  std::string key;      //!< dotted scenario key it perturbs
  std::string dist;     //!< "uniform" (value = U(min, max) per element), "normal" (nominal +
                        //!< N(0, sigma)), "attitude" (uniformly random unit quaternion)
  double min = 0.0, max = 0.0, sigma = 0.0;
};

struct Scenario {
  std::string file;                 //!< scenario file path as given
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  double duration_s = 5830.0;       //!< [s]
  double control_period_s = 0.1;    //!< [s] physics/firmware lockstep period (fixed by firmware)
  std::vector<std::string> boards;  //!< "adcs1", "adcs2"
  double realtime_factor = 0.0;     //!< 0: as fast as possible; 1: wall clock; k: k× wall clock
  EnvConfig env;
  SpacecraftConfig spacecraft;
  std::string spacecraft_preset = "aausat3";
  math::Vec3d inertia_error = math::Vec3d::Zero();  //!< [-] relative error of the truth J diagonal
  IntegratorSettings integrator;
  math::Quatd q_BN;
  math::Vec3d omega_BN_B = math::Vec3d::Zero();     //!< [rad/s]
  SensorErrors sensors;
  ActuatorErrors actuators;
  std::vector<Fault> faults;
  std::vector<Command> commands;  //!< [[commands]], time ordered
  bool detumble_enabled = true;   //!< firmware detumble mode flag (the apps' default: on)
  std::string start_mode = "detumble";  //!< firmware.start_mode: "detumble" (bench) | "boot" (cold boot, issue F)
  BdotPreset bdot_preset = BdotPreset::kDesigned;
  double bdot_wc_rad_s = 0.0;     //!< [rad/s] > 0 overrides the preset's SVF cutoff w_c
  double pointing_kp = 0.0;       //!< [N m/rad] > 0 overrides PointingConfig::designed() k_p (ADCS2)
  double pointing_kd = 0.0;       //!< [N m s/rad] > 0 overrides its k_d
  std::optional<math::Vec3d> pointing_ki_B;  //!< [N m/(rad s)] set: overrides its per-axis k_i
  std::string pointing_law = "lqr";  //!< firmware.pointing_law: ADCS2 nadir law "lqr" (PointingTask default) | "pd"
  bool residual_dipole_estimation = true;  //!< firmware.residual_dipole_estimation: ADCS2 EstimationConfig::residual_dipole
  std::string albedo_compensation = "zonal";  //!< firmware.albedo_compensation: ADCS2 onboard albedo "zonal" | "uniform" (ρ 0.3) | "off"
  double trust_sigma_deg = 1.2;   //!< firmware.trust_sigma_deg: ADCS2 EstimationConfig::trust_sigma_rad [deg]
  bool mag_alignment = true;      //!< firmware.mag_alignment: ADCS2 onboard magnetometer alignment (EstimationConfig)
  DetumbleScoring detumble;
  double adcs1_board_mW = 57.0;   //!< [mW] ADCS1 electronics, seed 001 Table H.9 "Standby"
  double adcs2_board_mW = 395.0;  //!< [mW] ADCS2 electronics, seed 001 Table H.9 "Standby"
  // outputs
  std::string out_dir = "out/sim";
  bool write_log = true;
  double log_period_s = 1.0;      //!< [s] CSV row period (multiple of the control period)
  bool plots = true;
  std::vector<Dispersion> dispersions;
  std::vector<std::pair<std::string, std::string>> dispersed;  //!< key, TOML value (MC runs)
};

struct LoadOptions {
  std::vector<std::string> overrides;  //!< "path.key=value", applied in order
  bool disperse = false;               //!< apply the dispersions with dispersion_seed
  std::uint64_t dispersion_seed = 0;
};

/// Reads, overrides, disperses and validates a scenario. Throws ScenarioError.
Scenario load_scenario(const std::string& path, const LoadOptions& options = LoadOptions{});

/// Physical truth inertia = nominal with the declared error: J_ii (1 + e_i), off-diagonal
/// J_ij sqrt((1 + e_i)(1 + e_j)) (a diagonal scaling D J D, D = diag(sqrt(1 + e))).
math::Mat3d truth_inertia(const Scenario& s);

}  // namespace adcs::sim
