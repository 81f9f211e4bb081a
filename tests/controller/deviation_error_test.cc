// Eq. (10)-(14), (19): the quaternion error, its sign convention, and the
// distance to the fixture for linear and angular units.
#include "controller/deviation_error.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/controller/test_support.h"

namespace vfsim {
namespace {

using testing::AngleBetween;
using testing::AxisAngle;
using testing::Deg;
using testing::Random;

Quat Exp(const Vec3& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle == 0) return Quat::Identity();
  return AxisAngle(rotation_vector / angle, angle);
}

DeviationError ErrorOf(const VirtualFixture& fixture, const Pose& tcp, const Pose& target) {
  ProjectionPair P;
  EXPECT_TRUE(fixture.Projections(tcp.q_B, target.q_B, &P));
  std::array<Vec3, 3> axes;
  const int k = fixture.FixtureAxes_C(tcp.q_B, target.q_B, &axes);
  return ComputeDeviationError(tcp, target, axes, k, P);
}

VirtualUnit Angular(UnitFrame frame, Vec3 axis) { return {UnitKind::kAngular, frame, axis, ""}; }
VirtualUnit Linear(UnitFrame frame, Vec3 axis) { return {UnitKind::kLinear, frame, axis, ""}; }

TEST(RotationVector, KnownRotations) {
  EXPECT_LT((RotationVector(AxisAngle(Vec3(0, 0, 1), Deg(90))) - Vec3(0, 0, kPi / 2)).norm(), 1e-12);
  EXPECT_LT((RotationVector(AxisAngle(Vec3(1, 1, 0), Deg(120))) -
             Deg(120) * Vec3(1, 1, 0).normalized())
                .norm(),
            1e-12);
  // 350 deg about z is -10 deg about z: the shortest rotation is returned.
  EXPECT_LT((RotationVector(AxisAngle(Vec3(0, 0, 1), Deg(350))) - Vec3(0, 0, -Deg(10))).norm(), 1e-12);
  EXPECT_EQ(RotationVector(Quat::Identity()), Vec3::Zero());
  // Tiny angles keep full relative precision.
  const Vec3 tiny = RotationVector(AxisAngle(Vec3(0, 1, 0), 1e-10));
  EXPECT_NEAR(tiny.y(), 1e-10, 1e-22);
}

TEST(RotationVector, HalfTurnAndDoubleCover) {
  // A half turn about x, and about -x, are the same rotation: one answer.
  const Quat about_x = AxisAngle(Vec3(1, 0, 0), kPi);
  const Quat about_minus_x = AxisAngle(Vec3(-1, 0, 0), kPi);
  for (const Quat& q : {about_x, about_minus_x}) {
    const Quat minus_q(-q.w(), -q.x(), -q.y(), -q.z());
    EXPECT_LT((RotationVector(q) - Vec3(kPi, 0, 0)).norm(), 1e-12);
    EXPECT_LT((RotationVector(minus_q) - Vec3(kPi, 0, 0)).norm(), 1e-12);
  }
  Random rng(3);
  for (int i = 0; i < 200; ++i) {
    const Quat q = rng.Rotation();
    const Quat minus_q(-q.w(), -q.x(), -q.y(), -q.z());
    const Vec3 r = RotationVector(q);
    EXPECT_LT((r - RotationVector(minus_q)).norm(), 1e-12);
    // The angle is the attitude distance computed from the rotation matrix,
    // and the vector rebuilds the rotation.
    EXPECT_NEAR(r.norm(), AngleBetween(Quat::Identity(), q), 1e-7);
    EXPECT_LT(AngleBetween(Exp(r), q), 1e-7);
  }
}

// +k e must reduce the error: e points from the TCP to the target, in C.
TEST(DeviationError, SignConventionPointsToTheTarget) {
  const VirtualFixture none({});
  Pose target{Vec3(0.621, 0, 0.548), Quat::Identity()};
  // Sec. 5.1: the TCP 6 mm above the target.
  Pose tcp{target.p_B + Vec3(0, 0, 0.006), Quat::Identity()};
  DeviationError e = ErrorOf(none, tcp, target);
  EXPECT_LT((e.e_C.head<3>() - Vec3(0, 0, -0.006)).norm(), 1e-15);
  EXPECT_NEAR(e.pos_m, 0.006, 1e-15);

  // The TCP turned +5 deg about its z: the error turns it back, -5 deg.
  tcp = Pose{target.p_B, target.q_B * AxisAngle(Vec3(0, 0, 1), Deg(5))};
  e = ErrorOf(none, tcp, target);
  EXPECT_LT((e.e_C.tail<3>() - Vec3(0, 0, -Deg(5))).norm(), 1e-12);
  EXPECT_NEAR(e.ori_rad, Deg(5), 1e-12);

  // e_p is expressed in C: with the TCP turned +90 deg about z_B, x_B = -y_C.
  tcp = Pose{target.p_B - Vec3(0.01, 0, 0), AxisAngle(Vec3(0, 0, 1), Deg(90))};
  target.q_B = tcp.q_B;
  e = ErrorOf(none, tcp, target);
  EXPECT_LT((e.e_C.head<3>() - Vec3(0, -0.01, 0)).norm(), 1e-15);
}

TEST(DeviationError, OnlyTheOffFixturePartOfThePositionCounts) {
  const VirtualFixture line_y({Linear(UnitFrame::kBase, Vec3(0, 1, 0))});
  const Pose target{Vec3(0.621, 0, 0.548), Quat::Identity()};
  const Pose tcp{target.p_B + Vec3(0.01, 0.02, 0.03), Quat::Identity()};
  const DeviationError e = ErrorOf(line_y, tcp, target);
  EXPECT_LT((e.e_V_C - (Vec6() << -0.01, 0, -0.03, 0, 0, 0).finished()).norm(), 1e-15);
  EXPECT_NEAR(e.pos_m, std::hypot(0.01, 0.03), 1e-15);  // Eq. (19)
  EXPECT_EQ(e.ori_rad, 0);
}

// Sec. 5.2.2: a pointer inclined 45 deg to base z, pivoting about it. The full
// 360 deg sweep, 180 deg included, stays on the fixture, for the allowed axis
// given in any frame.
TEST(DeviationError, FullPivotSweepShowsNoError) {
  const Vec3 z(0, 0, 1);
  const Quat q_tar = AxisAngle(Vec3(0, 1, 0), Deg(180 - 45));  // tool z 45 deg from -z_B
  const Vec3 p_pivot(0.6, 0.1, 0.3);
  const Pose target{p_pivot, q_tar};
  const VirtualFixture in_base({Angular(UnitFrame::kBase, z)});
  const VirtualFixture in_target({Angular(UnitFrame::kTarget, q_tar.conjugate() * z)});
  // In the TCP frame: the same axis as the tool carries it on target.
  const VirtualFixture in_tcp({Angular(UnitFrame::kTcp, q_tar.conjugate() * z)});
  for (int deg = 0; deg <= 360; ++deg) {
    SCOPED_TRACE("pivot angle " + std::to_string(deg) + " deg");
    const Pose tcp{p_pivot, AxisAngle(z, Deg(deg)) * q_tar};
    for (const VirtualFixture* f : {&in_base, &in_target, &in_tcp}) {
      const DeviationError e = ErrorOf(*f, tcp, target);
      EXPECT_LT(e.e_V_C.norm(), 1e-9);
    }
    // Without the fixture the same poses are errors of up to 180 deg.
    const DeviationError raw = ErrorOf(VirtualFixture({}), tcp, target);
    EXPECT_NEAR(raw.ori_rad, Deg(deg <= 180 ? deg : 360 - deg), 1e-9);
  }
}

// Random fixtures of every shape: moving inside U (along the linear units,
// rotating about an axis in the span of the angular ones) is no error.
TEST(DeviationError, DisplacementInsideUIsNoError) {
  Random rng(11);
  for (int p = 0; p <= 3; ++p) {
    for (int k = 0; k <= 3; ++k) {
      for (int trial = 0; trial < 25; ++trial) {
        SCOPED_TRACE("p=" + std::to_string(p) + " k=" + std::to_string(k));
        const std::vector<VirtualUnit> units = rng.Units(p, k, /*random_frames=*/true);
        const VirtualFixture fixture(units);
        const Pose target{rng.Vector(0.5), rng.Rotation()};
        const Mat3 R_tar = target.q_B.toRotationMatrix();
        // Rotation about an axis in the span of the allowed axes at the target.
        Vec3 axis_B = Vec3::Zero();
        for (int j = 0; j < k; ++j) {
          const VirtualUnit& u = units[p + j];
          const Vec3 a_B = u.frame == UnitFrame::kBase ? u.direction : Vec3(R_tar * u.direction);
          axis_B += rng.Uniform(-1, 1) * a_B.normalized();
        }
        Pose tcp{target.p_B, target.q_B};
        if (k > 0) tcp.q_B = AxisAngle(axis_B, rng.Uniform(-kPi, kPi)) * target.q_B;
        // Then a translation along the linear units as they stand now.
        const Mat3 R_tcp = tcp.q_B.toRotationMatrix();
        for (int i = 0; i < p; ++i) {
          const VirtualUnit& u = units[i];
          const Vec3 w_B = u.frame == UnitFrame::kBase     ? u.direction
                           : u.frame == UnitFrame::kTarget ? Vec3(R_tar * u.direction)
                                                           : Vec3(R_tcp * u.direction);
          tcp.p_B += rng.Uniform(-0.2, 0.2) * w_B;
        }
        const DeviationError e = ErrorOf(fixture, tcp, target);
        EXPECT_LT(e.e_V_C.norm(), 1e-9);
      }
    }
  }
}

// One allowed axis: |e_r| is the attitude distance to the nearest allowed
// orientation, found here by brute force over the pivot angle, and turning the
// TCP by e_r lands on the fixture.
TEST(DeviationError, AngularErrorIsTheDistanceToTheFixture) {
  Random rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    const Vec3 a_B = rng.Direction();
    const VirtualFixture fixture({Angular(UnitFrame::kBase, a_B)});
    const Pose target{Vec3::Zero(), rng.Rotation()};
    const Pose tcp{Vec3::Zero(), rng.Rotation()};
    const DeviationError e = ErrorOf(fixture, tcp, target);

    double best = 10;
    double best_phi = 0;
    for (int i = 0; i < 3600; ++i) {  // 0.1 deg grid, then refine
      const double phi = Deg(0.1 * i);
      const double d = AngleBetween(tcp.q_B, AxisAngle(a_B, phi) * target.q_B);
      if (d < best) best = d, best_phi = phi;
    }
    for (double step = Deg(0.05); step > 1e-12; step *= 0.5) {
      for (double phi : {best_phi - step, best_phi + step}) {
        const double d = AngleBetween(tcp.q_B, AxisAngle(a_B, phi) * target.q_B);
        if (d < best) best = d, best_phi = phi;
      }
    }
    EXPECT_NEAR(e.ori_rad, best, 1e-6) << "trial " << trial;
    // e_r is perpendicular to the allowed axis, and R_tcp Exp(e_r) is on the fixture.
    EXPECT_LT(std::abs(e.e_C.tail<3>().dot(tcp.q_B.conjugate() * a_B)), 1e-9);
    const Pose landed{Vec3::Zero(), tcp.q_B * Exp(e.e_C.tail<3>())};
    EXPECT_LT(ErrorOf(fixture, landed, target).ori_rad, 1e-7);
  }
}

