// The surface fixture's geometry, on a ball whose distances are known: the
// closest point of the offset surface from outside and from inside, its
// normal, a surface in the target frame moving with the target, refusals
// naming the field, and the fixture at a tick: the tangent plane is U and the
// error the normal's part.
#include "controller/surface.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controller/admittance_controller.h"
#include "controller/parameter_check.h"

namespace vfsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A ball of radius 30 mm about c: g = R - |p - c|, its gradient toward c.
class Ball : public RegionDistance {
 public:
  explicit Ball(const Vec3& c) : c_(c) {}
  double SignedDistance(const Vec3& p, Vec3* n) const override {
    *n = (c_ - p).normalized();
    return 0.030 - (p - c_).norm();
  }

 private:
  Vec3 c_;
};

SurfaceSpec OnBall(const Vec3& c, double offset_m, UnitFrame frame = UnitFrame::kBase) {
  SurfaceSpec s;
  s.region = std::make_shared<Ball>(c);
  s.offset_m = offset_m;
  s.frame = frame;
  return s;
}

const Pose kAtOrigin{Vec3::Zero(), Quat::Identity()};

TEST(Surface, TheClosestPointLiesOnTheOffsetSurfaceAlongTheNormal) {
  const Vec3 c(0.1, 0.2, 0.3);
  const Surface s(OnBall(c, 0.010));
  const Vec3 dir = Vec3(1, 2, 2) / 3;
  for (const double r : {0.070, 0.040, 0.035, 0.020, 0.005}) {  // outside both, on, between, inside the ball
    const SurfacePoint p = s.Closest(c + r * dir, kAtOrigin);
    EXPECT_LT((p.point_B - (c + 0.040 * dir)).norm(), 1e-12) << r;
    EXPECT_LT((p.normal_B - dir).norm(), 1e-12) << r;
    EXPECT_NEAR(p.distance_m, r - 0.040, 1e-12) << r;
  }
}

TEST(Surface, ASurfaceInTheTargetFrameMovesWithTheTarget) {
  const Surface s(OnBall(Vec3(0.05, 0, 0), 0, UnitFrame::kTarget));
  // The target 1 m up and turned 90 deg about z: the ball's centre at (0, 0.05, 1).
  const Pose target{Vec3(0, 0, 1), Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()))};
  const SurfacePoint p = s.Closest(Vec3(0, 0.10, 1), target);
  EXPECT_LT((p.point_B - Vec3(0, 0.08, 1)).norm(), 1e-12);
  EXPECT_LT((p.normal_B - Vec3(0, 1, 0)).norm(), 1e-12);
}

TEST(Surface, ASurfaceWithoutARegionOrWithALinearUnitBesideItIsRefused) {
  SurfaceSpec none;
  try {
    Surface{none};
    ADD_FAILURE() << "a surface without a region accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.key(), "geom");
  }
  try {
    VirtualFixture({VirtualUnit{UnitKind::kAngular, UnitFrame::kTcp, Vec3::UnitZ(), "a1"},
                    VirtualUnit{UnitKind::kLinear, UnitFrame::kBase, Vec3::UnitX(), "l1"}},
                   Quat::Identity(), std::make_shared<Surface>(OnBall(Vec3::Zero(), 0)));
    ADD_FAILURE() << "a linear unit beside a surface accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.key(), "units[1].direction");
  }
}

// The fixture at a tick: U's linear block is the tangent plane, in C, V's the
// normal, and the error is the vector to the closest point.
TEST(Surface, EvaluatedAsAFixtureTheTangentPlaneIsUAndTheErrorIsAlongTheNormal) {
  const VirtualFixture fixture({}, Quat::Identity(), std::make_shared<Surface>(OnBall(Vec3::Zero(), 0.010)));
  // The TCP 5 mm outside the offset sphere, above the centre along base y,
  // turned 90 deg about z: base y is C's x.
  const Quat q(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()));
  const Pose tcp{Vec3(0, 0.045, 0), q};
  ProjectionPair P;
  DeviationError e;
  ASSERT_TRUE(EvaluateFixture(fixture, tcp, Pose{Vec3::Zero(), q}, &P, &e));
  const Vec3 n_C = q.toRotationMatrix().transpose() * Vec3::UnitY();
  EXPECT_LT((n_C - Vec3::UnitX()).norm(), 1e-12);
  EXPECT_LT((P.P_V.topLeftCorner<3, 3>() - n_C * n_C.transpose()).norm(), 1e-12);
  EXPECT_LT((P.P_U.topLeftCorner<3, 3>() - (Mat3::Identity() - n_C * n_C.transpose())).norm(), 1e-12);
  EXPECT_NEAR(e.pos_m, 0.005, 1e-12);
  EXPECT_LT((e.e_V_C.head<3>() - Vec3(-0.005, 0, 0)).norm(), 1e-12);  // back toward the ball, in C
}

}  // namespace
}  // namespace vfsim
