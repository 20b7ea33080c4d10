// Deterministic random numbers for the data generator. std::mt19937_64's raw output is fixed by the
// C++ standard, but std::uniform_real_distribution and std::normal_distribution are not (they
// differ between standard libraries), so the conversions to uniform and normal values are written
// here: the same seed gives the same bytes on every platform.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

namespace dtf {

// SplitMix64 finaliser: a well-mixed 64-bit hash, used to derive independent seeds.
inline uint64_t mixSeed(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
// Seed of a sub-stream: hashSeeds(a, b, c) differs for every (a, b, c) with overwhelming odds.
inline uint64_t hashSeeds(uint64_t a, uint64_t b) { return mixSeed(mixSeed(a) ^ (b + 0x632be59bd9b4e019ULL)); }
inline uint64_t hashSeeds(uint64_t a, uint64_t b, uint64_t c) { return hashSeeds(hashSeeds(a, b), c); }
inline uint64_t hashSeeds(uint64_t a, uint64_t b, uint64_t c, uint64_t d) { return hashSeeds(hashSeeds(a, b, c), d); }

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(mixSeed(seed)) {}

  uint64_t nextU64() { return engine_(); }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n) (n > 0); the modulo bias is below 2^-40 for any n used here.
  uint64_t below(uint64_t n) { return engine_() % n; }
  // Standard normal by Box-Muller (both values used, so each call costs half a pair).
  double normal() {
    if (hasSpare_) {
      hasSpare_ = false;
      return spare_;
    }
    double u1 = 1.0 - uniform();  // (0, 1]
    double u2 = uniform();
    double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    hasSpare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
  }
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

}  // namespace dtf
