// The surface fixture's geometry.
#include "controller/surface.h"

#include <cmath>

#include "controller/parameter_check.h"

namespace vfsim {

Surface::Surface(SurfaceSpec spec) : spec_(std::move(spec)) {
  if (!spec_.region) throw ParameterError("geom", "no region", "a closed mesh geom of the model");
  if (spec_.frame == UnitFrame::kTcp) throw ParameterError("frame", "tcp", "base or target");
  if (!(std::isfinite(spec_.offset_m) && spec_.offset_m >= 0))
    throw ParameterError("offset", "negative or not finite", "a distance >= 0");
}

SurfacePoint Surface::Closest(const Vec3& p_B, const Pose& target) const {
  const bool moving = spec_.frame == UnitFrame::kTarget;
  const Mat3 R = moving ? target.q_B.toRotationMatrix() : Mat3::Identity();
  const Vec3 p = moving ? Vec3(R.transpose() * (p_B - target.p_B)) : p_B;
  Vec3 n;  // into the region
  const double g = spec_.region->SignedDistance(p, &n);  // positive inside
  SurfacePoint out;
  // Along -n by g reaches the surface, by the offset more the offset surface.
  out.distance_m = -g - spec_.offset_m;
  out.point_B = p - (g + spec_.offset_m) * n;
  out.normal_B = -n;
  if (moving) {
    out.point_B = target.p_B + R * out.point_B;
    out.normal_B = R * out.normal_B;
  }
  return out;
}

}  // namespace vfsim
