// A control tick allocates nothing: every controller's update() after construction, and the
// run loop's whole tick with controllers in it. This executable replaces the global
// allocator to count calls.
#include <gtest/gtest.h>

#include "../plant/plant_support.hpp"
#include "allocation_counter.hpp"
#include "freefloat/control/computed_torque.hpp"
#include "freefloat/control/force_feedback.hpp"
#include "freefloat/control/joint_gravity_compensation.hpp"
#include "freefloat/control/joint_pd.hpp"
#include "freefloat/control/spatial_force_feedback.hpp"

namespace freefloat {
namespace {

TEST(ControlNoAllocation, ControllersTickOnPreallocatedState) {
  const PlantDescription d = test::planarTestbedDescription();
  ControlContext context;
  context.inputs = Plant(d).inputNames();
  context.input_min.assign(context.inputs.size(), -12.0);
  context.input_max.assign(context.inputs.size(), 12.0);
  for (const DriveSpec& drive : d.drives) context.encoders.push_back(drive.joint);
  ForceFeedbackConfig ff{
      .force = {.kp = 0.1, .ki = 1500}, .torque = {.kp = 4, .ki = 1200}, .force_filter = 0.02};
  ComRegulatorConfig com{.gains = {.kp = 10}};
  com.static_model = test::planarSpaceRobotDescription().model;
  com.static_model_joints = {"sr_joint1", "sr_joint2", "sr_joint3", "sr_joint4"};
  ff.com = com;
  auto reference = std::make_shared<ReferenceTrajectory>();
  reference->coordinates = {"rp_x",      "rp_y",      "rp_psi",    "sr_wheel",
                            "sr_joint1", "sr_joint2", "sr_joint3", "sr_joint4"};
  reference->q = reference->v = reference->a = MatrixX::Constant(100, 8, 0.01);
  ForceFeedbackController force_feedback(context, ff);
  ComputedTorqueTracker tracker(context, d, reference, {.kp = 100, .kd = 20});
  JointPdController servo(context, {{"sr_joint1", 0.5}, {"sr_joint2", -0.5}}, 12, 0.5);
  Measurement m;
  m.wrench << 0.1, -0.2, -32.0, 0.01, 0.02, 0.003;
  m.joint_positions = VectorX::Constant(static_cast<Eigen::Index>(context.encoders.size()), 0.1);
  std::vector<double> command(16);
  const long before = test::allocationCount();
  for (int k = 0; k < 200; ++k) {
    m.t = k * 1e-3;
    m.joint_positions *= 1.001;
    force_feedback.update(m, command);
    tracker.update(m, command);
    servo.update(m, command);
  }
  EXPECT_EQ(test::allocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(command[0]));
}

// The spatial testbed's controllers, both laws with every option on.
TEST(ControlNoAllocation, SpatialControllersTickOnPreallocatedState) {
  const PlantDescription d = test::spatialTestbedDescription();
  ControlContext context;
  context.inputs = Plant(d).inputNames();
  context.input_min.assign(context.inputs.size(), -48.0);
  context.input_max.assign(context.inputs.size(), 48.0);
  for (const DriveSpec& drive : d.drives) context.encoders.push_back(drive.joint);
  SpatialForceFeedbackConfig config{.platform_joints = {"rp_joint1", "rp_joint2", "rp_joint3", "rp_joint4",
                                                        "rp_joint5", "rp_joint6", "rp_joint7"},
                                    .force = {.kp = 1, .ki = 1},
                                    .torque = {.kp = 3, .ki = 1},
                                    .posture_kp = 1,
                                    .posture_kd = 1,
                                    .force_filter = 0.03,
                                    .com_kp = 1,
                                    .com_kd = 2,
                                    .velocity_filter = 0.002,
                                    .sensor_deflection = true};
  SpatialForceFeedback tj(context, d, config);
  config.law = SpatialForceFeedbackConfig::Law::OperationalSpace;
  SpatialForceFeedback os(context, d, config);
  JointGravityCompensation joints(context, d, {"sr_joint1", "sr_joint2", "sr_joint3"});
  Measurement m;
  m.wrench << 0.1, -0.2, -184.0, 0.5, 1.2, 0.01;
  m.joint_positions = VectorX::Constant(static_cast<Eigen::Index>(context.encoders.size()), 0.3);
  std::vector<double> command(13);
  const long before = test::allocationCount();
  for (int k = 0; k < 200; ++k) {
    m.t = k * 1e-3;
    m.joint_positions *= 1.0001;
    tj.update(m, command);
    os.update(m, command);
    joints.update(m, command);
  }
  EXPECT_EQ(test::allocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(command[0]));
}

}  // namespace
}  // namespace freefloat
