// A surface fixture: the TCP guided over the surface of a region, at an
// offset outside it (anatomy: a probe kept on an organ, a burr on the planned
// surface of a bone; the region a closed mesh's, sim/mesh_region.h). Each
// tick the TCP's closest point on the offset surface becomes the fixture's
// local centre and the surface's tangent plane there its two linear units;
// the deviation error is the distance to that point, along the surface's
// normal. It is the path fixture (controller/path.h) one dimension up.
#pragma once

#include <memory>
#include <string>

#include "controller/boundary.h"
#include "controller/spatial.h"
#include "controller/unit_frame.h"

namespace vfsim {

struct SurfaceSpec {
  UnitFrame frame = UnitFrame::kBase;  // kBase or kTarget (the surface moves with the target)
  // The model's mesh geom whose surface guides; the scenario loader builds
  // `region` from it, in `frame`.
  std::string geom;
  std::shared_ptr<const RegionDistance> region;
  double offset_m = 0;  // the guided points lie this far outside the surface
};

struct SurfacePoint {
  Vec3 point_B = Vec3::Zero();      // the closest point of the offset surface, base frame
  Vec3 normal_B = Vec3::UnitZ();    // the surface's outward unit normal there, base frame
  double distance_m = 0;            // the TCP's signed distance from the offset surface, positive outside
};

class Surface {
 public:
  // Throws ParameterError naming the field (region, offset, frame).
  explicit Surface(SurfaceSpec spec);
  // The closest point to p_B (with the surface placed at target when it is
  // in the target frame). No allocation.
  SurfacePoint Closest(const Vec3& p_B, const Pose& target) const;
  const SurfaceSpec& spec() const { return spec_; }

 private:
  SurfaceSpec spec_;
};

}  // namespace vfsim
