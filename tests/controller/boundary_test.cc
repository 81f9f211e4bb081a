// Boundary fixtures: signed distances and directions worked out by hand for
// each shape and side, the limit on a velocity near, at and past a boundary,
// a boundary that moves with the target, and degenerate ones refused.
#include "controller/boundary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "controller/parameter_check.h"

namespace vfsim {
namespace {

const Pose kOrigin{Vec3::Zero(), Quat::Identity()};

BoundarySpec Wall(BoundarySide side) {  // the plane z = 0.1, its region z > 0.1
  BoundarySpec b;
  b.side = side;
  b.point_m = Vec3(0, 0, 0.1);
  b.normal = Vec3(0, 0, 2);  // any length
  return b;
}

TEST(Boundary, DistancesAndDirectionsOfEachShapeAndSide) {
  BoundaryDistance d = Boundary(Wall(BoundarySide::kKeepOut), "b").At(Vec3(0.3, 0.2, 0.05), kOrigin);
  EXPECT_NEAR(d.d_m, 0.05, 1e-15);
  EXPECT_LT((d.toward_B - Vec3(0, 0, 1)).norm(), 1e-15);
  EXPECT_NEAR(Boundary(Wall(BoundarySide::kKeepOut), "b").At(Vec3(0, 0, 0.12), kOrigin).d_m, -0.02, 1e-15);
  d = Boundary(Wall(BoundarySide::kKeepIn), "b").At(Vec3(0, 0, 0.05), kOrigin);  // outside the allowed side
  EXPECT_NEAR(d.d_m, -0.05, 1e-15);
  EXPECT_LT((d.toward_B - Vec3(0, 0, -1)).norm(), 1e-15);

  BoundarySpec ball;
  ball.shape = BoundaryShape::kSphere;
  ball.radius_m = 0.05;
  d = Boundary(ball, "b").At(Vec3(0.08, 0, 0), kOrigin);  // keep out: 30 mm outside
  EXPECT_NEAR(d.d_m, 0.03, 1e-15);
  EXPECT_LT((d.toward_B - Vec3(-1, 0, 0)).norm(), 1e-15);
  ball.side = BoundarySide::kKeepIn;
  d = Boundary(ball, "b").At(Vec3(0, 0.02, 0), kOrigin);  // keep in: 30 mm inside
  EXPECT_NEAR(d.d_m, 0.03, 1e-15);
  EXPECT_LT((d.toward_B - Vec3(0, 1, 0)).norm(), 1e-15);

  BoundarySpec tube;
  tube.shape = BoundaryShape::kCylinder;
  tube.side = BoundarySide::kKeepIn;
  tube.point_m = Vec3(0.1, 0, 0);
  tube.axis = Vec3(0, 0, 5);
  tube.radius_m = 0.02;
  d = Boundary(tube, "b").At(Vec3(0.1, 0.005, 0.3), kOrigin);  // along the axis does not count
  EXPECT_NEAR(d.d_m, 0.015, 1e-15);
  EXPECT_LT((d.toward_B - Vec3(0, 1, 0)).norm(), 1e-15);
}

TEST(Boundary, TheMotionTowardItFallsToZeroAtItAndTurnsBackPastIt) {
  const Boundary wall(Wall(BoundarySide::kKeepOut), "b");  // influence 10 mm
  const Vec3 v(0.02, 0, 0.04);                             // along the wall and toward it
  // Half the influence away: the part toward it halved, the rest kept.
  EXPECT_LT((wall.Limit(v, wall.At(Vec3(0, 0, 0.095), kOrigin), 5) - Vec3(0.02, 0, 0.02)).norm(), 1e-12);
  // Farther than the influence: untouched; moving away: untouched.
  EXPECT_LT((wall.Limit(v, wall.At(Vec3(0, 0, 0.05), kOrigin), 5) - v).norm(), 1e-15);
  EXPECT_LT((wall.Limit(-v, wall.At(Vec3(0, 0, 0.099), kOrigin), 5) + v).norm(), 1e-15);
  // At it: nothing toward it.
  EXPECT_LT((wall.Limit(v, wall.At(Vec3(0, 0, 0.1), kOrigin), 5) - Vec3(0.02, 0, 0)).norm(), 1e-12);
  // 2 mm past it: back out at k_V x depth = 5 x 0.002 = 0.01 m/s; with k_V 0, only still.
  EXPECT_LT((wall.Limit(v, wall.At(Vec3(0, 0, 0.102), kOrigin), 5) - Vec3(0.02, 0, -0.01)).norm(), 1e-12);
  EXPECT_LT((wall.Limit(v, wall.At(Vec3(0, 0, 0.102), kOrigin), 0) - Vec3(0.02, 0, 0)).norm(), 1e-12);
  // Already leaving faster than that: untouched.
  EXPECT_LT((wall.Limit(Vec3(0, 0, -0.05), wall.At(Vec3(0, 0, 0.102), kOrigin), 5) - Vec3(0, 0, -0.05)).norm(), 1e-15);
}

TEST(Boundary, ABoundaryInTheTargetFrameMovesWithTheTarget) {
  BoundarySpec b = Wall(BoundarySide::kKeepOut);
  b.frame = UnitFrame::kTarget;
  // The target 1 m along x, turned +90 deg about y: the target's z is base x.
  const Pose target{Vec3(1, 0, 0), Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitY()))};
  const BoundaryDistance d = Boundary(b, "b").At(Vec3(1.05, 0, 0), target);
  EXPECT_NEAR(d.d_m, 0.05, 1e-12);
  EXPECT_LT((d.toward_B - Vec3(1, 0, 0)).norm(), 1e-12);
}

