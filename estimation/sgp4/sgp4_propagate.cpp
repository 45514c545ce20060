// SGP4 propagation, near-Earth branch (Vallado et al. 2006, AIAA 2006-6753, "sgp4";
// Hoots & Roehrich 1980, STR#3 sect. 6): secular gravity + drag, long-period periodics,
// Kepler's equation for the modified eccentric longitude, short-period periodics.
#include <cmath>

#include "estimation/sgp4/sgp4.hpp"
#include "estimation/sgp4/wgs72.hpp"

namespace adcs::est {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
constexpr double kJ2 = wgs72::kJ2;
constexpr int kKeplerMaxIter = 10;  // Vallado 2006: bounded iteration
constexpr double kKeplerTol = 1.0e-12;

}  // namespace

const char* to_string(Sgp4Error e) {
  switch (e) {
    case Sgp4Error::None: return "ok";
    case Sgp4Error::MeanEccentricity: return "1: mean eccentricity out of range";
    case Sgp4Error::MeanMotion: return "2: mean motion <= 0";
    case Sgp4Error::PerturbedEccentricity: return "3: perturbed eccentricity out of range";
    case Sgp4Error::SemiLatusRectum: return "4: semi-latus rectum < 0";
    case Sgp4Error::SubOrbitalEpoch: return "5: epoch elements sub-orbital";
    case Sgp4Error::Decayed: return "6: satellite decayed";
    case Sgp4Error::DeepSpace: return "deep-space elements (period >= 225 min): no SDP4";
    case Sgp4Error::InvalidElements: return "elements outside SGP4 domain";
    case Sgp4Error::NotInitialised: return "sgp4 not initialised";
  }
  return "unknown";
}

Status to_status(Sgp4Error e) {
  switch (e) {
    case Sgp4Error::None: return Status::Ok;
    case Sgp4Error::DeepSpace: return Status::Unsupported;
    case Sgp4Error::InvalidElements: return Status::InvalidArgument;
    case Sgp4Error::NotInitialised: return Status::NotReady;
    case Sgp4Error::Decayed:
    case Sgp4Error::SubOrbitalEpoch: return Status::OutOfRange;
    case Sgp4Error::MeanEccentricity:
    case Sgp4Error::MeanMotion:
    case Sgp4Error::PerturbedEccentricity:
    case Sgp4Error::SemiLatusRectum: return Status::Numerical;
  }
  return Status::Fault;
}

Sgp4Error Sgp4::propagate_jd(double jd_day, double jd_fraction, math::Vec3d& r_km,
                             math::Vec3d& v_km_s) const {
  const double tsince_min =
      ((jd_day - epoch_jd_day_) + (jd_fraction - epoch_jd_fraction_)) * 1440.0;
  return propagate(tsince_min, r_km, v_km_s);
}

Sgp4Error Sgp4::propagate(double t, math::Vec3d& r_km, math::Vec3d& v_km_s) const {
  if (!initialised_) return Sgp4Error::NotInitialised;
  MeanState m{};
  const Sgp4Error e = secular(t, m);
  if (e != Sgp4Error::None) return e;
  return periodics(m, r_km, v_km_s);
}

// Secular gravity (J2, J2^2, J4) and atmospheric drag: mean elements at t [min].
Sgp4Error Sgp4::secular(double t, MeanState& m) const {
  const double xmdf = mo_ + mdot_ * t;
  const double argpdf = argpo_ + argpdot_ * t;
  const double nodedf = nodeo_ + nodedot_ * t;
  const double t2 = t * t;
  m = MeanState{0.0, no_, ecco_, xmdf, argpdf, nodedf + nodecf_ * t2};
  double tempa = 1.0 - cc1_ * t;
  double tempe = bstar_ * cc4_ * t;
  double templ = t2cof_ * t2;
  if (!isimp_) {
    const double delomg = omgcof_ * t;
    const double c = 1.0 + eta_ * std::cos(xmdf);
    const double delm = xmcof_ * (c * c * c - delmo_);
    const double temp = delomg + delm;
    m.mm = xmdf + temp;
    m.argpm = argpdf - temp;
    const double t3 = t2 * t;
    const double t4 = t3 * t;
    tempa = tempa - d2_ * t2 - d3_ * t3 - d4_ * t4;
    tempe = tempe + bstar_ * cc5_ * (std::sin(m.mm) - sinmao_);
    templ = templ + t3cof_ * t3 + t4 * (t4cof_ + t * t5cof_);
  }
  if (m.nm <= 0.0) return Sgp4Error::MeanMotion;
  // (xke/nm)^(2/3) with nm = no is ao, precomputed; then nm = xke / am^1.5.
  m.am = ao_ * tempa * tempa;
  m.nm = xke_ / (m.am * std::sqrt(m.am));
  m.em = m.em - tempe;
  if (m.em >= 1.0 || m.em < -0.001) return Sgp4Error::MeanEccentricity;
  if (m.em < 1.0e-6) m.em = 1.0e-6;
  m.mm = m.mm + no_ * templ;
  double xlm = m.mm + m.argpm + m.nodem;
  m.nodem = std::fmod(m.nodem, kTwoPi);
  m.argpm = std::fmod(m.argpm, kTwoPi);
  xlm = std::fmod(xlm, kTwoPi);
  m.mm = std::fmod(xlm - m.argpm - m.nodem, kTwoPi);
  // Near-Earth: no lunar-solar periodics, so the perturbed eccentricity is the mean one.
  if (m.em < 0.0 || m.em > 1.0) return Sgp4Error::PerturbedEccentricity;
  return Sgp4Error::None;
}

