#include "host_sim/devices/coil_field.hpp"

#include <cmath>

namespace adcs::sim {

using math::Vec3d;

Vec3d dipole_field(const Vec3d& m, const Vec3d& r) {
  const double d = r.norm();
  if (d <= 0.0) return Vec3d::Zero();
  const Vec3d u = r / d;
  return (kMu0 / (4.0 * math::kPi<double>)) * (3.0 * u * m.dot(u) - m) / (d * d * d);
}

namespace {
// Field of a straight segment a->b carrying 1 A at p (finite-wire Biot–Savart):
// B = μ0/(4π) (d̂ × ρ̂)/ρ (cos θ2 − cos θ1) with ρ the perpendicular distance.
Vec3d segment_field(const Vec3d& a, const Vec3d& b, const Vec3d& p) {
  const Vec3d l = b - a;
  const double len = l.norm();
  const Vec3d d = l / len;
  const Vec3d ap = p - a;
  const Vec3d rho = ap - d * ap.dot(d);  // from the wire line to p
  const double rho_n = rho.norm();
  if (rho_n < 1e-12) return Vec3d::Zero();
  const Vec3d bp = p - b;
  const double c1 = ap.dot(d) / ap.norm();
  const double c2 = bp.dot(d) / bp.norm();
  return (kMu0 / (4.0 * math::kPi<double>)) * (c1 - c2) / rho_n * d.cross(rho / rho_n);
}
}  // namespace

Vec3d square_loop_field_per_amp(const Vec3d& centre, const Vec3d& normal, double side,
                                const Vec3d& point) {
  const Vec3d n = normal.normalized();
  // Any unit vector orthogonal to n, then the right-handed in-plane pair (u, v).
  const Vec3d helper = std::abs(n.x()) < 0.9 ? Vec3d::UnitX() : Vec3d::UnitY();
  const Vec3d u = n.cross(helper).normalized();
  const Vec3d v = n.cross(u);
  const double h = 0.5 * side;
  // Corners counter-clockwise about n: (u,v) = (+,+) -> (−,+) -> (−,−) -> (+,−).
  const Vec3d c[4] = {centre + h * u + h * v, centre - h * u + h * v, centre - h * u - h * v,
                      centre + h * u - h * v};
  Vec3d b = Vec3d::Zero();
  for (int i = 0; i < 4; ++i) b += segment_field(c[i], c[(i + 1) % 4], point);
  return b;
}

double eq314_on_axis_field(double n_turns, double current_A, double side_m, double dist_m) {
  const double L2 = side_m * side_m;
  const double l2 = dist_m * dist_m;
  return n_turns * kMu0 * current_A * L2 /
         (2.0 * math::kPi<double> * (l2 + L2 / 4.0) * std::sqrt(l2 + L2 / 2.0));
}

double eq37_on_axis_field(double moment, double dist_m, double radius_m) {
  const double s = dist_m * dist_m + radius_m * radius_m;
  return kMu0 * moment / (2.0 * math::kPi<double> * s * std::sqrt(s));
}

}  // namespace adcs::sim
