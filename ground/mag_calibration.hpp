// Ground-side magnetometer calibration (issue G, deliverable 5): hard iron (offset) and soft
// iron (symmetric 3×3) from a dump of raw magnetometer samples, attitude-independent.
//
// Model: b = W (m − o), m the raw sample, b the true field in the sensor axes, o the hard-iron
// offset, W the soft-iron (and scale) matrix. Only |b| is known on the ground (the attitude
// is not), so the fit is the ellipsoid fit generalised to a varying field magnitude
// (Alonso & Shuster 2002, "TWOSTEP", centred form; Vasconcelos et al. 2011 for the ellipsoid):
//   |b_k|² = (m_k − o)ᵀ M (m_k − o),  M = WᵀW,
// linear in p = (M (6 entries), c = M o, k = oᵀ M o):  m_kᵀ M m_k − 2 cᵀ m_k + k = |b_k|².
// Linear least squares for p, then o = M⁻¹ c and W = M^½ (the symmetric root: a rotation of
// W, i.e. a sensor misalignment, is not observable from magnitudes). |b_k| is the reference
// magnitude per sample (IGRF along the orbit, or the truth in a simulator log) or one
// constant (the classic sphere/ellipsoid fit, e.g. a lab Helmholtz-coil test).
// Host only (double, heap).
#pragma once
#include <string>
#include <vector>

#include "common/math/types.hpp"

namespace adcs::ground {

struct MagCalibration {
  bool ok = false;
  std::string error;                                //!< why not ok
  math::Vec3d offset = math::Vec3d::Zero();         //!< [input unit] hard iron o
  math::Mat3d soft_iron = math::Mat3d::Identity();  //!< [-] W: b = W (m − o)
  int n = 0;                                        //!< samples used
  double rms_before = 0.0;  //!< [input unit] rms of |m| − |b_ref| (raw)
  double rms_after = 0.0;   //!< [input unit] rms of |W (m − o)| − |b_ref| (calibrated)
};

/// Fit from raw samples m and reference magnitudes b_ref (same unit, b_ref.size() == m.size()).
/// Needs ≥ 10 samples well spread in direction (else not ok: the normal matrix is singular).
MagCalibration fit_mag_calibration(const std::vector<math::Vec3d>& m, const std::vector<double>& b_ref);

struct MagCsvColumns {
  std::string raw_prefix;  //!< columns <prefix>_x/_y/_z[_unit] of the raw samples
  std::string ref_prefix;  //!< columns of a reference field vector (its norm is used); empty: none
};

/// Reads a CSV with a header row. raw_prefix empty: the first of mag_raw*, raw_mag*,
/// mag*_counts*, mag0*, fw_b_B found; ref_prefix empty: b_B (the simulator's truth field)
/// if present. Without a reference column every |b_ref| = ref_norm (must then be > 0).
/// Returns false with a message on a missing column or file.
bool read_mag_csv(const std::string& path, MagCsvColumns& cols, double ref_norm, std::vector<math::Vec3d>& m,
                  std::vector<double>& b_ref, std::string& error);

class Session;
/// The `calibrate-mag` verb (ground/mag_calibration_verb.cpp); field [raw unit] used when the
/// file has no reference columns.
int verb_calibrate_mag(Session& s, const std::string& file, const std::string& raw_prefix,
                       const std::string& ref_prefix, double field);

}  // namespace adcs::ground
