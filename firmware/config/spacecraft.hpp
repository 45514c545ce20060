// The spacecraft configuration the flight software assumes (AAUSAT3 after seed 001), as
// flight-safe constants. The simulator's truth model uses the same numbers for its nominal
// spacecraft (host_sim/truth aausat3_config(), checked equal by tests/sim/sim_config_test);
// a scenario may make the truth differ only through declared errors (inertia_error, sensor
// bias/misalignment/noise, dipole scale), docs/SCENARIOS.md.
//
// Body frame B = SBRF axes with the origin at the CoM (seed 001 §2.2.5); sensors and coils are
// mounted along B (identity mounting; mounting errors are scenario errors).
#pragma once

namespace adcs::config {

/// [kg] seed 001 Table B.2.
inline constexpr double kMass = 0.95782;

/// [kg m^2] inertia about the CoM in B, row-major: J_B = dcm_CBᵀ diag(0.0017, 0.0022, 0.0022)
/// dcm_CB with q_CB = (0.6991, −0.0207, 0.7147, −0.0073) normalised (seed 001 Table B.2,
/// principal moments and SBRF→CRF quaternion). Values printed (%.17g) from
/// host_sim/truth inertia_from_principal(); tests/sim/sim_config_test keeps them equal.
inline constexpr double kInertia_B[3][3] = {
    {0.0021997649958454351, -4.3136804535690986e-07, -1.0828701304393348e-05},
    {-4.3136804535690986e-07, 0.0021992081910598622, -1.9876906959610486e-05},
    {-1.0828701304393348e-05, -1.9876906959610513e-05, 0.0017010268130947051},
};

/// [A m^2] permanent magnet, seed 001 Table 3.6, along −z_B (§7.1).
inline constexpr double kPermanentMagnet_B[3] = {0.0, 0.0, -0.003};
/// [A m^2] residual dipole assumed by the truth model: 0.001 A m² (§2.5.4) along (1,1,1)/√3.
inline constexpr double kResidualDipole_B[3] = {0.00057735026918962584, 0.00057735026918962584,
                                                0.00057735026918962584};

// Magnetorquers (seed 001 §3.4, Tables 3.8 and 3.10): coil normals along x, y, z of B.
inline constexpr int kAirCoilTurns = 250;            //!< [-] Table 3.8
inline constexpr double kAirCoilSide_m = 0.075;      //!< [m] square coil side, Table 3.8
inline constexpr double kAirCoilMaxCurrent_A = 15.78e-3;  //!< [A] at 1.25 V and 85 °C, §3.4.3
inline constexpr int kIronCoilTurns = 200;           //!< [-] Table 3.10
inline constexpr double kIronCoilSeriesR_ohm = 62.5; //!< [Ω] current limiter, Table 3.10
inline constexpr double kCoilVoltageMax_V = 1.25;    //!< [V] full actuation (§3.4.3)

// Sensor noise figures (seed 001 §4.6): the defaults of the scenario's [sensors] table.
inline constexpr double kMagNoise_deg = 3.0;      //!< [deg] 1σ angular, §4.6.1 / Table 3.3
inline constexpr double kGyroNoise_deg_s = 0.2;   //!< [deg/s] 1σ, §4.6.3
inline constexpr double kSunNoise_deg = 3.33;     //!< [deg] 1σ, §4.6.2

}  // namespace adcs::config
