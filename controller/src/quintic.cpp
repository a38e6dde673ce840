#include "quintic.hpp"

namespace aerowrench::controller {

Blend quintic_blend(double t, double t0, double t1) {
  Blend b;
  if (t <= t0) return b;
  if (t >= t1) {
    b.s = 1.0;
    return b;
  }
  const double T = t1 - t0;
  const double x = (t - t0) / T;
  const double x2 = x * x;
  b.s = x2 * x * (10.0 - 15.0 * x + 6.0 * x2);
  b.ds = x2 * (30.0 - 60.0 * x + 30.0 * x2) / T;
  b.dds = x * (60.0 - 180.0 * x + 120.0 * x2) / (T * T);
  return b;
}

}  // namespace aerowrench::controller
