// ADCS2 attitude estimation task (issue G, deliverable 6), run from Adcs2App:
//   10 Hz (control slot)  sample_gyro(): analog gyros through the ADC, summed
//   1 Hz  (estimation)    step(): onboard models and the UKF
// Onboard models at the board time t: UTC = epoch_utc + (t − t0) (the board clock is synced to
// UTC once, later by the time telecommand), SGP4 (estimation/sgp4) from the uploaded TLE → r_N
// (TEME), GMST-82, IGRF-14 degree 10 float (date refreshed daily) → b_N, Sun ephemeris
// (estimation/sun, TT = UTC + TAI−UTC + 32.184 s) → sun_N, conical eclipse.
// Measurements: voted magnetometer field (DetumbleChain telemetry, bias included), six
// photodiodes (drivers/sunsensor → dark current/temperature/normalisation → three-largest
// rule, seed 001 §3.1.3), gyro mean of the last ten 10 Hz samples.
// Filter: AttitudeUkf12f with the tuned ADCS2 configuration (estimation/attitude/ukf_tuning.hpp),
// initialised by the SVD Wahba solution only when trusted (Table 6.1 step 0.1); bias estimate
// kept across re-initialisations (§6.3.3). The TLE and epoch come from configure() (Adcs2App:
// the stored ADCS_TLE, or the scenario's in the simulator), later from set_tle() (ADCS_TLE)
// and set_time_reference() (TIME_SYNC). Outputs are Stamped with validity; telemetry says why
// it distrusts itself.
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "common/math/quaternion.hpp"
#include "drivers/gyro/analog_gyro.hpp"
#include "drivers/sunsensor/sun_panels.hpp"
#include "estimation/attitude/attitude_ukf.hpp"
#include "estimation/attitude/mag_alignment.hpp"
#include "estimation/attitude/residual_dipole.hpp"
#include "estimation/igrf/igrf_model.hpp"
#include "estimation/sgp4/sgp4.hpp"
#include "estimation/sunsensor/albedo_onboard.hpp"
#include "estimation/sunsensor/six_face_sun.hpp"
#include "estimation/sunsensor/tilted_cell_sun.hpp"
#include "estimation/time/calendar.hpp"
#include "firmware/common/detumble_chain.hpp"

