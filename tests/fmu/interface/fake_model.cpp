// A minimal adapter for the glue tests: y[1] = tunable_offset + integral of gain * x (exact for
// a piecewise-constant x); y[2] = count. initialize() throws for gain < 0; fake_model_builds()
// counts its calls, so that the tests see when the glue builds the model.
#include <stdexcept>

#include "FakeModel_variables.hpp"
#include "aerowrench/fmu/model.hpp"

namespace aerowrench::fmu {

int g_fake_model_builds = 0;

namespace {

namespace vr = FakeModel::vr;

class Integrator final : public Model {
 public:
  void initialize(ValueStore& values, double) override {
    ++g_fake_model_builds;
    if (values.real(vr::gain) < 0.0) throw std::invalid_argument("gain must be >= 0");
    integral_ = 0.0;
    write(values);
  }
  void do_step(ValueStore& values, double, double h) override {
    if (values.boolean(vr::enabled)) integral_ += values.real(vr::gain) * values.real(vr::x) * h;
    write(values);
  }
  void save(StateWriter& out) const override { out.put(integral_); }
  void restore(StateReader& in) override { integral_ = in.get<double>(); }

 private:
  void write(ValueStore& values) const {
    values.set_real(vr::y[0], values.real(vr::tunable_offset) + integral_);
    values.set_real(vr::y[1], values.integer(vr::count));
  }
  double integral_ = 0.0;
};

}  // namespace

const ModelInfo& model_info() { return FakeModel::kModelInfo; }

std::unique_ptr<Model> create_model(const ModelContext&) { return std::make_unique<Integrator>(); }

}  // namespace aerowrench::fmu