std::string KeyOf(const BoundarySpec& b) {
  try {
    Boundary boundary(b, "fixture.boundaries[2]");
  } catch (const ParameterError& e) {
    return e.key();
  }
  return "";
}

// A shaft's points: from the TCP back along the shaft, spaced by the
// clearance. Those Near skips could not have been within `need` (or the
// influence), so the nearest of the points it looks at is every point's
// nearest whenever that is within; far from the boundary it looks at few.
TEST(Boundary, AShaftsPointsSkippedAreNoNearerThanAskedFor) {
  BoundarySpec spec;  // a ball of R 20 mm at the origin, kept out of
  spec.shape = BoundaryShape::kSphere;
  spec.radius_m = 0.02;
  spec.clearance_m = 0.002;
  spec.influence_m = 0.003;
  spec.shaft_m = 0.1;
  const Boundary b(spec, "b");
  Boundary::ToolPoints points;
  int far_looked = 0, calls = 0;
  for (double y = -0.06; y <= 0.06; y += 0.004)
    for (const double tilt : {0.0, 0.3, 0.8}) {
      // The tip 30 mm to the side, at height y, the shaft tilted toward the ball.
      const Vec3 tip(0.03, y, 0), shaft = Vec3(-std::sin(tilt), 0, std::cos(tilt));
      double every = 1;
      for (int k = 0; k <= 50; ++k) every = std::min(every, b.At(tip + k * 0.002 * shaft, kOrigin).d_m);
      for (const double need : {0.0, 0.005, 0.05}) {
        const int n = b.Near(tip, shaft, kOrigin, need, &points);
        ASSERT_GE(n, 1);
        EXPECT_EQ(points[0].r_B, Vec3::Zero());
        double nearest = 1;
        for (int k = 0; k < n; ++k) {
          EXPECT_NEAR(points[k].at.d_m, b.At(tip + points[k].r_B, kOrigin).d_m, 1e-15);
          nearest = std::min(nearest, points[k].at.d_m);
        }
        if (every <= std::max(need, spec.influence_m)) EXPECT_NEAR(nearest, every, 1e-15) << y << " " << tilt;
        else EXPECT_GT(nearest, std::max(need, spec.influence_m));
        if (need == 0 && every > 0.02) far_looked += n, ++calls;
      }
    }
  ASSERT_GT(calls, 0);
  EXPECT_LT(far_looked, 10 * calls);  // of 51 points along the shaft
  spec.shaft_m = 0;
  EXPECT_EQ(Boundary(spec, "b").Near(Vec3(0.03, 0, 0), Vec3::UnitZ(), kOrigin, 1, &points), 1);
}

TEST(Boundary, DegenerateBoundariesAreRefusedNamingTheKey) {
  BoundarySpec b = Wall(BoundarySide::kKeepOut);
  b.normal = Vec3::Zero();
  EXPECT_EQ(KeyOf(b), "fixture.boundaries[2].normal");
  b = BoundarySpec{};
  b.shape = BoundaryShape::kCylinder;
  b.axis = Vec3::Zero();
  EXPECT_EQ(KeyOf(b), "fixture.boundaries[2].axis");
  // A field's own bounds are the schema's (tcp is not a frame it offers a
  // boundary, a radius is at least 0.001 mm): past them, a caller's bug.
  b = BoundarySpec{};
  b.frame = UnitFrame::kTcp;
  EXPECT_THROW(Boundary(b, "fixture.boundaries[2]"), InvariantError);
  b = BoundarySpec{};
  b.shape = BoundaryShape::kSphere;
  b.radius_m = 0;
  EXPECT_THROW(Boundary(b, "fixture.boundaries[2]"), InvariantError);
  b = BoundarySpec{};
  b.influence_m = 0;
  EXPECT_THROW(Boundary(b, "fixture.boundaries[2]"), InvariantError);
}

}  // namespace
}  // namespace vfsim
