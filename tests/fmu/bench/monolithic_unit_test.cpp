// The monolithic loop's parameter mapping and output columns, on the real model descriptions.
#include "library_parameters.hpp"
#include "output_columns.hpp"
#include "parameter_values.hpp"
#include "error_text.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

using aerowrench::test::error_text;

namespace aerowrench::bench {
namespace {

cosim::ModelDescription model(const char* name) {
  return cosim::read_model_description(std::string(AEROWRENCH_SOURCE_DIR) + "/modelDescription/" + name);
}

cosim::SspParameter binding(const std::string& component, const std::string& variable, const std::string& type,
                            const std::string& value) {
  return {component, variable, type, value};
}

TEST(MonolithicParameters, ControllerDefaultsComeFromTheXmlNotTheStructs) {
  ParameterValues values(model("DroneController.xml"), "controller", {});
  const controller::FlightControllerParams p = controller_params(values);
  // HybridGains' own default tool offset is 0.5 m; the FMU's start value is 0.
  ASSERT_EQ(controller::HybridGains().tool_offset_B_m, Eigen::Vector3d(0.5, 0.0, 0.0));
  EXPECT_EQ(p.hybrid_gains.tool_offset_B_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(p.controller, controller::ControllerKind::kPose);            // start "pose"
  EXPECT_EQ(p.reference.kind, controller::ReferenceKind::kHover);        // start "hover"
  EXPECT_EQ(p.pose_gains.kp_position, Eigen::Vector3d::Constant(40.0));
  EXPECT_EQ(p.hybrid_gains.damping_wrench, Eigen::Vector3d::Constant(20.0));
  EXPECT_EQ(p.reference.contact.final_contact_wrench[0], 45.0);
  EXPECT_EQ(p.reference.tognon.polar_amplitude_rad, 2.356194490192345);
}

TEST(MonolithicParameters, BindingsOverrideTheStartValues) {
  ParameterValues values(model("DroneController.xml"), "controller",
                         {binding("controller", "controller", "String", "hybrid"),
                          binding("controller", "tool_offset_B[1]", "Real", "0.6"),
                          binding("plant", "tool_offset_B[2]", "Real", "9"),  // another component's
                          binding("controller", "hybrid_selection_pose[1]", "Real", "1")});
  const controller::FlightControllerParams p = controller_params(values);
  EXPECT_EQ(p.controller, controller::ControllerKind::kHybrid);
  EXPECT_EQ(p.hybrid_gains.tool_offset_B_m, Eigen::Vector3d(0.6, 0.0, 0.0));
  EXPECT_EQ(p.hybrid_gains.selection_pose[0], 1.0);
}

TEST(MonolithicParameters, PlantFromTheXmlAndBindings) {
  ParameterValues values(model("DronePlant.xml"), "plant",
                         {binding("plant", "wall_distance", "Real", "0.62"),
                          binding("plant", "wall_enabled", "Boolean", "false"),
                          binding("plant", "seed", "Integer", "7"),
                          binding("plant", "initial_q_WB[1]", "Real", "2")});
  const PlantParams p = plant_params(values);
  EXPECT_EQ(p.wall.distance_m, 0.62);
  EXPECT_FALSE(p.wall.enabled);
  EXPECT_EQ(p.seed, 7u);
  EXPECT_EQ(p.wall.stiffness_Npm, 1e5);
  EXPECT_EQ(p.tool.tip_offset_B_m, Eigen::Vector3d(0.6, 0.0, 0.0));
  EXPECT_EQ(p.initial.q_WB.coeffs(), Eigen::Quaterniond::Identity().coeffs());  // (2, 0, 0, 0) normalised
}

TEST(MonolithicParameters, ErrorsNameTheVariable) {
  ParameterValues values(model("DronePlant.xml"), "plant", {});
  EXPECT_NE(error_text<std::exception>([&] { values.require_every_parameter_used(); })
                .find("does not map these plant parameters: design, physics_step, motor_time_constant"),
            std::string::npos);
  EXPECT_EQ(error_text<std::exception>([&] { values.real("design"); }), "plant.design is a String, not a Real");
  EXPECT_EQ(error_text<std::exception>([&] { values.real("nothing"); }), "plant.nothing: no such variable with a start value");
  EXPECT_EQ(error_text<std::exception>([&] {
              ParameterValues(model("DronePlant.xml"), "plant", {binding("plant", "seed", "Integer", "1.5")});
            }),
            "parameter binding: '1.5' is not a valid Integer for plant.seed");
  ParameterValues negative(model("DronePlant.xml"), "plant", {binding("plant", "seed", "Integer", "-1")});
  EXPECT_EQ(error_text<std::exception>([&] { plant_params(negative); }), "seed -1 must be >= 0");
}

TEST(MonolithicColumns, PlantOutputsByFmuName) {
  PlantOutputs o;
  o.measured.q_WB = Eigen::Quaterniond(0.1, 0.2, 0.3, 0.4);  // w, x, y, z
  o.truth.p_W = Eigen::Vector3d(1.0, 2.0, 3.0);
  o.thrust_N = RotorVector::LinSpaced(6, 1.0, 6.0);
  const ColumnSource w = plant_output(o, 6, "q_WB[1]");
  const ColumnSource z = plant_output(o, 6, "q_WB[4]");
  const ColumnSource thrust6 = plant_output(o, 6, "thrust[6]");
  const ColumnSource thrust7 = plant_output(o, 6, "thrust[7]");
  const ColumnSource contact = plant_output(o, 6, "in_contact");
  EXPECT_EQ(w.value(), 0.1);
  EXPECT_EQ(z.value(), 0.4);
  EXPECT_EQ(plant_output(o, 6, "true_p_W[3]").value(), 3.0);
  EXPECT_EQ(thrust6.value(), 6.0);
  EXPECT_EQ(thrust7.value(), 0.0);  // beyond the design's rotors, as the FMU writes it
  EXPECT_EQ(contact.value(), 0.0);
  // Columns follow the data they point at.
  o.thrust_N[5] = 8.5;
  o.in_contact = true;
  EXPECT_EQ(thrust6.value(), 8.5);
  EXPECT_EQ(contact.value(), 1.0);
  EXPECT_THROW(plant_output(o, 6, "thrust[13]"), std::invalid_argument);
  EXPECT_THROW(plant_output(o, 6, "p_W[0]"), std::invalid_argument);
  EXPECT_THROW(plant_output(o, 6, "p_W"), std::invalid_argument);
  EXPECT_THROW(plant_output(o, 6, "in_contact[1]"), std::invalid_argument);
}

TEST(MonolithicColumns, ControllerOutputsByFmuName) {
  controller::ControllerCommand c;
  c.reference.contact_wrench_d << 1, 2, 3, 4, 5, 6;
  c.wrench_alloc_B << 7, 8, 9, 10, 11, 12;
  c.saturated = true;
  EXPECT_EQ(controller_output(c, 6, "ref_contact_force_W[3]").value(), 3.0);
  EXPECT_EQ(controller_output(c, 6, "ref_contact_torque_B[1]").value(), 4.0);
  EXPECT_EQ(controller_output(c, 6, "wrench_alloc[6]").value(), 12.0);
  EXPECT_EQ(controller_output(c, 6, "saturated").value(), 1.0);
  EXPECT_EQ(controller_output(c, 6, "ref_q_WB[1]").value(), 1.0);  // identity: w = 1
  EXPECT_THROW(controller_output(c, 6, "ref_contact_torque_B[4]"), std::invalid_argument);
}

}  // namespace
}  // namespace aerowrench::bench
