// Cost of the hot device-model paths (not a test: prints ns per call). Run:
//   build/<dir>/tests/unit/sim_devices/sim_devices_bench
#include <chrono>
#include <cstdio>

#include "host_sim/devices/sim_board.hpp"

using namespace adcs;
using namespace adcs::sim;

template <class F>
static double ns_per_call(int n, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) f(i);
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / n;
}

int main() {
  SimActuators act;
  SimBoard b(default_board_config(2, 1), act);
  DeviceTruth d;
  d.b_B = math::Vec3d(20e-6, -10e-6, 30e-6);
  b.update_truth(d);
  MagnetometerModel model(MagnetometerParams{}, Rng(1));
  volatile double sink = 0;
  const int n = 1000000;
  const double t_model = ns_per_call(n, [&](int) { sink = sink + model.measure(d.b_B).x(); });
  const double t_field = ns_per_call(n, [&](int i) { sink = sink + b.field_at_magnetometer_B(0, 1e-6 * i).x(); });
  const double t_i2c = ns_per_call(n, [&](int i) {
    b.set_time_us(static_cast<TimeUs>(i) * 2000);
    const std::uint8_t c = hmc6343::kPostMag;
    (void)b.i2c().write(kMagAddr7[0], &c, 1);
    b.set_time_us(static_cast<TimeUs>(i) * 2000 + 1000);
    std::uint8_t rx[6];
    (void)b.i2c().read(kMagAddr7[0], rx, 6);
    sink = sink + rx[0];
  });
  const double t_adc = ns_per_call(n, [&](int i) {
    std::uint16_t c;
    (void)b.adc().read(static_cast<std::uint8_t>(i % 3), c);
    sink = sink + c;
  });
  // One 10 Hz period as the firmware drives it: 3 duties, 6 enables on and off, evaluate.
  double t = 0;
  const double t_period = ns_per_call(100000, [&](int) {
    for (int a = 0; a < 3; ++a) act.command_duty(2, a, 6000, t);
    for (int k = 1; k <= 6; ++k) act.command_enable(2, k, true, t);
    for (int k = 1; k <= 6; ++k) act.command_enable(2, k, false, t + 0.088);
    sink = sink + act.evaluate(0.1).dipole_B.x();
    t += 0.1;
  });
  std::printf("magnetometer model measure():            %8.1f ns\n", t_model);
  std::printf("field at magnetometer (Earth+magnet+9 coils): %8.1f ns\n", t_field);
  std::printf("HMC6343 post-mag over I2C (write + read): %8.1f ns\n", t_i2c);
  std::printf("gyro ADC read:                           %8.1f ns\n", t_adc);
  std::printf("actuator period (15 commands + evaluate): %8.1f ns\n", t_period);
  return 0;
}
