#include "host_sim/truth/spacecraft_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace adcs::sim {

using math::Mat3d;
using math::Quatd;
using math::Vec3d;

Mat3d inertia_from_principal(const Vec3d& principal_C, const Quatd& q_CB) {
  const Mat3d dcm_CB = math::to_dcm(math::normalized(q_CB));
  return dcm_CB.transpose() * principal_C.asDiagonal() * dcm_CB;
}

FaceSet box_faces(const Vec3d& size_S, const Vec3d& centre_B, double c_specular, double c_diffuse) {
  FaceSet faces{};
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3;
    const int a2 = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      Face& f = faces[static_cast<std::size_t>(2 * axis + side)];
      const double sign = side == 0 ? 1.0 : -1.0;
      f.normal_B = sign * Vec3d::Unit(axis);
      f.area = size_S[a1] * size_S[a2];
      f.cop_B = centre_B + f.normal_B * (0.5 * size_S[axis]);
      f.c_specular = c_specular;
      f.c_diffuse = c_diffuse;
    }
  }
  return faces;
}

namespace {

SpacecraftConfig aausat3_base() {
  SpacecraftConfig c;
  c.mass = seed001::kMass;
  c.inertia_B = inertia_from_principal(seed001::principal_inertia_C(), seed001::q_CB());
  c.com_S = seed001::com_S();
  c.size_S = seed001::size_S();
  c.drag_coefficient = 2.0;
  c.srp_crk = 1.5;
  return c;
}

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("SpacecraftConfig: " + what);
}

}  // namespace

SpacecraftConfig aausat3_config() {
  SpacecraftConfig c = aausat3_base();
  c.faces = box_faces(c.size_S, 0.5 * c.size_S - c.com_S, 0.3, 0.3);
  c.srp_model = SrpModel::kOptical;
  c.residual_dipole_B = Vec3d(1.0, 1.0, 1.0).normalized() * seed001::kResidualDipole;
  c.permanent_magnet_B = Vec3d(0.0, 0.0, -seed001::kPermanentMagnet);
  c.atmosphere_corotates = true;
  validate(c);
  return c;
}

SpacecraftConfig seed_e4_config() {
  SpacecraftConfig c = aausat3_base();
  c.faces = box_faces(c.size_S, 0.5 * c.size_S - c.com_S, 0.0, 0.0);
  c.srp_model = SrpModel::kSeedCrk;
  c.residual_dipole_B = Vec3d(1.0, 1.0, 1.0).normalized() * seed001::kResidualDipole;
  c.permanent_magnet_B = Vec3d::Zero();
  c.atmosphere_corotates = false;
  validate(c);
  return c;
}

void validate(const SpacecraftConfig& c) {
  if (!(c.mass > 0.0) || !std::isfinite(c.mass)) fail("mass must be positive");
  const Mat3d& J = c.inertia_B;
  if (!J.allFinite()) fail("inertia not finite");
  if ((J - J.transpose()).cwiseAbs().maxCoeff() > 1e-12 * J.cwiseAbs().maxCoeff()) {
    fail("inertia not symmetric");
  }
  const Vec3d ev = Eigen::SelfAdjointEigenSolver<Mat3d>(J, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(ev.minCoeff() > 0.0)) fail("inertia not positive definite");
  // Principal moments of a real body obey I_i <= I_j + I_k.
  if (ev[2] > ev[0] + ev[1] * (1.0 + 1e-9)) fail("inertia violates the triangle inequality");
  for (const Face& f : c.faces) {
    if (std::abs(f.normal_B.norm() - 1.0) > 1e-9) fail("face normal not unit");
    if (!(f.area >= 0.0)) fail("face area negative");
    if (f.c_specular < 0.0 || f.c_diffuse < 0.0 || f.c_specular + f.c_diffuse > 1.0) {
      fail("optical coefficients outside [0, 1]");
    }
  }
  if (!(c.drag_coefficient >= 0.0)) fail("drag coefficient negative");
  if (!(c.srp_crk >= 0.0 && c.srp_crk <= 2.0)) fail("C_rk outside [0, 2]");
}

}  // namespace adcs::sim
