// Portable random numbers for campaigns: a run's stream depends only on (seed, run index),
// and the uniform/normal transforms are written here (std:: distributions differ between
// standard libraries), so a campaign gives the same bytes everywhere and on any number of
// threads.
#pragma once

#include <cstdint>
#include <random>

namespace unthrottled {

/// SplitMix64 finalizer (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
inline std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// The random stream of one run: mt19937_64 seeded from splitmix64 of (seed, run).
class RunRandom {
 public:
  RunRandom(std::uint64_t seed, std::uint64_t run)
      : engine_(splitmix64(splitmix64(seed) ^ splitmix64(run + 0x632be59bd9b4e019ULL))) {}

  /// Uniform on [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal by the Box-Muller transform (the second value is kept for the next call).
  double normal();
  /// Standard normal clipped to [-limit, limit] (limit <= 0: not clipped).
  double truncated_normal(double limit);

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace unthrottled