TEST(DeviationError, AngularShapesZeroAndTwoAndThree) {
  Random rng(9);
  const Pose target{Vec3::Zero(), rng.Rotation()};
  for (int trial = 0; trial < 50; ++trial) {
    const Pose tcp{Vec3::Zero(), rng.Rotation()};
    // k = 0: all of the rotation is error.
    EXPECT_NEAR(ErrorOf(VirtualFixture({}), tcp, target).ori_rad, AngleBetween(tcp.q_B, target.q_B),
                1e-7);
    // k = 3: none of it is.
    const VirtualFixture free({Angular(UnitFrame::kBase, Vec3(1, 0, 0)),
                               Angular(UnitFrame::kBase, Vec3(0, 1, 0)),
                               Angular(UnitFrame::kBase, Vec3(0, 0, 1))});
    EXPECT_EQ(ErrorOf(free, tcp, target).ori_rad, 0);
    // k = 2 (about x_B and y_B): only rotation about the normal z_B is error,
    // and the error is along it.
    const VirtualFixture plane({Angular(UnitFrame::kBase, Vec3(1, 0, 0)),
                                Angular(UnitFrame::kBase, Vec3(0, 1, 0))});
    const DeviationError e = ErrorOf(plane, tcp, target);
    const Vec3 normal_C = tcp.q_B.conjugate() * Vec3(0, 0, 1);
    EXPECT_LT(e.e_C.tail<3>().cross(normal_C).norm(), 1e-9);
  }
  // k = 2, a pure rotation about the normal: the error is all of it.
  const VirtualFixture plane({Angular(UnitFrame::kBase, Vec3(1, 0, 0)),
                              Angular(UnitFrame::kBase, Vec3(0, 1, 0))});
  const Pose turned{Vec3::Zero(), AxisAngle(Vec3(0, 0, 1), Deg(30)) * target.q_B};
  EXPECT_NEAR(ErrorOf(plane, turned, target).ori_rad, Deg(30), 1e-12);
}