namespace adcs::fw {

inline est::sun::SixFaceConfig no_unit_norm_fix() {
  est::sun::SixFaceConfig c;
  c.unit_norm_fix = false;
  return c;
}

inline math::Mat3f table_b2_inertia_B() {
  math::Mat3f j;
  j << 2.199765e-3f, -4.31368e-7f, -1.08287e-5f,
       -4.31368e-7f, 2.199208e-3f, -1.98769e-5f,
       -1.08287e-5f, -1.98769e-5f, 1.701027e-3f;
  return j;
}

/// Which rate process noise the UKF runs with (EstimationTask::set_rate_noise).
enum class RateNoise : std::uint8_t {
  Default = 0,   //!< EstimationConfig::q_omega (issue G's tuning; passes)
  NadirCapture,  //!< q_omega_nadir: POINTING with the nadir law
  NadirHold,     //!< q_omega_hold: the nadir hold has settled
};

struct EstimationConfig {
  const char* tle_line1 = nullptr;        //!< NUL-terminated TLE (copied into the Tle at configure)
  const char* tle_line2 = nullptr;
  est::JulianDate utc_at_t0{};            //!< UTC split JD at board time t0_us
  TimeUs t0_us = 0;                       //!< [us] board time of utc_at_t0
  int tai_minus_utc_s = 37;               //!< [s] leap seconds at the epoch (IERS, 2017–)
  drivers::AnalogGyroConfig gyro{};
  drivers::SunPanelsConfig sun{};
  est::sun::ChannelCal photodiode_cal{170e-6f, 1.7e-6f, 1.08e-7f, 28.0f, 2.2e-4f};  //!< SLCD-61N8 (host_sim sun_sensors.hpp)
  //! Three-largest rule (seed 001 §3.1.3) without the seed 000 §5.3 unit-norm fix: with the
  //! solar flux known to a few % (E_inc/E_cal) the fix makes the smallest component worse
  //! (0.1 → 0.3 in the sim, 10° errors; docs/SUNSENSOR_RATE.md inconsistency 3).
  est::sun::SixFaceConfig six_face = no_unit_norm_fix();
  math::Vec3f magnet_B = math::Vec3f(0.0f, 0.0f, -0.003f);  //!< [A m^2] permanent magnet (Table 3.6)
  //! [kg m^2] onboard inertia in B: seed 001 Table B.2 principal values (0.0017, 0.0022,
  //! 0.0022) in C rotated by ^c q = (0.6991, −0.0207, 0.7147, −0.0073) (≈ 90° about y, so the
  //! minor axis is z_B): J_B = dcm_CBᵀ diag(J_C) dcm_CB (numpy; the simulator's body is the
  //! same rotation, host_sim/truth/spacecraft_config.cpp). The filter runs in B (use_crf false).
  math::Mat3f inertia_B = table_b2_inertia_B();
  int gyro_samples_per_step = 10;         //!< 10 Hz gyro into the 1 Hz filter
  //! [rad] sun-vector 1σ for the UKF R (per unit-vector axis). The seed's 3.3° (§6.3.3) is
  //! the photodiode noise; the six-face rule's 85° cut and the albedo residual add biased
  //! errors of several degrees (sim p95 4.7°), so the sun is weighted down.
  float sun_sigma_rad = 0.0581f;
  //! true: the UKF sun R per step from the sun vector's geometry and albedo (SunVectorMeas::
  //! var_B: lit-face noise, 85° cut interval, albedo-model uncertainty), floored at
  //! sun_var_floor; false: the isotropic sun_sigma_rad.
  bool sun_geometry_r = true;
  float sun_var_floor = 1e-4f;            //!< [-] (0.57°)² floor per axis of the per-step sun R
  //! [-] sun R of an SBRF axis without a lit face (its component set to 0 by the 85° cut):
  //! the true value lies anywhere in (−lit_cos, lit_cos) and drifts slowly, so lit_cos²/3
  //! per step lets the filter average an error of up to 5° that persists for tens of steps
  //! (the sunlit peaks of 3.3–3.9° after eclipse exits, docs/ATTITUDE.md). 1.0 = no
  //! information: the update uses the lit axes only.
  float sun_dark_axis_var = 1.0f;
  //! [rad] the estimate is flagged valid once the filter's own 1σ (largest axis, full angle)
  //! has come below this after an initialisation (EstState::Converging until then), and stays
  //! valid until the next initialisation: the Wahba start carries the uncorrected magnetometer
  //! bias (8° in the seed conditions) until the rotation has made the bias observable.
  //! Onboard magnetometer alignment (estimation/attitude/mag_alignment.hpp) from the Sun–field
  //! angle on samples with three lit faces once the filter is trusted; the field goes into
  //! the filter corrected by it once valid.
  bool mag_alignment = true;
  est::MagAlignmentConfig mag_alignment_cfg{};
  float trust_sigma_rad = 0.0209f;        //!< 1.2°: seeds 1–7 of estimation.toml trusted at 118–124 s, max after ≤ 3.00°
  //! [-] P0 of the attitude error states (half-angle²): σ 5.7° half, 11° full, the Wahba
  //! initialisation error with an uncorrected 5 µT magnetometer bias (seed 1e-3: 3.6°)
  float p0_attitude = 1e-2f;
  float q_omega = 1e-9f;                  //!< [rad²/s²] rate process noise per step (ukf_tuning.hpp)
  //! [rad²/s²] the same while POINTING follows nadir with the nadir law (set_rate_noise):
  //! the rate then follows the gyro within ≈ 3.5 s instead of ≈ 35 s (√(R_gyro / Q_ω)), so a
  //! torque the dynamics model misses does not lag into the LQR's rate feedback
  //! (docs/POINTING.md "Session 11"). q_omega stays elsewhere: issue G's accuracy, and passes,
  //! whose tracking law is hurt by the noisier rate.
  float q_omega_nadir = 1e-7f;
  //! [rad²/s²] the same once the nadir hold has settled (PointingTask::nadir_held): ≈ 7.8 s.
  //! The capture needs the fast rate loop; the settled hold is better with less rate noise
  //! (docs/POINTING.md "Session 12": settled median 6.85° → 6.57° on Monte Carlo 50; 1e-9 in
  //! the hold loses 7 runs).
  float q_omega_hold = 2e-8f;
  //! Sun source: false = the six photodiodes (seed 001 §3.1.3, default); true = the twelve
  //! tilted cells (seed 000 §5.4, Grubin + least squares) on ADC channels cell_channel0 + k,
  //! V = I · cell_V_per_A, temperature of the cell's face from the sun-panel driver.
  bool tilted_cells = false;
  std::uint8_t cell_channel0 = 9;
  float cell_V_per_A = 20.0f;             //!< [V/A] cell current amplifier (host_sim sim_board.hpp)
  est::sun::ChannelCal cell_cal{121.4e-3f, 0.0f, 7.705e-5f, 28.0f, 0.165f};  //!< seed 000 Table 7
  est::sun::TiltedConfig tilted{};
  bool albedo_compensation = true;        //!< sun vector with the onboard albedo model once the UKF runs
  est::sun::AlbedoConfig albedo{};
  bool gyro_propagation = false;          //!< ukf_tuning.hpp: dynamics (false) or gyro-driven
  //! Onboard residual-dipole estimate (est::ResidualDipoleRls, docs/POINTING.md "Session 5"):
  //! learnt from the UKF's rate corrections; once converged it joins the UKF dipole input and
  //! (PointingTask) the controller's magnet compensation. false: not run, nothing fed.
  bool residual_dipole = true;
  est::ResidualDipoleConfig residual{};
  float residual_significance = 2.0f;     //!< fed only when |m̂| > this × √trace P (2σ-ish)
};

/// Why the estimate is (not) trusted (telemetry).
enum class EstState : std::uint8_t {
  NotConfigured = 0,  //!< no TLE / epoch
  NoOrbit,            //!< an onboard model failed (telemetry model_faults: SGP4 / IGRF date / field)
  WaitingInit,        //!< no trusted Wahba solution yet (eclipse, parallel vectors, no sensors)
  Running,            //!< filter running, estimate valid
  Degraded,           //!< filter running with a fault this step (see ukf faults)
  Converging,         //!< filter running, 1σ not yet below trust_sigma_rad: estimate not valid
};

struct AttitudeEstimate {
  math::Quatf q_BN;                                   //!< attitude of B rel. N (TEME)
  math::Vec3f omega_BN_B = math::Vec3f::Zero();       //!< [rad/s]
  float sigma_att_rad = 0.0f;                         //!< [rad] 1σ (largest axis)
};

struct EstimationTelemetry {
  EstState state = EstState::NotConfigured;
  math::Vec3f gyro_bias_B = math::Vec3f::Zero();      //!< [rad/s]
  math::Vec3f mag_bias_B_nT = math::Vec3f::Zero();    //!< [nT]
  float residual[9] = {};                             //!< sun, mag (unit vector), gyro [rad/s]
  std::uint8_t blocks = 0;                            //!< est::UkfBlock mask of the last update
  std::uint16_t ukf_faults = 0;                       //!< est::UkfFault bits of the last step
  std::uint32_t ukf_fault_count = 0, p_resets = 0;
  bool eclipse = false;                               //!< onboard model (illuminated fraction < 0.95)
  std::uint8_t sun_flag = 0;                          //!< est::sun::SunFlag of the last sun vector
  math::Vec3f mag_align_rad = math::Vec3f::Zero();    //!< [rad] magnetometer misalignment estimate δ
  bool mag_align_valid = false;                       //!< δ applied to the field (MagAlignment)
  std::uint32_t mag_align_samples = 0;
  std::uint32_t steps = 0, inits = 0, gyro_samples = 0, gyro_invalid = 0;
  std::uint32_t gyro_excluded = 0;                    //!< 10 Hz samples left out: FDI gyro fault
  std::uint8_t sgp4_error = 0;                        //!< est::Sgp4Error of the last propagation
  std::uint8_t model_faults = 0;                      //!< bit 0 SGP4, bit 1 IGRF date out of range, bit 2 IGRF field
  math::Vec3f residual_dipole_B = math::Vec3f::Zero();  //!< [A m^2] residual-dipole estimate (last solvable)
  float residual_sigma_Am2 = 0.0f;                    //!< [A m^2] its √trace P
  std::uint8_t residual_flags = 0;                    //!< bit 0 valid, bit 1 converged (fed), bit 2 sampled this step
  std::uint32_t residual_samples = 0;                 //!< RLS samples since configure
  math::Vec3f residual_tau_B_nNm = math::Vec3f::Zero();  //!< [nN m] the last sample τ of Eq. (1)
  std::uint32_t residual_skipped = 0;                 //!< samples the RLS refused (weak field, |τ| outlier)
};

class EstimationTask {
 public:
  EstimationTask() = default;
  /// Parses the TLE, initialises SGP4 and the filter; adc nullptr: no gyros/sun sensors.
  [[nodiscard]] Status configure(const EstimationConfig& cfg, hal::Adc* adc);
  bool configured() const { return configured_; }
  /// ADCS_TLE (flight path: AppTcTarget -> Adcs2App): strict parse and SGP4 initialisation
  /// into a temporary; InvalidArgument and nothing changed if either refuses. Otherwise the
  /// onboard models use the orbit from the next step(); the attitude filter, its biases and
  /// the time reference keep running (the orbit only moves the reference vectors). Before
  /// configure() only the check is made (configure() takes the orbit from its config).
  [[nodiscard]] Status set_tle(const char* line1, const char* line2);
  /// TIME_SYNC: UTC at board time t0_us (replaces configure()'s reference; filter kept).
  void set_time_reference(const est::JulianDate& utc_at_t0, TimeUs t0_us);
  /// 10 Hz: one gyro sample into the running mean (not while the FDI excludes the gyro).
  void sample_gyro(TimeUs now_us);
  /// One gyro read without the mean (DIAGNOSTICS); last_gyro() holds it, as after sample_gyro.
  void read_gyro(TimeUs now_us);
  const Stamped<drivers::GyroSample>& last_gyro() const { return last_gyro_; }
  /// FDI (docs/MODES.md): false leaves the gyro out of the filter (UKF on its dynamics model).
  void set_gyro_usable(bool on) { gyro_usable_ = on; }
  bool gyro_usable() const { return gyro_usable_; }
  /// The UKF's rate process noise from the next step() on: EstimationConfig::q_omega,
  /// q_omega_nadir while POINTING follows nadir with the nadir law (PointingTask::nadir_law),
  /// q_omega_hold once that hold has settled (PointingTask::nadir_held).
  void set_rate_noise(RateNoise r) { rate_noise_ = r; }
  /// One sun-panel read now (DIAGNOSTICS sensor check); invalid when not configured.
  Stamped<drivers::SunPanelsSample> read_sun_panels(TimeUs now_us) { return sun_panels_.read(now_us); }
  /// 10 Hz, after the control period: the coil dipole it realised (m_avg_B_uAm2) into the
  /// step's mean, the UKF's actuation input (UkfInput::dipole_B).
  void sample_dipole(const DetumbleTelemetry& tm);
  /// 1 Hz: models, measurements, Wahba/UKF. mag: the voted field of this period.
  void step(TimeUs now_us, const DetumbleTelemetry& mag);

