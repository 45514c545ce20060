// Models of the gyro-less rate EKF (seed 000 §5.1), float.
//  * Dynamics: torque-free Euler equations in principal axes, ω̇ = J⁻¹(−ω × Jω); the seed's
//    Jacobian F (its first row (J_yy − J_zz) x̂3/J_xx, (J_yy − J_zz) x̂2/J_xx, etc.).
//  * Measurement: the body-frame vector of a fixed (or slowly turning) reference direction
//    turns by −ω Δt between samples. The seed linearises ∂b/∂t ≈ [b×] ω, i.e.
//    b_{k+1} − b_k ≈ [b_k×] ω Δt (H = [b×] Δt; the seed prints z = b_k − b_{k+1}, the
//    opposite sign of its own H — we use z = b_{k+1} − b_k). Exact for a constant ω over the
//    step (Rodrigues/Cayley): b_{k+1} − b_k = [(b_k + b_{k+1})×] g, g = tan(|ω|Δt/2) ω/|ω|,
//    valid for |ω|Δt < π; we evaluate it at the mid-step rate.
#pragma once
#include "common/math/types.hpp"

namespace adcs::est::rate {

/// ω̇ [rad/s²] for principal inertias J = (J_xx, J_yy, J_zz) [kg m²].
math::Vec3f euler_rate(const math::Vec3f& J, const math::Vec3f& w);
/// Seed 000 §5.1 Jacobian F = ∂ω̇/∂ω at w.
math::Mat3f euler_jacobian(const math::Vec3f& J, const math::Vec3f& w);
/// One RK4 step of the Euler equations over dt [s].
math::Vec3f propagate_rate(const math::Vec3f& J, const math::Vec3f& w, float dt);

/// g(ω) = tan(|ω|Δt/2) ω/|ω| and its Jacobian G = ∂g/∂ω (series near ω = 0).
void cayley_vector(const math::Vec3f& w, float dt, math::Vec3f& g, math::Mat3f& G);

}  // namespace adcs::est::rate
