// Panel sun angle from V, I, T (seed 002 Eq. 1–3) against the device model's operating point
// (host_sim/devices panel_operating_point: the truth).
#include <gtest/gtest.h>

#include <cmath>

#include "estimation/sunsensor/panel_angle.hpp"
#include "host_sim/devices/sun_sensors.hpp"
#include "tests/support/verify.hpp"

namespace {

using namespace adcs;
using namespace adcs::est::sun;

PanelModel onboard(const sim::PanelParams& p) {
  PanelModel m;
  m.isc0_A = static_cast<float>(p.isc0_A);
  m.voc0_V = static_cast<float>(p.voc0_V);
  m.vmpp_V = static_cast<float>(p.vmpp_V);
  m.impp_A = static_cast<float>(p.impp_A);
  m.v_t_V = static_cast<float>(p.v_t_V);
  m.disc_dT_A_K = static_cast<float>(p.disc_dT_A_K);
  m.dvoc_dT_V_K = static_cast<float>(p.dvoc_dT_V_K);
  m.t_ref_C = static_cast<float>(p.t_ref_C);
  return m;
}

TEST(PanelAngle, RecoversSunAngleFromTruthOperatingPoint) {
  const sim::PanelParams p;
  const PanelModel m = onboard(p);
  double worst = 0.0, worst_eq3 = 0.0;
  int n_loaded = 0, n_open = 0;
  for (double t_C = -20.0; t_C <= 60.0; t_C += 10.0) {
    for (double ang = 0.0; ang <= 80.0; ang += 2.0) {
      const double cs = std::cos(math::deg2rad(ang));
      const sim::PanelReading r = sim::panel_operating_point(p, cs, t_C);
      if (r.voltage_V <= 0.0) continue;
      const PanelAngle a = panel_cos_sigma(m, static_cast<float>(r.voltage_V), static_cast<float>(r.current_A),
                                           static_cast<float>(t_C));
      ASSERT_TRUE(a.valid);
      const double e = std::fabs(std::acos(std::min(1.0, static_cast<double>(a.cos_sigma))) - math::deg2rad(ang));
      if (a.open_circuit) {
        ++n_open;
      } else {
        ++n_loaded;
        worst_eq3 = std::max(worst_eq3, std::fabs(std::acos(std::min(1.0, static_cast<double>(a.cos_sigma_eq3))) -
                                                  math::deg2rad(ang)));
      }
      worst = std::max(worst, e);
    }
  }
  EXPECT_GT(n_loaded, 100);
  EXPECT_GE(n_open, 3);  // hot panels at large angles fall below the bus voltage
  EXPECT_LT(worst, math::deg2rad(0.5));  // float, near 0° acos amplifies rounding
  EXPECT_GT(worst_eq3, 2.0 * worst);     // Eq. 3 alone ignores V_oc(σ)
  adcs::test::report("G.sun.panel_angle_max_err_deg", math::rad2deg(worst), "deg", "< 0.5", worst < math::deg2rad(0.5));
  adcs::test::report("G.sun.panel_eq3_only_max_err_deg", math::rad2deg(worst_eq3), "deg", "info (seed Eq. 3 alone)", true);
}

TEST(PanelAngle, DarkPanel) {
  const PanelModel m;
  EXPECT_FALSE(panel_cos_sigma(m, 0.0f, 0.0f, 20.0f).valid);
}

}  // namespace
