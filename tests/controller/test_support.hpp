// Shared test helpers: reference designs, an n = 8 and a balanced n = 12 design, random numbers.
#pragma once

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/design.hpp"
#include "reference_designs.hpp"

#include <Eigen/Geometry>
#include <random>
#include <string>

namespace aerowrench::controller::test {

inline Design tognon_n7() { return aerowrench::test::reference_design("tognon_n7_paper"); }
inline Design park_kim() { return aerowrench::test::reference_design("park_kim_table1"); }

// Tognon's etero-vectoring (d_i = 0.4 R_z(2 pi (i-1)/n) e1, k = 0.0192, c_i = (-1)^i) with seeded
// random unit directions; the first seed giving an omniplus design is used.
inline Design random_omniplus(int n, unsigned seed = 1) {
  const Design base = tognon_n7();
  for (unsigned s = seed;; ++s) {
    std::mt19937 rng(s);
    std::normal_distribution<double> normal(0.0, 1.0);
    Design d = base;
    d.name = "random-omniplus-n" + std::to_string(n);
    d.rotors.assign(n, base.rotors[0]);
    for (int i = 0; i < n; ++i) {
      Rotor& r = d.rotors[i];
      r.position_B_m = 0.4 * (Eigen::AngleAxisd(2.0 * M_PI * i / n, Eigen::Vector3d::UnitZ()) *
                              Eigen::Vector3d::UnitX());
      // One draw per statement, z first (constructor arguments are evaluated in an unspecified
      // order: GCC and clang differ, and would build different designs from one seed).
      const double z = normal(rng);
      const double y = normal(rng);
      r.direction_B = Eigen::Vector3d(normal(rng), y, z).normalized();
      r.spin = (i % 2 == 0) ? -1 : 1;  // (-1)^i with i = 1..n
    }
    d.hover_thrust_N.resize(0);
    if (check_omniplus(allocation_matrix(d)).omniplus) return d;
  }
}

// Park & Kim's hexarotor plus six rotors at the same places pointing the opposite way with the same
// spin: F = [F_A, -F_A], so F 1 = 0 (balanced, Tognon Def. 4), rank 6, n = 12.
inline Design balanced_n12() {
  Design d = park_kim();
  d.name = "balanced-n12";
  const int n = d.rotor_count();
  for (int i = 0; i < n; ++i) {
    Rotor r = d.rotors[i];
    r.direction_B = -r.direction_B;
    d.rotors.push_back(r);
  }
  for (Rotor& r : d.rotors) r.thrust_min_N = 0.5;
  d.hover_thrust_N.resize(0);
  return d;
}

// Uniform thrusts inside the box of the design.
inline Eigen::VectorXd random_thrusts(const Design& d, std::mt19937& rng, double lo_frac = 0.0,
                                      double hi_frac = 1.0) {
  std::uniform_real_distribution<double> unit(lo_frac, hi_frac);
  Eigen::VectorXd u(d.rotor_count());
  for (int i = 0; i < d.rotor_count(); ++i) {
    const Rotor& r = d.rotors[i];
    u[i] = r.thrust_min_N + unit(rng) * (r.thrust_max_N - r.thrust_min_N);
  }
  return u;
}

}  // namespace aerowrench::controller::test
