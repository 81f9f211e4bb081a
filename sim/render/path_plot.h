// A 3-D plot of paths: each path a polyline in its own colour inside a box
// whose axes are each scaled to the same side (as 3-D plots do), ticks on the
// three edges nearest the camera, a caption and a legend. Drawn as a MuJoCo
// scene of its own in the offscreen context.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "sim/render/offscreen_renderer.h"

namespace vfsim {

struct PathPlot {
  std::string caption;
  std::array<std::string, 3> axis_names{"x (mm)", "y (mm)", "z (mm)"};
  std::vector<std::vector<Vec3>> paths;  // in the axes' unit
  std::vector<std::string> legend;       // one per path, in the paths' colours (PlotColour)
};

// Draws the plot into r's whole frame, the scene's lights taken from d, and
// returns the pixels (RGB, top row first).
const std::vector<std::uint8_t>& DrawPathPlot(OffscreenRenderer* r, const mjData* d, const PathPlot& plot);

}  // namespace vfsim
