// Anatomy in the closed loop (scenarios/examples/anatomy/): a mesh forbidden
// region holds the tool out under a push at the hand's effort cap, whatever
// the law; tissue's contact force is the spring its stiffness says, logged
// apart from the hand's wrench, and the sensor reads their sum.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "tests/source_tree.h"
#include "tools/experiment/experiment.h"

namespace vfsim {
namespace {

struct Ticks : TickSink {
  std::vector<TickRecord> all;
  void OnTick(const TickRecord& r) override { all.push_back(r); }
};

RunResult RunAnatomy(const std::string& file, const std::string& name, Ticks* ticks,
                     const std::vector<std::string>& sets = {}) {
  const Scenario s =
      LoadScenario(vfsim::testing::SourceTree() + "/scenarios/examples/anatomy/" + file + ".yaml", name, sets);
  ClosedLoop loop = MakeClosedLoop(s, *LoadRobot(s));
  return loop.Run(s.duration_s, ticks);
}

const char* const kNearPlan = "target.p_mm=[500, -8, 320]";

double MaxHandForce(const Ticks& t) {
  double f = 0;
  for (const TickRecord& k : t.all) f = std::max(f, k.hand_wrench_B.head<3>().norm());
  return f;
}

// The drill guide with a plan too near the canal (the axis at y = -8 mm, the
// canal's surface at -6: inside the bit's 2 mm) and softer guidance (c_V
// 0.3): the push, the compensation or both take every law to the canal, and
// each is held out of it, the bit's surface past the mesh by at most the
// servo's lag. Watched only, the same run goes into the canal: the boundary
// did the holding. The script's push is the cap's (19.7 of 20 N); the hand's
// own impedance, pulling back toward where it meant to be, takes 2-4 N off it.
TEST(MeshBoundary, TheCanalHoldsTheBitOutUnderEveryPaperLawAtTheEffortCap) {
  for (const char* mode : {"none", "manual", "autonomous"}) {
    Ticks t;
    const RunResult r = RunAnatomy("drill_guide", mode, &t, {kNearPlan, "control.c_V=0.3"});
    ASSERT_EQ(r.status, RunStatus::kCompleted) << mode << ": " << r.fault_detail;
    ASSERT_EQ(r.safety.boundaries.size(), 1u);
    const SafetyRecord::BoundaryContact& c = r.safety.boundaries[0];
    EXPECT_GT(MaxHandForce(t), 15) << mode << ": the push near the 20 N cap";
    EXPECT_LT(c.closest_m, 0.001) << mode << ": the bit came to the canal's margin";
    EXPECT_LT(c.deepest_m, 0.0003) << mode;
    // Down the axis meanwhile: 10 mm into the bone at least.
    double lowest = 1;
    for (const TickRecord& k : t.all) lowest = std::min(lowest, k.tcp_B.p_B.z());
    EXPECT_LT(lowest, 0.300 - 0.010) << mode;
  }
  Ticks watched;
  const RunResult w = RunAnatomy("drill_guide", "none", &watched,
                                 {kNearPlan, "control.c_V=0.3", "fixture.boundaries=[{shape: mesh, geom: canal, side: keep_out, "
                                                     "clearance_mm: 2, influence_mm: 3, enforce: false}]"});
  ASSERT_EQ(w.status, RunStatus::kCompleted) << w.fault_detail;
  EXPECT_GT(w.safety.boundaries[0].deepest_m, 0.001);  // the bit 1 mm and more into the canal
  EXPECT_GT(w.safety.boundaries[0].contact.count, 100);
}

// A mesh kept in (resection.yaml: the ellipsoid as the planned volume): the
// hand pushes the drill's tip out along the long axis and then across, and
// the tip reaches the volume's wall and never leaves it. The bit's surface
// may pass the wall by a little: on a convex region kept in, a slide along
// the wall steps outward at every tick, and the pull-back takes it in again.
TEST(MeshBoundary, AResectionVolumeKeptInHoldsTheTipInsideIt) {
  Ticks t;
  const RunResult r = RunAnatomy("resection", "", &t);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
  const SafetyRecord::BoundaryContact& c = r.safety.boundaries[0];
  EXPECT_GT(c.contact.count, 100);  // at the wall
  EXPECT_LT(c.deepest_m, 0.001);    // the bit's surface past it by < 1 mm: the tip (2 mm in) inside
  double farthest = 0;
  for (const TickRecord& k : t.all) farthest = std::max(farthest, (k.tcp_B.p_B - Vec3(0.55, -0.09, 0.30)).norm());
  EXPECT_GT(farthest, 0.030);  // along the long axis, out toward its 40 mm
  EXPECT_LT(farthest, 0.040);
}

// The drill guide with a wall beside the entry (a half-space, y < -14 mm: a
// retractor's blade, say) that the tip never reaches but the shaft would:
// the push toward the canal tilts the bit, and with the tip alone held its
// shaft goes through the wall, while the summary, looking at the tip, sees
// nothing. With `shaft_mm: 120` (the bit's length) the whole bit is held
// out, by the loop turning it less: the shaft's clearance is computed here
// from the TCP's pose against the analytic plane at 121 points, and the
// summary's record is that clearance.
TEST(MeshBoundary, AHeldShaftKeepsTheWholeBitOutOfAWallItsTipNeverReaches) {
  const auto run = [](const char* shaft, double* clearance, double* record) {
    Ticks t;
    const RunResult r = RunAnatomy(
        "drill_guide", "none", &t,
        {std::string("fixture.boundaries=[{shape: mesh, geom: canal, side: keep_out, clearance_mm: 2, influence_mm: 3}, "
                     "{shape: half_space, point_mm: [0, -14, 0], normal: [0, -1, 0], clearance_mm: 2, "
                     "influence_mm: 3, shaft_mm: ") + shaft + "}]"});
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
    *clearance = 1;
    for (const TickRecord& k : t.all) {
      const Vec3 up = -k.tcp_B.q_B.toRotationMatrix().col(2);
      for (int i = 0; i <= 120; ++i)
        *clearance = std::min(*clearance, (k.tcp_B.p_B + i * 0.001 * up).y() + 0.014 - 0.002);
    }
    *record = r.safety.boundaries[1].closest_m;
    EXPECT_LT(r.safety.boundaries[0].deepest_m, 0.0003);  // the canal held meanwhile
  };
  double clearance = 0, record = 0;
  run("0", &clearance, &record);
  EXPECT_LT(clearance, -0.005);  // the shaft 5 mm and more into the wall
  EXPECT_GT(record, 0.001);      // the tip's ball clear of it
  run("120", &clearance, &record);
  EXPECT_GT(clearance, -0.0003);  // held out, within the servo's lag
  EXPECT_NEAR(record, clearance, 1e-4);
}

// A tracked patient: the bone and its canal move with the target (3 mm
// across, 2 mm up, every 3 s; `frame: target` on the mesh boundary, the
// existing moving-fixture machinery), and the bit pushed toward the canal is
// held out of the canal where it is at each tick. Its clearance is computed
// here from the TCP against the analytic canal (R 6 mm about the line along
// x through y = -12, z = 280 mm, models/anatomy/spine.xml) carried by the
// target's displacement, and the summary's record is that clearance (within
// the mesh's 0.013 mm). The limit knows where the region is, not how fast it
// moves: a canal coming at the bit is held only by the pull-back, k_V times
// the depth, so the bit goes in by at most the canal's speed over k_V
// (7.6 mm/s at the most, over 5/s: 1.5 mm). Held in the base frame instead,
// the mesh stays where it started and the moving canal is entered deeper.
TEST(MeshBoundary, ACanalThatMovesWithThePatientIsHeldOutWhereItIs) {
  const auto run = [](const char* frame, double* least, double* record) {
    Ticks t;
    const RunResult r = RunAnatomy(
        "drill_guide", "none", &t,
        {kNearPlan, "control.c_V=0.3", "target.motion={amplitude_mm: [0, 3, 2], period_s: 3}",
         std::string("fixture.boundaries=[{shape: mesh, geom: canal, side: keep_out, clearance_mm: 2, "
                     "influence_mm: 3, frame: ") + frame + "}]"});
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
    ASSERT_FALSE(t.all.empty());
    *least = 1;
    const Vec3 start = t.all.front().target_B.p_B;
    for (const TickRecord& k : t.all) {
      const Vec3 q = k.tcp_B.p_B - (k.target_B.p_B - start);  // the TCP where the canal started
      *least = std::min(*least, std::hypot(q.y() + 0.012, q.z() - 0.280) - 0.006 - 0.002);
    }
    *record = r.safety.boundaries[0].closest_m;
  };
  const double speed = 2 * std::acos(-1.0) / 3 * std::hypot(0.003, 0.002), k_V = 5;
  double least = 0, record = 0;
  run("target", &least, &record);
  EXPECT_LT(least, 0);  // the canal came at the bit faster than the pull-back
  EXPECT_GT(least, -speed / k_V);
  EXPECT_NEAR(record, least, 5e-5);
  double held = least;
  run("base", &least, &record);
  EXPECT_LT(least, held - 0.001);
}

// A probe guided over the sphere of organs.xml (surface.yaml: R 30 mm about
// (550, 80, 300) mm, the ball of R 10 mm on it, so the TCP on the sphere of
// R 40 mm): the hand sweeps it across the top and presses and pulls, and the
// fixture lets the sweep through while it keeps the TCP on that sphere,
// computed from the TCP alone against the analytic sphere (not the mesh the
// fixture used: its tessellation is within 0.25 mm of it,
// tests/sim/mesh_region_test.cc). With compensation it stays on it within the
// tessellation and the servo's lag; without, the push moves it off further.
TEST(MeshSurface, AProbeGuidedOverASphereStaysOnItWhileTheSweepGoesThrough) {
  const Vec3 centre(0.55, 0.08, 0.30);
  std::map<std::string, double> off;
  for (const char* mode : {"none", "manual", "autonomous"}) {
    Ticks t;
    const RunResult r = RunAnatomy("surface", mode, &t);
    ASSERT_EQ(r.status, RunStatus::kCompleted) << mode << ": " << r.fault_detail;
    double lo = 1, hi = -1, worst = 0;
    for (const TickRecord& k : t.all) {
      lo = std::min(lo, k.tcp_B.p_B.y()), hi = std::max(hi, k.tcp_B.p_B.y());
      worst = std::max(worst, std::abs((k.tcp_B.p_B - centre).norm() - 0.040));
    }
    EXPECT_GT(hi - lo, 0.040) << mode << ": the sweep along the surface got through";
    off[mode] = worst;
  }
  EXPECT_LT(off["manual"], 0.0005);
  EXPECT_LT(off["autonomous"], 0.0005);
  EXPECT_GT(off["none"], 2 * off["autonomous"]);
}

// A surface is checked at load, with the key: a geom that is not a closed
// mesh, a path beside it, a linear unit beside it.
TEST(MeshSurface, ABadSurfaceIsRefusedAtLoadNamingTheKey) {
  const std::string file = vfsim::testing::SourceTree() + "/scenarios/examples/anatomy/surface.yaml";
  const auto refused = [&](const std::vector<std::string>& sets, const std::string& expected) {
    try {
      LoadScenario(file, "none", sets);
      ADD_FAILURE() << "accepted: " << sets.back();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused({"fixture.surface.geom=organ_nope"}, "fixture.surface.geom");
  refused({"fixture.surface.geom=floor"}, "fixture.surface.geom");
  refused({"fixture.path={waypoints: [{p_mm: [550, 80, 340]}, {p_mm: [560, 80, 340]}]}"}, "fixture.surface");
  refused({"fixture.units=[{kind: linear, direction: [1, 0, 0]}]"}, "fixture.units[0].direction");
}

// A probe on tissue of a known stiffness: at rest the contact force is that
// stiffness times the indentation, the indentation computed from the probe's
// pose and the block's top alone (the ball of R 10 mm whose centre is the
// TCP, the top at z = 300 mm: models/anatomy/liver.xml, models/tools/probe.xml).
TEST(Tissue, AtRestTheContactForceIsTheStiffnessTimesTheIndentation) {
  for (const double K : {116.0, 4400.0}) {
    Ticks t;
    const std::string stiffness =
        "tissue.geoms=[{geom: tissue, stiffness_N_per_m: " + std::to_string(K) + ", damping_Ns_per_m: 1}]";
    const RunResult r = RunAnatomy("tissue", "autonomous", &t, {stiffness});
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
    const TickRecord& end = t.all.back();
    const double indentation = 0.300 - (end.tcp_B.p_B.z() - 0.010);
    ASSERT_GT(indentation, 0.001) << K;  // the compensation pressed the ball in
    EXPECT_NEAR(end.tissue_wrench_B[2], K * indentation, 0.01 * K * indentation) << K;
    EXPECT_NEAR(end.tissue_depth_m, indentation, 2e-5) << K;
    // Frictionless: the force is along the block's normal.
    EXPECT_LT(end.tissue_wrench_B.head<2>().norm(), 1e-6 * K) << K;
    EXPECT_NEAR(r.safety.max_tissue_depth_m, indentation, 0.0005) << K;
    EXPECT_GT(r.safety.tissue_contact.count, 1000) << K;
  }
}

// The sensor reads the hand and the tissue together: the wrench fed to the
// law is their sum (less the dead-band's 1 N of magnitude); told to take the
// true contact out (law_sees: hand_only), it is the hand's alone. On the stiff
// tissue, where the contact is ~20 N and the hand's stroke ~1 N; on ticks
// at rest (the TCP slower than 1 mm/s), so that the tool's inertia and the
// sensor chain's filter add nothing.
TEST(Tissue, TheSensorReadsTheSumAndTheOracleTheHandAlone) {
  for (const char* name : {"autonomous_stiff", "autonomous_stiff_oracle"}) {
    Ticks t;
    const RunResult r = RunAnatomy("tissue", name, &t);
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fault_detail;
    const bool oracle = std::string(name).find("oracle") != std::string::npos;
    int checked = 0;
    for (std::size_t i = t.all.size() / 2; i < t.all.size(); ++i) {
      const TickRecord& k = t.all[i];
      if ((k.tcp_B.p_B - t.all[i - 1].tcp_B.p_B).norm() > 0.001 / 200) continue;
      const Vec3 seen = k.hand_wrench_B.head<3>() + (oracle ? Vec3::Zero() : Vec3(k.tissue_wrench_B.head<3>()));
      const Vec3 expected = seen.norm() > 1 ? Vec3(seen * (1 - 1 / seen.norm())) : Vec3::Zero();
      const Vec3 gamma_B = k.tcp_B.q_B.toRotationMatrix() * k.control.gamma_C.head<3>();
      ASSERT_LT((gamma_B - expected).norm(), 0.3) << name << " at t " << k.t_s;
      ++checked;
    }
    EXPECT_GT(checked, 200);
    EXPECT_GT(t.all.back().tissue_wrench_B[2], 15) << name;  // and the contact is there, ~20 N
  }
}

}  // namespace
}  // namespace vfsim
