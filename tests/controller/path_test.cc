// The path fixture's geometry, against points and tangents worked out by hand:
// closest points on each side of a corner and past the ends, a tangent that
// turns continuously through a blended corner (and jumps at a sharp one), a
// smooth curve through its waypoints, a path that moves with the target, and
// degenerate paths refused naming the key.
#include "controller/path.h"

#include <gtest/gtest.h>

#include "controller/admittance_controller.h"
#include "controller/parameter_check.h"

namespace vfsim {
namespace {

// An L: 100 mm along x, then 100 mm along y.
PathSpec L(double blend_m = 0.01) {
  PathSpec p;
  p.waypoints_m = {Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.1, 0.1, 0)};
  p.corner_blend_m = blend_m;
  return p;
}

const Pose kAtOrigin{Vec3::Zero(), Quat::Identity()};

TEST(Path, ClosestPointsOnEitherSideOfTheCornerAndPastTheEnds) {
  const Path path(L());
  EXPECT_NEAR(path.length_m(), 0.2, 1e-15);
  PathPoint c = path.Closest(Vec3(0.05, 0.02, 0), kAtOrigin);  // above the first leg
  EXPECT_LT((c.point_B - Vec3(0.05, 0, 0)).norm(), 1e-15);
  EXPECT_LT((c.tangent_B - Vec3(1, 0, 0)).norm(), 1e-15);
  EXPECT_NEAR(c.s_m, 0.05, 1e-15);
  c = path.Closest(Vec3(0.12, 0.05, 0.01), kAtOrigin);  // beside the second leg
  EXPECT_LT((c.point_B - Vec3(0.1, 0.05, 0)).norm(), 1e-15);
  EXPECT_LT((c.tangent_B - Vec3(0, 1, 0)).norm(), 1e-15);
  EXPECT_NEAR(c.s_m, 0.15, 1e-15);
  // Outside the corner the corner itself is closest; its tangent is halfway.
  c = path.Closest(Vec3(0.13, -0.02, 0), kAtOrigin);
  EXPECT_LT((c.point_B - Vec3(0.1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((c.tangent_B - Vec3(1, 1, 0).normalized()).norm(), 1e-12);
  // Past either end: the end point, the end segment's tangent.
  c = path.Closest(Vec3(-0.05, 0.01, 0), kAtOrigin);
  EXPECT_LT(c.point_B.norm(), 1e-15);
  EXPECT_LT((c.tangent_B - Vec3(1, 0, 0)).norm(), 1e-15);
  EXPECT_TRUE(c.beyond_end);
  c = path.Closest(Vec3(0.1, 0.3, 0), kAtOrigin);
  EXPECT_LT((c.point_B - Vec3(0.1, 0.1, 0)).norm(), 1e-15);
  EXPECT_NEAR(c.s_m, 0.2, 1e-15);
  EXPECT_TRUE(c.beyond_end);
  EXPECT_FALSE(path.Closest(Vec3(0.13, -0.02, 0), kAtOrigin).beyond_end);  // the corner is no end
}

// Past an end the error is the whole way back to the end point, not only its
// part across the tangent.
TEST(Path, PastAnEndTheErrorIsTheDistanceToTheEndPoint) {
  const VirtualFixture fixture({}, Quat::Identity(), std::make_shared<Path>(L()));
  ProjectionPair P;
  DeviationError e;
  ASSERT_TRUE(EvaluateFixture(fixture, Pose{Vec3(0.1, 0.13, 0.04), Quat::Identity()}, kAtOrigin, &P, &e));
  EXPECT_NEAR(e.pos_m, 0.05, 1e-12);  // (0, 0.03, 0.04) from (0.1, 0.1, 0)
  EXPECT_LT((e.e_V_C.head<3>() - Vec3(0, -0.03, -0.04)).norm(), 1e-12);
}

// Largest change of the tangent between arc lengths h apart.
double LargestTurn(const Path& path, double h) {
  double worst = 0;
  for (double s = 0; s + h <= path.length_m(); s += h)
    worst = std::max(worst, (path.Tangent(s + h) - path.Tangent(s)).norm());
  return worst;
}

TEST(Path, TheTangentTurnsContinuouslyThroughABlendedCornerAndJumpsAtASharpOne) {
  // 90 deg over 2 x 10 mm of arc length, the tangent the normalised linear
  // blend (1-w) a + w b with w = 0 .. 1 over 20 mm: its angle atan(w / (1-w))
  // turns at 1 / (w^2 + (1-w)^2) per unit w, fastest (2) at the bisector, so
  // at most 2 x 50 /m = 100 rad/m: 0.01 over 0.1 mm.
  EXPECT_LT(LargestTurn(Path(L(0.01)), 1e-4), 0.01 * 1.001);
  // Halfway through the blend the tangent is the bisector, and fully turned at its end.
  const Path blended(L(0.01));
  EXPECT_LT((blended.Tangent(0.1) - Vec3(1, 1, 0).normalized()).norm(), 1e-12);
  EXPECT_LT((blended.Tangent(0.11) - Vec3(0, 1, 0)).norm(), 1e-12);
  EXPECT_LT((blended.Tangent(0.09) - Vec3(1, 0, 0)).norm(), 1e-12);
  // No blend: the corner is sharp, the full sqrt(2) jump between neighbours.
  EXPECT_GT(LargestTurn(Path(L(0)), 1e-4), 1.0);
}

TEST(Path, ASmoothCurvePassesThroughItsWaypointsWithAContinuousTangent) {
  PathSpec p = L();
  p.smooth = true;
  p.waypoints_m.push_back(Vec3(0, 0.1, 0.05));
  const Path path(p);
  for (const Vec3& w : p.waypoints_m) EXPECT_LT((path.Closest(w, kAtOrigin).point_B - w).norm(), 1e-12);
  // 32 chords a span: the tangent's change between neighbours is small
  // everywhere (the sharp L's is 1.41).
  EXPECT_LT(LargestTurn(path, 1e-4), 0.02);
  // And longer than the polyline through the same points (it bulges at the corners).
  PathSpec poly = p;
  poly.smooth = false;
  EXPECT_GT(path.length_m(), Path(poly).length_m());
}

TEST(Path, APathInTheTargetFrameMovesWithTheTarget) {
  PathSpec p = L();
  p.frame = UnitFrame::kTarget;
  const Path path(p);
  // The target 0.5 m up and turned 90 deg about z: the path's x is base y.
  const Pose target{Vec3(0, 0, 0.5), Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()))};
  // (0.05, 0.02) in the target frame is (-0.02, 0.05) in base, 0.5 m up.
  const PathPoint c = path.Closest(Vec3(-0.02, 0.05, 0.5), target);
  EXPECT_LT((c.point_B - Vec3(0, 0.05, 0.5)).norm(), 1e-12);
  EXPECT_LT((c.tangent_B - Vec3(0, 1, 0)).norm(), 1e-12);
}

std::string KeyOf(const PathSpec& p) {
  try {
    Path path(p);
  } catch (const ParameterError& e) {
    return e.key();
  }
  return "";
}

TEST(Path, DegeneratePathsAreRefusedNamingTheField) {
  PathSpec p = L();
  p.waypoints_m.resize(1);
  EXPECT_EQ(KeyOf(p), "waypoints");  // PathSpec's field: the loader maps it to fixture.path.waypoints
  p = L();
  p.waypoints_m.insert(p.waypoints_m.begin() + 2, Vec3(0.1, 0, 0));
  EXPECT_EQ(KeyOf(p), "waypoints[2]");
  p = L();
  p.frame = UnitFrame::kTcp;  // not a frame the schema offers a path
  EXPECT_THROW(Path{p}, InvariantError);
  p = L();
  p.waypoints_m[1].x() = NAN;
  EXPECT_EQ(KeyOf(p), "waypoints[1]");
  // A linear unit beside a path: the path gives the linear unit.
  try {
    VirtualFixture({{UnitKind::kLinear, UnitFrame::kBase, Vec3(0, 1, 0), "l1"}}, Quat::Identity(),
                   std::make_shared<Path>(L()));
    ADD_FAILURE() << "a linear unit beside a path accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.key(), "units[0].direction");
  }
}

// The fixture at a tick: U's linear block is the tangent, in C, and the error
// is the vector to the closest point.
TEST(Path, EvaluatedAsAFixtureTheTangentIsUAndTheErrorIsTheDistance) {
  const VirtualFixture fixture({}, Quat::Identity(), std::make_shared<Path>(L()));
  // TCP above the first leg, turned 90 deg about z: base x is C's -y.
  const Quat q(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()));
  const Pose tcp{Vec3(0.05, 0.02, 0.01), q};
  ProjectionPair P;
  DeviationError e;
  ASSERT_TRUE(EvaluateFixture(fixture, tcp, Pose{Vec3::Zero(), q}, &P, &e));
  const Vec3 t_C(0, -1, 0);
  EXPECT_LT((P.P_U.topLeftCorner<3, 3>() - t_C * t_C.transpose()).norm(), 1e-12);
  EXPECT_LT((P.P_U.topLeftCorner<3, 3>() + P.P_V.topLeftCorner<3, 3>() - Mat3::Identity()).norm(), 1e-12);
  EXPECT_NEAR(e.pos_m, std::hypot(0.02, 0.01), 1e-12);
  // In C: the closest point (0.05, 0, 0) minus the TCP, rotated into C.
  const Vec3 e_p_C = q.toRotationMatrix().transpose() * Vec3(0, -0.02, -0.01);
  EXPECT_LT((e.e_V_C.head<3>() - e_p_C).norm(), 1e-12);
}

}  // namespace
}  // namespace vfsim
