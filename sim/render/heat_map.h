// A table of numbers as a heat map, drawn offscreen with MuJoCo's 2-D
// drawing (mjr_rectangle, mjr_label) in the plots' context: a row per
// label on the left, a column per label on top, each cell its value's colour
// (white at zero, red rising, blue falling, full at +-`full`) and its number.
#pragma once

#include <string>
#include <vector>

#include "sim/render/offscreen_renderer.h"

namespace vfsim {

struct HeatMap {
  std::string heading;
  std::vector<std::string> rows, columns;
  std::vector<std::vector<double>> values;  // [row][column]; NaN: not measured (grey, "n/a")
  double full = 2;
  std::string note;  // under the table
};

// The cell's colour for a value (RGB in 0..1).
void HeatColour(double value, double full, float rgb[3]);

// Draws the map into r's whole frame and returns the pixels (RGB, top row first).
const std::vector<std::uint8_t>& DrawHeatMap(OffscreenRenderer* r, const HeatMap& map);

}  // namespace vfsim
