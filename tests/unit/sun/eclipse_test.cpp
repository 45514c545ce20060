// Eclipse models: hand cases, the seed equations checked numerically, and shadow events
// along the AAUSAT-II orbit compared between cylindrical, conical and an independent
// brute-force 3-D ray count over the solar disc.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "estimation/frames/rotations.hpp"
#include "estimation/sun/eclipse.hpp"
#include "estimation/sun/sun.hpp"
#include "estimation/time/time_scales.hpp"

namespace adcs::est {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRe = kEarthRadiusKm<double>;
constexpr double kRs = kSunRadiusKm<double>;
const math::Vec3d kSunX(kAuKm, 0.0, 0.0);

TEST(Eclipse, HandCases) {
  const math::Vec3d s = kSunX.normalized();
  // Behind the Earth on the axis: umbra in both models.
  EXPECT_TRUE(in_shadow_cylindrical<double>(math::Vec3d(-7000, 0, 0), s));
  auto il = illumination_conical<double>(math::Vec3d(-7000, 0, 0), kSunX);
  ASSERT_TRUE(il.ok());
  EXPECT_EQ(il.value().state, Shadow::Umbra);
  EXPECT_EQ(il.value().fraction, 0.0);
  EXPECT_NEAR(il.value().rho_earth, std::asin(kRe / 7000.0), 1e-15);
  // Sun side and terminator: sunlit.
  for (const math::Vec3d& r : {math::Vec3d(7000, 0, 0), math::Vec3d(0, 7000, 0), math::Vec3d(-3000, 7000, 0)}) {
    EXPECT_FALSE(in_shadow_cylindrical<double>(r, s));
    il = illumination_conical<double>(r, kSunX);
    ASSERT_TRUE(il.ok());
    EXPECT_EQ(il.value().state, Shadow::Sunlit);
    EXPECT_EQ(il.value().fraction, 1.0);
  }
  // 22 km outside the cylinder, 7000 km behind: no cylindrical shadow, but inside the
  // penumbra cone (it widens by ~7000 km x ρ☉ = 33 km): partial.
  EXPECT_FALSE(in_shadow_cylindrical<double>(math::Vec3d(-7000, 6400, 0), s));
  il = illumination_conical<double>(math::Vec3d(-7000, 6400, 0), kSunX);
  ASSERT_TRUE(il.ok());
  EXPECT_EQ(il.value().state, Shadow::Penumbra);
  EXPECT_GT(il.value().fraction, 0.0);
  EXPECT_LT(il.value().fraction, 1.0);
  // Just inside the cylinder edge, but behind: cylindrical shadow.
  EXPECT_TRUE(in_shadow_cylindrical<double>(math::Vec3d(-7000, 6378.0, 0), s));
  // Beyond the umbra tip on the axis: annular (antumbra), fraction 1 − ρ⊕²/ρ☉².
  il = illumination_conical<double>(math::Vec3d(-2.0e6, 0, 0), kSunX);
  ASSERT_TRUE(il.ok());
  EXPECT_EQ(il.value().state, Shadow::Antumbra);
  const double a = std::asin(kRs / (kAuKm + 2.0e6)), b = std::asin(kRe / 2.0e6);
  EXPECT_NEAR(il.value().fraction, 1.0 - b * b / (a * a), 1e-12);
  // Inside the Earth: rejected.
  EXPECT_EQ(illumination_conical<double>(math::Vec3d(100, 0, 0), kSunX).status(), Status::InvalidArgument);
}

TEST(Eclipse, FloatMatchesDouble) {
  // The float instantiation (ADCS2 runs float) gives the same state and a close fraction
  // across a penumbra crossing 7000 km behind the Earth.
  const math::Vec3f sun_f(static_cast<float>(kAuKm), 0.0f, 0.0f);
  double worst = 0.0;
  int penumbra = 0;
  for (int k = 0; k <= 100; ++k) {
    const double y = 6340.0 + 0.8 * k;  // crosses the penumbra
    const auto d = illumination_conical<double>(math::Vec3d(-7000.0, y, 0.0), kSunX);
    const auto f = illumination_conical<float>(math::Vec3f(-7000.0f, static_cast<float>(y), 0.0f), sun_f);
    ASSERT_TRUE(d.ok() && f.ok());
    EXPECT_EQ(d.value().state, f.value().state);
    penumbra += d.value().state == Shadow::Penumbra ? 1 : 0;
    worst = std::fmax(worst, std::abs(static_cast<double>(f.value().fraction) - d.value().fraction));
  }
  EXPECT_GT(penumbra, 50);
  EXPECT_LT(worst, 0.01);
  std::printf("float vs double illuminated fraction: max %.2g\n", worst);
}

TEST(Eclipse, LensAreaLimits) {
  // Half-covered small disc by a huge one whose edge passes through its centre: ~1/2.
  const double a = 0.00465, b = 1.1;
  EXPECT_NEAR(detail::lens_area(a, b, b) / (kPi * a * a), 0.5, 2e-3);
  // Equal discs at distance r: 2 r² (π/3 − √3/4)·... classic value (2π/3 − √3/2) r².
  EXPECT_NEAR(detail::lens_area(1.0, 1.0, 1.0), 2.0 * kPi / 3.0 - std::sqrt(3.0) / 2.0, 1e-12);
  // Float version of a thin segment keeps its precision (series branch).
  const float fa = detail::lens_area(0.00465f, 1.1f, 1.1f) / (3.14159265f * 0.00465f * 0.00465f);
  EXPECT_NEAR(fa, 0.5f, 3e-3f);
}

TEST(Eclipse, SeedEquationsCheckedNumerically) {
  // Seed 001 Eq. 4.1–4.4: R_Ese = Earth->satellite, R_ES = Earth->Sun, R_sS = −R_Ese + R_ES
  // (4.2), d = sin θ |R_Ese| (4.1), eclipse if d < r_E and θ < 90°. The text defines θ as the
  // angle between −R_Ese and R_sS, but Eq. 4.3 (and so 4.4) uses −R_ES instead of −R_Ese.
  auto seed = [](const math::Vec3d& r_ese, const math::Vec3d& r_es, bool as_printed, double* d_out) {
    const math::Vec3d r_ss = -r_ese + r_es;
    const math::Vec3d other = as_printed ? -r_es : -r_ese;
    const double c = r_ss.normalized().dot(other.normalized());
    *d_out = std::sqrt(1.0 - c * c) * r_ese.norm();
    return *d_out < kRe && std::acos(c) < kPi / 2.0;
  };
  const math::Vec3d r_ese(-7000.0, 1000.0, 0.0);  // clearly in shadow, 1000 km off the axis
  double d = 0.0;
  // As printed: θ ~ 180° for any LEO position (R_sS ~ R_ES), d ~ 0: never an eclipse.
  EXPECT_FALSE(seed(r_ese, kSunX, true, &d));
  EXPECT_LT(d, 0.1);
  // With θ as the text defines it, Eq. 4.1 and the criterion are right.
  EXPECT_TRUE(seed(r_ese, kSunX, false, &d));
  EXPECT_NEAR(d, 1000.0, 0.5);
  EXPECT_TRUE(in_shadow_cylindrical<double>(r_ese, kSunX.normalized()));
  // Corrected seed criterion == our cylindrical model over a sweep of positions.
  int disagree = 0, shadowed = 0;
  for (int k = 0; k < 720; ++k) {
    const double ang = (k + 0.5) * kPi / 360.0;
    const math::Vec3d r(7000.0 * std::cos(ang), 7000.0 * std::sin(ang) * 0.8, 7000.0 * std::sin(ang) * 0.6);
    const bool ours = in_shadow_cylindrical<double>(r, kSunX.normalized());
    disagree += seed(r, kSunX, false, &d) != ours ? 1 : 0;
    shadowed += ours ? 1 : 0;
  }
  EXPECT_EQ(disagree, 0);
  EXPECT_GT(shadowed, 100);
  // Seed 000 §3.5: C = R⊕ S/(R☉ − R⊕) = 1.385e6 km with R⊕ = 6378.140, R☉ = 6.9599e5 and
  // S ≈ 1 AU (the seed rounds S to 1.5e8 km; with 1 AU = 1.496e8 km C = 1.3836e6 km).
  EXPECT_NEAR(umbra_cone_length_km(kAuKm, 6378.140, 6.9599e5), 1.385e6, 0.003e6);
}

// ---- AAUSAT-II orbit (TLE of seed 001 line 971, VERIFIED-RECIPES.md), two-body Kepler ----
// 1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779
// 2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983
// Mean elements used as osculating two-body elements: the geometry (altitude ~630 km,
// sun-synchronous, eclipses every orbit) is what matters here, not SGP4 accuracy.
struct Orbit {
  double a_km, e, inc, raan, argp, m0, n;  // [km], [-], [rad] x4, [rad/s]
};

Orbit aausat2() {
  constexpr double kMu = 398600.4418;  // [km^3/s^2]
  Orbit o{};
  o.n = 14.81792083 * 2.0 * kPi / 86400.0;
  o.a_km = std::cbrt(kMu / (o.n * o.n));
  o.e = 0.0016322;
  o.inc = 97.9326 * kPi / 180.0;
  o.raan = 342.7215 * kPi / 180.0;
  o.argp = 34.9001 * kPi / 180.0;
  o.m0 = 325.3249 * kPi / 180.0;
  return o;
}

math::Vec3d kepler_r_N(const Orbit& o, double t_s) {
  const double m = o.m0 + o.n * t_s;
  double ea = m;
  for (int i = 0; i < 12; ++i) {
    ea -= (ea - o.e * std::sin(ea) - m) / (1.0 - o.e * std::cos(ea));
  }
  const math::Vec3d r_pf(o.a_km * (std::cos(ea) - o.e), o.a_km * std::sqrt(1.0 - o.e * o.e) * std::sin(ea), 0.0);
  return rot3(-o.raan) * rot1(-o.inc) * rot3(-o.argp) * r_pf;
}

struct Scene {
  Orbit orbit = aausat2();
  JulianDate tt0{};
  math::Vec3d r_sat(double t) const { return kepler_r_N(orbit, t); }
  math::Vec3d r_sun(double t) const {
    const SunVector s = sun_N(JulianDate{tt0.day, tt0.frac + t / 86400.0});
    return s.sHat * s.dist_km;
  }
};

Scene make_scene() {
  Scene sc;
  // TLE epoch 2009 day 279.82913737 = 2009-10-06T19:53:57.469 UTC.
  const auto tt = jd_tt_from_utc(CalendarDate{2009, 10, 6, 19, 53, 57.468768});
  EXPECT_TRUE(tt.ok());
  sc.tt0 = tt.value();
  return sc;
}

/// Independent check: count rays from the satellite to points of the solar disc that miss
/// the Earth sphere (closest approach of the segment to the centre > R⊕). grid x grid
/// samples on the disc (area-uniform); rim_only: sample the rim instead.
double brute_fraction(const math::Vec3d& p, const math::Vec3d& sun, int grid, bool rim_only = false) {
  const math::Vec3d los = (sun - p).normalized();
  const math::Vec3d e1 = los.cross(math::Vec3d::UnitZ()).normalized();
  const math::Vec3d e2 = los.cross(e1);
  int lit = 0, total = 0;
  auto visible = [&](double u, double v) {
    const math::Vec3d d = sun + kRs * (u * e1 + v * e2) - p;
    double s = -p.dot(d) / d.dot(d);
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    return (p + s * d).norm() >= kRe;
  };
  if (rim_only) {
    for (int k = 0; k < grid; ++k) {
      const double ang = 2.0 * kPi * k / grid;
      lit += visible(std::cos(ang), std::sin(ang)) ? 1 : 0;
      ++total;
    }
    return static_cast<double>(lit) / total;
  }
  for (int i = 0; i < grid; ++i) {
    for (int j = 0; j < grid; ++j) {
      const double u = -1.0 + (2.0 * i + 1.0) / grid, v = -1.0 + (2.0 * j + 1.0) / grid;
      if (u * u + v * v > 1.0) continue;
      lit += visible(u, v) ? 1 : 0;
      ++total;
    }
  }
  return static_cast<double>(lit) / total;
}

/// Bisection of a sign change of g on [t0, t1] to 1 ms.
template <class G>
double bisect(G g, double t0, double t1) {
  const bool s0 = g(t0);
  for (int i = 0; i < 60 && t1 - t0 > 1e-3; ++i) {
    const double tm = 0.5 * (t0 + t1);
    (g(tm) == s0 ? t0 : t1) = tm;
  }
  return 0.5 * (t0 + t1);
}

struct Events {
  double pen_in, umb_in, umb_out, pen_out, cyl_in, cyl_out;
};

TEST(Eclipse, AausatOrbitEventsAgree) {
  const Scene sc = make_scene();
  auto conical = [&](double t) { return illumination_conical<double>(sc.r_sat(t), sc.r_sun(t)).value(); };
  auto cyl = [&](double t) { return in_shadow_cylindrical<double>(sc.r_sat(t), sc.r_sun(t).normalized()); };
  // Scan three orbits at 1 s for the conical penumbra/umbra and cylindrical transitions.
  std::vector<Events> ev;
  Events cur{};
  Shadow prev = conical(0.0).state;
  bool prev_cyl = cyl(0.0);
  const double t_end = 3.0 * 2.0 * kPi / sc.orbit.n;
  int found = 0;
  for (double t = 1.0; t < t_end; t += 1.0) {
    const Shadow st = conical(t).state;
    const bool c = cyl(t);
    auto is = [&](Shadow want) { return [&, want](double x) { return conical(x).state == want; }; };
    if (prev == Shadow::Sunlit && st != Shadow::Sunlit) cur.pen_in = bisect(is(Shadow::Sunlit), t - 1.0, t);
    if (prev != Shadow::Umbra && st == Shadow::Umbra) cur.umb_in = bisect(is(Shadow::Umbra), t - 1.0, t);
    if (prev == Shadow::Umbra && st != Shadow::Umbra) cur.umb_out = bisect(is(Shadow::Umbra), t - 1.0, t);
    if (!prev_cyl && c) cur.cyl_in = bisect(cyl, t - 1.0, t);
    if (prev_cyl && !c) cur.cyl_out = bisect(cyl, t - 1.0, t);
    if (prev != Shadow::Sunlit && st == Shadow::Sunlit) {
      cur.pen_out = bisect(is(Shadow::Sunlit), t - 1.0, t);
      if (cur.pen_in > 0.0) {  // a complete eclipse seen from its start
        ev.push_back(cur);
        ++found;
      }
      cur = Events{};
    }
    prev = st;
    prev_cyl = c;
  }
  ASSERT_GE(found, 2);

  for (const Events& e : ev) {
    const double pen_dur_in = e.umb_in - e.pen_in, pen_dur_out = e.pen_out - e.umb_out;
    std::printf("eclipse: penumbra %.2f s in / %.2f s out, umbra %.1f s; cylinder in %+.2f s, out %+.2f s "
                "from the penumbra midpoints\n",
                pen_dur_in, pen_dur_out, e.umb_out - e.umb_in, e.cyl_in - 0.5 * (e.pen_in + e.umb_in),
                e.cyl_out - 0.5 * (e.umb_out + e.pen_out));
    EXPECT_GT(pen_dur_in, 1.0);
    EXPECT_LT(pen_dur_in, 60.0);
    // Cylindrical entry/exit lie between the penumbra and umbra cones (within the penumbra).
    EXPECT_GE(e.cyl_in, e.pen_in);
    EXPECT_LE(e.cyl_in, e.umb_in);
    EXPECT_GE(e.cyl_out, e.umb_out);
    EXPECT_LE(e.cyl_out, e.pen_out);

    // Fraction monotonic through both penumbrae (0.02 s steps).
    double last = 1.0;
    for (double t = e.pen_in; t <= e.umb_in; t += 0.02) {
      const double f = conical(t).fraction;
      EXPECT_LE(f, last + 1e-12);
      last = f;
    }
    last = 0.0;
    for (double t = e.umb_out; t <= e.pen_out; t += 0.02) {
      const double f = conical(t).fraction;
      EXPECT_GE(f, last - 1e-12);
      last = f;
    }

    // Independent brute-force geometry: first/last obstruction of the rim, full cover of the
    // rim, and the 50 % point; all within 5 s of the models.
    auto rim = [&](double t) { return brute_fraction(sc.r_sat(t), sc.r_sun(t), 720, true); };
    auto area = [&](double t) { return brute_fraction(sc.r_sat(t), sc.r_sun(t), 80); };
    const double w = 20.0;
    const double bf_pen_in = bisect([&](double t) { return rim(t) < 1.0; }, e.pen_in - w, e.pen_in + w);
    const double bf_umb_in = bisect([&](double t) { return rim(t) > 0.0; }, e.umb_in - w, e.umb_in + w);
    const double bf_umb_out = bisect([&](double t) { return rim(t) > 0.0; }, e.umb_out - w, e.umb_out + w);
    const double bf_pen_out = bisect([&](double t) { return rim(t) < 1.0; }, e.pen_out - w, e.pen_out + w);
    const double bf_half_in = bisect([&](double t) { return area(t) < 0.5; }, e.pen_in - w, e.umb_in + w);
    const double bf_half_out = bisect([&](double t) { return area(t) < 0.5; }, e.umb_out - w, e.pen_out + w);
    const double con_half_in = bisect([&](double t) { return conical(t).fraction < 0.5; }, e.pen_in, e.umb_in);
    std::printf("  brute-force minus conical: pen_in %+.3f umb_in %+.3f umb_out %+.3f pen_out %+.3f s; "
                "50%%: conical %+.3f, cylinder %+.3f s\n",
                bf_pen_in - e.pen_in, bf_umb_in - e.umb_in, bf_umb_out - e.umb_out, bf_pen_out - e.pen_out,
                bf_half_in - con_half_in, bf_half_in - e.cyl_in);
    EXPECT_NEAR(bf_pen_in, e.pen_in, 5.0);
    EXPECT_NEAR(bf_umb_in, e.umb_in, 5.0);
    EXPECT_NEAR(bf_umb_out, e.umb_out, 5.0);
    EXPECT_NEAR(bf_pen_out, e.pen_out, 5.0);
    EXPECT_NEAR(bf_half_in, con_half_in, 5.0);
    EXPECT_NEAR(bf_half_in, e.cyl_in, 5.0);
    EXPECT_NEAR(bf_half_out, e.cyl_out, 5.0);

    // Fraction itself along the entry penumbra, conical vs brute force (200 x 200 grid).
    double worst = 0.0;
    for (int k = 1; k < 10; ++k) {
      const double t = e.pen_in + k * 0.1 * pen_dur_in;
      worst = std::fmax(worst, std::abs(brute_fraction(sc.r_sat(t), sc.r_sun(t), 200) - conical(t).fraction));
    }
    std::printf("  max |fraction conical - brute force| in penumbra: %.4f\n", worst);
    EXPECT_LT(worst, 0.02);
  }
}

}  // namespace
}  // namespace adcs::est