  const Stamped<AttitudeEstimate>& output() const { return out_; }
  const EstimationTelemetry& telemetry() const { return tm_; }
  const Stamped<est::sun::SunVectorMeas>& sun_measurement() const { return sun_; }
  const math::Vec3f& model_sun_N() const { return sun_N_; }
  const math::Vec3f& model_field_N_nT() const { return b_N_nT_; }
  /// Onboard orbit of the last step (SGP4, TEME) and GMST of the same instant, for the
  /// pointing references (issue H); valid while the models ran without fault.
  /// Residual dipole [A m²] in B, valid once converged (and EstimationConfig::residual_dipole):
  /// the pointing controller compensates it with the permanent magnet.
  const Stamped<math::Vec3f>& residual_dipole() const { return res_; }
  const math::Vec3f& model_r_N_km() const { return r_N_km_; }
  const math::Vec3f& model_v_N_km_s() const { return v_N_km_s_; }
  float model_gmst_rad() const { return gmst_rad_; }
  bool models_valid() const { return configured_ && tm_.steps > 0 && tm_.model_faults == 0; }
  /// A magnetometer reading [nT] as the filter uses it: minus the estimated bias, rotated by
  /// the estimated alignment once valid (est::MagAlignment::correct).
  math::Vec3f corrected_field_B_nT(const math::Vec3f& raw_B_nT) const { return align_.correct(raw_B_nT, tm_.mag_bias_B_nT); }
  /// Onboard field model [T] in the orbit frame O (estimation/frames/orbit_frame.hpp) at board
  /// time t_us: SGP4 + GMST + IGRF with the coefficients of the current day (the secular change
  /// over a prediction horizon is negligible). The LQR's field prediction (PointingTask).
  /// NotReady before the models ran; InvalidArgument if a model fails at t_us.
  [[nodiscard]] Status predict_field_O_T(TimeUs t_us, math::Vec3f& b_O_T) const;

