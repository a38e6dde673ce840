#include "stepping_scheme.hpp"

namespace aerowrench::cosim {
namespace {

class Jacobi final : public SteppingScheme {
public:
  void step(CoupledSystem& s, long k, double t, double h) override {
    for (size_t l = 0; l < s.links.size(); ++l) s.link_values[l] = s.links[l].at(k - s.links[l].delay_steps);
    for (Component& c : s.components) send_inputs(c, s.link_values);
    for (Component& c : s.components) c.instance->do_step(t, h);
    for (size_t ci = 0; ci < s.components.size(); ++ci) {
      read_observed(s.components[ci]);
      store_outputs(s, ci, k + 1);
    }
  }
};

class GaussSeidel final : public SteppingScheme {
public:
  void step(CoupledSystem& s, long k, double t, double h) override {
    for (const size_t ci : s.order) {
      Component& c = s.components[ci];
      for (const size_t l : c.links_in) {
        const Link& link = s.links[l];
        const bool stepped = s.components[link.source].position < c.position;
        s.link_values[l] = link.at(k + (stepped ? 1 : 0) - link.delay_steps);
      }
      send_inputs(c, s.link_values);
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
