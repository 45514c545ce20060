// Sample mean / standard deviation helper for the noise-statistics tests.
#pragma once
#include <cmath>
#include <cstddef>

namespace adcs::sim::test {

struct Stats {
  double sum = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  void add(double x) {
    sum += x;
    sum2 += x * x;
    ++n;
  }
  double mean() const { return sum / static_cast<double>(n); }
  double stddev() const {
    const double m = mean();
    return std::sqrt((sum2 - static_cast<double>(n) * m * m) / static_cast<double>(n - 1));
  }
};

constexpr int kSamples = 100000;  // acceptance: 10^5 samples, mean and σ within 5 %

}  // namespace adcs::sim::test
