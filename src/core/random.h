#pragma once
// Deterministic random numbers. There is no global generator in teletwin: every consumer owns an
// Rng seeded from the scenario seed and a stream name, so adding a consumer never shifts another's
// draws. The distributions are written here (not std::normal_distribution) so that results are
// bit-identical across standard libraries.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

namespace teletwin {

// SplitMix64 finaliser; good avalanche, used to derive stream seeds.
constexpr uint64_t Mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// FNV-1a hash of a stream name, to derive independent streams from one seed.
constexpr uint64_t HashName(std::string_view name) {
  uint64_t h = 0xCBF29CE484222325ull;
  for (char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ull;
  }
  return h;
}

// xoshiro256** generator with portable uniform and normal draws.
class Rng {
 public:
  explicit Rng(uint64_t seed, std::string_view stream = "") {
    uint64_t x = Mix64(seed ^ HashName(stream));
    for (auto& s : s_) {
      x = Mix64(x);
      s = x;
    }
  }

  // next raw 64-bit value
  uint64_t Next() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  // uniform in [0, 1) with 53 random bits
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

  // uniform in [lo, hi)
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

  // standard normal by Box-Muller (one value per call; the pair's second value is discarded so
  // the stream position depends only on the number of calls)
  double Normal() {
    double u1 = Uniform();
    while (u1 <= 0.0) u1 = Uniform();
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

  // normal with mean and standard deviation
  double Normal(double mean, double stddev) { return mean + stddev * Normal(); }

  // integer uniform in [0, n)
  uint64_t Below(uint64_t n) { return n == 0 ? 0 : Next() % n; }

 private:
  static constexpr uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

}  // namespace teletwin
