// Virtual units, D and the projections P_U, P_V (Eq. 1-4).
#include "controller/virtual_fixture.h"

#include "controller/boundary.h"
#include "controller/parameter_check.h"
#include "controller/surface.h"

#include <sstream>
#include <stdexcept>

namespace vfsim {

bool SpanProjector(const std::array<Vec3, 3>& u, int n, Mat3* P) {
  constexpr double tol = VirtualFixture::kIndependenceTolerance;
  switch (n) {
    case 0:
      P->setZero();
      return true;
    case 1:
      *P = u[0] * u[0].transpose();
      return true;
    case 2: {
      const Vec3 normal = u[0].cross(u[1]);
      const double sine = normal.norm();
      if (!(sine > tol)) return false;
      const Vec3 nh = normal / sine;
      *P = Mat3::Identity() - nh * nh.transpose();
      return true;
    }
    case 3: {
      // The volume spanned, and every pair, must be non-degenerate.
      if (!(std::abs(u[0].dot(u[1].cross(u[2]))) > tol)) return false;
      P->setIdentity();
      return true;
    }
  }
  return false;
}

namespace {

std::string UnitLabel(const VirtualUnit& unit, std::size_t index) {
  std::ostringstream os;
  os << ToString(unit.kind) << " unit " << index;
  if (!unit.name.empty()) os << " '" << unit.name << "'";
  os << " (frame " << ToString(unit.frame) << ", direction [" << unit.direction.x()
     << ", " << unit.direction.y() << ", " << unit.direction.z() << "])";
  return os.str();
}

// The field of unit i's direction, as ParameterError names it (the caller maps it to its input's key).
std::string DirectionKey(std::size_t index) { return "units[" + std::to_string(index) + "].direction"; }

// A path or a surface gives the linear units: throws ParameterError naming
// the first linear unit beside it.
void RefuseLinearUnits(const std::vector<VirtualUnit>& units, const std::string& beside, const std::string& why) {
  for (std::size_t i = 0; i < units.size(); ++i)
    if (units[i].kind == UnitKind::kLinear)
      throw ParameterError(DirectionKey(i), UnitLabel(units[i], i) + ": a linear unit beside " + beside,
                           "angular units only: " + why);
}

}  // namespace

VirtualFixture::VirtualFixture(const std::vector<VirtualUnit>& units,
                               const Quat& q_B_tar_nominal)
    : units_(units) {
  const Mat3 R_nominal = q_B_tar_nominal.normalized().toRotationMatrix();
  for (std::size_t i = 0; i < units.size(); ++i) {
    const VirtualUnit& unit = units[i];
    const int kind = unit.kind == UnitKind::kLinear ? 0 : 1;
    if (!unit.direction.allFinite()) {
      throw ParameterError(DirectionKey(i), UnitLabel(unit, i) + ": direction is not finite",
                           "a finite, non-zero 3-vector");
    }
    const double length = unit.direction.norm();
    if (!(length > 1e-12)) {
      throw ParameterError(DirectionKey(i), UnitLabel(unit, i) + ": direction has zero length",
                           "a finite, non-zero 3-vector");
    }
    if (num_[kind] == kMaxUnitsPerKind) {
      throw ParameterError(DirectionKey(i), UnitLabel(unit, i) + ": more than 3 " + ToString(unit.kind) + " units",
                           "at most 3 of each kind");
    }
    unit_[kind][num_[kind]] = Unit{unit.frame, unit.direction / length};
    ++num_[kind];
    // With the TCP on the nominal target every frame is known, so units in
    // different frames can be compared.
    std::array<Vec3, kMaxUnitsPerKind> u_C;
    const int n = Directions_C(kind, R_nominal, R_nominal, &u_C);
    Mat3 P;
    if (!SpanProjector(u_C, n, &P)) {
      throw ParameterError(DirectionKey(i),
                           UnitLabel(unit, i) + ": linearly dependent on the " + ToString(unit.kind) +
                               " units before it",
                           "linearly independent directions");
    }
  }
}

VirtualFixture::VirtualFixture(const std::vector<VirtualUnit>& units, const Quat& q_B_tar_nominal,
                               std::shared_ptr<const Path> path)
    : VirtualFixture(units, q_B_tar_nominal) {
  if (!path) return;
  RefuseLinearUnits(units, "a path", "the path gives the linear one");
  path_ = std::move(path);
}

VirtualFixture::VirtualFixture(const std::vector<VirtualUnit>& units, const Quat& q_B_tar_nominal,
                               std::shared_ptr<const Surface> surface)
    : VirtualFixture(units, q_B_tar_nominal) {
  if (!surface) return;
  RefuseLinearUnits(units, "a surface", "the surface gives the two linear ones");
  surface_ = std::move(surface);
}

void VirtualFixture::SetBoundaries(std::vector<Boundary> boundaries) {
  boundaries_ = std::make_shared<const std::vector<Boundary>>(std::move(boundaries));
}

const std::vector<Boundary>& VirtualFixture::boundaries() const {
  static const std::vector<Boundary> none;
  return boundaries_ ? *boundaries_ : none;
}

int VirtualFixture::Directions_C(int kind, const Mat3& R_B_tcp, const Mat3& R_B_tar,
                                 std::array<Vec3, kMaxUnitsPerKind>* u_C) const {
  for (int i = 0; i < num_[kind]; ++i) {
    const Unit& unit = unit_[kind][i];
    switch (unit.frame) {
      case UnitFrame::kBase: (*u_C)[i] = R_B_tcp.transpose() * unit.direction; break;
      case UnitFrame::kTarget: (*u_C)[i] = R_B_tcp.transpose() * (R_B_tar * unit.direction); break;
      case UnitFrame::kTcp: (*u_C)[i] = unit.direction; break;
    }
  }
  return num_[kind];
}

VirtualFixture::DMatrix VirtualFixture::D_C(const Quat& q_B_tcp, const Quat& q_B_tar) const {
  const Mat3 R_B_tcp = q_B_tcp.toRotationMatrix();
  const Mat3 R_B_tar = q_B_tar.toRotationMatrix();
  std::array<Vec3, kMaxUnitsPerKind> lin, ang;
  const int p = Directions_C(0, R_B_tcp, R_B_tar, &lin);
  const int k = Directions_C(1, R_B_tcp, R_B_tar, &ang);
  DMatrix D = DMatrix::Zero(6, p + k);  // Eq. (2)
  for (int i = 0; i < p; ++i) D.block<3, 1>(0, i) = lin[i];
  for (int j = 0; j < k; ++j) D.block<3, 1>(3, p + j) = ang[j];
  return D;
}

bool VirtualFixture::Projections(const Quat& q_B_tcp, const Quat& q_B_tar,
                                 ProjectionPair* out) const {
  const Mat3 R_B_tcp = q_B_tcp.toRotationMatrix();
  const Mat3 R_B_tar = q_B_tar.toRotationMatrix();
  std::array<Vec3, kMaxUnitsPerKind> u_C;
  Mat3 P_lin, P_ang;
  if (!SpanProjector(u_C, Directions_C(0, R_B_tcp, R_B_tar, &u_C), &P_lin)) return false;
  if (!SpanProjector(u_C, Directions_C(1, R_B_tcp, R_B_tar, &u_C), &P_ang)) return false;
  // Eq. (3): P_U = D (D^T D)^-1 D^T, block by block.
  out->P_U.setZero();
  out->P_U.topLeftCorner<3, 3>() = P_lin;
  out->P_U.bottomRightCorner<3, 3>() = P_ang;
  out->P_V = Mat6::Identity() - out->P_U;  // Eq. (4)
  return true;
}

int VirtualFixture::FixtureAxes_C(const Quat& q_B_tcp, const Quat& q_B_tar,
                                  std::array<Vec3, kMaxUnitsPerKind>* axes_C) const {
  const Mat3 R_B_tcp = q_B_tcp.toRotationMatrix();
  const Mat3 R_B_tar = q_B_tar.toRotationMatrix();
  for (int j = 0; j < num_[1]; ++j) {
    const Unit& unit = unit_[1][j];
    const Vec3 axis_B =
        unit.frame == UnitFrame::kBase ? unit.direction : Vec3(R_B_tar * unit.direction);
    (*axes_C)[j] = R_B_tcp.transpose() * axis_B;
  }
  return num_[1];
}

}  // namespace vfsim
