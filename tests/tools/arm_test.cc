// The second arm's scenarios (scenarios/examples/panda/): the Panda runs a
// plane fixture, a path and a remote centre of motion through the whole
// program (scenario file, loop, ticks.csv, summary), each held to what its
// fixture means. Release speed; label 'fault' (whole runs, like the faults').
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim/kinematics.h"
#include "sim/render/camera_view.h"
#include "tests/source_tree.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/run_output.h"
#include "tests/tools/test_files.h"

namespace vfsim {
namespace {

struct ArmRun {
  nlohmann::json summary;
  std::map<std::string, std::vector<double>> ticks;
};

ArmRun RunExample(const std::string& name) {
  const Scenario s = LoadScenario(vfsim::testing::SourceTree() + "/scenarios/examples/panda/" + name + ".yaml", "", {});
  const std::string dir = TestDir() + "/" + name;
  RunScenario(s, *LoadRobot(s), dir, nullptr);
  return {nlohmann::json::parse(std::ifstream(dir + "/summary.json")), ReadTicks(dir + "/ticks.csv")};
}

double Span(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

// Completed, the whole script played, no fixture violation, no ringing, no
// joint at its limit: a clean run on seven joints.
void ExpectClean(const ArmRun& r) {
  EXPECT_EQ(r.summary["status"], "completed") << r.summary.dump(2);
  EXPECT_EQ(r.summary["safety"]["fixture_violation"]["ticks"], 0);
  EXPECT_FALSE(r.summary["safety"]["ringing"]["rings"].get<bool>());
  EXPECT_EQ(r.summary["safety"]["joint_limit"]["ticks"], 0);
  EXPECT_TRUE(r.summary["hand_script"]["finished"].get<bool>()) << r.summary["hand_script"].dump();
  EXPECT_FALSE(r.summary["hand_script"]["stalled"].get<bool>()) << r.summary["hand_script"].dump();
  for (int j = 1; j <= 7; ++j) EXPECT_TRUE(r.ticks.count("q_joint" + std::to_string(j))) << j;
}

TEST(PandaScenarios, PlaneFixtureKeepsTheHeightWhileTheToolMovesInThePlane) {
  const ArmRun r = RunExample("plane");
  ExpectClean(r);
  // Pushed 0.5 down for every 1 along: the height holds to a fraction of a
  // millimetre while the tool travels tens of millimetres in the plane.
  EXPECT_LT(Span(r.ticks.at("p_tcp_z")) * 1e3, 0.5);
  EXPECT_GT(std::hypot(Span(r.ticks.at("p_tcp_x")), Span(r.ticks.at("p_tcp_y"))) * 1e3, 60);
  // No rotation allowed: the tool keeps pointing down.
  for (double w : r.ticks.at("q_tcp_x")) ASSERT_GT(std::abs(w), 1 - 1e-6);
}

TEST(PandaScenarios, PathFixtureLeadsTheToolAroundTheCorner) {
  const ArmRun r = RunExample("path");
  ExpectClean(r);
  // Along the first leg (100 mm in y) and into the second (along x).
  EXPECT_GT(Span(r.ticks.at("p_tcp_y")) * 1e3, 99);
  EXPECT_GT(*std::max_element(r.ticks.at("p_tcp_x").begin(), r.ticks.at("p_tcp_x").end()) * 1e3, 450 + 20);
  // On the path all the way: the measured distance stays within the corner's
  // 10 mm blend's rounding.
  EXPECT_LT(*std::max_element(r.ticks.at("err_pos_mm").begin(), r.ticks.at("err_pos_mm").end()), 3);
  EXPECT_LT(Span(r.ticks.at("p_tcp_z")) * 1e3, 0.5);
}

TEST(PandaScenarios, RemoteCentreHoldsThePointerTipWhileTheToolTilts) {
  const ArmRun r = RunExample("remote_centre");
  ExpectClean(r);
  const auto& x = r.ticks.at("p_tcp_x");
  const auto& y = r.ticks.at("p_tcp_y");
  const auto& z = r.ticks.at("p_tcp_z");
  for (std::size_t i = 0; i < x.size(); ++i)
    ASSERT_LT(std::hypot(x[i] - 0.45, y[i], z[i] - 0.25) * 1e3, 0.5) << "tick " << i;
  // The tool tilted by most of the hand's 25 deg: w, x of the TCP quaternion
  // from Rx(180) turn by half the tilt.
  double tilt = 0;
  for (double qx : r.ticks.at("q_tcp_x")) tilt = std::max(tilt, 2 * std::acos(std::min(1.0, std::abs(qx))) * 180 / kPi);
  EXPECT_GT(tilt, 20);
}

// Per-joint lists follow the arm: the PA10's six-angle default seed is not
// taken for seven joints, and a list of the wrong length names its key.
// The default `workspace` camera frames the whole arm at its start with the
// task: every link's origin falls inside the picture, not only the TCP's
// surroundings (on the Panda the links filled the frame).
TEST(PandaScenarios, TheWorkspaceCameraHasTheWholeArmInThePicture) {
  for (const char* name : {"path", "plane", "remote_centre"}) {
    const Scenario s = LoadScenario(vfsim::testing::SourceTree() + "/scenarios/examples/panda/" + name + ".yaml", "", {});
    const auto robot = LoadRobot(s);
    const double fovy = 45, aspect = 16.0 / 9;
    const FreeView v = FrameWorkspace(WorkspacePoints(s, *robot), fovy, aspect, 138, -23);
    DataPtr d = robot->MakeData();
    ForwardKinematics(*robot, s.q0, d.get());
    const std::vector<Vec3> links = BodyOrigins(*robot, d.get());
    ASSERT_GE(links.size(), 8u) << name;
    for (const Vec3& p : links) {
      double x = 0, y = 0;
      ASSERT_TRUE(ProjectToPicture(v, fovy, aspect, p, &x, &y)) << name;
      EXPECT_LE(std::abs(x), 1.0) << name << " " << p.transpose();
      EXPECT_LE(std::abs(y), 1.0) << name << " " << p.transpose();
    }
  }
}

TEST(PandaScenarios, PerJointListsHaveTheArmsLength) {
  const std::string arm =
      "robot:\n  model: panda.xml\n  names: {joints: joint1 joint2 joint3 joint4 joint5 joint6 joint7,\n"
      "          actuators: actuator1 actuator2 actuator3 actuator4 actuator5 actuator6 actuator7}\n"
      "target: {p_mm: [450, 0, 400], rpy_deg: [180, 0, 0]}\n"
      "fixture: {units: [{kind: linear, frame: base, direction: [1, 0, 0]}]}\n";
  EXPECT_NE(ScenarioRefusal(WriteTestFile("no_seed.yaml", arm))
                .find("start.ik_seed_deg: missing: the default is the PA10's six angles and this arm has 7 joints"),
            std::string::npos)
      << ScenarioRefusal(WriteTestFile("no_seed.yaml", arm));
  const std::string six = ScenarioRefusal(WriteTestFile("six.yaml", arm + "start: {joints_deg: [0, -30, 0, -140, 0, 110]}\n"));
  EXPECT_NE(six.find("six.yaml:"), std::string::npos) << six;
  EXPECT_NE(six.find("start.joints_deg: expected a list of 7 numbers"), std::string::npos) << six;
  EXPECT_EQ(ScenarioRefusal(WriteTestFile("seven.yaml", arm + "start: {joints_deg: [0, -30, 0, -140, 0, 110, 45]}\n")), "");
}

}  // namespace
}  // namespace vfsim
