// 2-D line plots drawn offscreen with MuJoCo's own figure renderer
// (mjr_figure), into the same OSMesa context as the scenes: no plotting
// library to install. A plot is one or more panels stacked top to bottom.
#pragma once

#include <string>
#include <vector>

#include "sim/render/offscreen_renderer.h"

namespace vfsim {

struct Series {
  std::string name;  // in the legend
  std::vector<double> x, y;
  float rgb[3] = {0, 0, 0};
};

struct Panel {
  std::string title;   // above the panel
  std::string xlabel;  // under the x axis, with its unit
  std::string ylabel;  // beside the y axis, with its unit
  std::vector<Series> series;
  bool legend = true;  // the first panel's series make the figure's legend
};

// A series as (x, y) points, at most MuJoCo's 1000 a line: longer ones keep
// each stretch's minimum and maximum, in order, so no peak is lost.
std::vector<std::pair<double, double>> ThinSeries(const Series& s);

// The plot's colours for up to 8 series, readable on white and in grey.
const float* PlotColour(int i);

// Draws the panels into r's whole frame, heading on top, and returns the
// pixels (RGB, top row first). Series are thinned by ThinSeries.
const std::vector<std::uint8_t>& DrawPlot(OffscreenRenderer* r, const std::string& heading,
                                          const std::vector<Panel>& panels);

}  // namespace vfsim
