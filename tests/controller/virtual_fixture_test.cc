// Eq. (1)-(4): D, P_U and P_V for fixtures of every shape, in every frame, and
// the refusal of bad units.
#include "controller/virtual_fixture.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/controller/test_support.h"

namespace vfsim {
namespace {

using testing::Random;
using testing::TextbookProjection;

VirtualUnit Unit(UnitKind kind, UnitFrame frame, Vec3 direction, std::string name = "") {
  return VirtualUnit{kind, frame, direction, std::move(name)};
}

// For every p, k in 0..3 and random frames and orientations, the projections
// are those of the paper's formula and have the properties of Sec. 3.
TEST(VirtualFixture, ProjectionPropertiesForEveryShape) {
  Random rng(7);
  for (int p = 0; p <= 3; ++p) {
    for (int k = 0; k <= 3; ++k) {
      for (int trial = 0; trial < 20; ++trial) {
        SCOPED_TRACE("p=" + std::to_string(p) + " k=" + std::to_string(k) +
                     " trial=" + std::to_string(trial));
        const VirtualFixture fixture(rng.Units(p, k, /*random_frames=*/true));
        ASSERT_EQ(fixture.num_linear(), p);
        ASSERT_EQ(fixture.num_angular(), k);
        const Quat q_tcp = rng.Rotation(), q_tar = rng.Rotation();
        ProjectionPair P;
        ASSERT_TRUE(fixture.Projections(q_tcp, q_tar, &P));
        const VirtualFixture::DMatrix D = fixture.D_C(q_tcp, q_tar);
        ASSERT_EQ(D.cols(), p + k);

        EXPECT_LT((P.P_U * P.P_U - P.P_U).norm(), 1e-12) << "P_U^2 = P_U";
        EXPECT_LT((P.P_U.transpose() - P.P_U).norm(), 1e-12) << "P_U^T = P_U";
        EXPECT_LT((P.P_U + P.P_V - Mat6::Identity()).norm(), 1e-12) << "P_U + P_V = I";
        EXPECT_LT((P.P_U * D - D).norm(), 1e-12) << "P_U D = D";
        EXPECT_LT((P.P_V * D).norm(), 1e-12) << "P_V D = 0";
        EXPECT_NEAR(P.P_U.trace(), p + k, 1e-12) << "rank of P_U";
        EXPECT_LT((P.P_U - TextbookProjection(D)).norm(), 1e-9) << "Eq. (3)";
      }
    }
  }
}

// Units are rotated into the control frame C (the TCP frame) every tick.
TEST(VirtualFixture, UnitsAreRotatedIntoTheControlFrame) {
  const Vec3 y(0, 1, 0);
  const Quat q_tcp = testing::AxisAngle(Vec3(0, 0, 1), testing::Deg(90));  // x_B -> y_B
  const Quat q_tar = testing::AxisAngle(Vec3(1, 0, 0), testing::Deg(90));  // y_B -> z_B

  // A base unit along y_B, seen from a TCP turned +90 deg about z: y_B = x_C.
  const VirtualFixture base({Unit(UnitKind::kLinear, UnitFrame::kBase, y)});
  EXPECT_LT((base.D_C(q_tcp, q_tar).col(0).head<3>() - Vec3(1, 0, 0)).norm(), 1e-12);
  // A target unit along y_TAR = z_B, and z_B in C is z_C.
  const VirtualFixture target({Unit(UnitKind::kLinear, UnitFrame::kTarget, y)});
  EXPECT_LT((target.D_C(q_tcp, q_tar).col(0).head<3>() - Vec3(0, 0, 1)).norm(), 1e-12);
  // A TCP unit never turns in C.
  const VirtualFixture tcp({Unit(UnitKind::kAngular, UnitFrame::kTcp, 2 * y)});
  const VirtualFixture::DMatrix D = tcp.D_C(q_tcp, q_tar);
  EXPECT_LT((D.col(0) - (Vec6() << 0, 0, 0, 0, 1, 0).finished()).norm(), 1e-12);
}

TEST(VirtualFixture, NoUnitsMeansEverythingIsV) {
  const VirtualFixture none({});
  ProjectionPair P;
  ASSERT_TRUE(none.Projections(Quat::Identity(), Quat::Identity(), &P));
  EXPECT_EQ(P.P_U, Mat6::Zero());
  EXPECT_EQ(P.P_V, Mat6::Identity());
}

std::string RefusalOf(const std::vector<VirtualUnit>& units) {
  try {
    VirtualFixture fixture(units);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(VirtualFixture, RefusesZeroLengthUnitNamingIt) {
  const std::string msg = RefusalOf({Unit(UnitKind::kLinear, UnitFrame::kBase, Vec3(1, 0, 0), "l1"),
                                     Unit(UnitKind::kAngular, UnitFrame::kBase, Vec3::Zero(), "a1")});
  EXPECT_NE(msg.find("angular unit 1 'a1'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("zero length"), std::string::npos) << msg;
  EXPECT_NE(msg.find("allowed:"), std::string::npos) << msg;
}

TEST(VirtualFixture, RefusesNonFiniteUnitNamingIt) {
  const std::string msg =
      RefusalOf({Unit(UnitKind::kLinear, UnitFrame::kTcp, Vec3(NAN, 0, 1), "tool_axis")});
  EXPECT_NE(msg.find("linear unit 0 'tool_axis'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;
  EXPECT_NE(RefusalOf({Unit(UnitKind::kLinear, UnitFrame::kBase, Vec3(0, INFINITY, 0))}), "");
}

TEST(VirtualFixture, RefusesLinearlyDependentUnitNamingIt) {
  // Parallel, anti-parallel, and a third unit in the plane of the first two.
  EXPECT_NE(RefusalOf({Unit(UnitKind::kLinear, UnitFrame::kBase, Vec3(0, 1, 0), "l1"),
                       Unit(UnitKind::kLinear, UnitFrame::kBase, Vec3(0, -3, 0), "l2")})
                .find("linear unit 1 'l2'"),
            std::string::npos);
  const std::string msg = RefusalOf({Unit(UnitKind::kAngular, UnitFrame::kBase, Vec3(1, 0, 0)),
                                     Unit(UnitKind::kAngular, UnitFrame::kBase, Vec3(0, 1, 0)),
                                     Unit(UnitKind::kAngular, UnitFrame::kBase, Vec3(1, 1, 0), "a3")});
  EXPECT_NE(msg.find("angular unit 2 'a3'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("linearly dependent"), std::string::npos) << msg;
  // A linear and an angular unit along the same vector are independent (Eq. 2).
  EXPECT_EQ(RefusalOf({Unit(UnitKind::kLinear, UnitFrame::kBase, Vec3(0, 0, 1)),
                       Unit(UnitKind::kAngular, UnitFrame::kBase, Vec3(0, 0, 1))}),
            "");
}

TEST(VirtualFixture, RefusesMixedFrameUnitsDependentOnTarget) {
  // y in the target frame is z_B at this target: dependent on a base z unit.
  const Quat q_tar = testing::AxisAngle(Vec3(1, 0, 0), testing::Deg(90));
  EXPECT_THROW(VirtualFixture({Unit(UnitKind::kLinear, UnitFrame::kBase, Vec3(0, 0, 1)),
                               Unit(UnitKind::kLinear, UnitFrame::kTarget, Vec3(0, 1, 0))},
                              q_tar),
               std::invalid_argument);
  EXPECT_NO_THROW(VirtualFixture({Unit(UnitKind::kLinear, UnitFrame::kBase, Vec3(0, 0, 1)),
                                  Unit(UnitKind::kLinear, UnitFrame::kTarget, Vec3(0, 1, 0))}));
}

TEST(VirtualFixture, RefusesAFourthUnitOfAKind) {
  const std::string msg = RefusalOf({Unit(UnitKind::kLinear, UnitFrame::kBase, Vec3(1, 0, 0)),
                                     Unit(UnitKind::kLinear, UnitFrame::kBase, Vec3(0, 1, 0)),
                                     Unit(UnitKind::kLinear, UnitFrame::kBase, Vec3(0, 0, 1)),
                                     Unit(UnitKind::kLinear, UnitFrame::kBase, Vec3(1, 1, 1), "l4")});
  EXPECT_NE(msg.find("more than 3"), std::string::npos) << msg;
}

// A base unit and a TCP unit can become parallel as the tool turns; the tick
// must learn of it rather than divide by zero.
TEST(VirtualFixture, ReportsMixedFrameUnitsThatTurnDependent) {
  const VirtualFixture fixture({Unit(UnitKind::kLinear, UnitFrame::kBase, Vec3(1, 0, 0)),
                                Unit(UnitKind::kLinear, UnitFrame::kTcp, Vec3(0, 1, 0))});
  ProjectionPair P;
  EXPECT_TRUE(fixture.Projections(Quat::Identity(), Quat::Identity(), &P));
  // Turned 90 deg about z, the TCP's y axis is the base's -x.
  const Quat q_tcp = testing::AxisAngle(Vec3(0, 0, 1), testing::Deg(90));
  EXPECT_FALSE(fixture.Projections(q_tcp, Quat::Identity(), &P));
}

// SpanProjector's closed forms against hand-computed projectors.
TEST(SpanProjector, HandComputedCases) {
  Mat3 P;
  std::array<Vec3, 3> u = {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  ASSERT_TRUE(SpanProjector(u, 1, &P));
  EXPECT_EQ(P, (Mat3() << 0, 0, 0, 0, 0, 0, 0, 0, 1).finished());
  ASSERT_TRUE(SpanProjector(u, 2, &P));  // the x-z plane
  EXPECT_LT((P - (Mat3() << 1, 0, 0, 0, 0, 0, 0, 0, 1).finished()).norm(), 1e-15);
  ASSERT_TRUE(SpanProjector(u, 3, &P));
  EXPECT_EQ(P, Mat3::Identity());
  ASSERT_TRUE(SpanProjector(u, 0, &P));
  EXPECT_EQ(P, Mat3::Zero());
  const double s = std::sqrt(0.5);
  u = {Vec3(s, s, 0), Vec3(0, 0, 0), Vec3(0, 0, 0)};
  ASSERT_TRUE(SpanProjector(u, 1, &P));
  EXPECT_LT((P - (Mat3() << 0.5, 0.5, 0, 0.5, 0.5, 0, 0, 0, 0).finished()).norm(), 1e-15);
}

}  // namespace
}  // namespace vfsim