 private:
  bool models(TimeUs now_us);
  /// SGP4 → r, v (TEME), GMST and the IGRF field in N at utc; returns model_faults bits (0 ok).
  std::uint8_t orbit_field(const est::JulianDate& utc, math::Vec3d& r_km, math::Vec3d& v_km_s, double& gmst,
                           math::Vec3f& b_N_nT, est::Sgp4Error* sgp4_error = nullptr) const;
  void measure_sun(TimeUs now_us);
  bool tilted_cosines(const drivers::SunPanelsSample& p, float (&c)[est::sun::kTiltedCells]);
  void sample_residual(const est::UkfInput<float>& in, Status s, const math::Vec3f& fed_B);

  EstimationConfig cfg_{};
  bool configured_ = false;
  RateNoise rate_noise_ = RateNoise::Default;
  est::Sgp4 sgp4_{};
  est::IgrfModel<float, est::kIgrfOnboardDegree> igrf_{};
  double igrf_day_ = -1.0;                 // JD day of the last set_date
  est::AttitudeUkf12f ukf_{};
  est::MagAlignment align_{};
  drivers::AnalogGyro gyro_{nullptr, drivers::AnalogGyroConfig{}};
  drivers::SunPanels sun_panels_{nullptr, drivers::SunPanelsConfig{}};
  math::Vec3f gyro_sum_ = math::Vec3f::Zero();
  int gyro_n_ = 0;
  Stamped<drivers::GyroSample> last_gyro_{};
  bool gyro_usable_ = true;
  math::Vec3f dipole_sum_uAm2_ = math::Vec3f::Zero();
  int dipole_n_ = 0;
  math::Vec3f sun_N_ = math::Vec3f::UnitX(), b_N_nT_ = math::Vec3f::Zero();
  math::Vec3f r_N_km_ = math::Vec3f::Zero();
  math::Vec3f v_N_km_s_ = math::Vec3f::Zero();
  float gmst_rad_ = 0.0f;
  math::Vec3f cell_n_B_[est::sun::kTiltedCells];
  hal::Adc* adc_ = nullptr;
  bool eclipse_ = false;
  bool trusted_ = false;                   // 1σ came below trust_sigma_rad since the last init
  TimeUs last_mag_t_us_ = 0;
  TimeUs last_step_us_ = 0;
  Stamped<est::sun::SunVectorMeas> sun_{};
  Stamped<AttitudeEstimate> out_{};
  est::ResidualDipoleRls res_rls_{};
  struct ResidualPrev {                    // step k−1 of the residual-dipole sample
    bool ok = false;
    math::Vec3f c = math::Vec3f::Zero(), r = math::Vec3f::Zero(), fed_B = math::Vec3f::Zero(),
                b_uT = math::Vec3f::Zero();
  } res_prev_{};
  Stamped<math::Vec3f> res_{};
  EstimationTelemetry tm_{};
};

}  // namespace adcs::fw
