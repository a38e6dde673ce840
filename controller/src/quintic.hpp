// Internal: the quintic blend s(t) from 0 at t0 to 1 at t1 with zero first and second derivatives
// at both ends: s = 10 x^3 - 15 x^4 + 6 x^5, x = (t - t0) / (t1 - t0), clamped outside [t0, t1].
#pragma once

namespace aerowrench::controller {

struct Blend {
  double s = 0.0;    // value
  double ds = 0.0;   // ds/dt
  double dds = 0.0;  // d2s/dt2
};

Blend quintic_blend(double t, double t0, double t1);

}  // namespace aerowrench::controller
