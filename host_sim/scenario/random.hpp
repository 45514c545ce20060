// Deterministic random numbers for scenario dispersions. std::mt19937_64 is fully specified
// by the C++ standard; the deviates are our own (not std::*_distribution, whose algorithms
// differ between standard libraries), so a seed gives the same numbers everywhere.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

namespace adcs::sim {

/// SplitMix64 finaliser (Steele, Lea, Flood 2014): decorrelates nearby seeds.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// Seed of Monte Carlo run `index` of a campaign: depends only on (campaign seed, index), so
/// sharded and unsharded campaigns draw identical runs.
constexpr std::uint64_t run_seed(std::uint64_t campaign_seed, std::uint64_t index) {
  return splitmix64(splitmix64(campaign_seed) ^ (index + 1) * 0xD1B54A32D192ED03ULL);
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : e_(seed) {}
  /// Uniform in (0, 1), 53 bits, never 0.
  double uniform() { return (static_cast<double>(e_() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box–Muller, no cached second value so draw order is simple).
  double gauss() {
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    return r * std::cos(6.283185307179586 * uniform());
  }

 private:
  std::mt19937_64 e_;
};

}  // namespace adcs::sim
