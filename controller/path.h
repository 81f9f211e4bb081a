// A path fixture, Bettini's original: the TCP is guided along a polyline
// through waypoints, or a smooth curve through them (Catmull-Rom, sampled
// finely), given in the base frame or in the target frame (then it moves with
// the target). Each tick the TCP's closest point on the path becomes the
// fixture's local centre and the path's tangent there its one linear unit;
// the deviation error is the distance to that point. The tangent is blended
// over corner_blend_m of arc length on either side of a corner, so the
// preferred direction turns continuously through it. Past an end, the error
// is the whole vector to the end point: autonomous compensation pulls the tool
// back like a spring there, and the admittance along the tangent still lets
// the user come back.
#pragma once

#include <vector>

#include "controller/spatial.h"
#include "controller/virtual_fixture.h"

namespace vfsim {

struct PathSpec {
  UnitFrame frame = UnitFrame::kBase;  // kBase or kTarget
  std::vector<Vec3> waypoints_m;       // in `frame`, at least 2, consecutive ones apart
  bool smooth = false;                 // a Catmull-Rom curve through the waypoints
  double corner_blend_m = 0.005;       // arc length over which a corner's tangent turns, each side
};

struct PathPoint {
  Vec3 point_B = Vec3::Zero();    // the closest point on the path, base frame
  Vec3 tangent_B = Vec3::UnitX(); // the (blended) unit tangent there, base frame
  double s_m = 0;                 // its arc length from the first waypoint
  bool beyond_end = false;        // the TCP is past an end of the path (the end point is closest)
};

class Path {
 public:
  // Throws ParameterError naming the scenario key (fixture.path.*) for a
  // degenerate path: fewer than 2 waypoints, two consecutive ones closer than
  // 1 micrometre, a non-finite value, a frame other than base or target, a
  // negative blend.
  explicit Path(const PathSpec& spec);

  // The closest point to p_B (with the path placed at target when it is in
  // the target frame). No allocation.
  PathPoint Closest(const Vec3& p_B, const Pose& target) const;
  // The blended tangent at arc length s, in the path's frame.
  Vec3 Tangent(double s_m) const;
  double length_m() const { return s_.back(); }
  UnitFrame frame() const { return frame_; }
  // The vertices of the polyline (the samples of a smooth curve), path frame.
  const std::vector<Vec3>& vertices() const { return v_; }

 private:
  UnitFrame frame_;
  std::vector<Vec3> v_;   // vertices, path frame
  std::vector<double> s_; // arc length at each vertex
  std::vector<Vec3> t_;   // each segment's unit tangent
  double blend_m_ = 0;
  bool smooth_ = false;
};

}  // namespace vfsim
