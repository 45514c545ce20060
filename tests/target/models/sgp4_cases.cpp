#include "tests/target/models/sgp4_cases.hpp"

#include <cstdint>
#include <cstring>

#include "estimation/sgp4/sgp4.hpp"

namespace adcs::test {
namespace {

struct Case {
  const char* line1;
  const char* line2;
  double stop_min;  //!< [min] points at stop * k / 10, k = 0..10 (Vallado's stop time)
};

// AAUSAT-II (VERIFIED-RECIPES.md) and the near-Earth cases of SGP4-VER.TLE, line 2 cut to 69
// columns (the file appends start/stop/step); 33333..33335 (stale checksums) are deep space.
constexpr Case kCases[] = {
    {"1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779",
     "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983", 10080.0},
    {"1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753",
     "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667", 4320.0},
    {"1 06251U 62025E   06176.82412014  .00008885  00000-0  12808-3 0  3985",
     "2 06251  58.0579  54.0425 0030035 139.1568 221.1854 15.56387291  6774", 2880.0},
    {"1 22312U 93002D   06094.46235912  .99999999  81888-5  49949-3 0  3953",
     "2 22312  62.1486  77.4698 0308723 267.9229  88.7392 15.95744531 98783", 1440.0},
    {"1 28057U 03049A   06177.78615833  .00000060  00000-0  35940-4 0  1836",
     "2 28057  98.4283 247.6961 0000884  88.1964 271.9322 14.35478080140550", 2880.0},
    {"1 28350U 04020A   06167.21788666  .16154492  76267-5  18678-3 0  8894",
     "2 28350  64.9977 345.6130 0024870 260.7578  99.9590 16.47856722116490", 2880.0},
    {"1 28872U 05037B   05333.02012661  .25992681  00000-0  24476-3 0  1534",
     "2 28872  96.4736 157.9986 0303955 244.0492 110.6523 16.46015938 10708", 60.0},
    {"1 29141U 85108AA  06170.26783845  .99999999  00000-0  13519-0 0   718",
     "2 29141  82.4288 273.4882 0015848 277.2124  83.9133 15.93343074  6828", 440.0},
    {"1 29238U 06022G   06177.28732010  .00766286  10823-4  13334-2 0   101",
     "2 29238  51.5595 213.7903 0202579  95.2503 267.9010 15.73823839  1061", 1440.0},
    {"1 88888U          80275.98708465  .00073094  13844-3  66816-4 0    87",
     "2 88888  72.8435 115.9689 0086731  52.6988 110.5714 16.05824518  1058", 1440.0},
};
constexpr int kSteps = 10;

std::int64_t scaled(double x, double scale) {
  const double y = x * scale;
  return static_cast<std::int64_t>(y >= 0.0 ? y + 0.5 : y - 0.5);
}

std::uint64_t bits(double x) {
  std::uint64_t u = 0;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

void print_point(hal::Console& out, std::uint32_t cat, int k, double t, est::Sgp4Error e,
                 const math::Vec3d& r, const math::Vec3d& v) {
  out.print("SGP4 ");
  out.print_uint(cat);
  out.print(" ");
  out.print_int(k);
  out.print(" ");
  out.print_int(scaled(t, 1e3));
  out.print(" ");
  out.print_int(static_cast<int>(e));
  for (int i = 0; i < 3; ++i) {
    out.print(" ");
    out.print_int(scaled(r[i], 1e10));
  }
  for (int i = 0; i < 3; ++i) {
    out.print(" ");
    out.print_int(scaled(v[i], 1e13));
  }
  for (int i = 0; i < 6; ++i) {
    out.print(" ");
    out.print_hex(bits(i < 3 ? r[i] : v[i - 3]), 16);
  }
  out.print("\n");
}

}  // namespace

int run_sgp4_cases(hal::Console& out) {
  int bad = 0;
  std::uint64_t lines = 0;
  for (const Case& c : kCases) {
    est::Tle tle;
    if (!est::parse_tle(c.line1, c.line2, tle).ok()) {
      out.print("SGP4_PARSE_FAILED ");
      out.print(c.line1);
      out.print("\n");
      ++bad;
      continue;
    }
    est::Sgp4 sgp4;
    const est::Sgp4Error ie = sgp4.init(tle);
    if (ie != est::Sgp4Error::None) {
      out.print("SGP4 ");
      out.print_uint(tle.catalog_number);
      out.print(" init ");
      out.print_int(static_cast<int>(ie));
      out.print("\n");
      ++lines;
      continue;
    }
    for (int k = 0; k <= kSteps; ++k) {
      const double t = c.stop_min * static_cast<double>(k) / static_cast<double>(kSteps);
      math::Vec3d r = math::Vec3d::Zero(), v = math::Vec3d::Zero();
      const est::Sgp4Error e = sgp4.propagate(t, r, v);
      print_point(out, tle.catalog_number, k, t, e, r, v);
      ++lines;
    }
  }
  out.print("SGP4_DONE ");
  out.print_uint(lines);
  out.print("\n");
  return bad;
}

}  // namespace adcs::test
