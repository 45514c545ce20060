// SGP4 initialisation (Vallado et al. 2006, AIAA 2006-6753: "initl" and "sgp4init",
// near-Earth branch; Hoots & Roehrich 1980, STR#3 sect. 6 "SGP4" initialisation equations).
// Variable names follow the paper so the equations can be checked line by line.
#include <cmath>

#include "estimation/sgp4/sgp4.hpp"
#include "estimation/sgp4/wgs72.hpp"

namespace adcs::est {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDeg2Rad = kPi / 180.0;
constexpr double kXpdotp = 1440.0 / kTwoPi;  //!< [rev/day per rad/min]
constexpr double kX2o3 = 2.0 / 3.0;
constexpr double kDeepSpacePeriod_min = 225.0;
constexpr double kR = wgs72::kRadiusEarth_km;
constexpr double kJ2 = wgs72::kJ2;
constexpr double kJ4 = wgs72::kJ4;
constexpr double kJ3oJ2 = wgs72::kJ3oJ2;

}  // namespace

Sgp4Error Sgp4::init(const Tle& tle) {
  *this = Sgp4{};  // no coefficient of a previous satellite survives
  // TLE units -> SGP4 units (rad, rad/min), as in Vallado's twoline2rv.
  const Elements el{tle.eccentricity,
                    tle.inclination_deg * kDeg2Rad,
                    tle.raan_deg * kDeg2Rad,
                    tle.arg_perigee_deg * kDeg2Rad,
                    tle.mean_anomaly_deg * kDeg2Rad,
                    tle.mean_motion_rev_day / kXpdotp,
                    tle.bstar};
  if (!(el.ecco >= 0.0 && el.ecco < 1.0) || !(el.no_kozai > 0.0)) {
    return Sgp4Error::InvalidElements;
  }
  xke_ = 60.0 / std::sqrt(kR * kR * kR / wgs72::kMu_km3_s2);
  vkmpersec_ = kR * xke_ / 60.0;
  const Sgp4Error geometry = init_geometry(el);
  if (geometry != Sgp4Error::None) return geometry;
  init_drag(el);
  init_secular_rates();
  if (!isimp_) init_higher_order_drag();
  epoch_jd_day_ = tle.epoch_jd_day;
  epoch_jd_fraction_ = tle.epoch_jd_fraction;

  // Like sgp4init: propagate to the epoch; elements that fail there are not usable.
  initialised_ = true;
  math::Vec3d r_km;
  math::Vec3d v_km_s;
  const Sgp4Error at_epoch = propagate(0.0, r_km, v_km_s);
  if (at_epoch != Sgp4Error::None) initialised_ = false;
  return at_epoch;
}

// initl: recover the Brouwer ("un-Kozai'd") mean motion and semi-major axis.
Sgp4Error Sgp4::init_geometry(const Elements& el) {
  ecco_ = el.ecco;
  inclo_ = el.inclo;
  nodeo_ = el.nodeo;
  argpo_ = el.argpo;
  mo_ = el.mo;
  bstar_ = el.bstar;
  const double eccsq = ecco_ * ecco_;
  omeosq_ = 1.0 - eccsq;
  rteosq_ = std::sqrt(omeosq_);
  cosio_ = std::cos(inclo_);
  const double cosio2 = cosio_ * cosio_;

  const double ak = std::pow(xke_ / el.no_kozai, kX2o3);
  const double d1 = 0.75 * kJ2 * (3.0 * cosio2 - 1.0) / (rteosq_ * omeosq_);
  double del = d1 / (ak * ak);
  const double adel = ak * (1.0 - del * del - del * (1.0 / 3.0 + 134.0 * del * del / 81.0));
  del = d1 / (adel * adel);
  no_ = el.no_kozai / (1.0 + del);
  if (!(no_ > 0.0)) return Sgp4Error::InvalidElements;
  if (kTwoPi / no_ >= kDeepSpacePeriod_min) return Sgp4Error::DeepSpace;

  ao_ = std::pow(xke_ / no_, kX2o3);
  sinio_ = std::sin(inclo_);
  const double po = ao_ * omeosq_;
  const double con42 = 1.0 - 5.0 * cosio2;
  con41_ = -con42 - cosio2 - cosio2;  // 3 cos^2 i - 1
  posq_ = po * po;
  rp_ = ao_ * (1.0 - ecco_);
  x1mth2_ = 1.0 - cosio2;
  x7thm1_ = 7.0 * cosio2 - 1.0;
  return Sgp4Error::None;
}