TEST(TwistAbout, SplitsIntoTwistAndPerpendicularSwing) {
  Random rng(13);
  for (int i = 0; i < 100; ++i) {
    const Quat q = rng.Rotation();
    const Vec3 a = rng.Direction();
    const Quat t = TwistAbout(q, a);
    const Quat s = t.conjugate() * q;
    EXPECT_LT(t.vec().cross(a).norm(), 1e-12) << "the twist turns about a";
    EXPECT_LT(std::abs(s.vec().dot(a)), 1e-12) << "the swing has no part about a";
    EXPECT_NEAR(t.norm(), 1.0, 1e-12);
  }
  // A half turn about an axis perpendicular to a: no twist.
  EXPECT_EQ(TwistAbout(AxisAngle(Vec3(1, 0, 0), kPi), Vec3(0, 0, 1)).coeffs(),
            Quat::Identity().coeffs());
}

// Eq. (11)-(14) as written (OrientationError::kProjected).
DeviationError WrittenErrorOf(const VirtualFixture& fixture, const Pose& tcp, const Pose& target) {
  ProjectionPair P_T;
  EXPECT_TRUE(fixture.Projections(target.q_B, target.q_B, &P_T));
  return ComputeProjectedDeviationError(tcp, target, P_T);
}

// A pure turn about the allowed axis lies in U for the written error too, the
// half-turn included: the whole rotation vector is along the axis.
TEST(WrittenDeviationError, APureTurnAboutTheAllowedAxisIsNoError) {
  const Vec3 z(0, 0, 1);
  const Quat q_tar = AxisAngle(Vec3(0, 1, 0), Deg(135));
  const Pose target{Vec3(0.5, 0, 0.3), q_tar};
  const VirtualFixture pivot({Angular(UnitFrame::kBase, z)});
  for (int deg = 0; deg <= 360; deg += 5) {
    SCOPED_TRACE("turn " + std::to_string(deg) + " deg");
    const DeviationError e = WrittenErrorOf(pivot, Pose{target.p_B, AxisAngle(z, Deg(deg)) * q_tar}, target);
    EXPECT_LT(e.e_V_C.norm(), 1e-9);
  }
}

