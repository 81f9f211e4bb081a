// The path fixture's geometry.
#include "controller/path.h"

#include <algorithm>
#include <cmath>

#include "controller/parameter_check.h"

namespace vfsim {

namespace {

constexpr int kSamplesPerSpan = 32;  // a smooth curve's polyline: 32 chords between waypoints

// Uniform Catmull-Rom between p1 and p2 at u in [0, 1].
Vec3 CatmullRom(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return 0.5 * ((2 * p1) + (-p0 + p2) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u2 + (-p0 + 3 * p1 - 3 * p2 + p3) * u3);
}

// PathSpec's field of waypoint i, as ParameterError names it (the caller maps it to its input's key).
std::string WaypointKey(std::size_t i) { return "waypoints[" + std::to_string(i) + "]"; }

}  // namespace

Path::Path(const PathSpec& spec) : frame_(spec.frame) {
  VFSIM_DEMAND(spec.frame != UnitFrame::kTcp && IsNonNegative(spec.corner_blend_m),
               "a base or target frame, a corner blend >= 0");
  if (spec.waypoints_m.size() < 2)
    throw ParameterError("waypoints", std::to_string(spec.waypoints_m.size()) + " waypoints",
                         "at least 2");
  for (std::size_t i = 0; i < spec.waypoints_m.size(); ++i) {
    if (!spec.waypoints_m[i].allFinite()) throw ParameterError(WaypointKey(i), "not finite", "finite numbers");
    if (i > 0 && (spec.waypoints_m[i] - spec.waypoints_m[i - 1]).norm() < 1e-6)
      throw ParameterError(WaypointKey(i), "the same point as the waypoint before it",
                           "consecutive waypoints at least 0.001 mm apart");
  }
  const std::vector<Vec3>& w = spec.waypoints_m;
  if (spec.smooth) {
    // End tangents by reflection: the curve starts and ends along its chords.
    const std::size_t n = w.size();
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const Vec3 p0 = i == 0 ? 2 * w[0] - w[1] : w[i - 1];
      const Vec3 p3 = i + 2 == n ? 2 * w[n - 1] - w[n - 2] : w[i + 2];
      for (int k = 0; k < kSamplesPerSpan; ++k) v_.push_back(CatmullRom(p0, w[i], w[i + 1], p3, double(k) / kSamplesPerSpan));
    }
    v_.push_back(w.back());
  } else {
    v_ = w;
  }
  s_.assign(1, 0.0);
  for (std::size_t i = 1; i < v_.size(); ++i) {
    const Vec3 d = v_[i] - v_[i - 1];
    t_.push_back(d.normalized());
    s_.push_back(s_.back() + d.norm());
  }
  // A smooth curve's chords are short: its tangent is blended over them, so
  // that it is continuous too.
  smooth_ = spec.smooth;
  blend_m_ = spec.corner_blend_m;
}

Vec3 Path::Tangent(double s) const {
  const std::size_t n = t_.size();
  s = std::clamp(s, 0.0, s_.back());
  std::size_t i = static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
  i = std::min(i == 0 ? 0 : i - 1, n - 1);  // the segment [s_i, s_i+1] holding s
  // Blend over b of arc length each side of an inner vertex, at most half a
  // segment; a smooth curve's samples over half a chord each side.
  const auto half_blend = [&](std::size_t seg) {
    const double half = 0.5 * (s_[seg + 1] - s_[seg]);
    return smooth_ ? half : std::min(blend_m_, half);
  };
  Vec3 t = t_[i];
  const double from_start = s - s_[i], to_end = s_[i + 1] - s;
  if (i > 0) {
    const double b = std::min(half_blend(i), half_blend(i - 1));
    if (b > 0 && from_start < b) t = (0.5 + 0.5 * from_start / b) * t_[i] + (0.5 - 0.5 * from_start / b) * t_[i - 1];
  }
  if (i + 1 < n) {
    const double b = std::min(half_blend(i), half_blend(i + 1));
    if (b > 0 && to_end < b) t = (0.5 + 0.5 * to_end / b) * t_[i] + (0.5 - 0.5 * to_end / b) * t_[i + 1];
  }
  const double norm = t.norm();
  return norm > 1e-12 ? Vec3(t / norm) : t_[i];  // a full reversal: the segment's own
}

PathPoint Path::Closest(const Vec3& p_B, const Pose& target) const {
  // Into the path's frame.
  Vec3 p = p_B;
  Mat3 R = Mat3::Identity();
  if (frame_ == UnitFrame::kTarget) {
    R = target.q_B.toRotationMatrix();
    p = R.transpose() * (p_B - target.p_B);
  }
  double best = INFINITY, best_s = 0;
  bool beyond = false;
  Vec3 best_point = v_[0];
  for (std::size_t i = 0; i < t_.size(); ++i) {
    const double len = s_[i + 1] - s_[i];
    const double along = (p - v_[i]).dot(t_[i]);
    const double u = std::clamp(along, 0.0, len);
    const Vec3 c = v_[i] + u * t_[i];
    const double d = (p - c).squaredNorm();
    if (d < best) {
      best = d, best_s = s_[i] + u, best_point = c;
      beyond = (i == 0 && along < 0) || (i + 1 == t_.size() && along > len);
    }
  }
  PathPoint out;
  out.s_m = best_s;
  out.beyond_end = beyond;
  const Vec3 t = Tangent(best_s);
  if (frame_ == UnitFrame::kTarget) {
    out.point_B = target.p_B + R * best_point;
    out.tangent_B = R * t;
  } else {
    out.point_B = best_point;
    out.tangent_B = t;
  }
  return out;
}

}  // namespace vfsim
