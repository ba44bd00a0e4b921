#pragma once
// Deterministic random streams (DESIGN §3): each stage draws from its own
// stream derived from (seed, stage, actor), so results never depend on the
// order other stages ran in or on the thread count. The generator is
// SplitMix64 feeding xoshiro256**, and the distributions are our own, so the
// numbers are identical on every standard library.

#include <array>
#include <cstdint>
#include <string_view>

namespace eugene::core {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  // A stream for one stage and one actor (actor -1 for stage-wide draws).
  static Rng stream(std::uint64_t seed, std::string_view stage, int actor = -1);

  std::uint64_t next_u64();
  double uniform();                      // [0, 1)
  double uniform(double lo, double hi);  // [lo, hi)
  std::uint64_t below(std::uint64_t n);  // [0, n), n > 0, unbiased
  double normal();                       // standard normal (Box-Muller)

 private:
  std::array<std::uint64_t, 4> state_{};
};

}  // namespace eugene::core
