// The MJCF against the DH table, and the model's load-time checks.
#include "sim/robot_model.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "sim/kinematics.h"
#include "tests/sim/sim_test_support.h"

namespace vfsim {
namespace {

using testing::kPa10Joints;
using testing::DhFrame;
using testing::ModelPath;

// Every link body's frame is DH frame i, and the flange site DH frame 6 with
// a constant (here: identity) rotation offset, at random configurations.
TEST(RobotModel, ForwardKinematicsMatchTheDhTable) {
  const RobotModel robot(ModelPath());
  DataPtr d = robot.MakeData();
  std::mt19937 gen(1);
  Mat3 offset = Mat3::Zero();
  for (int trial = 0; trial < 200; ++trial) {
    VecJ q(kPa10Joints);
    for (int j = 0; j < kPa10Joints; ++j)
      q[j] = std::uniform_real_distribution<double>(robot.q_min()[j], robot.q_max()[j])(gen);
    SetJointPositions(robot, q, d.get());
    mj_kinematics(robot.m(), d.get());
    for (int i = 1; i <= kPa10Joints; ++i) {
      const int body = mj_name2id(robot.m(), mjOBJ_BODY, ("link" + std::to_string(i)).c_str());
      const Transform dh = DhFrame(q, i);
      const Vec3 p(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
      EXPECT_LT((p - dh.p).norm(), 1e-6) << "link " << i;
    }
    const Transform flange = SiteTransform(robot.m(), d.get(), robot.flange_site());
    const Transform dh6 = DhFrame(q, 6);
    EXPECT_LT((flange.p - dh6.p).norm(), 1e-6);
    const Mat3 this_offset = dh6.R.transpose() * flange.R;
    if (trial == 0) offset = this_offset;
    EXPECT_LT((this_offset - offset).norm(), 1e-9) << "the rotation offset is constant";
  }
  EXPECT_LT((offset - Mat3::Identity()).norm(), 1e-9);
}

TEST(RobotModel, StandsStraightUpAtZero) {
  const RobotModel robot(ModelPath());
  DataPtr d = robot.MakeData();
  mj_kinematics(robot.m(), d.get());
  const Transform flange = SiteTransform(robot.m(), d.get(), robot.flange_site());
  EXPECT_LT((flange.p - Vec3(0, 0, 1.317)).norm(), 1e-12);
  // Positive S2 and E1 tilt it toward +x.
  for (int j : {1, 2}) {
    VecJ q = VecJ::Zero(kPa10Joints);
    q[j] = 0.1;
    SetJointPositions(robot, q, d.get());
    mj_kinematics(robot.m(), d.get());
    EXPECT_GT(SiteTransform(robot.m(), d.get(), robot.flange_site()).p.x(), 0.01) << j;
  }
}

TEST(RobotModel, PublishedLimitsAndConstants) {
  const RobotModel robot(ModelPath());
  EXPECT_NEAR(robot.m()->opt.timestep, 1.0 / 1538, 1e-15);
  const double deg = kPi / 180;
  VecJ q_min(kPa10Joints), q_max(kPa10Joints), qdot(kPa10Joints);
  q_min << -177, -64, -107, -255, -165, -255;
  q_max << 177, 124, 158, 255, 165, 255;
  qdot << 1, 1, 2, 2 * kPi, 2 * kPi, 2 * kPi;
  EXPECT_LT((robot.q_min() - q_min * deg).norm(), 1e-9);
  EXPECT_LT((robot.q_max() - q_max * deg).norm(), 1e-9);
  EXPECT_LT((robot.qdot_max() - qdot).norm(), 1e-8);
  // The bare handle: TCP at the flange (Sec. 5.1), 0.35 kg carried by the sensor.
  EXPECT_LT(robot.T_ee_tcp().p.norm(), 1e-12);
  EXPECT_LT((robot.T_ee_tcp().R - Mat3::Identity()).norm(), 1e-12);
  EXPECT_NEAR(robot.tool_mass_kg(), 0.35, 1e-12);
  // Its centre of mass by hand: plate 0.08 kg at 5 mm, grip 0.22 kg at 70 mm,
  // socket 0.05 kg at 120 mm, on the axis, from the sensor face.
  EXPECT_LT((robot.tool_com_ft() - Vec3(0, 0, (0.08 * 0.005 + 0.22 * 0.07 + 0.05 * 0.12) / 0.35)).norm(),
            1e-12);
}

TEST(RobotModel, PointerPutsTheTcpAtItsTip) {
  const RobotModel robot(ModelPath(), testing::ToolPath("pointer"));
  // Sensor 15.7 mm, socket end 130 mm, rod 150 mm, all along the flange's z.
  EXPECT_LT((robot.T_ee_tcp().p - Vec3(0, 0, 0.0157 + 0.130 + 0.150)).norm(), 1e-12);
  EXPECT_NEAR(robot.tool_mass_kg(), 0.35 + 0.059, 1e-12);
}

std::string LoadError(const std::string& model, const std::string& tool = "") {
  try {
    RobotModel robot(model, tool);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotModel, RefusesBadModelsNamingTheFile) {
  EXPECT_NE(LoadError("/nonexistent/pa10.xml").find("/nonexistent/pa10.xml: cannot read"), std::string::npos);
  EXPECT_NE(LoadError(ModelPath(), "/nonexistent/tool.xml").find("/nonexistent/tool.xml"), std::string::npos);
  // A model without the sensor: named in the message.
  const std::string path = ::testing::TempDir() + "/no_sensor.xml";
  {
    std::ifstream in(ModelPath());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("<torque name=\"ft_torque\" site=\"ft\"/>"), 36, "");
    std::ofstream(path) << text;
    std::ofstream(::testing::TempDir() + "/tool.xml") << "<mujoco><site name=\"tcp\"/></mujoco>";
  }
  const std::string msg = LoadError(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("ft_torque"), std::string::npos) << msg;
  // MuJoCo's own compile errors come through with the file name.
  const std::string broken = ::testing::TempDir() + "/broken.xml";
  std::ofstream(broken) << "<mujoco><worldbody><body><geom type=\"sphere\"/></worldbody></mujoco>";
  EXPECT_NE(LoadError(broken).find(broken), std::string::npos);
}

}  // namespace
}  // namespace vfsim
