// Boundary (forbidden-region) fixtures: a half-space, a sphere or an infinite
// cylinder, as a region the TCP must keep out of or stay in, fixed in the base
// frame or moving with the target. Near the boundary the admittance toward it
// falls linearly to zero over `influence_m`, so a hand pushing into a wall
// slows the tool to a stop at it (the paper's "defining boundaries along
// preferred directions" through c_U); past it (servo lag), the motion toward
// it is replaced by a pull back at the compensation's rate, k_V times the depth.
#pragma once

#include "controller/enum_names.h"
#include "controller/spatial.h"
#include "controller/unit_frame.h"

namespace vfsim {

enum class BoundaryShape { kHalfSpace, kSphere, kCylinder };
enum class BoundarySide { kKeepOut, kKeepIn };
VFSIM_ENUM_NAMES(BoundaryShape, kBoundaryShapeNames,
    {BoundaryShape::kHalfSpace, "half_space"}, {BoundaryShape::kSphere, "sphere"},
    {BoundaryShape::kCylinder, "cylinder"})
VFSIM_ENUM_NAMES(BoundarySide, kBoundarySideNames,
    {BoundarySide::kKeepOut, "keep_out"}, {BoundarySide::kKeepIn, "keep_in"})

struct BoundarySpec {
  BoundaryShape shape = BoundaryShape::kHalfSpace;
  BoundarySide side = BoundarySide::kKeepOut;
  UnitFrame frame = UnitFrame::kBase;  // kBase or kTarget
  // The region: the half-space (x - point) . normal > 0; the ball |x - point|
  // < radius; the cylinder of that radius about the line through point along
  // axis. keep_out forbids the region, keep_in allows only it.
  Vec3 point_m = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // half-space, any length
  Vec3 axis = Vec3::UnitZ();    // cylinder, any length
  double radius_m = 0.05;       // sphere, cylinder
  double influence_m = 0.01;    // the admittance toward the boundary falls to zero over this
};

struct BoundaryDistance {
  double d_m = 0;                    // distance from the boundary, positive on the allowed side
  Vec3 toward_B = Vec3::UnitX();     // unit direction towards the boundary (into the forbidden side), base frame
};

class Boundary {
 public:
  // Throws ParameterError naming `key` (its scenario key, e.g.
  // "fixture.boundaries[0]") plus the field for a degenerate boundary.
  Boundary(const BoundarySpec& spec, const std::string& key);

  BoundaryDistance At(const Vec3& p_B, const Pose& target) const;
  // The linear velocity v_B (base frame) of a TCP at p_B, limited: its part
  // toward the boundary scaled by clamp(d / influence, 0, 1), or, past the
  // boundary, replaced by k_V * depth away from it. No allocation.
  Vec3 Limit(const Vec3& v_B, const Vec3& p_B, const Pose& target, double k_V_per_s) const;
  const BoundarySpec& spec() const { return spec_; }

 private:
  BoundarySpec spec_;  // directions normalised
};

}  // namespace vfsim
