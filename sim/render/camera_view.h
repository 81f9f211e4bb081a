// A free camera's view (MuJoCo's mjvCamera of type free: a point looked at,
// a distance, an azimuth and an elevation), framing a set of points, and
// where a point lands in the picture: pure geometry, no GL.
#pragma once

#include <vector>

#include "controller/spatial.h"

namespace vfsim {

struct FreeView {
  Vec3 lookat = Vec3::Zero();  // m, base (= world) frame
  double distance_m = 1.5;
  double azimuth_deg = 138;    // MuJoCo's: the view direction's heading about world z
  double elevation_deg = -23;  // negative: from above
};

// The view from azimuth/elevation that holds every point (and a margin)
// inside a picture of vertical field of view fovy_deg and width/height
// `aspect`, the points' bounding box centred. At least min_radius_m of scene
// around the centre, so that a single point still shows its surroundings.
FreeView FrameWorkspace(const std::vector<Vec3>& points, double fovy_deg, double aspect, double azimuth_deg,
                        double elevation_deg, double min_radius_m = 0.2);

// Where p lands: x, y in [-1, 1] across the picture's width and height (y
// up), as MuJoCo's free camera projects it; false if p is behind the camera.
bool ProjectToPicture(const FreeView& view, double fovy_deg, double aspect, const Vec3& p, double* x, double* y);

}  // namespace vfsim
