// Seeded, copyable Gaussian generator: xoshiro256** seeded by splitmix64, Box-Muller normals.
// Its whole state is a plain value, so a plant snapshot can save and restore it bit for bit.
#pragma once

#include <array>
#include <cstdint>

namespace aerowrench {

struct RandomState {
  std::array<std::uint64_t, 4> s{};
  double spare_normal = 0.0;
  bool has_spare = false;
};

class GaussianRandom {
 public:
  explicit GaussianRandom(std::uint64_t seed);
  std::uint64_t next_u64();
  double uniform();  // in (0, 1)
  double normal();   // N(0, 1)
  double normal(double sigma) { return sigma == 0.0 ? 0.0 : sigma * normal(); }
  const RandomState& state() const { return state_; }
  void set_state(const RandomState& state) { state_ = state; }

 private:
  RandomState state_;
};

}  // namespace aerowrench
