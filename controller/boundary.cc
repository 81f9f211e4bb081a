// The boundary fixtures' geometry and their limit on the commanded velocity.
#include "controller/boundary.h"

#include <algorithm>
#include <cmath>

#include "controller/parameter_check.h"

namespace vfsim {

Boundary::Boundary(const BoundarySpec& spec, const std::string& key) : spec_(spec) {
  // Each field's bounds are the schema's; the geometry is judged here.
  VFSIM_DEMAND(spec.frame != UnitFrame::kTcp && spec.point_m.allFinite() && IsPositive(spec.influence_m) &&
                   (spec.shape == BoundaryShape::kHalfSpace || IsPositive(spec.radius_m)),
               "a base or target frame, a finite point, radius and influence > 0");
  VFSIM_DEMAND(std::isfinite(spec.clearance_m) && spec.clearance_m >= 0, "a clearance >= 0");
  VFSIM_DEMAND(std::isfinite(spec.shaft_m) && spec.shaft_m >= 0, "a shaft >= 0");
  if (spec.shape == BoundaryShape::kMesh && !spec.region)
    throw ParameterError(key + ".geom", spec.geom.empty() ? "not given" : "'" + spec.geom + "' not built",
                         "the model's mesh geom whose mesh is the region");
  if (spec.shape == BoundaryShape::kHalfSpace) {
    if (!(spec.normal.allFinite() && spec.normal.norm() > 1e-9))
      throw ParameterError(key + ".normal", "zero length", "a non-zero 3-vector");
    spec_.normal.normalize();
  }
  if (spec.shape == BoundaryShape::kCylinder) {
    if (!(spec.axis.allFinite() && spec.axis.norm() > 1e-9))
      throw ParameterError(key + ".axis", "zero length", "a non-zero 3-vector");
    spec_.axis.normalize();
  }
}

BoundaryDistance Boundary::At(const Vec3& p_B, const Pose& target) const {
  // Into the boundary's frame.
  Mat3 R = Mat3::Identity();
  Vec3 p = p_B;
  if (spec_.frame == UnitFrame::kTarget) {
    R = target.q_B.toRotationMatrix();
    p = R.transpose() * (p_B - target.p_B);
  }
  // g: signed distance, positive inside the region; n: its gradient (into the region).
  double g = 0;
  Vec3 n = Vec3::UnitZ();
  const Vec3 r = p - spec_.point_m;
  switch (spec_.shape) {
    case BoundaryShape::kHalfSpace:
      g = r.dot(spec_.normal);
      n = spec_.normal;
      break;
    case BoundaryShape::kSphere: {
      const double len = r.norm();
      g = spec_.radius_m - len;
      n = len > 1e-12 ? Vec3(-r / len) : Vec3::UnitZ();  // at the centre any direction is as near
      break;
    }
    case BoundaryShape::kCylinder: {
      const Vec3 radial = r - r.dot(spec_.axis) * spec_.axis;
      const double len = radial.norm();
      g = spec_.radius_m - len;
      n = len > 1e-12 ? Vec3(-radial / len) : spec_.axis.unitOrthogonal();
      break;
    }
    case BoundaryShape::kMesh:
      g = spec_.region->SignedDistance(p, &n);
      break;
  }
  BoundaryDistance out;
  // The tool's ball: its surface, not the TCP, keeps the distance.
  if (spec_.side == BoundarySide::kKeepOut) {
    out.d_m = -g - spec_.clearance_m;  // allowed outside the region
    out.toward_B = R * n;
  } else {
    out.d_m = g - spec_.clearance_m;  // allowed inside it
    out.toward_B = -(R * n);
  }
  return out;
}

int Boundary::Near(const Vec3& p_B, const Vec3& shaft_B, const Pose& target, double need_m, ToolPoints* out) const {
  (*out)[0] = ToolPoint{Vec3::Zero(), At(p_B, target)};
  if (!(spec_.shaft_m > 0)) return 1;
  const int segments = std::clamp(static_cast<int>(std::ceil(spec_.shaft_m / std::max(spec_.clearance_m, 5e-4))), 1,
                                  kMaxShaftPoints);
  const double step = spec_.shaft_m / segments, need = std::max(need_m, spec_.influence_m);
  int n = 1;
  double last_t = 0, last_d = (*out)[0].at.d_m;
  for (int k = 1; k <= segments; ++k) {
    const double t = k * step;
    if (last_d - (t - last_t) > need) continue;
    const Vec3 r = t * shaft_B;
    (*out)[n++] = ToolPoint{r, At(p_B + r, target)};
    last_t = t;
    last_d = (*out)[n - 1].at.d_m;
  }
  return n;
}

Vec3 Boundary::Limit(const Vec3& v_B, const BoundaryDistance& b, double k_V_per_s) const {
  const double toward = v_B.dot(b.toward_B);
  if (b.d_m < 0)  // past it: away from it at k_V * depth at least
    return v_B + (std::min(toward, -k_V_per_s * -b.d_m) - toward) * b.toward_B;
  if (toward <= 0) return v_B;  // moving away: untouched
  const double scale = std::clamp(b.d_m / spec_.influence_m, 0.0, 1.0);
  return v_B - (1 - scale) * toward * b.toward_B;
}

}  // namespace vfsim
