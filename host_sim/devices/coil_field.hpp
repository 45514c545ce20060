// Magnetic flux density of the on-board sources at a sensor: square current loops (air-core
// magnetorquers, Biot–Savart for straight segments) and point dipoles (iron-core coils,
// permanent magnet). Seed 001 Eq. 3.7 and 3.14 are the on-axis special cases used as oracles.
#pragma once
#include "common/math/types.hpp"

namespace adcs::sim {

constexpr double kMu0 = 1.25663706212e-6;  //!< [H/m] vacuum permeability (CODATA 2018)

/// [T] field of a point dipole m [A m^2] at displacement r [m] from it:
/// B = μ0/(4π) (3 r̂ (m·r̂) − m) / |r|³.
math::Vec3d dipole_field(const math::Vec3d& m, const math::Vec3d& r);

/// [T per A·turn] field at `point` of a square loop of side `side` [m] centred at `centre`
/// with unit normal `normal` (current counter-clockwise about the normal), one turn, 1 A.
/// Exact Biot–Savart sum over the four straight sides.
math::Vec3d square_loop_field_per_amp(const math::Vec3d& centre, const math::Vec3d& normal,
                                      double side, const math::Vec3d& point);

/// Seed 001 Eq. 3.14: on-axis field [T] of an n-turn square coil of side L at distance l.
double eq314_on_axis_field(double n_turns, double current_A, double side_m, double dist_m);

/// Seed 001 Eq. 3.7: on-axis field [T] of a cylindrical magnet (moment m, radius r) at l.
double eq37_on_axis_field(double moment, double dist_m, double radius_m);

}  // namespace adcs::sim
