// Boundary (forbidden-region) fixtures: a half-space, a sphere, an infinite
// cylinder or a closed triangle mesh (anatomy: sim/mesh_region.h), as a region
// the TCP (a ball of the tool's clearance about it) must keep out of or stay
// in, fixed in the base frame or moving with the target; with a shaft, balls
// of the clearance along the tool's axis as well. The loop enforces
// them under every law (sim/closed_loop.h), as it does the twist limits. Near the boundary the admittance toward it
// falls linearly to zero over `influence_m`, so a hand pushing into a wall
// slows the tool to a stop at it (the paper's "defining boundaries along
// preferred directions" through c_U); past it (servo lag), the motion toward
// it is replaced by a pull back at the compensation's rate, k_V times the depth.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "controller/enum_names.h"
#include "controller/spatial.h"
#include "controller/unit_frame.h"

namespace vfsim {

enum class BoundaryShape { kHalfSpace, kSphere, kCylinder, kMesh };
enum class BoundarySide { kKeepOut, kKeepIn };
VFSIM_ENUM_NAMES(BoundaryShape, kBoundaryShapeNames,
    {BoundaryShape::kHalfSpace, "half_space"}, {BoundaryShape::kSphere, "sphere"},
    {BoundaryShape::kCylinder, "cylinder"}, {BoundaryShape::kMesh, "mesh"})
VFSIM_ENUM_NAMES(BoundarySide, kBoundarySideNames,
    {BoundarySide::kKeepOut, "keep_out"}, {BoundarySide::kKeepIn, "keep_in"})

// A region whose signed distance the controller cannot compute itself (a
// mesh's, from a distance library: sim/mesh_region.h), in the boundary's frame.
class RegionDistance {
 public:
  virtual ~RegionDistance() = default;
  // At p: g, the signed distance to the region's surface, positive inside,
  // and *n, its unit gradient (pointing into the region). No allocation.
  virtual double SignedDistance(const Vec3& p, Vec3* n) const = 0;
};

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
  // The tool's radius about the TCP (a drill bit's): the boundary is held
  // this far from the TCP, every distance reported from the ball's surface.
  double clearance_m = 0;
  // The tool's shaft held too: the segment this long from the TCP back along
  // the tool's axis (the TCP frame's -z: a bit from its tip toward the
  // chuck), as balls of the clearance along it. 0: the tip alone.
  double shaft_m = 0;
  // mesh: the model's geom (a mesh geom on a body welded to the world) whose
  // mesh, as placed, is the region; the scenario loader builds `region`.
  std::string geom;
  std::shared_ptr<const RegionDistance> region;
  // false: the region is only watched (contacts recorded, the motion not
  // limited): how near a law comes to it on its own.
  bool enforce = true;
};

struct BoundaryDistance {
  double d_m = 0;                    // distance from the boundary, positive on the allowed side
  Vec3 toward_B = Vec3::UnitX();     // unit direction towards the boundary (into the forbidden side), base frame
};

// One of the tool's points a tick looks at: its offset from the TCP (base
// frame) and its distance from a boundary.
struct ToolPoint {
  Vec3 r_B = Vec3::Zero();
  BoundaryDistance at;
};

class Boundary {
 public:
  // A shaft's points: spaced by the clearance (0.5 mm at the least), at most
  // this many along it.
  static constexpr int kMaxShaftPoints = 64;
  using ToolPoints = std::array<ToolPoint, kMaxShaftPoints + 1>;

  // Throws ParameterError naming `key` (its scenario key, e.g.
  // "fixture.boundaries[0]") plus the field for a degenerate boundary.
  Boundary(const BoundarySpec& spec, const std::string& key);

  BoundaryDistance At(const Vec3& p_B, const Pose& target) const;
  // The tool's points that may be within `need_m` of the boundary (or its
  // influence, if more): the TCP at p_B first, then, with a shaft, points
  // along it from p_B toward shaft_B (a unit vector, base frame). A point is
  // skipped where the distance of the last one looked at, less the way
  // between them, is more than that: the distance is 1-Lipschitz, so no
  // skipped point is nearer. Returns how many were looked at. No allocation.
  int Near(const Vec3& p_B, const Vec3& shaft_B, const Pose& target, double need_m, ToolPoints* out) const;
  // The linear velocity v_B (base frame) of a TCP at distance b from the
  // boundary (At's), limited: its part toward the boundary scaled by
  // clamp(d / influence, 0, 1), or, past the boundary, replaced by
  // k_V * depth away from it. No allocation.
  Vec3 Limit(const Vec3& v_B, const BoundaryDistance& b, double k_V_per_s) const;
  const BoundarySpec& spec() const { return spec_; }

 private:
  BoundarySpec spec_;  // directions normalised
};

}  // namespace vfsim
