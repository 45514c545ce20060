// Orbit of the spacecraft's centre of mass for the truth model, frame N = TEME of date
// (docs/FRAMES.md), SI units. Two propagators:
//  * SGP4 from a TLE (estimation/sgp4; Vallado et al. AIAA 2006-6753), the reference;
//  * two-body + J2 (Vallado 4th ed. Eq. 8-30, zonal J2 acceleration in the equatorial frame),
//    integrated with fixed-step RK4 (step <= 1 s), started from the SGP4 state at t = 0.
#pragma once
#include <memory>
#include <string>

#include "common/math/types.hpp"
#include "estimation/sgp4/sgp4.hpp"

namespace adcs::sim {

struct OrbitState {
  math::Vec3d r_N = math::Vec3d::Zero();  //!< [m] position, TEME
  math::Vec3d v_N = math::Vec3d::Zero();  //!< [m/s] velocity, TEME
};

enum class OrbitKind { kSgp4, kJ2 };

class OrbitModel {
 public:
  virtual ~OrbitModel() = default;
  /// State at t_s [s] since the scenario start. J2: t_s must not decrease between calls.
  virtual OrbitState at(double t_s) = 0;
};

/// SGP4 from a TLE; start_minus_epoch_s = (scenario start − TLE epoch) [s].
/// Throws std::invalid_argument (bad TLE) or std::runtime_error (SGP4 error) with the reason.
class Sgp4Orbit final : public OrbitModel {
 public:
  Sgp4Orbit(const est::Tle& tle, double start_minus_epoch_s);
  OrbitState at(double t_s) override;
  const est::Sgp4& propagator() const { return sgp4_; }

 private:
  est::Sgp4 sgp4_;
  double offset_s_;
};

/// Two-body + J2, RK4 with steps of at most max_step_s.
class J2Orbit final : public OrbitModel {
 public:
  explicit J2Orbit(const OrbitState& initial, double max_step_s = 1.0);
  OrbitState at(double t_s) override;
  /// [m/s^2] gravitational acceleration with J2 at r_N [m].
  static math::Vec3d acceleration(const math::Vec3d& r_N);

 private:
  void rk4(double h);
  OrbitState s_;
  double t_ = 0.0;
  double max_step_;
};

/// Parses a TLE (throws std::invalid_argument naming the field).
est::Tle parse_tle_or_throw(const std::string& line1, const std::string& line2);

/// Keplerian period from the TLE mean motion [s] (2π / n, un-Kozai'd).
double tle_period_s(const est::Sgp4& sgp4);

std::unique_ptr<OrbitModel> make_orbit(OrbitKind kind, const est::Tle& tle,
                                       double start_minus_epoch_s);

}  // namespace adcs::sim
