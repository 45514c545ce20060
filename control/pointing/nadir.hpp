// Nadir reference = the orbit reference frame O of seed 001 §2.2.3 (estimation/frames/
// orbit_frame.hpp, the same axes): z_O towards the Earth's centre (−r̂), y_O = −(orbit
// normal) = −(r × v)/|r × v|, x_O = y_O × z_O (along v for a circular orbit).
// Body axes aligned with R: the camera (+z_B) looks down, the patch antenna (−z_B) up.
// Two-body rate (h = r × v constant):  ω_ON_O = (0, −|h|/r², 0),
//                                      ω̇_ON_O = (0, 2 |h| (r·v)/r⁴, 0).
#pragma once
#include "control/pointing/reference.hpp"

namespace adcs::control::pointing {

/// Nadir / orbit-frame reference. Invalid if nav is invalid, r ~ 0 or r ∥ v.
[[nodiscard]] StampedReference nadir_reference(const NavInput& nav);

}  // namespace adcs::control::pointing
