// Twelve tilted cells (seed 000 §5.4–5.5, i = 11°): Grubin's cone intersection, observability
// over the whole sphere, noise with the seed's cell noise (3σ = 0.104 mA on 121.4 mA).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <vector>

#include "estimation/sunsensor/tilted_cell_sun.hpp"
#include "host_sim/devices/sun_sensors.hpp"
#include "tests/support/verify.hpp"
#include "tests/unit/sunsensor/test_util.hpp"

namespace {

using namespace adcs;
using namespace adcs::est::sun;
using adcs::test_sun::angle_f;
using adcs::test_sun::fibonacci;
using math::Vec3d;
using math::Vec3f;

constexpr double kCut = 0.08715574274765817;  // cos 85°

struct Cells {
  Vec3f n[kTiltedCells];
  Cells() { tilted_normals(math::deg2rad(11.0f), n); }
};

void cell_cosines(const Cells& cells, const Vec3d& s, float (&c)[kTiltedCells]) {
  for (int k = 0; k < kTiltedCells; ++k) {
    const double x = cells.n[k].cast<double>().dot(s);
    c[k] = static_cast<float>(x > kCut ? x : 0.0);
  }
}

TEST(Tilted, NormalsMatchDeviceModel) {
  const Cells cells;
  const auto dev = sim::tilted_cell_normals(math::deg2rad(11.0));
  for (int k = 0; k < kTiltedCells; ++k) {
    EXPECT_LT((cells.n[k].cast<double>() - dev[static_cast<std::size_t>(k)]).norm(), 1e-6) << k;
  }
}

TEST(Tilted, GrubinHandCase) {
  Vec3f sp, sm;
  ASSERT_TRUE(grubin(Vec3f::UnitX(), 0.5f, Vec3f::UnitY(), 0.5f, sp, sm));
  EXPECT_LT((sp - Vec3f(0.5f, 0.5f, std::sqrt(0.5f))).norm(), 1e-6f);
  EXPECT_LT((sm - Vec3f(0.5f, 0.5f, -std::sqrt(0.5f))).norm(), 1e-6f);
  EXPECT_FALSE(grubin(Vec3f::UnitX(), 0.9f, Vec3f::UnitY(), 0.9f, sp, sm));  // cones apart
  EXPECT_FALSE(grubin(Vec3f::UnitX(), 0.5f, Vec3f::UnitX(), 0.5f, sp, sm));  // parallel
}

// Observability: at every direction of a 20000-point grid at least 3 cells are lit (α < 85°)
// and their normals span R³ (smallest eigenvalue of Σ n nᵀ), and the algorithm recovers the
// direction from noise-free inputs (with and without the refinement).
TEST(Tilted, ObservableEverywhereOnTheSphere) {
  const Cells cells;
  TiltedConfig grub;
  grub.refine = false;
  TiltedConfig ref;
  int min_lit = 99;
  double min_eig = 1e9, worst_g = 0.0, worst_r = 0.0;
  Vec3d worst_g_s = Vec3d::Zero();
  const int n = adcs::test::scaled(20000, 200000);
  for (int k = 0; k < n; ++k) {
    const Vec3d s = fibonacci(k, n);
    float c[kTiltedCells];
    cell_cosines(cells, s, c);
    math::Mat3d a = math::Mat3d::Zero();
    int lit = 0;
    for (int j = 0; j < kTiltedCells; ++j) {
      if (c[j] > 0.0f) {
        ++lit;
        a += cells.n[j].cast<double>() * cells.n[j].cast<double>().transpose();
      }
    }
    if (lit < min_lit) {
      min_lit = lit;
      std::printf("fewest lit cells so far: %d at s = (%.4f %.4f %.4f)\n", lit, s.x(), s.y(), s.z());
    }
    min_eig = std::min(min_eig, Eigen::SelfAdjointEigenSolver<math::Mat3d>(a).eigenvalues()(0));
    const SunVectorMeas mg = sun_tilted(grub, cells.n, c);
    const SunVectorMeas mr = sun_tilted(ref, cells.n, c);
    ASSERT_EQ(mg.flag, SunFlag::Ok) << s.transpose();
    ASSERT_EQ(mr.flag, SunFlag::Ok) << s.transpose();
    if (angle_f(mg.s_B, s) > worst_g) {
      worst_g = angle_f(mg.s_B, s);
      worst_g_s = s;
    }
    worst_r = std::max(worst_r, angle_f(mr.s_B, s));
  }
  // Seed 000 §5.4 claims "a minimum of four solar cells" lit; with the 85° cut we find 3
  // (e.g. near the directions printed above): enough, and well conditioned.
  EXPECT_GE(min_lit, 3);
  EXPECT_GT(min_eig, 0.01);
  std::printf("noise-free worst: Grubin %.3g rad at s = (%.4f %.4f %.4f), refined %.3g rad\n", worst_g, worst_g_s.x(),
              worst_g_s.y(), worst_g_s.z(), worst_r);
  // Grubin alone (refine = false): exact except where the two cones it intersects are nearly
  // tangent, where float loses the intersection: 0.0072 rad at s = (−0.165, 0.905, −0.391) on
  // the 200 000-point grid (< 1e-3 rad on the 20 000-point one). The least-squares refinement (the
  // default) removes it: 3.4e-7 rad everywhere.
  EXPECT_LT(worst_g, 1e-2);
  EXPECT_LT(worst_r, 1e-3);
  adcs::test::report("G.sun.tilted_min_lit_cells", min_lit, "cells", ">= 3 (seed: 4)", min_lit >= 3);
  adcs::test::report("G.sun.tilted_min_eig_lit_normals", min_eig, "-", "> 0.01", min_eig > 0.01);
  adcs::test::report("G.sun.tilted_noisefree_max_err_deg", math::rad2deg(worst_r), "deg", "< 0.06 (refined, the default)",
                     worst_r < 1e-3);
  adcs::test::report("G.sun.tilted_grubin_alone_noisefree_max_err_deg", math::rad2deg(worst_g), "deg",
                     "info (near-tangent cones, float)", worst_g < 1e-2);
}

TEST(Tilted, NoiseSeedCellNoise) {
  const Cells cells;
  TiltedConfig grub;
  grub.refine = false;
  const TiltedConfig ref;
  const double sigma = 0.104e-3 / 3.0 / 121.4e-3;  // seed 000 §3.8 3σ = 0.104 mA, Table 7 I_sc
  std::mt19937_64 eng(11);
  std::normal_distribution<double> nd(0.0, sigma);
  std::vector<double> eg, er;
  const int n = adcs::test::scaled(20000, 200000);
  for (int k = 0; k < n; ++k) {
    const Vec3d s = fibonacci(k % 9973, 9973);
    float c[kTiltedCells];
    cell_cosines(cells, s, c);
    for (float& x : c) x = static_cast<float>(x + nd(eng));
    const SunVectorMeas a = sun_tilted(grub, cells.n, c);
    const SunVectorMeas b = sun_tilted(ref, cells.n, c);
    ASSERT_EQ(a.flag, SunFlag::Ok);
    ASSERT_EQ(b.flag, SunFlag::Ok);
    eg.push_back(angle_f(a.s_B, s));
    er.push_back(angle_f(b.s_B, s));
  }
  const double p95g = adcs::test_sun::percentile(eg, 0.95), p95r = adcs::test_sun::percentile(er, 0.95);
  EXPECT_LT(p95r, p95g);
  EXPECT_LT(p95r, math::deg2rad(0.2));
  adcs::test::report("G.sun.tilted_grubin_noise_p95_deg", math::rad2deg(p95g), "deg", "info", true);
  adcs::test::report("G.sun.tilted_refined_noise_p95_deg", math::rad2deg(p95r), "deg", "< 0.2 and < Grubin", p95r < p95g);
}

TEST(Tilted, EclipseAndTooFewLit) {
  const Cells cells;
  const TiltedConfig cfg;
  float dark[kTiltedCells] = {};
  EXPECT_EQ(sun_tilted(cfg, cells.n, dark).flag, SunFlag::Eclipse);
  float two[kTiltedCells] = {};
  two[0] = 0.9f;
  two[1] = 0.8f;
  EXPECT_EQ(sun_tilted(cfg, cells.n, two).flag, SunFlag::TooFewLit);
}

}  // namespace
