#include "aerowrench/design/design_fingerprint.hpp"

#include <cstring>

namespace aerowrench {
namespace {

class Fnv1a64 {
 public:
  void add(double value) {
    const double canonical = value == 0.0 ? 0.0 : value;
    std::uint64_t bits = 0;
    std::memcpy(&bits, &canonical, sizeof bits);
    for (int byte = 0; byte < 8; ++byte) {
      hash_ ^= (bits >> (8 * byte)) & 0xffU;
      hash_ *= 1099511628211ULL;
    }
  }
  void add(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) add(v[i]);
  }
  std::uint64_t hash() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

}  // namespace

std::int32_t design_fingerprint(const Design& design) {
  Fnv1a64 h;
  h.add(static_cast<double>(design.rotor_count()));
  h.add(design.mass_kg);
  h.add(design.gravity_mps2);
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) h.add(design.inertia_B_kgm2(row, col));
  }
  for (const Rotor& r : design.rotors) {
    h.add(r.position_B_m);
    h.add(r.direction_B);
    h.add(static_cast<double>(r.spin));
    h.add(r.drag_ratio_m);
    h.add(r.thrust_min_N);
    h.add(r.thrust_max_N);
    h.add(r.thrust_coefficient);
  }
  constexpr std::uint64_t kModulus = 2147483647ULL;  // 2^31 - 1
  return static_cast<std::int32_t>(1 + h.hash() % kModulus);
}

}  // namespace aerowrench