// Long-period periodics (J3), Kepler's equation, short-period periodics (J2), TEME r/v.
Sgp4Error Sgp4::periodics(const MeanState& m, math::Vec3d& r_km, math::Vec3d& v_km_s) const {
  const double ep = m.em;
  const double axnl = ep * std::cos(m.argpm);
  double temp = 1.0 / (m.am * (1.0 - ep * ep));
  const double aynl = ep * std::sin(m.argpm) + temp * aycof_;
  const double xl = m.mm + m.argpm + m.nodem + temp * xlcof_ * axnl;

  // Kepler's equation for u = E + omega, bounded Newton iteration.
  const double u = std::fmod(xl - m.nodem, kTwoPi);
  double eo1 = u;
  double tem5 = 9999.9;
  double sineo1 = 0.0;
  double coseo1 = 0.0;
  for (int ktr = 1; ktr <= kKeplerMaxIter && std::fabs(tem5) >= kKeplerTol; ++ktr) {
    sineo1 = std::sin(eo1);
    coseo1 = std::cos(eo1);
    tem5 = 1.0 - coseo1 * axnl - sineo1 * aynl;
    tem5 = (u - aynl * coseo1 + axnl * sineo1 - eo1) / tem5;
    if (std::fabs(tem5) >= 0.95) tem5 = tem5 > 0.0 ? 0.95 : -0.95;
    eo1 = eo1 + tem5;
  }

  // Short-period preliminary quantities.
  const double ecose = axnl * coseo1 + aynl * sineo1;
  const double esine = axnl * sineo1 - aynl * coseo1;
  const double el2 = axnl * axnl + aynl * aynl;
  const double pl = m.am * (1.0 - el2);
  if (pl < 0.0) return Sgp4Error::SemiLatusRectum;
  const double rl = m.am * (1.0 - ecose);
  const double rdotl = std::sqrt(m.am) * esine / rl;
  const double rvdotl = std::sqrt(pl) / rl;
  const double betal = std::sqrt(1.0 - el2);
  temp = esine / (1.0 + betal);
  const double sinu = m.am / rl * (sineo1 - aynl - axnl * temp);
  const double cosu = m.am / rl * (coseo1 - axnl + aynl * temp);
  double su = std::atan2(sinu, cosu);
  const double sin2u = (cosu + cosu) * sinu;
  const double cos2u = 1.0 - 2.0 * sinu * sinu;
  temp = 1.0 / pl;
  const double temp1 = 0.5 * kJ2 * temp;
  const double temp2 = temp1 * temp;

  // Short-period periodics (J2).
  const double mrt = rl * (1.0 - 1.5 * temp2 * betal * con41_) + 0.5 * temp1 * x1mth2_ * cos2u;
  su = su - 0.25 * temp2 * x7thm1_ * sin2u;
  const double xnode = m.nodem + 1.5 * temp2 * cosio_ * sin2u;
  const double xinc = inclo_ + 1.5 * temp2 * cosio_ * sinio_ * cos2u;
  const double mvt = rdotl - m.nm * temp1 * x1mth2_ * sin2u / xke_;
  const double rvdot = rvdotl + m.nm * temp1 * (x1mth2_ * cos2u + 1.5 * con41_) / xke_;

  // Orientation vectors and TEME position / velocity.
  const double sinsu = std::sin(su);
  const double cossu = std::cos(su);
  const double snod = std::sin(xnode);
  const double cnod = std::cos(xnode);
  const double sini = std::sin(xinc);
  const double cosi = std::cos(xinc);
  const double xmx = -snod * cosi;
  const double xmy = cnod * cosi;
  const math::Vec3d uvec(xmx * sinsu + cnod * cossu, xmy * sinsu + snod * cossu, sini * sinsu);
  const math::Vec3d vvec(xmx * cossu - cnod * sinsu, xmy * cossu - snod * sinsu, sini * cossu);
  r_km = (mrt * wgs72::kRadiusEarth_km) * uvec;
  v_km_s = (mvt * vkmpersec_) * uvec + (rvdot * vkmpersec_) * vvec;

  // Decay test on the osculating radius (Vallado 2006): r/v are still written.
  if (mrt < 1.0) return Sgp4Error::Decayed;
  return Sgp4Error::None;
}

}  // namespace adcs::est
