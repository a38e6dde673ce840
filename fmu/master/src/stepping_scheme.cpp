#include "stepping_scheme.hpp"

namespace aerowrench::cosim {
namespace {

class Jacobi final : public SteppingScheme {
 public:
  long ring_offset(const CoupledSystem&, const Link& link) const override {
    return -link.delay_steps;
  }

  void step(CoupledSystem& s, long k, double t, double h) override {
    for (Component& c : s.components) send_inputs(c, k);
    for (Component& c : s.components) c.instance->do_step(t, h);
    for (size_t ci = 0; ci < s.components.size(); ++ci) {
      read_observed(s.components[ci]);
      store_outputs(s, ci, k + 1);
    }
  }
};

class GaussSeidel final : public SteppingScheme {
 public:
  long ring_offset(const CoupledSystem& s, const Link& link) const override {
    const bool stepped = s.components[link.source].position < s.components[link.target].position;
    return (stepped ? 1 : 0) - link.delay_steps;
  }

  void step(CoupledSystem& s, long k, double t, double h) override {
    for (const size_t ci : s.order) {
      Component& c = s.components[ci];
      send_inputs(c, k);
      c.instance->do_step(t, h);
      read_observed(c);
      store_outputs(s, ci, k + 1);
    }
  }
};

}  // namespace

std::unique_ptr<SteppingScheme> make_stepping_scheme(Algorithm algorithm) {
  if (algorithm == Algorithm::Jacobi) return std::make_unique<Jacobi>();
  return std::make_unique<GaussSeidel>();
}

}  // namespace aerowrench::cosim
