// Spacecraft configuration of the truth model: mass properties, outer surfaces for drag and
// solar radiation pressure, magnetic dipoles.
//
// Body frame B = the Satellite Body Reference Frame (SBRF) of seed 001 §2.2.5 (axes parallel to
// the structure, z towards the batteries), with its origin moved to the centre of mass. The
// firmware's sensors and magnetorquers are defined in the same axes.
#pragma once
#include <array>

#include "common/math/quaternion.hpp"
#include "common/math/types.hpp"

namespace adcs::sim {

/// One flat outer surface. Optical coefficients follow seed 001 §2.5.3: absorbed fraction
/// c_absorb = 1 − c_specular − c_diffuse.
struct Face {
  math::Vec3d normal_B = math::Vec3d::UnitX();  //!< [-] outward unit normal
  double area = 0.0;                            //!< [m^2]
  math::Vec3d cop_B = math::Vec3d::Zero();      //!< [m] centre of pressure relative to the CoM
  double c_specular = 0.0;                      //!< [-] specular reflection coefficient C_rs
  double c_diffuse = 0.0;                       //!< [-] diffuse reflection coefficient C_rd
};

constexpr int kNumFaces = 6;
using FaceSet = std::array<Face, kNumFaces>;

/// Radiation pressure model.
enum class SrpModel {
  kOptical,  //!< per face, absorbed + specular + diffuse (seed 001 Eq. 2.15–2.20)
  kSeedCrk,  //!< per face, force along −sun with C_rk (seed 001 Eq. 2.21, App. D.4)
};

struct SpacecraftConfig {
  double mass = 0.0;                              //!< [kg]
  math::Mat3d inertia_B = math::Mat3d::Identity();  //!< [kg m^2] about the CoM, B axes
  math::Vec3d com_S = math::Vec3d::Zero();        //!< [m] CoM in structure coordinates (SBRF corner origin)
  math::Vec3d size_S = math::Vec3d::Zero();       //!< [m] outer box dimensions along x, y, z
  FaceSet faces{};                                //!< outer surfaces (B axes, CoP relative to CoM)
  double drag_coefficient = 2.0;                  //!< [-] C_a, seed 001 §2.5.2
  SrpModel srp_model = SrpModel::kOptical;
  double srp_crk = 1.5;                           //!< [-] C_rk for SrpModel::kSeedCrk (0..2)
  math::Vec3d residual_dipole_B = math::Vec3d::Zero();   //!< [A m^2] residual dipole, seed 001 §2.5.4
  math::Vec3d permanent_magnet_B = math::Vec3d::Zero();  //!< [A m^2] permanent magnet, seed 001 §3.3
  bool atmosphere_corotates = true;  //!< drag uses v − ω_E × r (true) or the inertial velocity (seed)

  /// Sum of the dipoles fixed to the body (residual + permanent magnet) [A m^2].
  math::Vec3d fixed_dipole_B() const { return residual_dipole_B + permanent_magnet_B; }
};

/// Inertia tensor in B from principal moments I_C (CRF, seed 001 §2.2.4) and q_CB, the
/// attitude of the principal frame C relative to B: J_B = dcm_CBᵀ · diag(I_C) · dcm_CB.
math::Mat3d inertia_from_principal(const math::Vec3d& principal_C, const math::Quatd& q_CB);

/// Six faces of a rectangular box of dimensions size_S whose geometric centre lies at
/// centre_B relative to the CoM; the CoP of each face is its centroid.
FaceSet box_faces(const math::Vec3d& size_S, const math::Vec3d& centre_B, double c_specular,
                  double c_diffuse);

/// AAUSAT3 as in seed 001 (Table B.2 mass properties, App. D.1 box 0.1 × 0.1 × 0.11 m),
/// with the permanent magnet of Table 3.6 (0.003 A m²) along −z_B (§7.1: "opposite direction
/// of the satellite's z-axis"), a 0.001 A m² residual dipole (§2.5.4), optical SRP with
/// C_rs = C_rd = 0.3 (face-on C_rk = 1.5 as in App. D.4) and a co-rotating atmosphere.
SpacecraftConfig aausat3_config();

/// The parameters seed 001 App. D/E used for the E.4 disturbance maxima: same mass
/// properties and box, C_a = 2, C_rk = 1.5 (simplified radiation model), residual dipole
/// 0.001 A m² (direction fixed here to (1,1,1)/√3; the seed draws it at random), no permanent
/// magnet (E.4 reports only the residual), drag with the inertial velocity (Eq. 2.12).
SpacecraftConfig seed_e4_config();

/// Checks physical consistency (positive mass, symmetric positive-definite inertia obeying
/// the triangle inequalities, unit normals, coefficients in range). Throws
/// std::invalid_argument naming the first violated condition.
void validate(const SpacecraftConfig& config);

/// Seed 001 Table B.2 values and the E.4 scenario constants.
namespace seed001 {
constexpr double kMass = 0.95782;                                 //!< [kg] Table B.2
inline math::Vec3d principal_inertia_C() { return {0.0017, 0.0022, 0.0022}; }  //!< [kg m^2] Table B.2
/// Table B.2 quaternion SBRF→CRF, (q1, q2, q3, q4) scalar last in the seed, here scalar first.
inline math::Quatd q_CB() { return math::normalized(math::Quatd(0.6991, -0.0207, 0.7147, -0.0073)); }
inline math::Vec3d com_S() { return {0.04907, 0.04891, 0.04298}; }  //!< [m] Table B.2
inline math::Vec3d size_S() { return {0.10, 0.10, 0.11}; }         //!< [m] App. D.1
constexpr double kResidualDipole = 0.001;     //!< [A m^2] §2.5.4
constexpr double kPermanentMagnet = 0.003;    //!< [A m^2] Table 3.6
constexpr double kDensityE4 = 5e-14;          //!< [kg/m^3] App. E.4, ~630 km
constexpr double kDensityD3 = 1.454e-13;      //!< [kg/m^3] §2.5.2 / App. D.3, 600 km (CIRA 72)
constexpr double kAltitudeE4 = 630e3;         //!< [m] App. E (AAUSAT-II orbit)
constexpr double kInclinationE4_deg = 97.9326;  //!< [deg] AAUSAT-II TLE, §2.1.2
constexpr double kRaanE4_deg = 342.7215;        //!< [deg] AAUSAT-II TLE, §2.1.2
// App. E.4 maxima over 10 orbits [N m]
constexpr double kMaxGravityGradientE4 = 0.86e-9;
constexpr double kMaxResidualDipoleE4 = 50.43e-9;
constexpr double kMaxDragE4 = 0.91e-9;
constexpr double kMaxRadiationE4 = 1.43e-9;
}  // namespace seed001

}  // namespace adcs::sim
