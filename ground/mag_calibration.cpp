#include "ground/mag_calibration.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <Eigen/Dense>

namespace adcs::ground {

using math::Mat3d;
using math::Vec3d;

MagCalibration fit_mag_calibration(const std::vector<Vec3d>& m, const std::vector<double>& b_ref) {
  MagCalibration r;
  if (m.size() != b_ref.size() || m.size() < 10) {
    r.error = "need >= 10 samples with a reference magnitude each";
    return r;
  }
  // Rows (x², y², z², 2xy, 2xz, 2yz, −2x, −2y, −2z, 1) · p = |b|², p = (M, c, k); the raw data
  // are scaled by their rms norm s for conditioning (M, c, k rescale exactly).
  double s = 0.0;
  for (const Vec3d& v : m) s += v.squaredNorm();
  s = std::sqrt(s / double(m.size()));
  if (!(s > 0.0) || !std::isfinite(s)) {
    r.error = "raw samples are zero or not finite";
    return r;
  }
  // A (near-)constant magnitude R makes the 10 columns dependent ((λM, λc, λk + (1−λ)R²) fit
  // equally): then the classic ellipsoid fit, k dropped (9 columns, right-hand side 1), and M
  // is scaled afterwards so that (m − o)ᵀ M (m − o) = R².
  double lo = b_ref[0], hi = b_ref[0], r2 = 0.0;
  for (double b : b_ref) {
    lo = b < lo ? b : lo;
    hi = b > hi ? b : hi;
    r2 += (b / s) * (b / s);
  }
  r2 /= double(b_ref.size());
  const bool constant = (hi - lo) <= 0.02 * hi;
  // Normal equations in fixed size (the project builds with EIGEN_NO_MALLOC); the unused
  // 10th column of the constant case is pinned by a unit diagonal and a zero right-hand side.
  using Mat10 = Eigen::Matrix<double, 10, 10>;
  using Vec10 = Eigen::Matrix<double, 10, 1>;
  Mat10 N = Mat10::Zero();
  Vec10 g = Vec10::Zero();
  for (std::size_t k = 0; k < m.size(); ++k) {
    const Vec3d v = m[k] / s;
    Vec10 a;
    a << v.x() * v.x(), v.y() * v.y(), v.z() * v.z(), 2 * v.x() * v.y(), 2 * v.x() * v.z(), 2 * v.y() * v.z(),
        -2 * v.x(), -2 * v.y(), -2 * v.z(), constant ? 0.0 : 1.0;
    const double y = constant ? 1.0 : (b_ref[k] / s) * (b_ref[k] / s);
    N += a * a.transpose();
    g += a * y;
  }
  if (constant) N(9, 9) = 1.0;
  const Eigen::JacobiSVD<Mat10> svd(N, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();
  if (!(sv(9) > 1e-12 * sv(0))) {  // normal equations: the square of the design's 1e-6
    r.error = "samples do not span the sphere of directions (singular fit)";
    return r;
  }
  Vec10 p = svd.solve(g);
  Mat3d M;
  M << p(0), p(3), p(4), p(3), p(1), p(5), p(4), p(5), p(2);
  if (constant) {  // mᵀMm − 2cᵀm = 1 ⇒ (m − o)ᵀ M (m − o) = 1 + oᵀ M o
    const Vec3d o = M.ldlt().solve(Vec3d(p(6), p(7), p(8)));
    const double q = 1.0 + o.dot(M * o);
    if (!(q > 0.0)) {
      r.error = "fitted quadric is not an ellipsoid";
      return r;
    }
    M *= r2 / q;
    const Vec3d c_scaled = M * o;
    p.segment<3>(6) = c_scaled;
  }
  const Eigen::SelfAdjointEigenSolver<Mat3d> es(M);
  if (es.info() != Eigen::Success || !(es.eigenvalues().minCoeff() > 0.0)) {
    r.error = "fitted quadric is not an ellipsoid (M not positive definite)";
    return r;
  }
  const Vec3d c(p(6), p(7), p(8));
  r.offset = M.ldlt().solve(c) * s;                           // o = M⁻¹ c (rescaled)
  r.soft_iron = es.operatorSqrt();                            // W = M^½ (scale-free: |b|/s vs m/s)
  r.n = static_cast<int>(m.size());
  double e0 = 0.0, e1 = 0.0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    const double d0 = m[k].norm() - b_ref[k], d1 = (r.soft_iron * (m[k] - r.offset)).norm() - b_ref[k];
    e0 += d0 * d0;
    e1 += d1 * d1;
  }
  r.rms_before = std::sqrt(e0 / double(m.size()));
  r.rms_after = std::sqrt(e1 / double(m.size()));
  r.ok = true;
  return r;
}

namespace {

struct Triplet {
  std::array<int, 3> col{-1, -1, -1};
  bool complete() const { return col[0] >= 0 && col[1] >= 0 && col[2] >= 0; }
};

// "fw_b_B_x_nT" → prefix "fw_b_B", axis 0; names without an _x/_y/_z token: axis −1.
int split_name(const std::string& name, std::string& prefix) {
  std::vector<std::string> tok;
  std::stringstream ss(name);
  for (std::string t; std::getline(ss, t, '_');) tok.push_back(t);
  for (int i = static_cast<int>(tok.size()) - 1; i >= 1; --i) {
    const std::string& t = tok[static_cast<std::size_t>(i)];
    if (t == "x" || t == "y" || t == "z") {
      prefix.clear();
      for (int j = 0; j < i; ++j) prefix += (j ? "_" : "") + tok[static_cast<std::size_t>(j)];
      return t[0] - 'x';
    }
  }
  return -1;
}

bool contains(const std::string& s, const char* w) { return s.find(w) != std::string::npos; }

std::string pick_raw(const std::map<std::string, Triplet>& t) {
  const auto first = [&](auto pred) -> std::string {
    for (const auto& [p, tr] : t)
      if (tr.complete() && pred(p)) return p;
    return {};
  };
  std::string p = first([](const std::string& q) { return contains(q, "mag") && contains(q, "raw"); });
  if (p.empty()) p = first([](const std::string& q) { return contains(q, "mag") && contains(q, "count"); });
  if (p.empty()) p = first([](const std::string& q) { return q.rfind("mag", 0) == 0; });
  if (p.empty()) p = first([](const std::string& q) { return q == "fw_b_B"; });
  return p;
}

}  // namespace

bool read_mag_csv(const std::string& path, MagCsvColumns& cols, double ref_norm, std::vector<Vec3d>& m,
                  std::vector<double>& b_ref, std::string& error) {
  std::ifstream f(path);
  if (!f) {
    error = "cannot read " + path;
    return false;
  }
  std::string line;
  if (!std::getline(f, line)) {
    error = path + ": empty";
    return false;
  }
  std::map<std::string, Triplet> trip;
  {
    std::stringstream ss(line);
    int i = 0;
    for (std::string name; std::getline(ss, name, ','); ++i) {
      std::string prefix;
      const int ax = split_name(name, prefix);
      if (ax >= 0) trip[prefix].col[static_cast<std::size_t>(ax)] = i;
    }
  }
  if (cols.raw_prefix.empty()) cols.raw_prefix = pick_raw(trip);
  if (cols.ref_prefix.empty() && trip.count("b_B") && trip["b_B"].complete()) cols.ref_prefix = "b_B";
  const auto raw = trip.find(cols.raw_prefix);
  if (cols.raw_prefix.empty() || raw == trip.end() || !raw->second.complete()) {
    error = path + ": no raw magnetometer columns (<prefix>_x/_y/_z)" +
            (cols.raw_prefix.empty() ? std::string() : " for prefix " + cols.raw_prefix);
    return false;
  }
  const auto ref = trip.find(cols.ref_prefix);
  const bool have_ref = !cols.ref_prefix.empty() && ref != trip.end() && ref->second.complete();
  if (!cols.ref_prefix.empty() && !have_ref) {
    error = path + ": no reference columns for prefix " + cols.ref_prefix;
    return false;
  }
  if (!have_ref && !(ref_norm > 0.0)) {
    error = "no reference field columns: give the field magnitude (--field)";
    return false;
  }
  while (std::getline(f, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) v.push_back(std::strtod(x.c_str(), nullptr));
    const auto at = [&](const Triplet& t) {
      Vec3d r;
      for (int a = 0; a < 3; ++a) {
        const auto c = static_cast<std::size_t>(t.col[static_cast<std::size_t>(a)]);
        r[a] = c < v.size() ? v[c] : std::numeric_limits<double>::quiet_NaN();
      }
      return r;
    };
    const Vec3d mm = at(raw->second);
    const double b = have_ref ? at(ref->second).norm() : ref_norm;
    if (!mm.allFinite() || !std::isfinite(b) || mm.isZero()) continue;  // missing / invalid rows
    m.push_back(mm);
    b_ref.push_back(b);
  }
  return true;
}

}  // namespace adcs::ground