// A turn theta about the allowed axis and a small tilt delta about b (base,
// perpendicular to the axis): the written e_V is delta (theta/2)/sin(theta/2)
// long, and its part that undoes the tilt (along -b in the base) is
// delta (theta/2) cot(theta/2): all of it on target, none at the half-turn,
// the same 90 deg either side of it (the rotation vector wraps at 180 deg).
// The nearest-orientation error is delta at every theta.
TEST(WrittenDeviationError, ATurnLeaksIntoTheTiltsError) {
  const Vec3 z(0, 0, 1), b(1, 0, 0);
  const Quat q_tar = AxisAngle(Vec3(0, 1, 0), Deg(135));
  const Pose target{Vec3(0.5, 0, 0.3), q_tar};
  const VirtualFixture pivot({Angular(UnitFrame::kBase, z)});
  const double delta = 1e-5;
  for (const double deg : {0.0, 30.0, 90.0, 150.0, 180.0, 210.0, 270.0, 330.0}) {
    SCOPED_TRACE("turn " + std::to_string(deg) + " deg");
    const double theta = Deg(deg <= 180 ? deg : 360 - deg);  // the rotation vector's angle
    const Pose tcp{target.p_B, AxisAngle(b, delta) * AxisAngle(z, Deg(deg)) * q_tar};
    const DeviationError e = WrittenErrorOf(pivot, tcp, target);
    const Vec3 e_V_B = tcp.q_B * Vec3(e.e_V_C.tail<3>());
    const double half = theta / 2;
    const double length = theta == 0 ? 1 : half / std::sin(half);
    const double restoring = theta == 0 ? 1 : half * std::cos(half) / std::sin(half);
    EXPECT_NEAR(e.ori_rad, delta * length, 1e-3 * delta);
    EXPECT_NEAR(-e_V_B.dot(b), delta * restoring, 1e-3 * delta);
    EXPECT_NEAR(e_V_B.dot(z), 0, 1e-3 * delta);
    EXPECT_NEAR(ErrorOf(pivot, tcp, target).ori_rad, delta, 1e-3 * delta) << "nearest";
  }
}

