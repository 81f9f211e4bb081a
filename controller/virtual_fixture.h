// Virtual units, the preferred-direction matrix D and the projections P_U, P_V
// (Castillo-Cruces & Wahrburg 2009, Sec. 3, Eq. 1-4).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "controller/enum_names.h"
#include "controller/spatial.h"
#include "controller/unit_frame.h"

namespace vfsim {

enum class UnitKind { kLinear, kAngular };
class Path;
class Surface;
class Boundary;


// Eq. (13)'s angle. The paper writes the error quaternion as
// [cos phi, e' sin phi] and takes e_r = phi e', which is half the rotation's
// angle; the usual reading (and the default here) is the whole angle
// (controller/deviation_error.h). kHalf measures and compensates half of it.
enum class ErrorAngle { kFull, kHalf };

// Eq. (11)-(14)'s orientation error for a fixture with allowed rotation axes.
// kProjected is the paper as written: e_r the rotation vector of
// R_ERR = R_TAR^T R_TCP (with Eq. 10's sign), in the target frame, projected
// by P_V of the fixture as it stands there (S^a = {R_TAR^T a}, Sec. 5.2.2);
// away from the target the allowed turn leaks into it (a turn theta about an
// allowed axis with a tilt delta gives |e_Vr| = delta (theta/2)/sin(theta/2),
// turned theta/2 about the axis). kNearest is the rotation to the nearest
// allowed orientation (a swing-twist split), free of the turn
// (controller/deviation_error.h). Both equal with no angular unit.
enum class OrientationError { kNearest, kProjected };

VFSIM_ENUM_NAMES(UnitKind, kUnitKindNames, {UnitKind::kLinear, "linear"}, {UnitKind::kAngular, "angular"})
VFSIM_ENUM_NAMES(ErrorAngle, kErrorAngleNames, {ErrorAngle::kFull, "full"}, {ErrorAngle::kHalf, "half"})
VFSIM_ENUM_NAMES(OrientationError, kOrientationErrorNames,
    {OrientationError::kNearest, "nearest"}, {OrientationError::kProjected, "projected"})

// One virtual unit (Sec. 3): a linear unit l allows translation along its
// direction, an angular unit a allows rotation about its axis.
struct VirtualUnit {
  UnitKind kind = UnitKind::kLinear;
  UnitFrame frame = UnitFrame::kBase;
  Vec3 direction = Vec3::Zero();  // in `frame`; any non-zero length
  std::string name;               // shown in error messages, e.g. "l1"
};

// Eq. (3)-(4) for one tick, in C. Block diagonal, since D is (Eq. 2).
struct ProjectionPair {
  Mat6 P_U = Mat6::Zero();      // onto U, the preferred directions
  Mat6 P_V = Mat6::Identity();  // onto V = ker(D^T), P_V = I - P_U
};

// Up to 3 linear and 3 angular units, possibly none of either kind. Directions
// are normalised at construction: P_U = D (D^T D)^-1 D^T does not depend on the
// length of D's columns. Nothing here allocates after construction.
class VirtualFixture {
 public:
  static constexpr int kMaxUnitsPerKind = 3;
  // Two unit directions closer than this (sine of the angle between them, or
  // the volume of three) count as linearly dependent.
  static constexpr double kIndependenceTolerance = 1e-6;

  // Validates the units and throws std::invalid_argument naming the offending
  // unit: non-finite or zero-length direction, more than three of a kind, or
  // a unit linearly dependent on the ones before it. Units in different frames
  // are checked with the TCP on the target at orientation q_B_tar_nominal;
  // they can still become dependent as the tool turns, which Projections()
  // reports.
  explicit VirtualFixture(const std::vector<VirtualUnit>& units,
                          const Quat& q_B_tar_nominal = Quat::Identity());
  // A path fixture (controller/path.h): the path gives the one linear unit,
  // its tangent at the TCP's closest point; `units` may only be angular
  // (throws ParameterError naming the first linear one).
  VirtualFixture(const std::vector<VirtualUnit>& units, const Quat& q_B_tar_nominal, std::shared_ptr<const Path> path);
  // A surface fixture (controller/surface.h): the surface gives the two
  // linear units, its tangent plane at the TCP's closest point; `units` may
  // only be angular (as for a path).
  VirtualFixture(const std::vector<VirtualUnit>& units, const Quat& q_B_tar_nominal,
                 std::shared_ptr<const Surface> surface);

  // The path, if this is a path fixture (else null).
  const Path* path() const { return path_.get(); }
  // The surface, if this is a surface fixture (else null).
  const Surface* surface() const { return surface_.get(); }
  // Boundary fixtures (controller/boundary.h) on top of the units or path:
  // set once, before the fixture is used.
  void SetBoundaries(std::vector<Boundary> boundaries);
  const std::vector<Boundary>& boundaries() const;
  // Eq. (13)'s reading, for the error this fixture measures.
  void set_error_angle(ErrorAngle angle) { error_angle_ = angle; }
  ErrorAngle error_angle() const { return error_angle_; }
  // Eq. (11)-(14)'s reading of the orientation error.
  void set_orientation_error(OrientationError e) { orientation_error_ = e; }
  OrientationError orientation_error() const { return orientation_error_; }

  int num_linear() const { return num_[0]; }
  int num_angular() const { return num_[1]; }
  const std::vector<VirtualUnit>& units() const { return units_; }

  // Eq. (2): D in C, 6 x (p + k), linear columns first, unit-length columns.
  using DMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
  DMatrix D_C(const Quat& q_B_tcp, const Quat& q_B_tar) const;

  // Eq. (3)-(4) at the given orientations. Returns false, leaving *out
  // untouched, if units in different frames have become linearly dependent.
  bool Projections(const Quat& q_B_tcp, const Quat& q_B_tar,
                   ProjectionPair* out) const;

  // The allowed rotation axes of the orientation fixture, in C: each angular
  // unit's direction as it stands at the target (for a TCP unit, the tool's
  // axis when the tool is on target). For base and target units this equals
  // the unit's column of D; it is what the deviation error measures against.
  // Returns k, the number of angular units.
  int FixtureAxes_C(const Quat& q_B_tcp, const Quat& q_B_tar,
                    std::array<Vec3, kMaxUnitsPerKind>* axes_C) const;

 private:
  struct Unit {
    UnitFrame frame;
    Vec3 direction;  // unit length, in `frame`
  };
  // Rotates the units of one kind into C; returns how many there are.
  int Directions_C(int kind, const Mat3& R_B_tcp, const Mat3& R_B_tar,
                   std::array<Vec3, kMaxUnitsPerKind>* u_C) const;

  std::vector<VirtualUnit> units_;                          // as given
  std::array<std::array<Unit, kMaxUnitsPerKind>, 2> unit_;  // [kind][i]
  std::array<int, 2> num_ = {0, 0};                         // [kind]
  std::shared_ptr<const Path> path_;                        // shared: a fixture is copied per run
  std::shared_ptr<const Surface> surface_;                  // likewise
  std::shared_ptr<const std::vector<Boundary>> boundaries_; // likewise; null: none
  ErrorAngle error_angle_ = ErrorAngle::kFull;
  OrientationError orientation_error_ = OrientationError::kNearest;
};

// Orthogonal projector onto span{u[0..n-1]} in R^3 (n <= 3, unit vectors),
// in closed form: 0, u u^T, I - n n^T with n = u0 x u1, or I. Returns false if
// the vectors are linearly dependent.
bool SpanProjector(const std::array<Vec3, 3>& u, int n, Mat3* P);

}  // namespace vfsim
