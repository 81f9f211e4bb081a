// Framing a workspace with a free camera.
#include "sim/render/camera_view.h"

#include <algorithm>
#include <cmath>

#include "controller/units.h"

namespace vfsim {

namespace {

// MuJoCo's free camera: it looks along forward from lookat - distance * forward.
Vec3 Forward(double azimuth_deg, double elevation_deg) {
  const double az = DegToRad(azimuth_deg), el = DegToRad(elevation_deg);
  return Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

}  // namespace

bool ProjectToPicture(const FreeView& v, double fovy_deg, double aspect, const Vec3& p, double* x, double* y) {
  const Vec3 f = Forward(v.azimuth_deg, v.elevation_deg);
  const Vec3 eye = v.lookat - v.distance_m * f;
  const Vec3 right = f.cross(Vec3::UnitZ()).normalized();
  const Vec3 up = right.cross(f);
  const Vec3 r = p - eye;
  const double depth = r.dot(f);
  if (depth <= 1e-9) return false;
  const double t = std::tan(fovy_deg * kPi / 360);
  *x = r.dot(right) / (depth * t * aspect);
  *y = r.dot(up) / (depth * t);
  return true;
}

FreeView FrameWorkspace(const std::vector<Vec3>& points, double fovy_deg, double aspect, double azimuth_deg,
                        double elevation_deg, double min_radius_m) {
  FreeView v;
  v.azimuth_deg = azimuth_deg, v.elevation_deg = elevation_deg;
  if (points.empty()) return v;
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  v.lookat = (lo + hi) / 2;
  double radius = min_radius_m;
  for (const Vec3& p : points) radius = std::max(radius, (p - v.lookat).norm());
  // The sphere about the centre fits the narrower of the two half-angles, 10 % spare.
  const double half_y = fovy_deg * kPi / 360, half_x = std::atan(std::tan(half_y) * aspect);
  v.distance_m = 1.1 * radius / std::sin(std::min(half_x, half_y));
  return v;
}

}  // namespace vfsim