// With no angular unit the two readings are one: every rotation is error.
TEST(WrittenDeviationError, EqualsTheNearestWithoutAngularUnits) {
  Random rng(21);
  const VirtualFixture line_y({Linear(UnitFrame::kBase, Vec3(0, 1, 0))});
  for (int i = 0; i < 50; ++i) {
    const Pose target{rng.Vector(0.5), rng.Rotation()};
    const Pose tcp{target.p_B + rng.Vector(0.01), target.q_B * Exp(rng.Vector(0.2))};
    const DeviationError a = WrittenErrorOf(line_y, tcp, target), n = ErrorOf(line_y, tcp, target);
    EXPECT_LT((a.e_V_C - n.e_V_C).norm(), 1e-12);
  }
}

// Eq. (11)'s sign as written: e_r = log(R_TAR^T R_TCP) points from the
// target to the TCP, opposite to Eq. (10)'s e_p. Integrating Eq. (18)'s
// compensation w = k_V e_r in C, the sign used here (Eq. 10's) brings a
// 3 deg error to a thousandth in 1.4 s; the written sign drives it away.
TEST(WrittenDeviationError, EquationElevensWrittenSignWouldDriveTheToolAway) {
  const VirtualFixture free({});
  const Pose target{Vec3::Zero(), AxisAngle(Vec3(0, 1, 0), Deg(135))};
  for (const double sign : {1.0, -1.0}) {  // Eq. 10's, Eq. 11's as written
    Pose tcp{Vec3::Zero(), target.q_B * AxisAngle(Vec3(1, 2, 3), Deg(3))};
    const double k_V = 5, dt = 1.0 / 200;
    for (int i = 0; i < 280; ++i) {
      const Vec3 w_C = sign * k_V * WrittenErrorOf(free, tcp, target).e_C.tail<3>();
      tcp.q_B = (tcp.q_B * Exp(w_C * dt)).normalized();
    }
    const double left = WrittenErrorOf(free, tcp, target).ori_rad / Deg(3);
    if (sign > 0) EXPECT_LT(left, 1e-3);
    else EXPECT_GT(left, 10);
  }
}

}  // namespace
}  // namespace vfsim
