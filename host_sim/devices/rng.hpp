// Deterministic random numbers for the device models. Every model owns one engine, seeded by
// its owner (SimBoard derives one seed per model from the board seed), so adding reads of one
// sensor never changes the stream of another. Same seed -> bit-identical outputs: the normal
// deviates come from our own Box–Muller transform, not from std::normal_distribution (whose
// algorithm differs between standard libraries).
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

namespace adcs::sim {

class Rng {
 public:
  explicit Rng(std::mt19937_64 engine) : engine_(engine) {}
  explicit Rng(std::uint64_t seed = 1) : engine_(seed) {}

  /// Uniform in (0, 1): 53 random bits, never exactly 0 (log-safe).
  double uniform() {
    return (static_cast<double>(engine_() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  }

  /// Standard normal deviate (Box–Muller, second value cached).
  double gauss() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double phi = 6.283185307179586 * uniform();
    spare_ = r * std::sin(phi);
    has_spare_ = true;
    return r * std::cos(phi);
  }

  double gauss(double sigma) { return sigma * gauss(); }

  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// Independent seed for sub-model `stream` of an owner seeded with `seed` (SplitMix64 mix).
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace adcs::sim
