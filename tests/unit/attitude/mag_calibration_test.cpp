// Ground magnetometer calibration (ground/mag_calibration.hpp) on synthetic data with a known
// hard iron and symmetric soft iron: random attitudes, field magnitude varying 20–50 µT as
// along an orbit (reference |b| per sample), 50 nT white noise; and the CSV reader on a file
// with the simulator log's column names.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "ground/mag_calibration.hpp"
#include "tests/support/verify.hpp"

namespace {

using namespace adcs;
using math::Mat3d;
using math::Vec3d;

struct Synthetic {
  std::vector<Vec3d> m, b_true;
  std::vector<double> ref;
};

// raw m = W⁻¹ b + o + noise, so that b = W (m − o).
Synthetic make(const Mat3d& W, const Vec3d& o, int n, double noise_nT, bool const_norm, unsigned seed) {
  std::mt19937_64 eng(seed);
  std::normal_distribution<double> nd;
  std::uniform_real_distribution<double> ud(20000.0, 50000.0);
  Synthetic s;
  const Mat3d Wi = W.inverse();
  for (int k = 0; k < n; ++k) {
    const Vec3d dir = Vec3d(nd(eng), nd(eng), nd(eng)).normalized();
    const double mag = const_norm ? 45000.0 : ud(eng);
    const Vec3d b = mag * dir;
    s.b_true.push_back(b);
    s.ref.push_back(mag);
    s.m.push_back(Wi * b + o + noise_nT * Vec3d(nd(eng), nd(eng), nd(eng)));
  }
  return s;
}

const Mat3d kW = (Mat3d() << 1.06, 0.03, -0.02, 0.03, 0.95, 0.015, -0.02, 0.015, 1.02).finished();
const Vec3d kO(5000.0, 1000.0, -3000.0);  // [nT] seed Table 6.2 bias as hard iron

TEST(MagCalibration, RecoversHardAndSoftIronWithVaryingFieldMagnitude) {
  const int n = adcs::test::scaled(2000, 20000);
  const Synthetic s = make(kW, kO, n, 50.0, false, 11);
  const ground::MagCalibration c = ground::fit_mag_calibration(s.m, s.ref);
  ASSERT_TRUE(c.ok) << c.error;
  const double e_o = (c.offset - kO).norm(), e_w = (c.soft_iron - kW).cwiseAbs().maxCoeff();
  double worst = 0.0;  // calibrated field vs truth
  for (std::size_t k = 0; k < s.m.size(); ++k) worst = std::max(worst, (c.soft_iron * (s.m[k] - c.offset) - s.b_true[k]).norm());
  std::printf("n %d: offset error %.1f nT, soft-iron max element error %.2e, rms |b| error %.1f -> %.1f nT, worst vector error %.0f nT\n",
              n, e_o, e_w, c.rms_before, c.rms_after, worst);
  adcs::test::report("G.magcal.offset_error", e_o, "nT", "<= 20 nT (noise 50 nT)", e_o <= 20.0);
  adcs::test::report("G.magcal.soft_iron_max_error", e_w, "-", "<= 5e-4", e_w <= 5e-4);
  EXPECT_LE(e_o, 20.0);
  EXPECT_LE(e_w, 5e-4);
  EXPECT_GT(c.rms_before, 2000.0);  // the raw data are far off
  EXPECT_LT(c.rms_after, 60.0);     // ≈ the 50 nT noise
  EXPECT_LT(worst, 400.0);          // 4σ of the noise + residual fit error, on 20–50 µT
}

TEST(MagCalibration, ConstantMagnitudeIsTheEllipsoidFitAndDegenerateDataIsRefused) {
  const Synthetic s = make(kW, kO, 1000, 0.0, true, 5);
  const ground::MagCalibration c = ground::fit_mag_calibration(s.m, s.ref);
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_LT((c.offset - kO).norm(), 1e-4);        // noise-free: exact (nT)
  EXPECT_LT((c.soft_iron - kW).cwiseAbs().maxCoeff(), 1e-9);
  // samples in one plane (a spin about one axis only): no fit
  std::vector<Vec3d> flat;
  std::vector<double> ref;
  for (int k = 0; k < 100; ++k) {
    flat.emplace_back(40000.0 * std::cos(0.1 * k), 40000.0 * std::sin(0.1 * k), 0.0);
    ref.push_back(40000.0);
  }
  const ground::MagCalibration d = ground::fit_mag_calibration(flat, ref);
  EXPECT_FALSE(d.ok);
  EXPECT_FALSE(d.error.empty());
  EXPECT_FALSE(ground::fit_mag_calibration(std::vector<Vec3d>(5, Vec3d(1, 2, 3)), std::vector<double>(5, 1.0)).ok);
}

TEST(MagCalibration, ReadsSimulatorLogColumns) {
  const Synthetic s = make(kW, kO, 500, 20.0, false, 3);
  const std::string path = testing::TempDir() + "mag_cal_log.csv";
  {
    std::ofstream f(path);
    f.precision(12);
    f << "t_s,b_B_x_nT,b_B_y_nT,b_B_z_nT,mode,fw_b_B_x_nT,fw_b_B_y_nT,fw_b_B_z_nT\n";
    for (std::size_t k = 0; k < s.m.size(); ++k) {
      // the reference columns are a rotated field of the same magnitude (only |b| is used)
      const Vec3d b(s.b_true[k].z(), s.b_true[k].x(), s.b_true[k].y());
      f << k << ',' << b.x() << ',' << b.y() << ',' << b.z() << ",3," << s.m[k].x() << ',' << s.m[k].y() << ','
        << s.m[k].z() << '\n';
    }
    f << "999,nan,nan,nan,3,nan,0,0\n";  // invalid row: skipped
  }
  ground::MagCsvColumns cols;
  std::vector<Vec3d> m;
  std::vector<double> ref;
  std::string err;
  ASSERT_TRUE(ground::read_mag_csv(path, cols, 0.0, m, ref, err)) << err;
  EXPECT_EQ(cols.raw_prefix, "fw_b_B");
  EXPECT_EQ(cols.ref_prefix, "b_B");
  ASSERT_EQ(m.size(), s.m.size());
  EXPECT_NEAR(ref[7], s.ref[7], 1e-6 * s.ref[7]);
  const ground::MagCalibration c = ground::fit_mag_calibration(m, ref);
  ASSERT_TRUE(c.ok);
  EXPECT_LT((c.offset - kO).norm(), 50.0);
  ground::MagCsvColumns bad{"nope", ""};
  EXPECT_FALSE(ground::read_mag_csv(path, bad, 0.0, m, ref, err));
  EXPECT_FALSE(ground::read_mag_csv(path + ".missing", cols, 0.0, m, ref, err));
  std::remove(path.c_str());
}

}  // namespace