// Drag coefficients C1..C5 with the atmospheric parameter s* (Vallado 2006 perigee fixes).
void Sgp4::init_drag(const Elements& el) {
  isimp_ = rp_ < (220.0 / kR + 1.0);
  sfour_ = 78.0 / kR + 1.0;
  qzms24_ = std::pow((120.0 - 78.0) / kR, 4.0);
  const double perige_km = (rp_ - 1.0) * kR;
  if (perige_km < 156.0) {
    double s4_km = perige_km - 78.0;
    if (perige_km < 98.0) s4_km = 20.0;
    qzms24_ = std::pow((120.0 - s4_km) / kR, 4.0);
    sfour_ = s4_km / kR + 1.0;
  }
  tsi_ = 1.0 / (ao_ - sfour_);
  eta_ = ao_ * ecco_ * tsi_;
  const double etasq = eta_ * eta_;
  const double eeta = ecco_ * eta_;
  const double psisq = std::fabs(1.0 - etasq);
  coef_ = qzms24_ * std::pow(tsi_, 4.0);
  coef1_ = coef_ / std::pow(psisq, 3.5);
  const double cc2 =
      coef1_ * no_ *
      (ao_ * (1.0 + 1.5 * etasq + eeta * (4.0 + etasq)) +
       0.375 * kJ2 * tsi_ / psisq * con41_ * (8.0 + 3.0 * etasq * (8.0 + etasq)));
  cc1_ = bstar_ * cc2;
  cc3_ = 0.0;
  if (ecco_ > 1.0e-4) cc3_ = -2.0 * coef_ * tsi_ * kJ3oJ2 * no_ * sinio_ / ecco_;
  cc4_ = 2.0 * no_ * coef1_ * ao_ * omeosq_ *
         (eta_ * (2.0 + 0.5 * etasq) + ecco_ * (0.5 + 2.0 * etasq) -
          kJ2 * tsi_ / (ao_ * psisq) *
              (-3.0 * con41_ * (1.0 - 2.0 * eeta + etasq * (1.5 - 0.5 * eeta)) +
               0.75 * x1mth2_ * (2.0 * etasq - eeta * (1.0 + etasq)) * std::cos(2.0 * el.argpo)));
  cc5_ = 2.0 * coef1_ * ao_ * omeosq_ * (1.0 + 2.75 * (etasq + eeta) + eeta * etasq);
}

// Secular rates of M, omega, Omega (J2, J2^2, J4) and the long-period / drag coefficients.
void Sgp4::init_secular_rates() {
  const double cosio2 = cosio_ * cosio_;
  const double cosio4 = cosio2 * cosio2;
  const double pinvsq = 1.0 / posq_;
  const double temp1 = 1.5 * kJ2 * pinvsq * no_;
  const double temp2 = 0.5 * temp1 * kJ2 * pinvsq;
  const double temp3 = -0.46875 * kJ4 * pinvsq * pinvsq * no_;
  const double con42 = 1.0 - 5.0 * cosio2;
  mdot_ = no_ + 0.5 * temp1 * rteosq_ * con41_ +
          0.0625 * temp2 * rteosq_ * (13.0 - 78.0 * cosio2 + 137.0 * cosio4);
  argpdot_ = -0.5 * temp1 * con42 + 0.0625 * temp2 * (7.0 - 114.0 * cosio2 + 395.0 * cosio4) +
             temp3 * (3.0 - 36.0 * cosio2 + 49.0 * cosio4);
  const double xhdot1 = -temp1 * cosio_;
  nodedot_ = xhdot1 + (0.5 * temp2 * (4.0 - 19.0 * cosio2) + 2.0 * temp3 * (3.0 - 7.0 * cosio2)) *
                          cosio_;
  omgcof_ = bstar_ * cc3_ * std::cos(argpo_);
  xmcof_ = 0.0;
  if (ecco_ > 1.0e-4) xmcof_ = -kX2o3 * coef_ * bstar_ / (ecco_ * eta_);
  nodecf_ = 3.5 * omeosq_ * xhdot1 * cc1_;
  t2cof_ = 1.5 * cc1_;
  // Guard against division by zero for i = 180 deg (Vallado 2006, temp4 = 1.5e-12).
  const double one_plus_cos = std::fabs(cosio_ + 1.0) > 1.5e-12 ? (1.0 + cosio_) : 1.5e-12;
  xlcof_ = -0.25 * kJ3oJ2 * sinio_ * (3.0 + 5.0 * cosio_) / one_plus_cos;
  aycof_ = -0.5 * kJ3oJ2 * sinio_;
  const double c = 1.0 + eta_ * std::cos(mo_);
  delmo_ = c * c * c;
  sinmao_ = std::sin(mo_);
}

// D2..D4 and the t^3..t^5 coefficients of the mean-longitude drag series (perigee >= 220 km).
void Sgp4::init_higher_order_drag() {
  const double cc1sq = cc1_ * cc1_;
  d2_ = 4.0 * ao_ * tsi_ * cc1sq;
  const double temp = d2_ * tsi_ * cc1_ / 3.0;
  d3_ = (17.0 * ao_ + sfour_) * temp;
  d4_ = 0.5 * temp * ao_ * tsi_ * (221.0 * ao_ + 31.0 * sfour_) * cc1_;
  t3cof_ = d2_ + 2.0 * cc1sq;
  t4cof_ = 0.25 * (3.0 * d3_ + cc1_ * (12.0 * d2_ + 10.0 * cc1sq));
  t5cof_ = 0.2 * (3.0 * d4_ + 12.0 * cc1_ * d3_ + 6.0 * d2_ * d2_ + 15.0 * cc1sq * (2.0 * d2_ + cc1sq));
}

}  // namespace adcs::est
