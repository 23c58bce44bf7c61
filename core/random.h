// Seeded randomness. Every random draw in throwcam comes from a Rng built from the study seed
// and a stream index (e.g. the throw number), so results do not depend on thread count or on
// the order in which work items run.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace throwcam {

// SplitMix64 finaliser: decorrelates (seed, stream) pairs into independent engine seeds.
constexpr std::uint64_t MixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream) : engine_(MixSeed(seed, stream)) {}

  // Uniform in [lo, hi). Implemented directly (not std::uniform_real_distribution) so the
  // sequence is identical across standard libraries.
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Unit(); }
  // Uniform in [-half_width, +half_width).
  double Symmetric(double half_width) { return Uniform(-half_width, half_width); }
  // Standard normal by Box-Muller on the engine's own bits, for the same reason.
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = 0.0;
    do {
      u1 = Unit();
    } while (u1 <= 0.0);
    const double u2 = Unit();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    spare_ = radius * std::sin(2.0 * 3.14159265358979323846 * u2);
    has_spare_ = true;
    return radius * std::cos(2.0 * 3.14159265358979323846 * u2);
  }
  std::uint64_t Bits() { return engine_(); }
  // Fisher-Yates on the engine's own bits (std::shuffle's draws differ between libraries).
  template <class T>
  void Shuffle(std::vector<T>& v) {
    for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[static_cast<size_t>(Bits() % i)]);
  }

 private:
  double Unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace throwcam
