// Spacecraft configuration against seed 001 App. B (Table B.2), App. D.1/D.3 and Table 3.6.
#include <gtest/gtest.h>

#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "host_sim/truth/disturbances.hpp"
#include "host_sim/truth/spacecraft_config.hpp"

namespace adcs::sim {
namespace {

using math::Mat3d;
using math::Vec3d;

TEST(SpacecraftConfig, InertiaHasTableB2PrincipalMoments) {
  const SpacecraftConfig c = seed_e4_config();
  Eigen::SelfAdjointEigenSolver<Mat3d> es(c.inertia_B);
  // Table B.2: (0.0017, 0.0022, 0.0022) kg m², minor axis ≈ SBRF z (q ≈ 90° about y).
  EXPECT_NEAR(es.eigenvalues()[0], 0.0017, 1e-12);
  EXPECT_NEAR(es.eigenvalues()[1], 0.0022, 1e-12);
  EXPECT_NEAR(es.eigenvalues()[2], 0.0022, 1e-12);
  EXPECT_GT(std::abs(es.eigenvectors().col(0).z()), 0.99);
  EXPECT_NEAR((c.inertia_B - c.inertia_B.transpose()).norm(), 0.0, 1e-18);
  EXPECT_NEAR(c.mass, 0.95782, 1e-12);
}

TEST(SpacecraftConfig, TableB2QuaternionIsUnit) {
  // Raw table values, before normalisation: |q| = 1 to the printed 4 decimals.
  const math::Quatd q(0.6991, -0.0207, 0.7147, -0.0073);
  EXPECT_NEAR(q.norm(), 1.0, 1e-4);
}

TEST(SpacecraftConfig, CentreOfPressureMatchesAppD3) {
  // App. D.3: r_scp = (0.0009, 0.0011, 0.0120) m from the CoM to the CoP (box centre).
  const SpacecraftConfig c = seed_e4_config();
  Vec3d centre = Vec3d::Zero();
  for (const Face& f : c.faces) centre += f.cop_B / kNumFaces;
  EXPECT_NEAR(centre.x(), 0.0009, 0.05e-3);
  EXPECT_NEAR(centre.y(), 0.0011, 0.05e-3);
  EXPECT_NEAR(centre.z(), 0.0120, 0.05e-3);
}

TEST(SpacecraftConfig, MaximumExposedAreaMatchesAppD1) {
  // App. D.1: maximal exposed area 0.0185 m² (box 0.1 × 0.1 × 0.11 m). Exact maximum of
  // Σ A_i max(0, n_i·v̂) is |(0.011, 0.011, 0.010)| = 0.018574 m².
  const SpacecraftConfig c = seed_e4_config();
  double best = 0.0;
  for (int i = 0; i <= 180; ++i) {
    for (int j = 0; j < 360; ++j) {
      const double th = math::deg2rad(0.5 * i), ph = math::deg2rad(1.0 * j);
      const Vec3d v(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      double a = 0.0;
      for (const Face& f : c.faces) a += f.area * std::max(0.0, f.normal_B.dot(v));
      best = std::max(best, a);
    }
  }
  EXPECT_NEAR(best, 0.0185, 0.0185 * 0.005);
  EXPECT_LE(best, 0.018574 + 1e-9);
}

TEST(SpacecraftConfig, PermanentMagnetTorqueMatchesTable36) {
  // Table 3.6: 0.003 A m² gives 145.20 nN m at the high field and 54.45 nN m at the low field
  // (48 000 and 18 000 nT per §3.3, i.e. 144 and 54 nN m; the table rounds to 1 %).
  const SpacecraftConfig c = aausat3_config();
  EXPECT_NEAR(c.permanent_magnet_B.z(), -0.003, 1e-15);  // §7.1: opposite to z_B
  EXPECT_NEAR(magnetic_torque(c.permanent_magnet_B, Vec3d(48000e-9, 0, 0)).norm(), 145.20e-9, 145.20e-9 * 0.01);
  EXPECT_NEAR(magnetic_torque(c.permanent_magnet_B, Vec3d(0, 18000e-9, 0)).norm(), 54.45e-9, 54.45e-9 * 0.01);
}

TEST(SpacecraftConfig, ValidateRejectsUnphysicalValues) {
  SpacecraftConfig c = seed_e4_config();
  EXPECT_NO_THROW(validate(c));
  SpacecraftConfig bad_mass = c;
  bad_mass.mass = 0.0;
  EXPECT_THROW(validate(bad_mass), std::invalid_argument);
  SpacecraftConfig bad_j = c;
  bad_j.inertia_B = Vec3d(0.001, 0.001, 0.003).asDiagonal();  // 0.003 > 0.001 + 0.001
  EXPECT_THROW(validate(bad_j), std::invalid_argument);
  SpacecraftConfig bad_optics = c;
  bad_optics.faces[0].c_specular = 0.8;
  bad_optics.faces[0].c_diffuse = 0.3;
  EXPECT_THROW(validate(bad_optics), std::invalid_argument);
}

TEST(SpacecraftConfig, BoxFacesAreOutwardAndSized) {
  const FaceSet f = box_faces(Vec3d(0.1, 0.1, 0.11), Vec3d::Zero(), 0.0, 0.0);
  EXPECT_NEAR(f[0].area, 0.011, 1e-15);                 // +x face: 0.1 × 0.11
  EXPECT_NEAR(f[4].area, 0.010, 1e-15);                 // +z face: 0.1 × 0.1
  EXPECT_NEAR(f[1].normal_B.x(), -1.0, 0.0);            // −x face
  EXPECT_NEAR(f[5].cop_B.z(), -0.055, 1e-15);           // −z face centroid
}

}  // namespace
}  // namespace adcs::sim
